// The live viewer in headless Chromium (the system's, driven by playwright-core; no browser
// download) against a real short run: starts `dfslam run SEQ --view --view-wait --port 0` (which
// processes its first frame once the page polls, so that a slow browser start cannot miss the run),
// opens the page, with every request to another host refused, and
// checks what a person would: the numbers change while the run progresses, the canvas is not one
// flat colour, one frustum per keyframe of summary.json, one trajectory point per tracked frame,
// the images shown (σ once finished). Saves a screenshot; ends the run's viewer with SIGTERM and
// expects exit status 0.
//   node live_browser.mjs DFSLAM SEQUENCE_DIR WORK_DIR SCREENSHOT.png NODE_MODULES_DIR
import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';

const [dfslam, sequence, work, screenshot, nodeModules] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(nodeModules), 'noop.js'));
const { chromium } = require('playwright-core');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let failed = false;
function fail(message) {
  console.error('live_browser: FAIL: ' + message);
  failed = true;
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const runDir = path.join(work, 'run');
const run = spawn(dfslam, ['run', sequence, '--out', runDir, '--force', '--eval', '--quiet', '--view', '--port', '0',
                           '--view-wait', '--view-linger', '120'], { stdio: ['ignore', 'pipe', 'pipe'] });
let stdout = '', stderr = '';
run.stdout.on('data', (d) => { stdout += d; });
run.stderr.on('data', (d) => { stderr += d; });
const exited = new Promise((resolve) => run.on('exit', (code, signal) => resolve({ code, signal })));

try {
  let url = null;
  for (let i = 0; i < 600 && !url; ++i) {
    const m = stdout.match(/live viewer at (http:\/\/127\.0\.0\.1:\d+\/)/);
    if (m) url = m[1];
    else await sleep(50);
  }
  if (!url) throw new Error('dfslam run --view printed no URL: ' + stdout + stderr);
  const origin = new URL(url).origin;

  const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
  const external = [];
  await page.route((u) => u.origin !== origin, (route) => {
    external.push(route.request().url());
    return route.abort();
  });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);

  // Watch the numbers until the run has finished.
  const running = new Set();
  let view = null;
  for (let i = 0; i < 2400; ++i) {
    view = await page.evaluate(() => window.dfslamLive && { ...window.dfslamLive });
    if (process.env.LIVE_BROWSER_DEBUG) console.log(Date.now(), JSON.stringify(view));
    if (view) for (const frames of view.framesSeen) running.add(frames);  // counts of states seen while running
    if (view && view.phase === 'finished') break;
    await sleep(100);
  }
  if (!view || view.phase !== 'finished') throw new Error('the page never saw the run finish: ' + JSON.stringify(view));
  // The finished state's images (σ) load after the state that names them.
  await page.waitForFunction(() => ['frame', 'depth', 'sigma'].every((id) => document.getElementById(id).naturalWidth > 0),
                             null, { timeout: 15000 }).catch(() => {});
  view = await page.evaluate(() => ({ ...window.dfslamLive }));

  for (let i = 0; i < 100 && !existsSync(path.join(runDir, 'summary.json')); ++i) await sleep(100);
  const summary = JSON.parse(readFileSync(path.join(runDir, 'summary.json'), 'utf8'));

  if (external.length) fail('the page asked for ' + external.join(', '));
  if (errors.length) fail('page errors: ' + errors.join('; '));
  if (!view.available) fail('no 3-D view: ' + JSON.stringify(view));
  if (running.size < 2) fail(`the numbers did not change while the run progressed (frames seen while running: ${[...running]})`);
  if (view.frustums !== summary.keyframes) fail(`frustums ${view.frustums}, summary.json keyframes ${summary.keyframes}`);
  if (view.clouds !== summary.keyframes) fail(`clouds ${view.clouds}, summary.json keyframes ${summary.keyframes}`);
  if (view.trajectoryPoints !== summary.tracked) fail(`trajectory points ${view.trajectoryPoints}, tracked ${summary.tracked}`);
  // The run has --eval: the aligned ground truth of every frame so far is drawn (one pose per
  // generated frame).
  // Offline, the newest keyframe's σ (marginal covariance of its code) is live, not only at the end.
  if (!view.sigmaWhileRunning) fail('no depth σ was shown while the run was running');
  if (view.groundtruthPoints !== summary.frames) fail(`ground-truth points ${view.groundtruthPoints}, frames ${summary.frames}`);
  if (view.frames !== summary.frames) fail(`frames ${view.frames}, summary.json frames ${summary.frames}`);
  if (view.edges < summary.keyframes - 1) fail(`${view.edges} graph edges for ${summary.keyframes} keyframes`);
  const images = await page.evaluate(() =>
    Object.fromEntries(['frame', 'depth', 'sigma'].map((id) => [id, document.getElementById(id).naturalWidth])));
  for (const [id, width] of Object.entries(images)) if (!(width > 0)) fail(`the ${id} image is not shown`);
  const numbers = await page.textContent('#counts');
  if (!numbers.includes('ate sim3 rmse m')) fail('no ATE in the numbers (the run has --eval)');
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
  await page.screenshot({ path: screenshot, fullPage: true });
  console.log(`live_browser: frames seen while running ${[...running].join(',')}; keyframes ${summary.keyframes}, ` +
              `frustums ${view.frustums}, points ${view.points}, trajectory ${view.trajectoryPoints}, ground truth ${view.groundtruthPoints}, edges ${view.edges}, ` +
              `canvas colours ${colours}, cloud bytes fetched ${view.bytes}; screenshot ${screenshot}`);
} catch (e) {
  fail(String(e && e.stack ? e.stack : e));
} finally {
  await browser.close();
  run.kill('SIGTERM');
  const end = await exited;
  if (end.code !== 0) fail(`dfslam run --view ended with ${JSON.stringify(end)}: ${stderr.slice(-2000)}`);
  console.log(stdout.trim());
  process.exitCode = failed ? 1 : 0;
}
