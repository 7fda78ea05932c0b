#!/usr/bin/env bash
# `cbfstl run` writes scene.json, people.csv and report.html; `cbfstl report DIR` rebuilds the
# same report from the files; --no-report skips it; missing or malformed files are named, exit
# code 2, and no half-written report is left. Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
cbfstl="$1/apps/cbfstl/cbfstl"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The reference run (exit 0 passed, 1 not passed: both write every file).
code=0
"$cbfstl" run --out "$work/run" --no-step-time >"$work/run.txt" || code=$?
[ "$code" -le 1 ] || fail "cbfstl run exited $code"
for f in trace.csv events.json summary.json scene.json people.csv report.html; do
  [ -s "$work/run/$f" ] || fail "missing $f"
  grep -q "wrote $work/run/$f" "$work/run.txt" || fail "'wrote $f' not printed"
done
ls "$work/run" | grep -q tmp && fail "temporary file left behind"

# scene.json and people.csv agree with each other and with trace.csv (schema of docs/outputs.md).
python3 - "$work/run" <<'PY'
import csv, json, sys
d = sys.argv[1]
scene = json.load(open(f"{d}/scene.json"))
assert scene["format"] == "cbfstl-scene/1" and scene["scenario"] == "reference", scene["format"]
assert len(scene["world"]["walls"]) == 5 and len(scene["world"]["discs"]) == 2
assert [p["name"] for p in scene["world"]["places"]] == ["ChargePose", "HomePose", "Platform2"]
assert scene["world"]["regions"][0]["name"] == "Corridor"
assert scene["robot"]["model"] == "omni3" and scene["robot"]["wheel_limit"] == 30
assert len(scene["tasks"]) >= 4 and all(len(t["window"]) == 2 for t in scene["tasks"])
assert scene["spec_start"] is not None and scene["sim"]["dt"] == 0.02
names = [p["name"] for p in scene["pedestrians"]]
assert names == ["p0", "p1", "p2"], names
people = list(csv.reader(open(f"{d}/people.csv")))
trace = list(csv.reader(open(f"{d}/trace.csv")))
assert people[0] == ["time"] + [f"{n}.{f}" for n in names for f in ("x", "y", "vx", "vy", "present")]
assert len(people) == len(trace), (len(people), len(trace))
assert all(p[0] == t[0] for p, t in zip(people[1:], trace[1:])), "times differ"
present = [row[5] for row in people[1:]]
assert present[0] == "0" and "1" in present, "p0 should appear during the run"
lo, hi = scene["world"]["bounds"]["min"], scene["world"]["bounds"]["max"]
assert lo[0] <= 0 and lo[1] <= 0 and hi[0] >= 20 and hi[1] >= 12, (lo, hi)
PY

# The report is self-contained and is rebuilt byte for byte from the run's files.
grep -q '<script id="cbfstl-run-data" type="application/json">{"format":"cbfstl-report-data/1"' \
  "$work/run/report.html" || fail "no embedded run data"
grep -qE '<(script|link)[^>]+(src|href)=' "$work/run/report.html" && fail "report loads a file"
"$cbfstl" report "$work/run" --out "$work/again.html" >"$work/report.txt" || fail "report failed"
grep -q "wrote $work/again.html" "$work/report.txt" || fail "report printed no 'wrote'"
cmp -s "$work/run/report.html" "$work/again.html" || fail "rebuilt report differs"
"$cbfstl" report "$work/run" >/dev/null || fail "report into the run directory failed"
cmp -s "$work/run/report.html" "$work/again.html" || fail "default --out differs"

# --no-report.
"$cbfstl" run --out "$work/bare" --no-step-time --no-report --duration 2 >"$work/bare.txt" || true
[ -s "$work/bare/scene.json" ] || fail "--no-report: no scene.json"
[ -e "$work/bare/report.html" ] && fail "--no-report wrote report.html"
grep -q "report.html" "$work/bare.txt" && fail "--no-report printed report.html"

# Errors: exit 2, the file named, nothing written.
expect_error() {  # expect_error PATTERN ARGS...
  local pattern=$1
  shift
  local rc=0
  "$cbfstl" "$@" >"$work/out.txt" 2>"$work/err.txt" || rc=$?
  [ "$rc" -eq 2 ] || fail "cbfstl $* exited $rc, expected 2"
  grep -qF -- "$pattern" "$work/err.txt" || fail "cbfstl $*: no '$pattern' in: $(cat "$work/err.txt")"
}
expect_error "cbfstl report: error: $work/nowhere: not a run directory" report "$work/nowhere"
cp -r "$work/run" "$work/broken"
rm "$work/broken/report.html"
rm "$work/broken/scene.json"
expect_error "$work/broken/scene.json: cannot open: No such file or directory" report "$work/broken"
cp "$work/run/scene.json" "$work/broken/scene.json"
printf '{\n  "format": "cbfstl-scene/1",\n  "world": [\n' >"$work/broken/scene.json"
expect_error "$work/broken/scene.json:4: not valid JSON" report "$work/broken"
cp "$work/run/scene.json" "$work/broken/scene.json"
sed -i '3s/^\([^,]*\),/\1,x/' "$work/broken/people.csv"
expect_error "$work/broken/people.csv:3:" report "$work/broken"
[ -e "$work/broken/report.html" ] && fail "a failed report left report.html"
ls "$work/broken" | grep -q tmp && fail "a failed report left a temporary file"
expect_error "cannot create temporary file" report "$work/run" --out "$work/no/such/dir/r.html"
"$cbfstl" report --help | grep -q "RUN_DIR\|run_dir" || fail "report --help"
"$cbfstl" run --help | grep -q -- "--no-report" || fail "run --help has no --no-report"
echo "report_cli: all checks passed"
