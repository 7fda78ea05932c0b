#!/usr/bin/env bash
# `cbfstl run` stopped by SIGINT, SIGTERM or SIGKILL at various moments into a directory that
# holds an earlier run: afterwards the directory holds exactly the earlier run's files or
# exactly the new run's, never a mix, and no `*.tmp.*` file or directory is left (a SIGKILL's
# staging directory is removed by the next run). An interrupted run exits 128 + signal and
# says what it left. Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
cbfstl="$1/apps/cbfstl/cbfstl"
scenario="$2/scenarios/large_crowd.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The earlier run is short (cheap to copy), the new one long (3000 s simulated: several
# seconds, so that the early signals land before it ends on an idle machine too).
run() { "$cbfstl" run "$scenario" "$@"; }
# Started in the background as the command itself, so that $! is its pid (a function would be
# a subshell between).

# The earlier run (seed 1) and, elsewhere, the whole new run (seed 2) to compare with.
run --out "$work/old" --seed 1 --duration 5 >/dev/null 2>&1 || [ $? -eq 1 ] || fail "the earlier run failed"
run --out "$work/new" --seed 2 --duration 3000 >/dev/null 2>&1 || [ $? -eq 1 ] ||
  fail "the new run failed"
cmp -s "$work/old/trace.csv" "$work/new/trace.csv" && fail "seeds 1 and 2 gave the same trace"

no_leftovers() {
  local left
  left=$(find "$work" -name '*.tmp.*')
  [ -z "$left" ] || fail "$1: left behind: $left"
}

interrupted=0
for signal in INT TERM; do
  for delay in 0.1 0.2 0.3 0.6 3; do
    rm -rf "$work/out"
    cp -r "$work/old" "$work/out"
    "$cbfstl" run "$scenario" --duration 3000 --out "$work/out" --seed 2 >"$work/stdout" \
      2>"$work/stderr" &
    pid=$!
    # The delays count from the staging directory's appearance: before it, the process may
    # still be starting (under a sanitizer on a loaded machine, longer than 0.1 s), and a
    # signal that lands before the tool installs its handler takes the default action.
    for _ in $(seq 200); do
      compgen -G "$work/.out.tmp.*" >/dev/null && break
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.05
    done
    sleep "$delay"
    kill -s "$signal" "$pid" 2>/dev/null || true
    code=0
    wait "$pid" || code=$?
    case=("SIG$signal after ${delay} s (exit $code)")
    if diff -r "$work/out" "$work/old" >/dev/null; then
      [ "$code" -eq $((128 + $(kill -l "$signal"))) ] || fail "$case: untouched but not interrupted"
      grep -q "interrupted by SIG$signal before the run finished: .* left as it was" "$work/stderr" ||
        fail "$case: no message: $(cat "$work/stderr")"
      interrupted=$((interrupted + 1))
    elif diff -r "$work/out" "$work/new" >/dev/null; then
      [ "$code" -le 1 ] || grep -q "the run had finished" "$work/stderr" ||
        fail "$case: the new run, exit $code, no message"
    else
      diff -rq "$work/out" "$work/old" || true
      fail "$case: the directory is neither run"
    fi
    no_leftovers "$case"
  done
done
[ "$interrupted" -ge 2 ] || fail "no interruption landed before the run finished ($interrupted)"

# SIGKILL cannot be handled: the directory is untouched and the staging directory stays until
# the next run into the same directory removes it.
rm -rf "$work/out"
cp -r "$work/old" "$work/out"
"$cbfstl" run "$scenario" --duration 600 --out "$work/out" --seed 2 >/dev/null 2>&1 &
pid=$!
# As above: the staging directory first (the tool has started), then the signal.
for _ in $(seq 200); do
  compgen -G "$work/.out.tmp.*" >/dev/null && break
  sleep 0.05
done
sleep 0.2
kill -s KILL "$pid"
wait "$pid" 2>/dev/null || true
diff -r "$work/out" "$work/old" >/dev/null || fail "SIGKILL changed the directory"
[ -d "$work/.out.tmp.$pid" ] || fail "SIGKILL: expected the staging directory .out.tmp.$pid"
run --out "$work/out" --seed 2 --duration 1 >/dev/null 2>&1 || [ $? -eq 1 ] ||
  fail "the run after SIGKILL failed"
no_leftovers "the run after SIGKILL"

# A run without the report leaves none of the earlier run's report: one run's files.
run --out "$work/new" --seed 2 --duration 5 --no-report >/dev/null 2>&1 || [ $? -eq 1 ] || fail "--no-report"
[ -e "$work/new/report.html" ] && fail "--no-report kept the earlier report.html"
# --out naming a file is refused before simulating, nothing written.
: >"$work/file"
code=0
run --out "$work/file" 2>"$work/stderr" >/dev/null || code=$?
[ "$code" -eq 2 ] || fail "--out FILE: exit $code"
grep -q "exists and is not a directory" "$work/stderr" || fail "--out FILE: $(cat "$work/stderr")"
[ -s "$work/file" ] && fail "--out FILE: the file was written"
no_leftovers "--out FILE"
echo "run_interrupt: ok ($interrupted interruptions before the end)"
