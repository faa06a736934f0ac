// worksheet-embed.spec.mjs — ?embed=1 inside an iframe of a page served from ANOTHER origin (a second
// static server on another port): the parent receives {type:"transformlab:resize", height} (going down as
// well as up, from a tall step to a short one) and, after a
// Check, {type:"transformlab:progress", worksheet, step, correct, attempts}; no site chrome is shown;
// "Copy embed code" gives an iframe snippet for the current page with ?embed=1.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { serveStatic, launchBrowser, labTest, ARTIFACTS } from './harness.mjs';
import { TS, ST, waitText, typeMatrix, press, feedback, stepNumber } from './worksheet-util.mjs';

// The course page: a script file (no inline script; the parent has a CSP too) that records every
// message from the iframe and resizes the iframe on transformlab:resize, as the README tells authors.
const PARENT_HTML = `<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self'; frame-src *; img-src 'self' data:; style-src 'self' 'unsafe-inline'">
<title>Course page</title><link rel="icon" href="data:,"><script src="parent.js" defer></script></head>
<body><h1>Lecture 1: composition</h1><div id="slot"></div></body></html>`;
const PARENT_JS = `// parent.js — records transformlab messages and sizes the iframe to the reported height.
window.received = [];
window.addEventListener('message', (e) => {
  if (!e.data || typeof e.data.type !== 'string' || !e.data.type.startsWith('transformlab:')) return;
  window.received.push({ origin: e.origin, data: e.data });
  if (e.data.type === 'transformlab:resize') document.querySelector('iframe').style.height = e.data.height + 'px';
});
const src = new URLSearchParams(location.search).get('src');
const f = document.createElement('iframe');
f.src = src;
f.title = 'transformlab worksheet';
f.style.width = '100%';
f.style.border = '0';
document.getElementById('slot').appendChild(f);
`;

test('embedded in a page from another origin: the parent gets resize and progress messages', async (t) => {
  const site = await serveStatic();
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'tl-parent-'));
  fs.writeFileSync(path.join(dir, 'index.html'), PARENT_HTML);
  fs.writeFileSync(path.join(dir, 'parent.js'), PARENT_JS);
  const parent = await serveStatic(dir);
  assert.notEqual(site.port, parent.port);
  const browser = await launchBrowser();
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  t.after(async () => { await browser.close(); await site.close(); await parent.close(); });
  try {
    // find the first matrix step's number from the site itself (not hard-coded)
    await page.goto(site.url + 'index.html#ws=composition');
    await page.waitForFunction(() => window.transformlabReady === true);
    const n = await stepNumber(page, /scale.*then.*translate/i);

    const src = `${site.url}index.html?embed=1#ws=composition&step=${n}`;
    await page.goto(`${parent.url}index.html?src=${encodeURIComponent(src)}`);
    const frame = page.frameLocator('iframe[title="transformlab worksheet"]');
    await frame.getByRole('heading', { name: new RegExp(`Step ${n} of`) }).waitFor({ timeout: 20000 });
    assert.equal(await frame.locator('.site-chrome').isVisible(), false, 'no site chrome in embed mode');

    // resize messages arrive from the site's origin with a plausible height, and the iframe follows it
    await page.waitForFunction(() => window.received.some((m) => m.data.type === 'transformlab:resize'));
    const resize = await page.evaluate(() => window.received.filter((m) => m.data.type === 'transformlab:resize').at(-1));
    assert.equal(resize.origin, site.url.replace(/\/$/, ''));
    assert.ok(Number.isFinite(resize.data.height) && resize.data.height > 300 && resize.data.height < 5000, `height ${resize.data.height}`);
    await page.waitForFunction((h) => Math.abs(document.querySelector('iframe').getBoundingClientRect().height - h) < 2, resize.data.height);

    // a wrong check, then a right one: two progress messages
    await frame.getByLabel('Answer, row 1, column 1').focus();
    const typeIn = async (rows) => {
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) {
        await frame.getByLabel(`Answer, row ${r + 1}, column ${c + 1}`).fill(String(rows[r][c]));
      }
    };
    await typeIn(ST);
    await frame.getByRole('button', { name: 'Check', exact: true }).press('Enter');
    await waitText(frame.getByRole('status', { name: 'Feedback' }), /order is reversed/i);
    await typeIn(TS);
    await frame.getByRole('button', { name: 'Check', exact: true }).press('Enter');
    await waitText(frame.getByRole('status', { name: 'Feedback' }), /Correct/);
    await page.waitForFunction(() => window.received.filter((m) => m.data.type === 'transformlab:progress').length >= 2);
    const prog = await page.evaluate(() => window.received.filter((m) => m.data.type === 'transformlab:progress').map((m) => m.data));
    assert.deepEqual(prog[0], { type: 'transformlab:progress', worksheet: 'composition', step: n, correct: false, attempts: 1 });
    assert.deepEqual(prog[1], { type: 'transformlab:progress', worksheet: 'composition', step: n, correct: true, attempts: 2 });
    // the feedback made the page taller or shorter: a fresh resize message followed
    const heights = await page.evaluate(() => window.received.filter((m) => m.data.type === 'transformlab:resize').map((m) => m.data.height));
    assert.ok(heights.length >= 2, `several resize messages (${heights.join(', ')})`);

    // heights go down as well as up: the reported height is the content's, not the iframe's own
    // (a document's scrollHeight is at least its viewport: the iframe could only ever grow)
    const lastHeight = () => page.evaluate(() => window.received.filter((m) => m.data.type === 'transformlab:resize').at(-1).data.height);
    const contentHeight = () => frame.locator('body').evaluate((b) => b.getBoundingClientRect().height);
    const settled = async () => {
      await page.waitForFunction(() => { const f = document.querySelector('iframe'); return Math.abs(f.getBoundingClientRect().height - (window.received.filter((m) => m.data.type === 'transformlab:resize').at(-1).data.height)) < 2; });
      await page.waitForTimeout(400);
      await page.waitForFunction(() => { const f = document.querySelector('iframe'); return Math.abs(f.getBoundingClientRect().height - (window.received.filter((m) => m.data.type === 'transformlab:resize').at(-1).data.height)) < 2; });
    };
    await frame.getByRole('link', { name: /^1\./ }).click();   // step 1: the Compose figure, a tall step
    await frame.getByRole('heading', { name: /^Step 1 of/ }).waitFor();
    await frame.locator('.ws-figure canvas').first().waitFor();
    await settled();
    const tall = await lastHeight();
    await frame.getByRole('link', { name: new RegExp(`^${n}\\.`) }).click();   // back to the short matrix step
    await frame.getByRole('heading', { name: new RegExp(`^Step ${n} of`) }).waitFor();
    await settled();
    const short = await lastHeight();
    assert.ok(short < tall - 300, `the iframe shrinks: ${tall} px at step 1, then ${short} px at step ${n}`);
    const content = await contentHeight();
    const iframeH = await page.evaluate(() => document.querySelector('iframe').getBoundingClientRect().height);
    assert.ok(Math.abs(iframeH - content) <= 2, `no blank space: the iframe is ${iframeH} px, its content ${content} px`);
    // and nothing scrolls inside the iframe (the content fits the height it reported)
    assert.equal(await frame.locator('html').evaluate((d) => d.scrollHeight <= d.clientHeight + 1), true);
    assert.deepEqual(errors, []);
    if (process.env.TL_SCREENSHOT_ALWAYS) await page.screenshot({ path: path.join(ARTIFACTS, 'worksheet_embed_parent.png'), fullPage: true });
  } catch (e) {
    fs.mkdirSync(ARTIFACTS, { recursive: true });
    await page.screenshot({ path: path.join(ARTIFACTS, 'worksheet_embed_failure.png'), fullPage: true }).catch(() => {});
    throw e;
  }
});

labTest('"Copy embed code" gives an iframe snippet of this worksheet with ?embed=1', '#ws=composition&step=2', async ({ page, lab }) => {
  await press(page, 'button', 'Copy embed code');
  const code = page.getByLabel(/Embed code/);
  await code.waitFor();
  const snippet = await code.inputValue();
  assert.match(snippet, /^<iframe src="[^"]+" title="transformlab worksheet: [^"]+" width="100%" height="\d+" style="border:0" loading="lazy"><\/iframe>$/);
  const src = snippet.match(/src="([^"]+)"/)[1].replace(/&amp;/g, '&');
  const u = new URL(src);
  assert.equal(u.searchParams.get('embed'), '1');
  assert.match(u.hash, /^#ws=composition&step=2&seed=1$/);
  assert.equal(u.origin + u.pathname, lab.server.url + 'index.html');
  await waitText(page.locator('.ws-embed-box [role="status"]'), /Copied|Ctrl\+C/);
  // the snippet's URL really opens the worksheet without chrome
  await page.goto(src);
  await page.waitForFunction(() => window.transformlabReady === true);
  await page.getByRole('heading', { name: /^Step 2 of/ }).waitFor();
  assert.equal(await page.locator('html.embed').count(), 1);
  assert.equal(await page.locator('.site-chrome').isVisible(), false);
  lab.expectNoErrors();
});
