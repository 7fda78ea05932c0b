#!/usr/bin/env bash
# The main job: run the reference scenario (embedded in the binary; scenarios/reference.yaml)
# with the freshly built CLI, writing trace.csv, events.json and summary.json into OUT_DIR.
# Exit code as `cbfstl run`: 0 = specification satisfied and no safety violation.
set -euo pipefail
build=${1:-build/release}
out=${2:-cbfstl-out}
exec "$build/apps/cbfstl/cbfstl" run --out "$out"
