// embed-tools.spec.mjs — what an instructor embeds: a figure's "Copy embed code", the worksheet's code
// with the "for students" option (student=1: no Import progress, Reset progress or Copy embed code), and
// "Link to this figure" inside a worksheet step or an embed opening the full lab in a new tab instead of
// replacing the page it is on. One browser for the file, a fresh context per test.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { serveStatic, launchBrowser, ARTIFACTS } from './harness.mjs';

let browser, server;
test.before(async () => { server = await serveStatic(); browser = await launchBrowser(); });
test.after(async () => { await browser.close(); await server.close(); });

// A fresh context at `pathAndHash`; body({ page, context, errors }); a screenshot when it throws.
function embedTest(name, pathAndHash, body) {
  return test(name, async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    try {
      await page.goto(server.url + pathAndHash);
      await page.waitForFunction(() => window.transformlabReady === true, null, { timeout: 20000 });
      await body({ page, context, errors });
      assert.deepEqual(errors, []);
    } catch (e) {
      fs.mkdirSync(ARTIFACTS, { recursive: true });
      await page.screenshot({ path: path.join(ARTIFACTS, `embed_tools_${name.replace(/[^a-z0-9]+/gi, '_').slice(0, 60)}.png`), fullPage: true }).catch(() => {});
      throw e;
    } finally {
      await context.close();
    }
  });
}

const srcOf = (snippet) => new URL(snippet.match(/src="([^"]+)"/)[1].replace(/&amp;/g, '&'));

embedTest('a figure has "Copy embed code": an iframe of the figure as its link is now, with ?embed=1', 'index.html#fig=compose', async ({ page }) => {
  await page.getByLabel('First from an expression').fill('R(30)');
  await page.getByRole('button', { name: 'Copy embed code' }).click();
  const code = page.getByLabel(/Embed code/);
  await code.waitFor();
  const snippet = await code.inputValue();
  assert.match(snippet, /^<iframe src="[^"]+" title="transformlab figure: Compose[^"]*" width="100%" height="\d+" style="border:0" loading="lazy"><\/iframe>$/);
  const u = srcOf(snippet);
  assert.equal(u.searchParams.get('embed'), '1');
  assert.equal(u.searchParams.get('student'), null, 'a figure has no instructor buttons to hide');
  assert.match(decodeURIComponent(u.hash), /^#fig=compose&.*R\(30\)/, `the figure's state is in the link: ${u.hash}`);
  await page.goto(u.toString());
  await page.waitForFunction(() => window.transformlabReady === true);
  await page.getByRole('heading', { name: /Compose/ }).first().waitFor();
  assert.equal(await page.locator('.site-chrome').isVisible(), false);
  assert.equal(await page.getByRole('button', { name: 'Copy embed code' }).count(), 0, 'no embed code inside an embed');
  assert.equal(await page.getByLabel('First from an expression').inputValue(), 'R(30)');
});

embedTest('the worksheet\'s embed code "for students" hides Import, Reset and Copy embed code; unticked it keeps them', 'index.html#ws=composition&step=2', async ({ page }) => {
  await page.getByRole('button', { name: 'Copy embed code' }).click();
  const code = page.getByLabel(/Embed code/);
  await code.waitFor();
  const option = page.getByRole('checkbox', { name: /For students/ });
  assert.equal(await option.isChecked(), true, 'on by default: the code is pasted for students');
  const forStudents = srcOf(await code.inputValue());
  assert.equal(forStudents.searchParams.get('student'), '1');
  await option.uncheck();
  const forAll = srcOf(await code.inputValue());
  assert.equal(forAll.searchParams.get('student'), null);
  assert.equal(forAll.searchParams.get('embed'), '1');

  await page.goto(forStudents.toString());
  await page.waitForFunction(() => window.transformlabReady === true);
  await page.getByRole('heading', { name: /^Step 2 of/ }).waitFor();
  for (const name of ['Import progress…', 'Reset progress', 'Copy embed code']) {
    assert.equal(await page.getByRole('button', { name }).count(), 0, `no "${name}" for students`);
  }
  for (const name of ['Print for pair work', 'Export progress']) {
    assert.equal(await page.getByRole('button', { name }).count(), 1, `"${name}" stays`);
  }
  await page.goto(forAll.toString());
  await page.waitForFunction(() => window.transformlabReady === true);
  await page.getByRole('heading', { name: /^Step 2 of/ }).waitFor();
  for (const name of ['Import progress…', 'Reset progress', 'Copy embed code']) {
    assert.equal(await page.getByRole('button', { name }).count(), 1, `"${name}" without student=1`);
  }
});

embedTest('"Link to this figure" in a worksheet step opens the figure in a new tab; the worksheet stays', 'index.html#ws=composition&step=1', async ({ page, context }) => {
  const link = page.locator('.ws-figure').getByRole('link', { name: /Link to this figure/ });
  await link.waitFor();
  assert.match(await link.textContent(), /opens in a new tab/);
  const [tab] = await Promise.all([context.waitForEvent('page'), link.click()]);
  await tab.waitForLoadState();
  const u = new URL(tab.url());
  assert.match(u.hash, /^#fig=compose/);
  assert.equal(u.searchParams.get('embed'), null);
  await tab.waitForFunction(() => window.transformlabReady === true);
  await tab.close();
  assert.match(page.url(), /#ws=composition&step=1/, 'the worksheet was not replaced');
  await page.getByRole('heading', { name: /^Step 1 of/ }).waitFor();
});

embedTest('"Link to this figure" inside ?embed=1 opens the full lab (no embed=1) in a new tab', 'index.html?embed=1#fig=compose', async ({ page, context }) => {
  const link = page.getByRole('link', { name: /Link to this figure/ });
  const [tab] = await Promise.all([context.waitForEvent('page'), link.click()]);
  await tab.waitForLoadState();
  const u = new URL(tab.url());
  assert.equal(u.searchParams.get('embed'), null, `full lab: ${tab.url()}`);
  assert.match(u.hash, /^#fig=compose/);
  await tab.waitForFunction(() => window.transformlabReady === true);
  assert.equal(await tab.locator('.site-chrome').isVisible(), true);
  await tab.close();
  assert.match(page.url(), /\?embed=1#fig=compose/, 'the embed stays where it was');
});
