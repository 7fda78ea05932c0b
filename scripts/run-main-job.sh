#!/usr/bin/env bash
# The main job: run the reference scenario with the freshly built tools and write its report
# into OUT_DIR. Until the simulator and the reference scenario land (issue 4), the main job is
# the library's two closed-loop examples, which print their outcome and fail if it is wrong.
set -euo pipefail
build=${1:-build/release}
out=${2:-cbfstl-out}
mkdir -p "$out"
status=0
for example in "$build"/examples/example_*; do
  [ -x "$example" ] || continue
  name=$(basename "$example")
  "$example" | tee "$out/$name.txt" || status=1
done
echo "main job: outputs in $out/"
exit $status
