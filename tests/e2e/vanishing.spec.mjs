// vanishing.spec.mjs — #fig=vanishing driven as a person would, in one page load: a bad deep link is named and
// the default (two-point) used; each preset picked by its button gives one, two, three finite vanishing points;
// the yaw slider turned by keyboard moves the road's vanishing point (readout against tan(yaw) / (aspect tan 30°))
// and the picture's pixels; a typed yaw; bad typed angles named with the last good state kept; at phone size
// no horizontal scroll and the picture still drawn.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const PIC = '.vp-picture canvas';
const TAN30 = Math.tan(Math.PI / 6), ASPECT = 1.5;
// the road family's vanishing point "(x, y)" in NDC from its table row
async function roadVp(page) {
  const t = await page.locator('tr.vp-fam-z .vp-at').innerText();
  const m = /^\((-?[\d.]+), (-?[\d.]+)\)/.exec(t.replace(/−/g, '-'));
  assert.ok(m, t);
  return [Number(m[1]), Number(m[2])];
}
async function typeYaw(page, v) {
  const t = page.getByLabel('yaw (degrees) typed');
  await t.fill(String(v));
  await t.press('Enter');
}

figTest('vanishing: presets count the finite vanishing points, the yaw by keys and typing moves them, bad input named, phone layout', '#fig=vanishing&yaw=500&preset=four', async ({ page, lab }) => {
  // the bad link: both values named, the two-point default used
  await waitText(page.locator('#route-message'), /yaw=500 is not an angle in degrees from -180 to 180/);
  assert.match(await page.locator('#route-message').innerText(), /preset=four is not one of one, two, three/);
  await waitText(page.locator('.vp-count'), /^Two finite vanishing points/);
  const s0 = await stats(page, PIC);
  assert.ok(s0.colours > 10 && s0.nonBackground > 0.01, `picture drawn (${JSON.stringify(s0)})`);
  const sw = await stats(page, '.vp-world canvas');
  assert.ok(sw.nonBackground > 0.005, `world view drawn (${JSON.stringify(sw)})`);

  // each preset by its button
  for (const [label, word, n] of [['One-point', 'One', 1], ['Three-point', 'Three', 3], ['Two-point', 'Two', 2]]) {
    await page.getByRole('button', { name: label }).click();
    await waitText(page.locator('.vp-count'), new RegExp(`^${word} finite vanishing point`));
    assert.equal(await page.locator('.figure-vanishing').getAttribute('data-finite-count'), String(n));
    assert.equal(await page.getByRole('button', { name: label }).getAttribute('aria-pressed'), 'true');
    const inf = await page.locator('.vp-at', { hasText: 'at infinity' }).count();
    assert.equal(inf, 3 - n, `${label}: ${3 - n} families at infinity`);
    assert.doesNotMatch(await page.locator('.figure-vanishing').innerText(), /NaN|Infinity/);
  }
  await page.getByRole('button', { name: 'One-point' }).click();
  await waitText(page.locator('.vp-preset-text'), /^One-point perspective: the camera looks straight down the road/);
  assert.match(await page.locator('.vp-count').innerText(), /parallel to the image plane.*at infinity/);
  assert.deepEqual(await roadVp(page), [0, 0]);
  assert.match(await page.locator('.vp-horizon').innerText(), /y = 0/);
  await snap(page, PIC, 'one');

  // the yaw slider by keyboard: five steps right, the road's vanishing point moves left by tan(5°) / (1.5 tan 30°)
  const yaw = page.getByLabel('yaw (degrees)', { exact: true });
  await yaw.focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  assert.equal(await page.getByLabel('yaw (degrees) typed').inputValue(), '5');
  const v5 = await roadVp(page);
  assert.ok(Math.abs(v5[0] + Math.tan((5 * Math.PI) / 180) / (ASPECT * TAN30)) < 1e-3 && Math.abs(v5[1]) < 1e-9, `${v5}`);
  assert.ok(await diff(page, PIC, 'one') > 0.002, 'the picture changed with the yaw');
  assert.equal(await page.locator('.figure-vanishing').getAttribute('data-finite-count'), '2');   // the cross lines now meet too

  // a typed yaw
  await typeYaw(page, '45/2');
  const v225 = await roadVp(page);
  assert.ok(Math.abs(v225[0] + Math.tan((22.5 * Math.PI) / 180) / (ASPECT * TAN30)) < 1e-3, `${v225}`);
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /yaw=22\.5&pitch=0/);
  await snap(page, PIC, 'y225');

  // bad typed angles: named, the last good yaw 22.5° stays
  for (const bad of ['abc', '200', '1/0']) {
    await typeYaw(page, bad);
    await waitText(page.locator('#vp-yaw-msg'), /^yaw \(degrees\): .*keeps 22\.5°\.$/);
    assert.equal(await page.getByLabel('yaw (degrees) typed').getAttribute('aria-invalid'), 'true');
    assert.deepEqual(await roadVp(page), v225);
  }
  assert.ok(await diff(page, PIC, 'y225') < 0.0005, 'a refused yaw leaves the picture');
  // a pitch typed: the third vanishing point appears
  const pt = page.getByLabel('pitch (degrees) typed');
  await pt.fill('-15');
  await pt.press('Enter');
  await waitText(page.locator('.vp-count'), /^Three finite vanishing points/);
  assert.match(await page.locator('tr.vp-fam-y .vp-at').innerText(), /of −d/);   // looking down: the verticals meet below, the image of −y

  // phone size: no horizontal page scroll, the picture drawn
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  const over = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(over <= 0, `horizontal scroll of ${over}px at 390 wide`);
  const sp = await stats(page, PIC);
  assert.ok(sp.nonBackground > 0.01, `phone picture drawn (${JSON.stringify(sp)})`);
  lab.expectNoErrors();
});
