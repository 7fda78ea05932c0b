#!/usr/bin/env bash
# Builds the libFuzzer target over the scenario loader (tests/fuzz, clang only) and runs it for
# a bounded time from the seed corpus. Fails on any crash, sanitizer report, abort (an
# exception other than cbfstl::Error) or hang.
# Usage: io_scenario_fuzz.test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
source="$2"
if ! command -v clang++-14 >/dev/null; then
  echo "clang++-14 not found: fuzz test skipped"
  exit 0
fi
fuzz_build="$build/fuzz-build-io"
cmake -S "$source/tests/fuzz" -B "$fuzz_build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=Release -DCBFSTL_FUZZ_IO=ON >/dev/null
cmake --build "$fuzz_build" -j2 --target io_scenario_fuzz
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp "$source"/tests/fuzz/corpus/io_scenario/*.yaml "$corpus/"
# Crash reproducers (if any) go to the build dir, not the source tree.
"$fuzz_build/io_scenario_fuzz" -max_total_time="${IO_FUZZ_SECONDS:-20}" -seed=1 -max_len=4096 \
  -timeout=10 -artifact_prefix="$fuzz_build/" -print_final_stats=1 "$corpus"
