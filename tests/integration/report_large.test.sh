#!/usr/bin/env bash
# The report stays usable for a large run: scenarios/large_crowd.yaml (10 minutes at 50 Hz,
# 50 pedestrians) gives a report.html under 20 MB that opens in headless chromium in under
# 3 s (median of three loads). Prints the numbers recorded in docs/performance.md; the
# screenshot is kept in BUILD_DIR/test-artifacts/. Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
build_dir=$1
source_dir=$2
cbfstl="$build_dir/apps/cbfstl/cbfstl"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

started=$(date +%s.%N)
code=0
# Whether the run passes is integration.io_shipped_scenarios' to check (exit 1 is a failed
# verdict); here it must write everything.
"$cbfstl" run "$source_dir/scenarios/large_crowd.yaml" --out "$work/run" >"$work/run.txt" 2>&1 ||
  code=$?
[ "$code" -le 1 ] || { cat "$work/run.txt"; fail "cbfstl run exited $code"; }
finished=$(date +%s.%N)
steps=$(($(wc -l <"$work/run/trace.csv") - 1))
[ "$steps" -eq 30001 ] || fail "expected 30001 steps, got $steps"
bytes=$(stat -c %s "$work/run/report.html")
echo "large_crowd: $steps steps, run + report $(echo "$finished - $started" | bc) s;" \
  "report.html $((bytes / 1000)) kB, people.csv $(($(stat -c %s "$work/run/people.csv") / 1000)) kB," \
  "trace.csv $(($(stat -c %s "$work/run/trace.csv") / 1000)) kB"
[ "$bytes" -lt 20000000 ] || fail "report.html is $bytes bytes (budget 20 MB)"

mkdir -p "$build_dir/test-artifacts"
node "$source_dir/web/tests/report_browser.test.mjs" "$work/run/report.html" \
  "$build_dir/test-artifacts/report-large-crowd.png" --loads 3 --max-load-ms 3000
