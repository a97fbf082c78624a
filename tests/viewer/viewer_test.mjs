// hipan view in a real browser (issue #22): Debian's chromium, headless, driven by playwright-core.
// It evaluates one Corridor task with the oracle on the body tier and on the physics tier (joints
// recorded), writes a viewer folder of both, serves it on the loopback, and checks the page: the
// first frame, no console errors, a canvas that is not blank, as many boxes as the world file and
// as many robots as methods, the robots at their trajectories' ends after a scrub to the end, and
// legs where joints were recorded. It saves screenshots beside its output. It exits 77 (ctest's
// skip) only when chromium cannot start.
//
// usage: node viewer_test.mjs HIPAN_BINARY OUT_DIR
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../src/hipan/viz/web/package.json'));
const { chromium } = require('playwright-core');

const [hipan, out] = process.argv.slice(2);
if (!hipan || !out) {
  console.error('usage: node viewer_test.mjs HIPAN_BINARY OUT_DIR');
  process.exit(2);
}
let failures = 0;
function check(cond, what) {
  console.log(`${cond ? 'ok  ' : 'FAIL'} ${what}`);
  if (!cond) failures += 1;
}

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
const run = (args) => execFileSync(hipan, args, { stdio: ['ignore', 'pipe', 'inherit'] }).toString();
// one short task of the benchmark's Corridor world, on both tiers
const task = ['--family', 'corridor', '--tasks-per-band', '1', '--task', '0'];
run(['eval', 'nav', '--method', 'oracle', ...task, '--out', path.join(out, 'body')]);
run(['eval', 'nav', '--method', 'oracle', ...task, '--tier', 'physics', '--record-joints', '--out', path.join(out, 'physics')]);
const folder = path.join(out, 'view');
run(['view', path.join(out, 'body'), path.join(out, 'physics'), '--task', '0', '--out', folder]);
const world = JSON.parse(fs.readFileSync(path.join(folder, 'world.json')));
const replay = JSON.parse(fs.readFileSync(path.join(folder, 'replay.json')));
check(replay.runs.length === 2, 'two runs in replay.json');
check(replay.runs[1].samples.joints !== undefined && replay.runs[0].samples.joints === undefined,
      'joints recorded on the physics tier only');

// a static server on the loopback, as a user would serve the folder
const types = { '.html': 'text/html', '.js': 'text/javascript', '.json': 'application/json' };
const server = http.createServer((req, res) => {
  const file = path.join(folder, decodeURIComponent(new URL(req.url, 'http://x').pathname));
  if (!file.startsWith(folder) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
    const index = path.join(file, 'index.html');
    if (fs.existsSync(index)) { res.writeHead(200, { 'content-type': 'text/html' }); res.end(fs.readFileSync(index)); return; }
    res.writeHead(404);
    res.end();
    return;
  }
  res.writeHead(200, { 'content-type': types[path.extname(file)] || 'application/octet-stream' });
  res.end(fs.readFileSync(file));
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const url = `http://127.0.0.1:${server.address().port}/`;

let browser;
try {
  browser = await chromium.launch({
    executablePath: process.env.HIPAN_CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
} catch (e) {
  console.log(`SKIP: chromium cannot start (${e.message.split('\n')[0]})`);
  server.close();
  process.exit(77);
}
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.hipanViewer && (window.hipanViewer.ready || window.hipanViewer.errors.length),
                             null, { timeout: 60000 });
  await page.waitForFunction(() => window.hipanViewer.frames > 2, null, { timeout: 30000 });
  check(errors.length === 0, `no console errors (${errors.join(' | ')})`);
  const stats = await page.evaluate(() => window.hipanViewer.canvasStats());
  check(stats.variance > 50, `the canvas is not blank (grey-level variance ${stats.variance.toFixed(0)})`);
  const counts = await page.evaluate(() => [window.hipanViewer.boxCount(), window.hipanViewer.robotCount()]);
  check(counts[0] === world.boxes.length, `boxes drawn ${counts[0]} = boxes in world.json ${world.boxes.length}`);
  check(counts[1] === replay.runs.length, `robots drawn ${counts[1]} = methods ${replay.runs.length}`);
  await page.screenshot({ path: path.join(out, 'viewer-start.png') });
  // scrub to the end: each robot stands at its trajectory's last sample
  await page.evaluate(() => window.hipanViewer.setTime(window.hipanViewer.duration));
  for (let i = 0; i < replay.runs.length; ++i) {
    const [p, e] = await page.evaluate((k) => [window.hipanViewer.robotPosition(k), window.hipanViewer.trajectoryEnd(k)], i);
    const d = Math.hypot(p[0] - e[0], p[1] - e[1], p[2] - e[2]);
    check(d < 1e-3, `robot ${i} (${replay.runs[i].method}, ${replay.runs[i].tier}) at its trajectory's end (${d.toExponential(1)} m)`);
  }
  await page.screenshot({ path: path.join(out, 'viewer-end.png') });
  // side by side, and the other cameras, draw without errors
  await page.evaluate(() => window.hipanViewer.setLayout('side'));
  await page.screenshot({ path: path.join(out, 'viewer-side.png') });
  await page.evaluate(() => { window.hipanViewer.setLayout('overlay'); window.hipanViewer.setCamera('follow'); });
  await page.evaluate(() => window.hipanViewer.setTime(window.hipanViewer.duration / 2));
  await page.screenshot({ path: path.join(out, 'viewer-follow.png') });
  await page.evaluate(() => window.hipanViewer.setCamera('fpv'));
  const fpv = await page.evaluate(() => window.hipanViewer.canvasStats());
  check(fpv.variance > 20, `the depth camera's view is not blank (variance ${fpv.variance.toFixed(0)})`);
  await page.screenshot({ path: path.join(out, 'viewer-fpv.png') });
  check(errors.length === 0, `still no console errors (${errors.join(' | ')})`);
} finally {
  await browser.close();
  server.close();
}
console.log(`${failures === 0 ? 'passed' : `${failures} check(s) failed`}; screenshots in ${out}`);
process.exit(failures === 0 ? 0 : 1);
