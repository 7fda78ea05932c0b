#!/usr/bin/env bash
# Runs every benchmark binary in BUILD_DIR with repetitions, printing median and worst-case
# aggregates; results go to BUILD_DIR/bench-results/*.json as well.
set -euo pipefail
build=${1:-build/bench}
mkdir -p "$build/bench-results"
for exe in "$build"/bench/bench_*; do
  [ -x "$exe" ] || continue
  name=$(basename "$exe")
  echo "== $name"
  "$exe" --benchmark_repetitions=${BENCH_REPETITIONS:-10} \
         --benchmark_report_aggregates_only=true \
         --benchmark_out="$build/bench-results/$name.json" --benchmark_out_format=json
done
