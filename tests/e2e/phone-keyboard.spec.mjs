// phone-keyboard.spec.mjs — the worksheet and Compose on a phone (390×844), and the worksheet with the
// keyboard: the step starts on the first screen (tools and step list fold), Compose's plots sit right
// under its editors, "Skip to the step" and the answer before the figure make step 1's button a few Tabs
// away, Enter in the last answer cell checks (Ctrl+Enter anywhere), wrong cells are aria-invalid and an
// edited cell loses its mark and the stale feedback, and the focus ring has 3:1 contrast (WCAG 1.4.11).
// One browser for the file, a fresh context per test.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { serveStatic, launchBrowser, ARTIFACTS } from './harness.mjs';
import { TS, ST, waitText, typeMatrix, feedback } from './worksheet-util.mjs';

const PHONE = { width: 390, height: 844 };
const LAPTOP = { width: 1280, height: 900 };
let browser, server;
test.before(async () => { server = await serveStatic(); browser = await launchBrowser(); });
test.after(async () => { await browser.close(); await server.close(); });

function viewTest(name, hash, viewport, body) {
  return test(name, async () => {
    const context = await browser.newContext({ viewport });
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    try {
      await page.goto(server.url + 'index.html' + hash);
      await page.waitForFunction(() => window.transformlabReady === true, null, { timeout: 20000 });
      await body({ page });
      assert.deepEqual(errors, []);
    } catch (e) {
      fs.mkdirSync(ARTIFACTS, { recursive: true });
      await page.screenshot({ path: path.join(ARTIFACTS, `phone_keyboard_${name.replace(/[^a-z0-9]+/gi, '_').slice(0, 60)}.png`), fullPage: true }).catch(() => {});
      throw e;
    } finally {
      await context.close();
    }
  });
}

const top = (loc) => loc.evaluate((e) => e.getBoundingClientRect().top + scrollY);
const bottom = (loc) => loc.evaluate((e) => e.getBoundingClientRect().bottom + scrollY);

viewTest('phone: the step starts on the first screen; the tools and the step list are folded and open on demand', '#ws=composition&step=2', PHONE, async ({ page }) => {
  const title = page.getByRole('heading', { name: /^Step 2 of/ });
  const t = await top(title);
  assert.ok(t < 700, `the step's title starts at ${Math.round(t)} px (the screen is 844 px tall)`);
  const cell = page.getByLabel('Answer, row 1, column 1', { exact: true });
  assert.ok(await top(cell) < 1000, `the first answer cell at ${Math.round(await top(cell))} px`);
  // folded: the tools are not shown until their summary is opened
  const print = page.getByRole('button', { name: 'Print for pair work' });
  assert.equal(await print.isVisible(), false);
  await page.locator('summary', { hasText: 'Variant 1' }).click();
  assert.equal(await print.isVisible(), true);
  // the step list: folded, its summary says where the student is; a step picked folds it again
  const nav = page.getByRole('navigation', { name: 'Steps' });
  await waitText(nav.locator('summary'), /step 2 of \d+, 0 completed/);
  assert.equal(await nav.getByRole('link').first().isVisible(), false);
  await nav.locator('summary').click();
  await nav.getByRole('link', { name: /^3\./ }).click();
  await page.getByRole('heading', { name: /^Step 3 of/ }).waitFor();
  assert.equal(await nav.getByRole('link').first().isVisible(), false, 'folded again after a step was picked');
});

async function plotsUnderEditor(page, scope) {
  const lastCell = scope.getByLabel('Then, row 3, column 3', { exact: true });
  const plot = scope.locator('.panel-a canvas');
  await plot.waitFor();
  const gap = (await top(plot)) - (await bottom(lastCell));
  assert.ok(gap >= 0 && gap < 160, `the first plot starts ${Math.round(gap)} px under the second editor's cells`);
  const expr = scope.getByLabel('Then from an expression');
  assert.ok((await top(plot)) > (await top(expr)), 'the plot comes after the editors');
}

viewTest('phone: Compose\'s plots are right under the cells being edited', '#fig=compose', PHONE, async ({ page }) => {
  await plotsUnderEditor(page, page);
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= innerWidth));
});

viewTest('phone: the Compose figure inside the worksheet too', '#ws=composition&step=1', PHONE, async ({ page }) => {
  await plotsUnderEditor(page, page.locator('.ws-figure'));
});

const focusedName = (page) => page.evaluate(() => {
  const a = document.activeElement;
  return a ? (a.getAttribute('aria-label') || a.textContent || '').trim() : '';
});
async function tabsTo(page, re, max) {
  for (let i = 1; i <= max; i++) {
    await page.keyboard.press('Tab');
    if (re.test(await focusedName(page))) return i;
  }
  assert.fail(`Tab did not reach ${re} in ${max} presses (last: "${await focusedName(page)}")`);
}

viewTest('keyboard: "Skip to the step", and step 1\'s button comes before the figure\'s cells', '#ws=composition&step=1', LAPTOP, async ({ page }) => {
  await page.locator('.ws-figure .panel-a canvas').waitFor();
  const toSkip = await tabsTo(page, /^Skip to the step$/, 15);
  await page.keyboard.press('Enter');
  assert.match(await focusedName(page), /^Step 1 of/);
  const toButton = await tabsTo(page, /mark as done|Done ✓/, 5);
  assert.ok(toSkip + 1 + toButton <= 14, `${toSkip} Tabs to the skip link, Enter, ${toButton} Tab(s) to the button`);
  // without the skip link: the tools and the step list, but not the figure's ~22 controls
  await page.reload();
  await page.waitForFunction(() => window.transformlabReady === true);
  await page.locator('.ws-figure .panel-a canvas').waitFor();
  const plain = await tabsTo(page, /mark as done|Done ✓/, 60);
  assert.ok(plain <= 30, `${plain} Tabs from the top to step 1's button`);
  const cellFocusedAfter = await tabsTo(page, /^First, row 1, column 1$/, 10);
  assert.ok(cellFocusedAfter >= 1, 'the figure\'s cells follow the button');
  // the global skip link goes to the step too (not to a route of its own)
  await page.reload();
  await page.waitForFunction(() => window.transformlabReady === true);
  await tabsTo(page, /^Skip to content$/, 3);
  await page.keyboard.press('Enter');
  assert.match(await focusedName(page), /^Step 1 of/);
  assert.match(page.url(), /#ws=composition&step=1/);
});

viewTest('keyboard: Ctrl+Enter checks, Enter in the last cell checks; wrong cells are aria-invalid; an edit clears the mark and the stale message', '#ws=composition&step=2', LAPTOP, async ({ page }) => {
  await typeMatrix(page, ST);                         // focus ends in the last cell
  await page.getByLabel('Answer, row 1, column 1', { exact: true }).focus();
  await page.keyboard.press('Control+Enter');
  await waitText(feedback(page), /order is reversed/i);
  const state = () => page.evaluate(() => [...document.querySelectorAll('.ws-matrix-answer .me-cell')].map((c) => ({
    label: c.getAttribute('aria-label'), wrong: c.classList.contains('me-mark-wrong'), invalid: c.getAttribute('aria-invalid') === 'true' })));
  const marked = (await state()).filter((c) => c.wrong);
  assert.ok(marked.length >= 1, 'the verdict marks wrong cells');
  assert.deepEqual((await state()).map((c) => c.invalid), (await state()).map((c) => c.wrong), 'exactly the wrong cells are aria-invalid');
  // correct one wrong cell: it loses its mark and aria-invalid, the others keep theirs; the feedback goes
  const firstWrong = (await state()).findIndex((c) => c.wrong);
  const r = Math.floor(firstWrong / 3), c = firstWrong % 3;
  await page.getByLabel(new RegExp(`^Answer, row ${r + 1}, column ${c + 1}`)).fill(String(TS[r][c]));
  const after = await state();
  assert.equal(after[firstWrong].wrong, false);
  assert.equal(after[firstWrong].invalid, false);
  assert.equal(after[firstWrong].label, `Answer, row ${r + 1}, column ${c + 1}`);
  for (let i = 0; i < 9; i++) if (i !== firstWrong) assert.equal(after[i].invalid, marked.some((m) => m.label === after[i].label), `cell ${i} keeps its state`);
  assert.equal((await feedback(page).textContent()).trim(), '', 'the stale message is gone');
  // the right answer, then Enter in the last cell checks
  await typeMatrix(page, TS);
  assert.equal(await focusedName(page), 'Answer, row 3, column 3');
  await page.keyboard.press('Enter');
  await waitText(feedback(page), /Correct/);
  assert.equal((await state()).some((x) => x.invalid || x.wrong), false);
});

// WCAG 2 relative luminance contrast of two CSS colours.
function contrast(a, b) {
  const lum = (rgb) => {
    const [r, g, bl] = rgb.match(/\d+(\.\d+)?/g).slice(0, 3).map(Number).map((v) => v / 255)
      .map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p);
  return (x + 0.05) / (y + 0.05);
}

viewTest('the focus ring has at least 3:1 contrast with the page and with white', '#ws=composition&step=2', LAPTOP, async ({ page }) => {
  const rings = [];
  const ringOf = async (label) => rings.push({ label, ...(await page.evaluate(() => {
    const s = getComputedStyle(document.activeElement);
    return { color: s.outlineColor, style: s.outlineStyle, width: s.outlineWidth };
  })) });
  await tabsTo(page, /^Skip to the step$/, 15);
  await ringOf('skip link');
  await page.keyboard.press('Enter');
  await ringOf('step title');
  await page.getByLabel('Answer, row 1, column 1', { exact: true }).focus();
  await ringOf('answer cell');
  await tabsTo(page, /^Check$/, 20);
  await ringOf('Check button');
  const paper = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  for (const r of rings) {
    assert.notEqual(r.style, 'none', `${r.label} shows a ring`);
    for (const bg of [paper, 'rgb(255, 255, 255)']) {
      const k = contrast(r.color, bg);
      assert.ok(k >= 3, `${r.label}: ring ${r.color} on ${bg} is ${k.toFixed(2)}:1`);
    }
  }
});
