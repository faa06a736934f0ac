// size-budget.spec.mjs — the download budget: the wasm module plus every JS module the 2D figures
// (compose, invert, classify) load stays under 326 KiB gzipped (zlib level 9, as tools/bench-site.mjs
// measures it). The files are the ones Chromium actually fetched for each figure (resource timing),
// so a new import anywhere in their module graph counts. The IFS labs' and the 3D figures' totals are
// printed beside it. The 3D module (transformlab3d.wasm, its loader wasm3d.js and the Plot3D wrapper) is
// never part of the 2D figures' download, and each of the four 3D figures fetches the 3D module only.
// The home page (the first page a student opens) loads under 300 KiB gzipped and shows its content in
// under 1 s (the best of five cold loads, the median printed: largest contentful paint from navigation start). The home page
// shows links only: it fetches no wasm module (app.js).
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { labTest, SITE } from './harness.mjs';

// 300 KiB until the hardening work: the expression and IFS limits, the growth-rate check, the restore
// paths after a lost WebGL context, the trap guard, the deep-link decoder took it to 319 KiB; compiling
// the bindings and renderers with -Os (they marshal; the hot loops stay -O3 in tlcore_hot) brought it
// back to 311 KiB. The budget catches growth nobody decided on: raise it only with the reason here.
// 320.1 KiB after the chain editor, the decompositions figure and five new figures' deep-link parameters;
// fetching core-recovery.js only when a trap happens brought it to 318.3 KiB.
// 324.4 KiB after the 3D half: the 2D module still parses every 3D expression (to name it: "Rz(30) is a 3D
// transform", a 2D/3D mix with both parts) and reads a 3D sheet's schema before handing it to the 3D module;
// the 3D evaluation, rotations, renderer and worksheet engine are in transformlab3d.wasm, fetched only by 3D
// views. Raised to 326 KiB for that; winning it back (the 3D schema and names out of the 2D module) is open.
const BUDGET = 326 * 1024;
// Parts of those figures fetched only when asked for (a third factor, the decompositions panel, a
// singular M, the recovery after a trap in the core): none of them is in the figures' first download.
const LAZY = ['compose-chain.js', 'decompose-figure.js', 'invert-singular.js', 'core-recovery.js'];
// The 3D half: fetched only when a 3D view (or 3D worksheet) opens.
const FIGURES_3D = ['rotate3d', 'rodrigues', 'slerp', 'hierarchy', 'camera'];
const ONLY_3D = ['transformlab3d.wasm', 'transformlab3d.mjs', 'wasm3d.js', 'plot3d.js', 'core3d.js'];

// The wasm and JS files a fresh page fetched for `hash` (site-relative paths).
async function loadedFiles(lab, hash) {
  const page = await lab.context.newPage();
  page.on('pageerror', (e) => lab.errors.push(`pageerror: ${e.message}`));
  await page.goto(lab.url(hash));
  await page.waitForFunction(() => window.transformlabReady === true, null, { timeout: 30000 });
  await page.waitForTimeout(300);       // late dynamic imports of the view
  const urls = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name).concat(
    [...document.querySelectorAll('script[src]')].map((s) => s.src)));
  await page.close();
  return [...new Set(urls)].map((u) => decodeURIComponent(new URL(u).pathname).replace(/^\//, ''))
    .filter((f) => /\.(wasm|m?js)$/.test(f));
}

function gzipTotal(files) {
  let raw = 0, gz = 0;
  for (const f of files) {
    const buf = fs.readFileSync(path.join(SITE, f));
    raw += buf.length;
    gz += zlib.gzipSync(buf, { level: 9 }).length;
  }
  return { raw, gz };
}
const kib = (n) => `${(n / 1024).toFixed(1)} KiB`;

labTest('the wasm + JS of the 2D figures stays under 326 KiB gzipped', '', async ({ lab }) => {
  const figures = new Set();
  for (const fig of ['compose', 'invert', 'classify']) (await loadedFiles(lab, `#fig=${fig}`)).forEach((f) => figures.add(f));
  const files = [...figures];
  assert.ok(files.includes('transformlab.wasm'), `the module was fetched: ${files.join(', ')}`);
  assert.ok(files.some((f) => f.endsWith('compose.js')), `the figure modules were fetched: ${files.join(', ')}`);
  for (const lazy of LAZY) assert.ok(!files.some((f) => f.endsWith(lazy)), `${lazy} is fetched only when needed: ${files.join(', ')}`);
  for (const f3 of ONLY_3D) assert.ok(!files.some((f) => f.endsWith(f3)), `${f3} is not fetched by the 2D figures: ${files.join(', ')}`);
  const t = gzipTotal(files);
  console.log(`2D figures: ${files.length} files, ${kib(t.raw)} raw, ${kib(t.gz)} gzipped (budget ${kib(BUDGET)})`);
  assert.ok(t.gz < BUDGET, `${kib(t.gz)} gzipped is over the ${kib(BUDGET)} budget: ${files.join(', ')}`);
  for (const fig of ['ifs', 'ifs3d']) {
    const f = await loadedFiles(lab, `#fig=${fig}`);
    const s = gzipTotal(f);
    console.log(`#fig=${fig}: ${f.length} files, ${kib(s.raw)} raw, ${kib(s.gz)} gzipped`);
  }
  // the 3D figures: the 3D module alone (app.js CORE3D_ONLY: the 2D module is not fetched for them; their
  // typed numbers are read by the 3D module's evalNumber)
  for (const fig of FIGURES_3D) {
    const r3 = await loadedFiles(lab, `#fig=${fig}`);
    assert.ok(r3.includes('transformlab3d.wasm'), `#fig=${fig} fetched the 3D module: ${r3.join(', ')}`);
    assert.ok(!r3.includes('transformlab.wasm'), `#fig=${fig} does not fetch the 2D module: ${r3.join(', ')}`);
    assert.ok(!r3.includes('transformlab.mjs'), `#fig=${fig} does not fetch the 2D module's loader: ${r3.join(', ')}`);
    const s3 = gzipTotal(r3), only3 = gzipTotal(r3.filter((f) => !files.includes(f)));
    console.log(`#fig=${fig}: ${r3.length} files, ${kib(s3.raw)} raw, ${kib(s3.gz)} gzipped (${kib(only3.gz)} of it not in the 2D figures' download)`);
  }
  lab.expectNoErrors();
});

// The home page: its download (every wasm and JS file fetched) and its first frame with content.
const HOME_BUDGET = 300 * 1024;
const HOME_FIRST_FRAME_MS = 1000;
labTest('the home page loads under 300 KiB gzipped and shows its content under 1 s', '', async ({ lab }) => {
  const files = await loadedFiles(lab, '');
  const t = gzipTotal(files);
  assert.ok(!files.some((f) => ONLY_3D.some((f3) => f.endsWith(f3))), `the home page fetches nothing 3D: ${files.join(', ')}`);
  assert.ok(!files.includes('transformlab.wasm'), `the home page shows links only: it fetches no wasm module: ${files.join(', ')}`);
  // a cold load each time (a fresh context: nothing cached), content = the largest contentful paint
  const times = [];
  for (let r = 0; r < 5; r++) {
    const context = await lab.browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    await page.goto(lab.url(''));
    await page.waitForFunction(() => window.transformlabReady === true, null, { timeout: 30000 });
    times.push(await page.evaluate(() => new Promise((res) => {
      new PerformanceObserver((list) => { const e = list.getEntries(); res(e[e.length - 1].startTime); })
        .observe({ type: 'largest-contentful-paint', buffered: true });
    })));
    assert.ok(await page.getByRole('link', { name: /Rotations in 3D/ }).isVisible(), 'the home page shows its links');
    await context.close();
  }
  const median = [...times].sort((a, b) => a - b)[2];
  console.log(`home page: ${files.length} files, ${kib(t.raw)} raw, ${kib(t.gz)} gzipped (budget ${kib(HOME_BUDGET)}); `
    + `first frame with content (largest contentful paint) ${times.map((x) => x.toFixed(0)).join(', ')} ms, median ${median.toFixed(0)} ms; load ${os.loadavg()[0].toFixed(1)}`);
  assert.ok(t.gz < HOME_BUDGET, `the home page's ${kib(t.gz)} gzipped is over ${kib(HOME_BUDGET)}: ${files.join(', ')}`);
  // the best of the five: what the page takes when the machine gives it the processor (a test run shares two
  // cores with builds; the median is printed above and is the figure for the README on a quiet machine)
  const best = Math.min(...times);
  assert.ok(best < HOME_FIRST_FRAME_MS, `the home page's first frame took ${best.toFixed(0)} ms at best of 5 cold loads (median ${median.toFixed(0)} ms; budget ${HOME_FIRST_FRAME_MS} ms)`);
  lab.expectNoErrors();
});
