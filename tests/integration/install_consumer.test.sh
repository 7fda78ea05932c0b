#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and builds + runs a consumer project that
# finds it with find_package(cbfstl). Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
compiler=$(cache CMAKE_CXX_COMPILER)
sanitize=$(cache CBFSTL_SANITIZE)
flags=""
[ -n "$sanitize" ] && flags="-fsanitize=${sanitize//;/,}"

cmake -S "$source/tests/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
output=$("$work/build/consumer")
echo "$output"
[ "$output" = "cbfstl 0.1.0: solved, 2 samples" ]

# io's scenario part alone: a project that reads scenarios links it and none of io's later
# parts (analysis, outputs, run).
cmake -S "$source/tests/consumer_io_scenario" -B "$work/scenario" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/scenario" >/dev/null
output=$("$work/scenario/io_scenario_consumer")
echo "$output"
[ "$output" = "scenario duration 2.5 s" ]
link=$(ninja -C "$work/scenario" -t commands io_scenario_consumer | tail -1)
case "$link" in *libcbfstl_io_scenario.a*) ;; *) echo "no libcbfstl_io_scenario.a: $link"; exit 1 ;; esac
case "$link" in *libcbfstl_io_analysis.a* | *libcbfstl_io_outputs.a* | *libcbfstl_io_run.a*)
  echo "cbfstl::io_scenario links a later part of io: $link"; exit 1 ;;
esac

# The installed tool finds its video plugin in the installed library directory.
code=0
"$work/prefix/bin/cbfstl" run --out "$work/run" --duration 1 --no-report \
  --video "$work/run.mp4" --video-size 320x240 >"$work/run.txt" 2>"$work/run.err" || code=$?
[ "$code" -le 1 ] || { echo "installed cbfstl run --video exited $code: $(cat "$work/run.err")"; exit 1; }
grep -q "wrote $work/run.mp4 (" "$work/run.txt" || { echo "no video from the installed tool"; exit 1; }
