#!/usr/bin/env bash
# `cbfstl run`: the embedded reference scenario end to end, its outputs, determinism, the QP
# dump, and the error path. Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
cbfstl="$1/apps/cbfstl/cbfstl"
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The reference scenario passes (exit 0) and writes its three files.
"$cbfstl" run --out "$work/a" --no-step-time --dump-qp "$work/qp.jsonl" >"$work/a.txt" ||
  fail "reference run exited $?"
grep -q "scenario reference (seed 1): PASSED" "$work/a.txt" || fail "no PASSED line"
for f in trace.csv events.json summary.json; do [ -s "$work/a/$f" ] || fail "missing $f"; done
ls "$work/a" | grep -q tmp && fail "temporary file left behind"

# summary.json carries the fields the issue names, with the verdict the run printed.
python3 - "$work/a/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["stl"]["satisfied"] is True and s["stl"]["robustness"] > 0, s["stl"]
assert s["safety"]["collisions"] == 0 and s["safety"]["min_clearance_m"] > 0
assert s["speed"]["max_mps"] <= s["speed"]["cap_mps"] * (1 + 1e-9)
assert 0.0 <= s["fov"]["in_view_ratio"] <= 1.0
assert s["controller"]["infeasible_steps"] == 0
for k in ("p50", "p99", "max"):
    assert k in s["controller"]["step_time_us"]
assert s["scenario"] == "reference" and s["seed"] == 1 and s["cbfstl_version"]
assert len(s["stl"]["tasks"]) >= 4
# The social-navigation metrics: the reference run succeeds without any contact.
n, c = s["navigation"], s["contacts"]
assert n["success"] is True and n["time_to_goal_s"] > 0, n
assert 0 < n["path"]["efficiency"] <= 1 and n["path"]["length_m"] > 0, n["path"]
assert c["list"] == [] and c["robot_caused"] == 0 and c["user"] == 0 and c["obstacles"] == 0, c
assert s["user"]["in_view_ratio"] == s["fov"]["in_view_ratio"]
PY

# One QP per step in the dump, each a JSON object with the answer.
steps=$(($(wc -l <"$work/a/trace.csv") - 1))
[ "$(wc -l <"$work/qp.jsonl")" -eq "$steps" ] || fail "QP dump has not one line per step"
head -1 "$work/qp.jsonl" | python3 -c "import json,sys; d=json.loads(sys.stdin.read()); assert 'H' in d and 'u' in d"

# The same seed gives a byte-identical trace; another seed does not.
"$cbfstl" run --out "$work/b" --no-step-time >/dev/null || fail "second run failed"
cmp -s "$work/a/trace.csv" "$work/b/trace.csv" || fail "same seed, different trace"
"$cbfstl" run --out "$work/c" --no-step-time --seed 7 >/dev/null || true
cmp -s "$work/a/trace.csv" "$work/c/trace.csv" && fail "different seeds, same trace"

# The written trace is valid monitor input.
"$cbfstl" monitor --spec "robot.speed <= 1.000001" --trace "$work/a/trace.csv" >/dev/null ||
  fail "monitor rejects the run's trace"

# The monitor, given the scenario's places, checks the run's own specification on the run's
# trace at the specification's start and agrees with summary.json.
at=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['stl']['evaluated_at_s'])" "$work/a/summary.json")
"$cbfstl" monitor --scenario "$source_dir/scenarios/reference.yaml" --trace "$work/a/trace.csv" \
  --at "$at" >"$work/monitor.txt" || fail "monitor of the reference spec exited $?"
python3 - "$work/monitor.txt" "$work/a/summary.json" <<'PY' || fail "monitor and summary disagree"
import json, re, sys
text = open(sys.argv[1]).read()
rho = float(re.search(r"robustness at t = [^:]+: (\S+)", text).group(1))
expected = json.load(open(sys.argv[2]))["stl"]["robustness"]
assert abs(rho - expected) <= 1e-12 * max(1.0, abs(expected)), (rho, expected)
PY

# Every scenario file in the repository runs without error (exit 0 or 1, never 2).
for scenario in "$source_dir"/scenarios/*.yaml; do
  set +e
  "$cbfstl" run "$scenario" --out "$work/s" --duration 5 >/dev/null 2>"$work/err.txt"
  code=$?
  set -e
  [ $code -le 1 ] || fail "$scenario: exit $code: $(cat "$work/err.txt")"
done

# A bad scenario: exit 2, the error names the field, and no output is written.
printf 'name: bad\ncontroller:\n  max_speed: -1\n' >"$work/bad.yaml"
set +e
"$cbfstl" run "$work/bad.yaml" --out "$work/bad" 2>"$work/bad.txt"
code=$?
set -e
[ $code -eq 2 ] || fail "bad scenario exit $code"
grep -q "controller.max_speed = -1" "$work/bad.txt" || fail "error does not name the field: $(cat "$work/bad.txt")"
[ ! -e "$work/bad/summary.json" ] || fail "outputs written for a failed load"
# Bad option values: exit 2 before anything runs, the option and the value named, and no
# 309-digit bound (CLI11's own check printed `not in range 0 to 1.797...e+308`).
bad_option() { # EXPECTED_MESSAGE ARGS...
  local expected=$1
  shift
  set +e
  "$cbfstl" run "$@" --out "$work/opt" >/dev/null 2>"$work/opt.txt"
  local code=$?
  set -e
  [ $code -eq 2 ] || fail "run $* exited $code"
  grep -qF "cbfstl: error: $expected" "$work/opt.txt" || fail "run $*: $(cat "$work/opt.txt")"
  grep -q "[0-9]\{20\}\|e+308" "$work/opt.txt" && fail "run $*: a huge number: $(cat "$work/opt.txt")"
  [ ! -e "$work/opt" ] || fail "run $* wrote outputs"
}
bad_option "--duration: 'abc' is not a number; expected seconds > 0, e.g. 30" --duration abc
bad_option "--duration: 'nan' is not a finite number; expected seconds > 0" --duration nan
bad_option "--duration: 0 s: must be > 0" --duration 0
bad_option "--duration: -2 s: must be > 0" --duration -2
bad_option "--seed: 'x' is not a seed: expected an integer from 0 to 4294967295" --seed x
bad_option "--seed: '-1' is not a seed" --seed -1

# Warnings are printed by run too, on stderr, before the run.
printf 'world: {discs: [{center: [0, 0], radius: 0.5}]}\nrobot: {initial: [0.7, 0, 0]}\n' \
  >"$work/warn.yaml"
set +e
"$cbfstl" run "$work/warn.yaml" --duration 0.1 --no-report --out "$work/warn" >/dev/null \
  2>"$work/warn.txt"
set -e
grep -qF "cbfstl run: warning: $work/warn.yaml:2:18: robot.initial = (0.7, 0): the robot starts 0.2 m from world.discs[0]" \
  "$work/warn.txt" || fail "no start warning: $(cat "$work/warn.txt")"
echo "io_run_cli: ok"
