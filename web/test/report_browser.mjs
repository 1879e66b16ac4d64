// Opens a report page in headless Chromium (the system's, driven by playwright-core; no browser
// download) with every network request refused, and checks that the 3-D view drew: the canvas is
// not one flat colour and holds one frustum per keyframe of summary.json. Saves a screenshot.
//   node report_browser.mjs REPORT.html SUMMARY.json SCREENSHOT.png NODE_MODULES_DIR
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [report, summaryPath, screenshot, nodeModules] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(nodeModules), 'noop.js'));
const { chromium } = require('playwright-core');
const summary = JSON.parse(readFileSync(summaryPath, 'utf8'));

function fail(message) {
  console.error('report_browser: FAIL: ' + message);
  process.exitCode = 1;
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  const external = [];
  await page.route(/^(?!file:|data:|blob:)/, (route) => {
    external.push(route.request().url());
    return route.abort();
  });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(pathToFileURL(path.resolve(report)).href);
  await page.waitForFunction(() => window.dfslamView && window.dfslamView.ready, null, { timeout: 30000 });
  const view = await page.evaluate(() => window.dfslamView);
  if (external.length) fail('the page asked for ' + external.join(', '));
  if (errors.length) fail('page errors: ' + errors.join('; '));
  if (!view.available) fail('no 3-D view: ' + JSON.stringify(view));
  if (view.frustums !== summary.keyframes) fail(`frustums ${view.frustums}, summary.json keyframes ${summary.keyframes}`);
  // Distinct colours of the canvas (drawn with preserveDrawingBuffer): a blank view has one.
  const colours = await page.evaluate(() => {
    const canvas = document.querySelector('#canvas-holder canvas');
    if (!canvas) return 0;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0);
    const pixels = context.getImageData(0, 0, copy.width, copy.height).data;
    const seen = new Set();
    for (let i = 0; i < pixels.length; i += 4) seen.add((pixels[i] << 16) | (pixels[i + 1] << 8) | pixels[i + 2]);
    return seen.size;
  });
  if (colours < 10) fail(`the canvas is blank (${colours} colours)`);
  const numbers = await page.textContent('#counts');
  if (!numbers.includes(String(summary.frames))) fail('the numbers table does not show frames ' + summary.frames);
  await page.locator('#canvas-holder').scrollIntoViewIfNeeded();
  await page.screenshot({ path: screenshot, fullPage: false });
  console.log(`report_browser: frustums ${view.frustums}, canvas colours ${colours}, screenshot ${screenshot}`);
} finally {
  await browser.close();
}
