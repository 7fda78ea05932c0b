#!/usr/bin/env bash
# `cbfstl monitor`: exit codes 0/1/2, the robustness CSV, and error messages.
# Usage: stl_cli.test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
cli="$1/apps/cbfstl/cbfstl"
[ -x "$cli" ] || { echo "FAIL: $cli not built"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run EXPECTED_CODE ARGS...: runs the CLI, keeps stdout/stderr in $out/$err.
run() {
  local expected=$1
  shift
  "$cli" "$@" >"$work/out" 2>"$work/err"
  local code=$?
  out=$(cat "$work/out")
  err=$(cat "$work/err")
  [ "$code" -eq "$expected" ] || fail "cbfstl $* exited $code, expected $expected (stderr: $err)"
}
expect_in() { # TEXT NEEDLE WHAT
  case "$1" in *"$2"*) ;; *) fail "$3 does not contain '$2': $1" ;; esac
}

cat >"$work/trace.csv" <<'CSV'
time,x,robot.x,robot.y
0,1,0,0
0.5,2,0.5,0
1.0,-1,1,0
1.5,3,1.5,0
CSV

# Satisfied: F[0,1] x at t=0 = max(1, 2, -1) = 2.
run 0 monitor --spec 'eventually[0,1] x > 0' --trace "$work/trace.csv" --signal "$work/rho.csv"
expect_in "$out" "robustness at t = 0: 2 (satisfied)" "stdout"
[ "$(head -n 1 "$work/rho.csv")" = "time,robustness" ] || fail "CSV header: $(head -n 1 "$work/rho.csv")"
[ "$(wc -l <"$work/rho.csv")" -eq 5 ] || fail "CSV has $(wc -l <"$work/rho.csv") lines, expected 1 + 4"
# Rows by hand: windows [t, t+1] cut at the end: 2, 3, 3, 3.
[ "$(sed -n 2p "$work/rho.csv")" = "0,2" ] || fail "row 1: $(sed -n 2p "$work/rho.csv")"
[ "$(sed -n 5p "$work/rho.csv")" = "1.5,3" ] || fail "row 4: $(sed -n 5p "$work/rho.csv")"

# Violated, with per-conjunct report: G x > 0 is -1, G robot.x <= 2 is 2 - 1.5 = 0.5.
run 1 monitor --spec 'always x > 0 and always robot.x <= 2' --trace "$work/trace.csv"
expect_in "$out" "robustness at t = 0: -1 (violated)" "stdout"
expect_in "$out" "conjunct 1: -1 (violated): always x > 0" "stdout"
expect_in "$out" "conjunct 2: 0.5 (satisfied): always robot.x <= 2" "stdout"

# Specification from a file, with a let and a comment.
printf '# speed\nlet moving = robot.x >= 0;\nalways moving\n' >"$work/spec.stl"
# robot.x >= 0 with robot.x = 0 at t = 0: a margin of exactly 0 meets a non-strict bound.
run 0 monitor --spec "$work/spec.stl" --trace "$work/trace.csv"
expect_in "$out" "robustness at t = 0: 0 (satisfied: on the boundary, |robustness| <= 1e-9)" \
  "stdout"

# One verdict rule, the tolerance of run's speed-cap check (issue 15 item 12): a speed on
# its cap by rounding (1 + 2.2e-15) holds the cap; 2e-9 over it does not.
printf 'time,robot.speed\n0,0.5\n0.02,1.0000000000000022\n0.04,1\n' >"$work/cap.csv"
run 0 monitor --spec 'always robot.speed <= 1.0' --trace "$work/cap.csv"
expect_in "$out" "(satisfied: on the boundary" "stdout"
printf 'time,robot.speed\n0,0.5\n0.02,1.000000002\n' >"$work/over.csv"
run 1 monitor --spec 'always robot.speed <= 1.0' --trace "$work/over.csv"
expect_in "$out" "(violated)" "stdout"

# A formula with '/' is text, not a path (issue 15 item 13d): x / 2 - 0.25 at t = 0 is 0.25.
run 0 monitor --spec 'x / 2 >= 0.25' --trace "$work/trace.csv"
expect_in "$out" "robustness at t = 0: 0.25 (satisfied)" "stdout"
run 0 monitor --spec 'eventually[0,1](x/2 > 0) and robot.x/1 >= -1' --trace "$work/trace.csv"
expect_in "$out" "conjunct 1: 1 (satisfied)" "stdout"
# ... and an argument ending in .stl is a file name, even without a '/'.
run 2 monitor --spec 'missing.stl' --trace "$work/trace.csv"
expect_in "$err" "--spec missing.stl: no such specification file" "stderr"

# The whole signal of a conjunction is the conjuncts' min, row by row: G x > 0 is -1 at
# 0, 0.5, 1.0 and 3 at 1.5; G robot.x <= 2 is 0.5 everywhere; min: -1, -1, -1, 0.5.
run 1 monitor --spec 'always x > 0 and always robot.x <= 2' --trace "$work/trace.csv" \
  --signal "$work/rho2.csv"
[ "$(sed -n 2p "$work/rho2.csv")" = "0,-1" ] || fail "and row 1: $(sed -n 2p "$work/rho2.csv")"
[ "$(sed -n 5p "$work/rho2.csv")" = "1.5,0.5" ] || fail "and row 4: $(sed -n 5p "$work/rho2.csv")"

# Epoch timestamps (issue 15 item 13a): the window [0.2, 0.3] of t_0 holds x = 3 and x = 1.
printf 'time,x\n1700000000.1,3\n1700000000.2,3\n1700000000.3,3\n1700000000.4,1\n' \
  >"$work/epoch.csv"
run 1 monitor --spec 'always[0.2,0.3](x > 2)' --trace "$work/epoch.csv"
expect_in "$out" "robustness at t = 1700000000.1: -1 (violated)" "stdout"

# RTAMT operators left out say what to write instead (item 13e).
run 2 monitor --spec 'x > 0 iff robot.x > 0' --trace "$work/trace.csv"
expect_in "$err" "the RTAMT operator 'a iff b' is not supported; write (a -> b) and (b -> a)" \
  "stderr"

# Errors: exit 2 with a message on stderr.
run 2 monitor --spec 'always[0, 1 x > 0' --trace "$work/trace.csv"
expect_in "$err" "cbfstl monitor: error: spec:1:13: expected ']' after the time bound, found 'x'" "stderr"
run 2 monitor --spec 'always robot.z > 0' --trace "$work/trace.csv"
expect_in "$err" "unknown signal 'robot.z': the trace has no such column (did you mean 'robot.x'?)" "stderr"
run 2 monitor --spec "$work/missing.stl" --trace "$work/trace.csv"
expect_in "$err" "missing.stl: no such specification file" "stderr"
run 2 monitor --spec 'x > 0' --trace "$work/none.csv"
expect_in "$err" "none.csv: cannot open trace file" "stderr"
printf 'time,x\n0,1\n1,abc\n' >"$work/bad.csv"
run 2 monitor --spec 'x > 0' --trace "$work/bad.csv"
expect_in "$err" "bad.csv:3:3: value 'abc' in column 'x' is not a number" "stderr"
printf 'time,x\n0,1\n0,2\n' >"$work/order.csv"
run 2 monitor --spec 'x > 0' --trace "$work/order.csv"
expect_in "$err" "order.csv:3:1: time '0' must be greater than the previous sample's time" "stderr"
run 2 monitor --spec 'x > 0'
expect_in "$err" "--trace is required" "stderr"
run 2 frobnicate

# --help and --version.
run 0 monitor --help
expect_in "$out" "--signal" "monitor --help"
run 0 --version
expect_in "$out" "cbfstl " "--version"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all cbfstl monitor checks passed"
