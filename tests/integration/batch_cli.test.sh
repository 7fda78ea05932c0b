#!/usr/bin/env bash
# `cbfstl batch`: a tiny suite end to end; --emit reproduced by `cbfstl run` bit for bit;
# resume runs nothing again and gives the same results.csv; a directory of another suite and a
# bad suite are refused (exit 2, nothing written); shards merged give the bytes of one run.
# Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
cbfstl="$1/apps/cbfstl/cbfstl"
source_dir=$2
suite="$source_dir/tests/data/suites/tiny.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# One run with the runs kept and the episodes emitted.
"$cbfstl" batch "$suite" --out "$work/a" -j 2 --keep-runs --emit "$work/emit" >"$work/a.txt" 2>&1 ||
  fail "batch exited $?: $(cat "$work/a.txt")"
for f in suite.json results.csv summary.json report.html; do [ -s "$work/a/$f" ] || fail "missing $f"; done
n=$(ls "$work/a/episodes" | wc -l)
[ "$n" -eq 4 ] || fail "expected 4 episode records, got $n"
[ "$(($(wc -l <"$work/a/results.csv") - 1))" -eq 4 ] || fail "results.csv has not 4 rows"
ls -R "$work/a" | grep -q '\.tmp\.' && fail "temporary file left behind"
python3 - "$work/a" <<'PY' || fail "aggregates disagree with the records"
import csv, json, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "results.csv"))))
assert [r["id"] for r in rows] == sorted(r["id"] for r in rows)
for r in rows:
    rec = json.load(open(os.path.join(d, "episodes", r["id"] + ".json")))
    assert r["stl.robustness"] == json.dumps(rec["summary"]["stl"]["robustness"]), r["id"]
    assert r["scene"] == "students" and r["group"] == "scene=students"
s = json.load(open(os.path.join(d, "summary.json")))
assert s["groups"][0]["episodes"] == 4 and s["all"]["ran"] == 4
assert "stl.robustness" in s["groups"][0]["metrics"]
html = open(os.path.join(d, "report.html")).read()
assert all('href="runs/%s/report.html"' % r["id"] in html for r in rows)
PY

# An emitted episode run alone gives the kept run's trace byte for byte.
first=$(ls "$work/emit" | head -1)
id=${first%.yaml}
"$cbfstl" run "$work/emit/$first" --out "$work/single" --no-step-time --no-report >/dev/null || true
cmp "$work/single/trace.csv" "$work/a/runs/$id/trace.csv" || fail "emitted $id: trace differs"
cmp "$work/single/summary.json" "$work/a/runs/$id/summary.json" || fail "emitted $id: summary differs"

# Without --keep-runs: no runs/, the same results.
"$cbfstl" batch "$suite" --out "$work/b" -j 1 >/dev/null 2>&1 || fail "batch without runs failed"
[ -e "$work/b/runs" ] && fail "runs/ written without --keep-runs"
cmp "$work/a/results.csv" "$work/b/results.csv" || fail "results differ with and without runs kept"
cmp "$work/a/summary.json" "$work/b/summary.json" || fail "summary differs with and without runs kept"

# Resume: nothing runs again, the records are untouched, the aggregates the same.
stat -c '%Y %s %n' "$work/b/episodes/"* >"$work/mtimes.before"
sleep 1
"$cbfstl" batch "$suite" --out "$work/b" >"$work/resume.txt" 2>&1 || fail "resume failed"
grep -q "ran 0 now" "$work/resume.txt" || fail "resume ran episodes again: $(cat "$work/resume.txt")"
stat -c '%Y %s %n' "$work/b/episodes/"* | cmp -s - "$work/mtimes.before" || fail "records rewritten"
cmp "$work/a/results.csv" "$work/b/results.csv" || fail "results.csv changed on resume"
# A run that lost two episodes (as if killed) runs exactly those two.
rm "$work/b/episodes/$id.json" "$work/b/results.csv"
rm "$(ls "$work/b/episodes/"* | tail -1)"
"$cbfstl" batch "$suite" --out "$work/b" >"$work/resume2.txt" 2>&1 || fail "second resume failed"
grep -q "ran 2 now" "$work/resume2.txt" || fail "expected 2 episodes to run: $(cat "$work/resume2.txt")"
cmp "$work/a/results.csv" "$work/b/results.csv" || fail "resumed results.csv differs from one run"

# Another suite's directory: refused, exit 2, nothing written.
printf 'base: %s\nvary: {sim.seed: [1, 2], sim.duration: [0.5]}\n' \
  "$source_dir/scenarios/minimal.yaml" >"$work/other.yaml"
ls -lR --time-style=full-iso "$work/b" >"$work/listing.before"
set +e
"$cbfstl" batch "$work/other.yaml" --out "$work/b" >/dev/null 2>"$work/other.err"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "another suite's --out: exit $rc, expected 2"
grep -q "suite.json: holds the results of another suite" "$work/other.err" || fail "message: $(cat "$work/other.err")"
ls -lR --time-style=full-iso "$work/b" | cmp -s - "$work/listing.before" || fail "something written into another suite's --out"

# A bad suite: exit 2, the message names file, line and key, no output directory.
printf 'base: %s\nvary:\n  controller.max_sped: [1]\n' "$source_dir/scenarios/minimal.yaml" >"$work/bad.yaml"
set +e
"$cbfstl" batch "$work/bad.yaml" --out "$work/bad" --emit "$work/bad-emit" 2>"$work/bad.err"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "bad suite: exit $rc, expected 2"
grep -q "bad.yaml:3:3: vary.controller.max_sped: controller.max_sped: unknown key" "$work/bad.err" ||
  fail "bad suite message: $(cat "$work/bad.err")"
[ -e "$work/bad" ] || [ -e "$work/bad-emit" ] && fail "a bad suite wrote something"

# A bad worker count: exit 2 with the option and the value (not CLI11's 309-digit range).
set +e
"$cbfstl" batch "$suite" --out "$work/j0" -j 0 2>"$work/j0.err"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "-j 0: exit $rc, expected 2"
grep -qF -- "--jobs: '0' is not a count: expected an integer >= 1" "$work/j0.err" ||
  fail "-j 0 message: $(cat "$work/j0.err")"
[ ! -e "$work/j0" ] || fail "-j 0 wrote something"

# Shards merged: the bytes of the single run.
for k in 1 2 3; do
  "$cbfstl" batch "$suite" --out "$work/shard$k" --shard "$k/3" -j 1 >/dev/null 2>&1 || fail "shard $k failed"
done
[ "$(ls "$work/shard1/episodes" | wc -l)" -eq 2 ] || fail "shard 1/3 of 4 episodes should hold 2"
"$cbfstl" batch merge "$work/shard1" "$work/shard2" "$work/shard3" --out "$work/merged" >/dev/null ||
  fail "merge failed"
for f in suite.json results.csv summary.json report.html; do
  cmp "$work/b/$f" "$work/merged/$f" || fail "merged $f differs from one run"
done
diff -r "$work/b/episodes" "$work/merged/episodes" >/dev/null || fail "merged records differ"
# Merging an incomplete set says so (exit 1).
set +e
"$cbfstl" batch merge "$work/shard1" --out "$work/partial" >/dev/null 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "incomplete merge: exit $rc, expected 1"
echo "batch_cli: ok"
