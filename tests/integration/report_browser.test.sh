#!/usr/bin/env bash
# The reference run's report.html in headless chromium (web/tests/report_browser.test.mjs):
# scene drawn, play, scrub, charts, hover, no network, no console error. Screenshots are kept
# in BUILD_DIR/test-artifacts/. Arguments: BUILD_DIR SOURCE_DIR.
set -euo pipefail
build_dir=$1
source_dir=$2
cbfstl="$build_dir/apps/cbfstl/cbfstl"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -x /usr/bin/chromium ] || fail "/usr/bin/chromium missing: run scripts/install-deps.sh"
[ -d "$source_dir/web/node_modules/playwright-core" ] ||
  fail "web/node_modules missing: run scripts/install-deps.sh"

code=0
"$cbfstl" run --out "$work/run" >/dev/null || code=$?
[ "$code" -le 1 ] || fail "cbfstl run exited $code"
mkdir -p "$build_dir/test-artifacts"
node "$source_dir/web/tests/report_browser.test.mjs" "$work/run/report.html" \
  "$build_dir/test-artifacts/report-reference.png"
