#!/usr/bin/env bash
# `cbfstl validate`: exit codes 0 (valid) / 1 (pre-flight check fails) / 2 (error), the
# summary, and positioned error messages.
# Usage: io_validate_cli.test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
cli="$1/apps/cbfstl/cbfstl"
source_dir="$2"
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

# The shipped scenarios are valid.
run 0 validate "$source_dir/scenarios/reference.yaml"
expect_in "$out" "reference.yaml: ok" "stdout"
expect_in "$out" "places: 3 (ChargePose, HomePose, Platform2)" "stdout"
expect_in "$out" "tasks: 5" "stdout"
run 0 validate "$source_dir/scenarios/minimal.yaml"
expect_in "$out" "minimal.yaml: ok" "stdout"
expect_in "$out" "tasks: 0 (no specification)" "stdout"

# The complete example of docs/scenario.md is valid.
sed -n '/^## Complete example/,$p' "$source_dir/docs/scenario.md" | sed -n '/^```yaml$/,/^```$/p' |
  sed '1d;$d' >"$work/doc.yaml"
run 0 validate "$work/doc.yaml"
expect_in "$out" "doc.yaml: ok" "stdout"

# A scenario with a specification file next to it, two obstacles and a walker.
cat >"$work/go.stl" <<'STL'
eventually[0,30] dist(robot, Goal) < 0.3
STL
cat >"$work/ok.yaml" <<'YAML'
world:
  discs: [{center: [2, 1], radius: 0.3}]
  polygons: [[[4, -2], [5, -2], [5, -1]]]
  places: {Goal: [6, 0]}
pedestrians:
  scripted: [{position: [3, 3], velocity: [0, -1]}]
specification: {file: go.stl}
YAML
run 0 validate "$work/ok.yaml"
expect_in "$out" "$work/ok.yaml: ok" "stdout"
expect_in "$out" "obstacles: 1 discs, 1 polygons, 0 wall segments" "stdout"
expect_in "$out" "pedestrians: 1 scripted, 0 replayed" "stdout"
expect_in "$out" "tasks: 1" "stdout"

# Valid file, unreachable deadline: 100 m in 10 s at v_max = 1 m/s.
cat >"$work/far.yaml" <<'YAML'
world: {places: {Far: [100, 0]}}
specification: {text: "eventually[0,10] dist(robot, Far) < 0.3"}
YAML
run 1 validate "$work/far.yaml"
expect_in "$out" "far.yaml: pre-flight check failed" "stdout"
expect_in "$out" "error: task 1" "stdout"

# Errors: exit 2, FILE:LINE:COL, field path, value, suggestion.
printf 'controller:\n  max_sped: 1\n' >"$work/typo.yaml"
run 2 validate "$work/typo.yaml"
expect_in "$err" "cbfstl validate: error: $work/typo.yaml:2:3: controller.max_sped: unknown key (did you mean 'max_speed'?)" "stderr"
printf 'sim:\n  period: -0.5\n' >"$work/bad.yaml"
run 2 validate "$work/bad.yaml"
expect_in "$err" "$work/bad.yaml:2:11: sim.period = -0.5: must be > 0" "stderr"
printf 'world: {places: {Home: [0, 0]}}\nspecification: {text: "eventually dist(robot, Hom) < 1"}\n' \
  >"$work/spec.yaml"
run 2 validate "$work/spec.yaml"
expect_in "$err" "$work/spec.yaml:2:47: 'Hom' is not a place" "stderr"
expect_in "$err" "did you mean 'Home'?" "stderr"
# A barrier compile error in an inline specification: the scenario's line and column.
cat >"$work/compile.yaml" <<'YAML'
world: {places: {Home: [3, 0]}}
specification:
  text: |
    eventually[0,10] dist(robot, Home) < 1
      and always[0,60] robot.speed <= 1.0
YAML
run 2 validate "$work/compile.yaml"
expect_in "$err" "cbfstl validate: error: $work/compile.yaml:5:24: 'robot.speed': signal 'robot.speed' is not part of the state" "stderr"

# Warnings: valid, exit 0, each at its FILE:LINE:COL with the field and the value.
cat >"$work/warn.yaml" <<'YAML'
world:
  discs: [{center: [0, 0], radius: 0.5}]
  regions: {Bow: [[0, 0], [2, 2], [2, 0], [0, 2]]}
robot: {initial: [0.7, 0, 90]}
user: {initial: [0.9, 0.3]}
controller: {sampling_period: 0.01}
YAML
run 0 validate "$work/warn.yaml"
expect_in "$out" "warn.yaml: ok" "stdout"
expect_in "$out" "  warning: $work/warn.yaml:3:18: world.regions.Bow = [...]: edges 0-1 and 2-3 cross" "stdout"
expect_in "$out" "  warning: $work/warn.yaml:4:27: robot.initial[2] = 90: read as radians" "stdout"
expect_in "$out" "  warning: $work/warn.yaml:4:18: robot.initial = (0.7, 0): the robot starts 0.2 m from world.discs[0]" "stdout"
expect_in "$out" "  warning: $work/warn.yaml:5:17: user.initial = (0.9, 0.3): the user starts" "stdout"
expect_in "$out" "  warning: $work/warn.yaml:6:31: controller.sampling_period = 0.01: shorter than" "stdout"
run 0 validate "$work/ok.yaml"
case "$out" in *warning*) fail "warnings for a clean scenario: $out" ;; esac

# A 0-byte file is the empty scenario.
: >"$work/empty.yaml"
run 0 validate "$work/empty.yaml"
expect_in "$out" "empty.yaml: ok" "stdout"
expect_in "$out" "tasks: 0 (no specification)" "stdout"

run 2 validate "$work/missing.yaml"
expect_in "$err" "missing.yaml: no such scenario file" "stderr"
run 2 validate
expect_in "$err" "file is required" "stderr"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all io_validate_cli checks passed"
