# The two commands a new user needs (see README.md):
#   make run    install what is missing, build the command-line tool (release) and run the
#               main job
#   make test   install what is missing, build and run the whole suite: release build + tests,
#               then the same tests built with clang under AddressSanitizer + UBSan,
#               then the clang-format check.
# Both are idempotent and safe to re-run.

JOBS ?= $(shell nproc)
OUT ?= cbfstl-out

.PHONY: all deps configure release cli sanitize run test test-release test-sanitize format \
	format-check bench clean

all: release

deps:
	@scripts/install-deps.sh

configure: deps
	cmake --preset release

release: configure
	cmake --build --preset release -j $(JOBS)

# The main job needs the command-line tool and what it links (build preset `cli`), not the
# test suite, the benchmarks or the video plugin: a fresh `make run` compiles a third as much.
cli: configure
	cmake --build --preset cli -j $(JOBS)

sanitize: deps
	cmake --preset sanitize
	cmake --build --preset sanitize -j $(JOBS)

run: cli
	scripts/run-main-job.sh build/release $(OUT)

test-release: release
	ctest --preset release -j $(JOBS)

test-sanitize: sanitize
	ctest --preset sanitize -j $(JOBS)

test: test-release test-sanitize format-check
	@echo "make test: all suites passed"

format:
	scripts/format.sh fix

format-check: deps
	scripts/format.sh check

bench: deps
	cmake --preset bench
	cmake --build --preset bench -j $(JOBS)
	scripts/run-benchmarks.sh build/bench

clean:
	rm -rf build
