// pipeline.spec.mjs — #fig=pipeline driven as a person would: type M = I and the camera (eye (0, 0, 5) looking
// at the origin, fovy 90, near 1, far 10, a 400 x 300 viewport), step through the six stages with Next and with
// the keys, read the traced vertex (1, 1.5, 0) in every space against a hand computation, see the picture change
// at every stage, have bad typed values refused by name with the last good state kept, step back, a bad link
// named, and the phone layout without a horizontal scroll.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const CANVAS = '.pl-space canvas';
// the traced vertex's row for a space -> its numbers (the first parenthesised list)
async function row(page, space) {
  const t = await page.locator(`.pl-trace tr[data-space="${space}"] td`).innerText();
  const m = /\(([^)]*)\)/.exec(t);
  assert.ok(m, t);
  return { nums: m[1].split(',').map(Number), text: t };
}
const near = (got, want, what) => {
  assert.equal(got.length, want.length, `${what}: ${got}`);
  want.forEach((v, i) => assert.ok(Math.abs(got[i] - v) < 1e-4, `${what}: ${got} vs ${want}`));
};
async function type(page, label, value) {
  const t = page.getByLabel(label, { exact: true });
  await t.fill(String(value));
  await t.press('Enter');
}

figTest('pipeline: a vertex traced by hand through object, world, eye, clip, NDC and window; Next/Back and keys; bad values refused; phone layout',
  '#fig=pipeline&eye=0,0,5&fovy=90&near=1&far=10&w=400&h=300&vertex=8', async ({ page, lab }) => {
    await waitText(page.locator('#pl-stage-title'), /^Stage 0 of 5: Object space/);
    assert.ok(await page.getByRole('button', { name: 'Back' }).isDisabled(), 'no stage before the object');
    // a person types M = I (the default M is T(0.5, 0, -1) Ry(30°)) and the target (0, 0, 0)
    for (const [r, c, v] of [[1, 1, 1], [1, 3, 0], [1, 4, 0], [3, 1, 0], [3, 3, 1], [3, 4, 0]]) await type(page, `M row ${r}, column ${c}`, v);
    const target = page.getByRole('group', { name: 'target' });
    for (const n of ['x', 'y', 'z']) { const f = target.getByLabel(n, { exact: true }); await f.fill('0'); await f.press('Enter'); }
    near((await row(page, 'object')).nums, [1, 1.5, 0, 1], 'object');

    // by hand: eye = V p = (1, 1.5, -5, 1); P (fovy 90, aspect 4/3, n 1, f 10): clip = (0.75, 1.5, 35/9, 5);
    // NDC = (0.15, 0.3, 7/9); window = (200·1.15, 150·1.3, (7/9 + 1)/2) = (230, 195, 8/9); canvas row 300 − 195 = 105.
    const want = { world: [1, 1.5, 0, 1], eye: [1, 1.5, -5, 1], clip: [0.75, 1.5, 35 / 9, 5], ndc: [0.15, 0.3, 7 / 9], window: [230, 195, 8 / 9] };
    const titles = { world: /World space/, eye: /Eye \(camera\) space/, clip: /Clip space/, ndc: /Normalized device/, window: /Window \(screen\) space/ };
    const next = page.getByRole('button', { name: 'Next' });
    const s0 = await stats(page, CANVAS);
    assert.ok(s0.colours > 5 && s0.nonBackground > 0.005, `object space drawn (${JSON.stringify(s0)})`);
    let i = 0;
    for (const space of ['world', 'eye', 'clip', 'ndc', 'window']) {
      await snap(page, CANVAS, `before-${space}`);
      if (i % 2 === 0) await next.click();
      else { await next.focus(); await page.keyboard.press('n'); }   // the key steps as the button does
      i++;
      await waitText(page.locator('#pl-stage-title'), titles[space]);
      near((await row(page, space)).nums, want[space], space);
      assert.ok(await diff(page, CANVAS, `before-${space}`) > 0.002, `the picture changed at ${space}`);
    }
    assert.match((await row(page, 'window')).text, /canvas row 105 /);
    assert.ok(await next.isDisabled(), 'no stage after the window');
    // the matrices: this stage's W and, at clip, P's entries
    assert.deepEqual((await page.locator('table.pl-m-window td').allInnerTexts()).map((t) => t.trim()),
      ['200', '0', '0', '200', '0', '150', '0', '150', '0', '0', '0.5', '0.5', '0', '0', '0', '1']);
    await page.getByRole('button', { name: 'Back' }).focus();
    await page.keyboard.press('b');
    await page.keyboard.press('PageUp');
    await waitText(page.locator('#pl-stage-title'), /Clip space/);
    assert.deepEqual((await page.locator('table.pl-m-clip td').allInnerTexts()).map((t) => t.trim()),
      ['0.75', '0', '0', '0', '0', '1', '0', '0', '0', '0', '-1.2222', '-2.2222', '0', '0', '-1', '0']);
    assert.equal(await page.locator('.pl-trace tr').count(), 4, 'the trace shows the spaces reached so far');

    // bad typed values: refused by name, the last good state kept
    for (const [label, bad, where, re] of [['near typed', 'abc', '#pl-near-msg', /^near: /], ['M row 2, column 4', '1e9', '#pl-msg', /^M: M's entry in row 2, column 4/],
      ['fovy typed', '200', '#pl-fovy-msg', /^fovy: /]]) {
      await type(page, label, bad);
      await waitText(page.locator(where), re);
      near((await row(page, 'clip')).nums, want.clip, `after the bad ${label}`);
      assert.doesNotMatch(await page.locator('.figure-pipeline').innerText(), /NaN|Infinity/);
    }
    // a good change: a wider viewport (w = 800: aspect 8/3, so clip x = 1 / (8/3) = 0.375, NDC x = 0.075, window x = 400 · 1.075 = 430)
    await type(page, 'viewport width typed', 800);
    await page.locator('.pl-next').focus();
    await page.keyboard.press('End');
    await waitText(page.locator('#pl-stage-title'), /Window/);
    near((await row(page, 'window')).nums, [430, 195, 8 / 9], 'window at width 800');
    assert.match(await page.locator('a.deeplink').getAttribute('href'), /stage=5&vertex=8&.*w=800&h=300/);

    // a bad link in the same page: named, the rest used
    await page.evaluate(() => { location.hash = '#fig=pipeline&stage=9&vertex=3&fovy=0'; });
    await waitText(page.locator('.pl-problem'), /stage=9 is not a stage.*fovy=0 is not an angle/);
    await waitText(page.locator('#pl-stage-title'), /Stage 0 of 5/);
    assert.equal(await page.getByLabel('The traced vertex', { exact: true }).inputValue(), '3');

    // the phone: no horizontal scroll, the space still drawn
    await page.setViewportSize({ width: 390, height: 844 });
    await page.waitForTimeout(300);
    const m = await page.evaluate(() => ({ sw: document.documentElement.scrollWidth, iw: innerWidth }));
    assert.ok(m.sw <= m.iw, `the page is ${m.sw} px wide in a ${m.iw} px window`);
    const sp = await stats(page, CANVAS);
    assert.ok(sp.nonBackground > 0.005, `drawn on the phone (${JSON.stringify(sp)})`);
    lab.expectNoErrors();
  });
