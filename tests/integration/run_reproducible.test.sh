#!/usr/bin/env bash
# Reproducible by default: two `cbfstl run`s of a scenario with the same seed give byte-identical
# trace.csv, summary.json and report.html (and the other files); step times appear only with
# --profile. Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
cbfstl="$1/apps/cbfstl/cbfstl"
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

for scenario in "" "$source_dir/scenarios/large_crowd.yaml"; do
  extra=()
  [ -n "$scenario" ] && extra=("$scenario" --duration 30)
  for run in a b; do
    "$cbfstl" run "${extra[@]}" --seed 3 --out "$work/$run" >/dev/null 2>&1 || [ $? -eq 1 ] ||
      fail "run $run of '${scenario:-reference}' failed"
  done
  for file in trace.csv summary.json report.html events.json scene.json people.csv; do
    cmp "$work/a/$file" "$work/b/$file" || fail "${scenario:-reference}: $file differs"
  done
  head -1 "$work/a/trace.csv" | grep -q step_time_us && fail "step_time_us without --profile"
  python3 - "$work/a/summary.json" <<'PY' || fail "step-time percentiles without --profile"
import json, sys
t = json.load(open(sys.argv[1]))["controller"]["step_time_us"]
sys.exit(0 if all(t[k] is None for k in ("p50", "p99", "max")) else 1)
PY
done

# --profile measures them: the column and the percentiles are there.
"$cbfstl" run --seed 3 --out "$work/p" --profile >/dev/null 2>&1 || [ $? -eq 1 ] || fail "--profile"
head -1 "$work/p/trace.csv" | grep -q step_time_us || fail "--profile: no step_time_us column"
python3 - "$work/p/summary.json" <<'PY' || fail "--profile: no step-time percentiles"
import json, sys
t = json.load(open(sys.argv[1]))["controller"]["step_time_us"]
sys.exit(0 if all(isinstance(t[k], (int, float)) and t[k] > 0 for k in ("p50", "p99", "max")) else 1)
PY
echo "run_reproducible: ok"
