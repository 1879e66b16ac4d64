#!/usr/bin/env bash
# The live viewer (`dfslam run --view`) in headless Chromium against a short generated run
# (web/test/live_browser.mjs). Exit 77 (ctest: skipped) with a message when chromium, node or the
# npm packages (scripts/setup.sh) are missing.
#   live_browser_test.sh DFSLAM NODE_MODULES_DIR WORK_DIR
set -euo pipefail
dfslam=$1 node_modules=$2 work=$3
here=$(cd "$(dirname "$0")/../.." && pwd)
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then echo "browser test skipped: $chromium not installed (Debian package chromium; scripts/setup.sh)"; exit 77; fi
if ! command -v node >/dev/null; then echo "browser test skipped: node not installed"; exit 77; fi
if [ ! -d "$node_modules/playwright-core" ] || [ ! -d "$node_modules/three" ]; then
  echo "browser test skipped: $node_modules lacks playwright-core or three (run scripts/setup.sh, which runs npm ci)"; exit 77
fi
rm -rf "$work" && mkdir -p "$work"
export OMP_WAIT_POLICY=passive
# 100 frames at 128x96 of the office loop (the system rectifies them onto its 256x192 camera): long
# enough (a progress update every 0.5 s, over 4 s or more) for the page to see the numbers change even
# when its first WebGL draw (SwiftShader, on a loaded CI machine) stalls it for seconds. 60 frames
# ran in 2.7 s, and one CI run saw a single running state before the finished one.
"$dfslam" synth --scene office --motion loop --frames 100 --size 128x96 --quiet --out "$work/seq"
node "$here/web/test/live_browser.mjs" "$dfslam" "$work/seq" "$work" "$work/live_screenshot.png" "$node_modules"
