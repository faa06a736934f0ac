// views-a11y.spec.mjs — EVERY view of the lab, and representative states, at a phone width (390×844),
// and every view again at a laptop size (1300×1000), each saved as a screenshot (ARTIFACTS/views/):
// no page is wider than its viewport (document.documentElement.scrollWidth <= innerWidth), and axe-core
// (tests/e2e/node_modules/axe-core, pinned in package.json + package-lock.json) finds no violation.
//   views:  home, every #fig= of the router, #ws=index, every step of every worksheet in
//           worksheets/index.json, the same in ?embed=1 (one worksheet, one figure)
//   states: a wrong answer shown (marked cells, feedback, hint offer), hints and the worked solution
//           open, a solved step, the embed-code box, the reset question, a bad deep link's message,
//           an unknown worksheet, the phone's tools and step list opened
// axe runs in the page itself: the site's CSP (script-src 'self') refuses inline scripts, so axe.min.js
// is served under the site's own origin (a routed URL whose body is the file's content) and added with
// page.addScriptTag({ url }); the test checks that window.axe really is there (no silent pass).
// One browser for the whole file; each view is a fresh navigation (hash-only where the router allows).
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { test } from 'node:test';
import { serveStatic, launchBrowser, SITE, ARTIFACTS } from './harness.mjs';

const require = createRequire(import.meta.url);
const AXE_SOURCE = fs.readFileSync(require.resolve('axe-core/axe.min.js'), 'utf8');
const AXE_PATH = '__test-axe.min.js';
const PHONE = { width: 390, height: 844 };
const LAPTOP = { width: 1300, height: 1000 };

const FIGURES = ['compose', 'invert', 'classify', 'ifs', 'ifs3d', 'frame', 'interpret', 'linearity', 'reflect', 'vectors', 'linearity&mode=picture&m=H(0.5,0)', 'solve', 'rotate3d', 'rodrigues', 'slerp', 'hierarchy', 'projection', 'vanishing', 'pipeline', 'ffd', 'camera'];
// figure states with parts of their own: the chain of factors, the decompositions, a singular M
const FIGURE_STATES = ['#fig=compose&chain=R(45);T(1,0);S(2,1)', '#fig=classify&m=R(45)%20S(1,2)%20R(-45)&decomp=svd', '#fig=invert&m=S(0,1)'];
const worksheets = JSON.parse(fs.readFileSync(path.join(SITE, 'worksheets', 'index.json'), 'utf8'));
const wsList = (Array.isArray(worksheets) ? worksheets : worksheets.worksheets).map((w) => {
  const doc = JSON.parse(fs.readFileSync(path.join(SITE, 'worksheets', w.file), 'utf8'));
  return { id: w.id, steps: doc.steps.length };
});

let browser, server, context, page;
const errors = [];
const failures = [];   // every view's problems, reported together at the end

test.before(async () => {
  server = await serveStatic();
  browser = await launchBrowser();
  context = await browser.newContext({ viewport: PHONE });
  await context.route(`**/${AXE_PATH}`, (route) => route.fulfill({ status: 200, contentType: 'text/javascript', body: AXE_SOURCE }));
  page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
});
test.after(async () => { await browser.close(); await server.close(); });

// Wait until the router mounted the view for `hash` and the figures had a frame or two to draw.
async function waitRouted(hash) {
  await page.waitForFunction((want) => window.transformlabReady === true
    && decodeURIComponent(window.transformlabRoutedHash || '') === decodeURIComponent(want), hash, { timeout: 30000 });
  await settle();
}
async function settle() {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 250)))));
}

async function open(hash, query = '') {
  await page.goto(`${server.url}index.html${query}${hash}`);
  await waitRouted(hash);
}

// The two checks of one view/state; problems are collected (with a screenshot) and asserted at the end.
async function checkView(label) {
  const width = await page.evaluate(() => {
    const sw = document.documentElement.scrollWidth;
    const out = [];
    if (sw > innerWidth) {
      for (const el of document.querySelectorAll('body *')) {
        const r = el.getBoundingClientRect();
        if (r.right > innerWidth + 0.5 && r.width > 0 && getComputedStyle(el).position !== 'fixed') {
          out.push(`${el.tagName.toLowerCase()}${el.className && typeof el.className === 'string' ? '.' + el.className.trim().split(/\s+/).join('.') : ''} right=${Math.round(r.right)}`);
        }
      }
    }
    return { sw, iw: innerWidth, out: out.slice(0, 6) };
  });
  const problems = [];
  if (width.sw > width.iw) problems.push(`wider than the viewport: scrollWidth ${width.sw} > ${width.iw} (${width.out.join('; ')})`);
  if (!(await page.evaluate(() => typeof window.axe === 'object'))) await page.addScriptTag({ url: `${server.url}${AXE_PATH}` });
  assert.equal(await page.evaluate(() => typeof window.axe), 'object', 'axe-core was injected (the CSP allows a same-origin script)');
  const violations = await page.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((v) => `${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 4).map((n) => n.target.join(' ')).join(' | ')}`);
  });
  problems.push(...violations);
  if (problems.length) {
    failures.push(`${label}:\n    ${problems.join('\n    ')}`);
    fs.mkdirSync(ARTIFACTS, { recursive: true });
    await page.screenshot({ path: path.join(ARTIFACTS, `views_a11y_${label.replace(/[^a-z0-9]+/gi, '_').slice(0, 70)}.png`), fullPage: true }).catch(() => {});
  }
  return problems;
}

test('the checks can fail: a planted image without alt text and a too-wide box are found', async () => {
  await open('');
  await page.addScriptTag({ url: `${server.url}${AXE_PATH}` });
  assert.equal(await page.evaluate(() => typeof window.axe), 'object', 'axe-core was injected (the CSP allows a same-origin script)');
  await page.evaluate(() => {
    const img = document.createElement('img');
    img.src = 'data:image/gif;base64,R0lGODlhAQABAAAAACw=';
    img.id = 'planted';
    const wide = document.createElement('div');
    wide.style.cssText = 'width: 600px; height: 10px';
    document.getElementById('view').append(img, wide);
  });
  const before = failures.length;
  const problems = await checkView('planted problems (expected)');
  failures.length = before;   // expected: not a failure of the site
  assert.ok(problems.some((p) => p.startsWith('image-alt')), problems.join('\n'));
  assert.ok(problems.some((p) => p.startsWith('wider than the viewport')), problems.join('\n'));
});

// Every view once: home, the figures, the worksheet list, every step of every worksheet. Each is checked
// and saved as a screenshot (ARTIFACTS/views/<size>-<view>.png: the record of what a student sees at
// both sizes, to look at after a run).
async function everyView(size) {
  const views = ['', '#ws=index', ...FIGURES.map((f) => `#fig=${f}`), ...FIGURE_STATES];
  for (const w of wsList) for (let s = 1; s <= w.steps; s++) views.push(`#ws=${w.id}&step=${s}`);
  fs.mkdirSync(path.join(ARTIFACTS, 'views'), { recursive: true });
  for (const hash of views) {
    await open(hash);
    await checkView(`${size}: ${hash || 'home'}`);
    const name = `${size}-${(hash || 'home').replace(/[^a-z0-9]+/gi, '_').replace(/^_/, '')}.png`;
    await page.screenshot({ path: path.join(ARTIFACTS, 'views', name), fullPage: true });
  }
}

test('every view at 390 px: no horizontal overflow, no axe-core violation', async () => {
  await everyView('phone');
  // embed mode: no site chrome
  await open('#ws=composition&step=1', '?embed=1');
  await checkView('?embed=1#ws=composition&step=1');
  await open('#fig=compose', '?embed=1');
  await checkView('?embed=1#fig=compose');
  await open('#ws=composition&step=2', '?embed=1&student=1');
  await checkView('?embed=1&student=1#ws=composition&step=2');
  assert.deepEqual(errors, [], 'no console or page errors');
});

test('representative states at 390 px: wrong answer, hints and solution, solved, tools opened, bad links', async () => {
  await page.goto(`${server.url}index.html#ws=index`);
  await page.evaluate(() => localStorage.clear());
  // a wrong answer shown: the reversed order in the composition worksheet's step 2
  await open('#ws=composition&step=2');
  const rows = [[2, 0, 6], [0, 2, 2], [0, 0, 1]];
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) await page.getByLabel(`Answer, row ${r + 1}, column ${c + 1}`, { exact: true }).fill(String(rows[r][c]));
  await page.getByRole('button', { name: 'Check', exact: true }).click();
  await page.locator('.ws-feedback.ws-bad .ws-feedback-body').waitFor();
  await page.getByRole('button', { name: 'Check', exact: true }).click();
  await page.getByRole('button', { name: 'Check', exact: true }).click();
  await settle();
  await checkView('wrong answer shown (composition step 2)');
  // hints and the worked solution open
  const hint = page.locator('.ws-hint-button');
  if (await hint.isVisible() && await hint.isEnabled()) await hint.click();
  await page.getByRole('button', { name: 'Show the worked solution' }).click();
  await settle();
  await checkView('hint and worked solution open (composition step 2)');
  // solved
  const good = [[2, 0, 3], [0, 2, 1], [0, 0, 1]];
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) await page.getByLabel(new RegExp(`^Answer, row ${r + 1}, column ${c + 1}\\b`)).fill(String(good[r][c]));
  await page.getByRole('button', { name: 'Check', exact: true }).click();
  await page.locator('.ws-feedback.ws-good .ws-feedback-body').waitFor();
  await settle();
  await checkView('solved (composition step 2)');
  // the tools and the step list opened on a phone, the embed-code box, the reset question
  for (const s of await page.locator('.ws-player summary').all()) await s.click();
  await page.getByRole('button', { name: 'Copy embed code' }).click();
  await page.getByLabel(/Embed code/).waitFor();
  await page.getByRole('button', { name: 'Reset progress' }).click();
  await settle();
  await checkView('tools, step list, embed code and reset question open');
  // a figure's embed code
  await open('#fig=compose');
  await page.getByRole('button', { name: 'Copy embed code' }).click();
  await page.getByLabel(/Embed code/).waitFor();
  await checkView('#fig=compose with the embed code open');
  // bad links: a step that does not exist, an unknown worksheet
  await open('#ws=composition&step=99');
  await checkView('#ws=composition&step=99 (message)');
  await open('#ws=no-such-sheet');
  await checkView('#ws=no-such-sheet');
  assert.deepEqual(errors, [], 'no console or page errors');
});

test('every view at 1300×1000: no horizontal overflow, no axe-core violation', async () => {
  await page.setViewportSize(LAPTOP);
  await everyView('laptop');
  await page.setViewportSize(PHONE);
  assert.deepEqual(errors, [], 'no console or page errors');
});

test('all views and states were clean', () => {
  assert.equal(failures.length, 0, `${failures.length} views or states with problems:\n  ${failures.join('\n  ')}`);
});
