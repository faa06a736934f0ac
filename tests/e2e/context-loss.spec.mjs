// context-loss.spec.mjs — every view with a WebGL canvas survives a context loss: after
// WEBGL_lose_context's loseContext() the figure says so, after restoreContext() it is drawn again
// (non-background pixels; the deterministic 2D plots pixel for pixel as before) and its state (inputs,
// selections, view) is what it was.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openLab, canvasPixels, pixelStats, pixelDiff } from './harness.mjs';

const VIEWS = [
  { hash: '#fig=compose&first=R(30)&then=T(1,2)', exact: true },
  { hash: '#fig=invert&m=S(2,1)', exact: true },
  { hash: '#fig=classify&m=H(0.5,0)', exact: true },
  { hash: '#fig=ifs&entry=fern', exact: false },
  { hash: '#fig=ifs3d', exact: false },
  { hash: '#ws=composition&step=1', exact: true },                 // the compose figure in a worksheet
  { hash: '#ws=rotate-about-point&step=4', exact: true },          // a manipulate figure
  { hash: '#ws=ifs&step=1', exact: false },                        // the IFS lab in a worksheet
];

// Values of every form control and data-* state of the view (what must survive).
const viewState = (page) => page.evaluate(() => {
  const v = document.getElementById('view');
  const controls = [...v.querySelectorAll('input, select, textarea')].map((e) => `${e.id || e.name || e.className}=${e.type === 'checkbox' ? e.checked : e.value}`);
  const data = [...v.querySelectorAll('[data-image]')].map((e) => e.dataset.image);
  return { controls, data };
});
const canvasIds = (page) => page.evaluate(() => [...document.querySelectorAll('#view canvas')]
  .filter((c) => c.width > 1 && c.getContext('webgl2'))  // webgl2 canvases only (getContext of another kind is null)
  .map((c, i) => { if (!c.id) c.id = `tl-test-canvas-${i}`; return `#${c.id}`; }));

async function settle(page, ms = 700) {
  await page.waitForTimeout(ms);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

for (const { hash, exact } of VIEWS) {
  test(`context loss and restore on ${hash}`, async (t) => {
    const lab = await openLab(t, hash);
    const { page } = lab;
    try {
      await settle(page, 1500);
      const ids = await canvasIds(page);
      assert.ok(ids.length > 0, 'the view has a WebGL canvas');
      const before = {};
      for (const id of ids) {
        before[id] = await canvasPixels(page, id);
        assert.ok(pixelStats(before[id]).nonBackground > 0.005, `${id} drew something before the loss`);
      }
      const state = await viewState(page);
      await page.evaluate((sel) => {
        window.__tlLose = sel.map((s) => document.querySelector(s).getContext('webgl2').getExtension('WEBGL_lose_context'));
        for (const ext of window.__tlLose) ext.loseContext();
      }, ids);
      await page.waitForFunction((n) => document.querySelectorAll('.gl-lost-notice').length === n, ids.length, { timeout: 5000 });
      const note = await page.locator('.gl-lost-notice').first().textContent();
      assert.match(note, /graphics of this figure were lost.*drawn again.*inputs are kept/);
      assert.equal(await page.getByRole('status').filter({ hasText: 'graphics of this figure were lost' }).count(), ids.length);
      await settle(page, 300);
      await page.evaluate(() => { for (const ext of window.__tlLose) ext.restoreContext(); });
      await page.waitForFunction(() => document.querySelectorAll('.gl-lost-notice').length === 0, null, { timeout: 5000 });
      await settle(page, exact ? 500 : 2500);
      for (const id of ids) {
        const after = await canvasPixels(page, id);
        assert.equal(await page.$eval(id, (c) => c.getContext('webgl2').isContextLost()), false);
        assert.ok(pixelStats(after).nonBackground > 0.005, `${id} is drawn again after the restore`);
        if (exact) assert.ok(pixelDiff(before[id], after) < 0.002, `${id} looks as before (differs in ${pixelDiff(before[id], after)})`);
      }
      assert.deepEqual(await viewState(page), state, 'the figure state is kept');
      lab.expectNoErrors();
    } catch (e) {
      await lab.screenshot(`context-loss ${hash}`);
      throw e;
    }
  });
}
