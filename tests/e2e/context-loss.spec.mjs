// context-loss.spec.mjs — every view with a WebGL canvas survives a context loss: after
// WEBGL_lose_context's loseContext() the figure says so, after restoreContext() it is drawn again
// (non-background pixels; the deterministic 2D plots pixel for pixel as before) and its state (inputs,
// selections, view) is what it was.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openLab } from './harness.mjs';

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

// In the page (no pixel arrays sent over): the fraction of pixels unlike the corner pixel, and with
// `keep` the image is kept as window.__tlBefore[sel]; `compare` gives the fraction that differ from it.
const pixels = (page, sel, { keep = false, compare = false } = {}) => page.evaluate(([s, k, cmp]) => {
  const c = document.querySelector(s);
  const cv = document.createElement('canvas');
  cv.width = c.width; cv.height = c.height;
  const g = cv.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  let differ = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2]) differ++;
  const out = { nonBackground: differ / (d.length / 4) };
  window.__tlBefore = window.__tlBefore || {};
  if (cmp) {
    const b = window.__tlBefore[s];
    let n = 0;
    if (!b || b.length !== d.length) n = d.length / 4;
    else for (let i = 0; i < d.length; i += 4) if (d[i] !== b[i] || d[i + 1] !== b[i + 1] || d[i + 2] !== b[i + 2]) n++;
    out.diff = n / (d.length / 4);
  }
  if (k) window.__tlBefore[s] = d;
  return out;
}, [sel, keep, compare]);

async function settle(page, ms = 700) {
  await page.waitForTimeout(ms);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

// One browser for the whole file: each view is a subtest, reached by a hash navigation.
test('context loss and restore on every view with a canvas', async (t) => {
  const lab = await openLab(t, '');
  const { page } = lab;
  for (const { hash, exact } of VIEWS) {
    await t.test(hash, async () => {
      try {
        await lab.gotoHash(hash);
        await settle(page, 1500);
        const ids = await canvasIds(page);
        assert.ok(ids.length > 0, 'the view has a WebGL canvas');
        for (const id of ids) {
          assert.ok((await pixels(page, id, { keep: true })).nonBackground > 0.005, `${id} drew something before the loss`);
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
          const after = await pixels(page, id, { compare: true });
          assert.equal(await page.$eval(id, (c) => c.getContext('webgl2').isContextLost()), false);
          assert.ok(after.nonBackground > 0.005, `${id} is drawn again after the restore`);
          if (exact) assert.ok(after.diff < 0.002, `${id} looks as before (differs in ${after.diff})`);
        }
        assert.deepEqual(await viewState(page), state, 'the figure state is kept');
        lab.expectNoErrors();
      } catch (e) {
        await lab.screenshot(`context-loss ${hash}`);
        throw e;
      }
    });
  }
});
