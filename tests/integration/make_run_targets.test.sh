#!/usr/bin/env bash
# `make run` builds only what the main job needs (issue 15, item 15): the build preset `cli`,
# whose one target is the command-line tool, and that target's closure holds no test, benchmark
# or video-plugin build step. `make test` (the `release` preset) still builds everything.
# Usage: make_run_targets.test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build="$1"
source_dir="$2"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# The recipe, without running it: the tool's preset, never the full build.
recipe=$(make -n -C "$source_dir" run OUT=unused 2>&1)
case "$recipe" in *"cmake --build --preset cli"*) ;; *) fail "make run does not build the cli preset: $recipe" ;; esac
case "$recipe" in *"cmake --build --preset release"*) fail "make run builds everything: $recipe" ;; esac
tests_recipe=$(make -n -C "$source_dir" test-release 2>&1)
case "$tests_recipe" in *"cmake --build --preset release "*) ;; *) fail "make test-release does not build everything: $tests_recipe" ;; esac

targets=$(python3 -c "
import json, sys
presets = json.load(open(sys.argv[1]))['buildPresets']
print(' '.join(next(p for p in presets if p['name'] == 'cli').get('targets', [])))" \
  "$source_dir/CMakePresets.json")
[ "$targets" = "cbfstl_cli" ] || fail "build preset cli targets '$targets', expected cbfstl_cli"

# What building that target runs, from an empty build directory: the tool and its libraries.
commands=$(ninja -C "$build" -t commands cbfstl_cli)
outputs=$(printf '%s\n' "$commands" | grep -o ' -o [^ ]*' | sed 's/^ -o //')
[ -n "$outputs" ] || fail "no build step for cbfstl_cli"
printf '%s\n' "$outputs" | grep -q '^apps/cbfstl/cbfstl$' || fail "cbfstl_cli does not link the tool"
unwanted=$(printf '%s\n' "$outputs" | grep -E '^(tests|bench)/|cbfstl-video|src/video/' || true)
[ -z "$unwanted" ] && echo "cbfstl_cli: $(printf '%s\n' "$commands" | wc -l) of $(ninja -C "$build" -t commands | wc -l) build steps" ||
  fail "the main job builds more than it needs: $unwanted"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all make_run_targets checks passed"
