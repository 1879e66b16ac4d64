#!/usr/bin/env bash
# The report in headless Chromium (web/test/report_browser.mjs). Exit 77 (ctest: skipped) with a
# message when chromium, node or the npm packages (scripts/setup.sh) are missing.
#   browser_test.sh MAKE_FIXTURE_REPORT NODE_MODULES_DIR WORK_DIR
set -euo pipefail
make_report=$1 node_modules=$2 work=$3
here=$(cd "$(dirname "$0")/../.." && pwd)
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then echo "browser test skipped: $chromium not installed (Debian package chromium; scripts/setup.sh)"; exit 77; fi
if ! command -v node >/dev/null; then echo "browser test skipped: node not installed"; exit 77; fi
if [ ! -d "$node_modules/playwright-core" ] || [ ! -d "$node_modules/three" ]; then
  echo "browser test skipped: $node_modules lacks playwright-core or three (run scripts/setup.sh, which runs npm ci)"; exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$make_report" "$work"
node "$here/web/test/report_browser.mjs" "$work/report.html" "$work/fixture_summary.json" "$work/report_screenshot.png" "$node_modules"
