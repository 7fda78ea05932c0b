#!/usr/bin/env bash
# `cbfstl run --video` and `cbfstl report --video`: a short reference run rendered to H.264
# that ffprobe decodes with the asked frame size and one frame per 1/fps s of the run, with its
# progress on stderr; bad options, a missing ffmpeg or a missing directory exit 2 without
# writing the video, the last two before simulating. Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
cbfstl="$1/apps/cbfstl/cbfstl"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# probe FILE -> "WIDTH HEIGHT FRAMES DURATION"
probe() {
  ffprobe -v error -select_streams v:0 -show_entries stream=width,height,nb_frames,duration \
    -of json "$1" | python3 -c '
import json, sys
s = json.load(sys.stdin)["streams"][0]
print(s["width"], s["height"], s["nb_frames"], s["duration"])'
}

# 8 s of the reference scenario at 25 fps: frames at 0, 0.04, ..., 7.98 or 8 (= duration*fps +-1).
# Exit 1 is expected: 8 s are too short for the specification's deadlines.
code=0
"$cbfstl" run --out "$work/run" --duration 8 --no-report --video "$work/run.mp4" \
  --video-size 640x360 >"$work/run.txt" 2>"$work/run.err" || code=$?
[ "$code" -le 1 ] || fail "run --video exited $code: $(cat "$work/run.err")"
grep -q "wrote $work/run.mp4 (" "$work/run.txt" || fail "no 'wrote' line for the video"
# Progress on stderr, a line per tenth of the frames, the last at 100 %.
[ "$(grep -c '^cbfstl run: video: [0-9]*/[0-9]* frames ([0-9]* %)$' "$work/run.err")" -eq 10 ] ||
  fail "progress: $(cat "$work/run.err")"
grep -q '^cbfstl run: video: \([0-9]*\)/\1 frames (100 %)$' "$work/run.err" ||
  fail "no 100 % line: $(cat "$work/run.err")"
read -r width height frames duration <<<"$(probe "$work/run.mp4")"
[ "$width" = 640 ] && [ "$height" = 360 ] || fail "frame size ${width}x$height, expected 640x360"
python3 - "$frames" "$duration" 8 25 <<'PY' || fail "frames $frames / duration $duration"
import sys
frames, duration, seconds, fps = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
assert abs(frames - seconds * fps) <= 1, (frames, seconds * fps)
assert abs(duration - frames / fps) <= 1.0 / fps, (duration, frames / fps)
PY
ls "$work" | grep -q tmp && fail "temporary file left behind"

# The same run directory again through `cbfstl report`, at another rate and the default size.
"$cbfstl" report "$work/run" --out "$work/report.html" --video "$work/again.mkv" --video-fps 5 \
  >"$work/report.txt" || fail "report --video exited $?"
ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=width,height,nb_read_frames \
  -of csv=p=0 "$work/again.mkv" >"$work/again.txt"
[ "$(cat "$work/again.txt")" = "1280,720,41" ] || fail "report video: $(cat "$work/again.txt")"

# Bad options: exit 2, a message naming the problem, no video written.
set +e
"$cbfstl" run --out "$work/run2" --duration 1 --no-report --video "$work/odd.mp4" \
  --video-size 641x360 >/dev/null 2>"$work/err.txt"
code=$?
set -e
[ "$code" -eq 2 ] || fail "odd size exited $code, expected 2"
grep -q "641x360: width must be even" "$work/err.txt" || fail "odd size: $(cat "$work/err.txt")"
[ ! -e "$work/odd.mp4" ] || fail "a video was written despite the error"
set +e
"$cbfstl" report "$work/run" --out "$work/r.html" --video "$work/x.avi" >/dev/null 2>"$work/err.txt"
code=$?
set -e
[ "$code" -eq 2 ] || fail "avi exited $code, expected 2"
grep -q "'.avi' is not supported" "$work/err.txt" || fail "avi: $(cat "$work/err.txt")"

# What would fail the encoding is said before simulating (exit 2, nothing written, --out not
# created): a missing ffmpeg, a directory that does not exist. A video inside the --out
# directory the run creates is fine.
expect_early_error() {  # MESSAGE ARGS...
  local message=$1
  shift
  set +e
  "$@" >/dev/null 2>"$work/err.txt"
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "$* exited $code, expected 2: $(cat "$work/err.txt")"
  grep -qF -- "$message" "$work/err.txt" || fail "$*: $(cat "$work/err.txt")"
  [ ! -e "$work/early" ] || fail "$*: the run went ahead (--out was created)"
}
expect_early_error "--video: $work/v.mp4: cannot write the video: ffmpeg not found on PATH" \
  env PATH=/nonexistent "$cbfstl" run --out "$work/early" --video "$work/v.mp4"
expect_early_error "--video: $work/no/v.mp4: cannot write the video: directory '$work/no' does not exist" \
  "$cbfstl" run --out "$work/early" --video "$work/no/v.mp4"
expect_early_error "--video: $work/no/v.mp4: cannot write the video: directory '$work/no' does not exist" \
  "$cbfstl" report "$work/run" --out "$work/early" --video "$work/no/v.mp4"
code=0
"$cbfstl" run --out "$work/inside" --duration 1 --no-report --video "$work/inside/run.mp4" \
  >/dev/null 2>"$work/err.txt" || code=$?
[ "$code" -le 1 ] && [ -s "$work/inside/run.mp4" ] || fail "video inside --out: $(cat "$work/err.txt")"

# The video lives in a plugin loaded only for --video: the tool itself does not link Cairo,
# and without the plugin beside it (or installed) --video fails clearly, exit 2.
ldd "$cbfstl" | grep -q libcairo && fail "cbfstl links Cairo; it should load it with the plugin"
mkdir "$work/alone"
cp "$cbfstl" "$work/alone/cbfstl"
set +e
"$work/alone/cbfstl" run --out "$work/run3" --duration 1 --no-report --video "$work/none.mp4" \
  >/dev/null 2>"$work/err.txt"
code=$?
set -e
[ "$code" -eq 2 ] || fail "no plugin exited $code, expected 2"
grep -q "video support is not available" "$work/err.txt" || fail "no plugin: $(cat "$work/err.txt")"
grep -q "$work/alone/cbfstl-video.so: not found" "$work/err.txt" || fail "no plugin: $(cat "$work/err.txt")"
[ ! -e "$work/none.mp4" ] || fail "a video was written without the plugin"
"$work/alone/cbfstl" run --out "$work/run3" --duration 1 --no-report >/dev/null 2>&1 || [ $? -eq 1 ] \
  || fail "a run without --video needs the plugin"
echo "video CLI: ok"
