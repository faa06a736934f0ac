// projection.spec.mjs — #fig=projection driven as a person would: step d with the arrow keys on the slider and
// type it, read both matrices and the chosen corner's projection against the lecture's formulas
// (x, y, z) -> (d·x/z, d·y/z, d) and (x, y, 0)/(z/d + 1), reach d = ∞ and see Po, see both pictures drawn and
// changing with d, and have bad typed d (0, text, -1) refused with a message while the last good state stays.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const CS = '.pj-simple canvas', CA = '.pj-alt canvas';
const cells = async (page, cls) => (await page.locator(`table.${cls} td`).allInnerTexts()).map((t) => t.trim());
// "(a, b, c) → … = (u, v, w)" -> [u, v, w]
const imageOf = async (loc) => {
  const m = /= \(([^)]*)\)/.exec(await loc.innerText());
  assert.ok(m, await loc.innerText());
  return m[1].split(',').map(Number);
};
async function typeD(page, value) {
  const t = page.getByLabel('d typed (a number, or inf)');
  await t.fill(String(value));
  await t.press('Enter');
}

figTest('projection: d by keys and typing, the matrices and the corner follow the formulas, d = ∞ is Po, bad d and a bad link refused', '#fig=projection', async ({ page, lab }) => {
  // default d = 2, corner (1.5, 1, 4)
  await waitText(page.locator('.pj-s-point'), /= \(0\.75, 0\.5, 2\)/);
  assert.deepEqual(await cells(page, 'pj-m-simple'), ['1', '0', '0', '0', '0', '1', '0', '0', '0', '0', '1', '0', '0', '0', '0.5', '0']);
  assert.deepEqual(await cells(page, 'pj-m-alt'), ['1', '0', '0', '0', '0', '1', '0', '0', '0', '0', '0', '0', '0', '0', '0.5', '1']);
  for (const sel of [CS, CA]) {
    const s = await stats(page, sel);
    assert.ok(s.colours > 10 && s.nonBackground > 0.01, `${sel} drawn (${JSON.stringify(s)})`);
  }
  await snap(page, CS, 's2');
  await snap(page, CA, 'a2');

  // the slider by keyboard: one stop up from 2 is 3
  const range = page.getByLabel('d (stops up to ∞)');
  await range.focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.getByLabel('d typed (a number, or inf)').inputValue(), '3');
  const [x, y, z] = [1.5, 1, 4];
  let d = 3;
  const s3 = await imageOf(page.locator('.pj-s-point'));
  [d * x / z, d * y / z, d].forEach((v, i) => assert.ok(Math.abs(s3[i] - v) < 1e-4, `P(3): ${s3} vs ${v}`));
  const a3 = await imageOf(page.locator('.pj-a-point'));
  [x / (z / d + 1), y / (z / d + 1), 0].forEach((v, i) => assert.ok(Math.abs(a3[i] - v) < 1e-4, `Pa(3): ${a3} vs ${v}`));
  assert.equal((await cells(page, 'pj-m-simple'))[14], '0.3333');
  assert.ok(await diff(page, CS, 's2') > 0.003, 'the P(d) picture changed with d');
  assert.ok(await diff(page, CA, 'a2') > 0.003, 'the Pa(d) picture changed with d');

  // typed d = 5/2, another corner
  await typeD(page, '5/2');
  await page.getByLabel('The chosen corner').selectOption('0');   // (-0.5, -0.5, 2)
  d = 2.5;
  const s25 = await imageOf(page.locator('.pj-s-point'));
  [d * -0.5 / 2, d * -0.5 / 2, d].forEach((v, i) => assert.ok(Math.abs(s25[i] - v) < 1e-4, `P(2.5): ${s25} vs ${v}`));
  assert.equal((await cells(page, 'pj-m-alt'))[14], '0.4');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /d=2\.5&pt=0/);

  // bad typed d: each is refused by name, the last good d = 2.5 stays
  for (const bad of ['0', 'abc', '-1']) {
    await typeD(page, bad);
    await waitText(page.locator('#pj-d-msg'), /^d: .*keeps d = 2\.5\.$/);
    assert.equal(await page.getByLabel('d typed (a number, or inf)').getAttribute('aria-invalid'), 'true');
    assert.equal((await cells(page, 'pj-m-alt'))[14], '0.4');
    assert.doesNotMatch(await page.locator('.figure-projection').innerText(), /NaN|Infinity/);
  }

  // the last stop: d = ∞, Pa(d) is Po, P(d) has no picture
  await snap(page, CA, 'a25');
  await range.focus();
  await page.keyboard.press('End');
  await waitText(page.locator('.pj-a-title'), /^Po: d = ∞/);
  assert.equal(await page.getByLabel('d typed (a number, or inf)').inputValue(), '∞');
  assert.ok(await page.locator('#pj-d-msg').isHidden(), 'a good d clears the message');
  assert.deepEqual(await cells(page, 'pj-m-alt'), ['1', '0', '0', '0', '0', '1', '0', '0', '0', '0', '0', '0', '0', '0', '0', '1']);
  assert.deepEqual(await imageOf(page.locator('.pj-a-point')), [-0.5, -0.5, 0]);   // orthographic: (x, y, 0)
  assert.match(await page.locator('.pj-s-point').innerText(), /w = 0, a point at infinity/);
  assert.ok(await diff(page, CA, 'a25') > 0.003, 'the picture turned orthographic');
  const sInf = await stats(page, CA);
  assert.ok(sInf.nonBackground > 0.01, `still drawn at ∞ (${JSON.stringify(sInf)})`);
  // typed inf and back to a number
  await typeD(page, '1');
  await waitText(page.locator('.pj-a-title'), /^Pa\(d\)/);
  await typeD(page, 'inf');
  await waitText(page.locator('.pj-a-title'), /^Po/);
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /d=inf/);
  // the depth panel: z_ndc for near/far, A and B in order, a bad far refused
  const dcan = '.pj-depth canvas';
  const ds = await stats(page, dcan);
  assert.ok(ds.colours > 5 && ds.nonBackground > 0.005, `depth drawn (${JSON.stringify(ds)})`);
  await snap(page, dcan, 'd0');
  const typed = async (label, v) => { const t = page.getByLabel(`${label} typed`); await t.fill(String(v)); await t.press('Enter'); };
  await typed('near n', 2);
  await typed('far f', 50);
  // z_ndc = (f + n)/(f − n) − 2 f n / ((f − n) dist) at A = 12, B = 13
  const zn = (dist) => 52 / 48 - 200 / (48 * dist);
  const read = await page.locator('.pj-depth-read').innerText();
  const got = [...read.matchAll(/z_ndc = (-?[\d.]+)/g)].map((m) => Number(m[1]));
  assert.equal(got.length, 2, read);
  assert.ok(Math.abs(got[0] - zn(12)) < 1e-5 && Math.abs(got[1] - zn(13)) < 1e-5, `${got} vs ${zn(12)}, ${zn(13)}`);
  assert.equal(await page.locator('.pj-depth-read').getAttribute('data-order-kept'), 'true');
  assert.ok(await diff(page, dcan, 'd0') > 0.002, 'the depth curve changed with near and far');
  await typed('far f', 1.5);   // below near: refused by the core, named
  await waitText(page.locator('#pj-depth-msg'), /^far f: far must be a number above near .*keeps near 2, far 50/);
  assert.equal(await page.getByLabel('far f typed').inputValue(), '50');
  // a bad deep link (in the same page: one page load less) is named and the defaults are used
  await page.evaluate(() => { location.hash = '#fig=projection&d=-3&pt=12'; });
  await waitText(page.locator('.pj-problem'), /d=-3 is not a distance.*pt=12 is not a corner/);
  await waitText(page.locator('.pj-s-point'), /= \(0\.75, 0\.5, 2\)/);
  lab.expectNoErrors();
});
