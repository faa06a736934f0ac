// linearity.spec.mjs — the Linearity figure (#fig=linearity) driven as a person would: drag p with the
// mouse, move q with the arrow keys, type into the fields, press the lecture's named maps; the readout's
// numbers are checked against hand computations. Its picture mode (the worksheet's "name the transform
// from its picture") shows no name or matrix. The linearity worksheet's choice and point steps check.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff, worldToPage } from './figures_util.mjs';
import { waitText, press, feedback, openStep } from './worksheet-util.mjs';

async function drag(page, handle, to) {
  const b = await handle.boundingBox();
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move((b.x + to.x) / 2, (b.y + to.y) / 2, { steps: 4 });
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await page.mouse.up();
}
const BEFORE = '.lin-before canvas', AFTER = '.lin-after canvas';

figTest('default shear: both rules hold, the numbers are the shear of p, q, p + q', '#fig=linearity', async ({ page, lab }) => {
  // p = (1, 0.5), q = (0.5, 1.5), a = 2, L = H(0.5, 0): x′ = x + 0.5y
  const sum = await page.locator('.lin-sum').innerText();
  assert.match(sum, /L\(p \+ q\) = L\(1\.5, 2\) = \(2\.5, 2\)/);
  assert.match(sum, /L\(p\) \+ L\(q\) = \(1\.25, 0\.5\) \+ \(1\.25, 1\.5\) = \(2\.5, 2\)\s+— equal/);
  assert.match(await page.locator('.lin-scale').innerText(), /L\(a·p\) = L\(2, 1\) = \(2\.5, 1\).*a·L\(p\) = 2·\(1\.25, 0\.5\) = \(2\.5, 1\)\s+— equal/);
  assert.equal(await page.locator('.figure-linearity').getAttribute('data-linear'), 'yes');
  for (const sel of [BEFORE, AFTER]) {
    const s = await stats(page, sel);
    assert.ok(s.colours > 20 && s.nonBackground > 0.03, `${sel} drawn`);
  }
  lab.expectNoErrors();
});

figTest('dragging p with the mouse moves it (snapped to quarters) and the images follow', '#fig=linearity', async ({ page, lab }) => {
  await snap(page, AFTER, 'before-drag');
  const handle = page.getByRole('button', { name: /^p at \(1, 0\.5\)/ });
  await drag(page, handle, await worldToPage(page, BEFORE, 2.02, 0.98));
  assert.equal(await page.getByLabel('p (x, y)').inputValue(), '2, 1');
  // p + q = (2.5, 2.5); the shear: (2.5 + 1.25, 2.5)
  await waitText(page.locator('.lin-sum'), /L\(p \+ q\) = L\(2\.5, 2\.5\) = \(3\.75, 2\.5\)/);
  await page.getByRole('button', { name: /^p at \(2, 1\)/ }).waitFor();
  assert.ok(await diff(page, AFTER, 'before-drag') > 0.002, 'the images were redrawn');
  lab.expectNoErrors();
});

figTest('arrow keys move q by 0.25 (Shift: 1); the typed field and the readout agree', '#fig=linearity', async ({ page, lab }) => {
  const q = page.getByRole('button', { name: /^q at/ });
  await q.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowDown');
  assert.equal(await page.getByLabel('q (x, y)').inputValue(), '1, 0.5');
  assert.match(await q.getAttribute('aria-label'), /^q at \(1, 0\.5\)/);
  // p + q = (2, 1) -> (2.5, 1)
  await waitText(page.locator('.lin-sum'), /L\(p \+ q\) = L\(2, 1\) = \(2\.5, 1\)/);
  lab.expectNoErrors();
});

figTest('the translation trap: x′ = x + 5 breaks the sum rule by (5, 0); with a = 1 the scale rule holds', '#fig=linearity', async ({ page, lab }) => {
  await press(page, 'button', 'x′ = x + 5: translate');
  await waitText(page.locator('.lin-verdict'), /not linear/);
  const sum = await page.locator('.lin-sum').innerText();
  // T(p + q) = (6.5, 2), T(p) + T(q) = (6, 0.5) + (5.5, 1.5) = (11.5, 2)
  assert.match(sum, /L\(p \+ q\) = L\(1\.5, 2\) = \(6\.5, 2\)/);
  assert.match(sum, /= \(11\.5, 2\)\s+— not equal: they differ by \(5, 0\)/);
  assert.equal(await page.locator('.figure-linearity').getAttribute('data-linear'), 'no');
  assert.equal(await page.getByLabel('L from an expression').inputValue(), 'T(5,0)');
  const a = page.getByLabel('a (a number)');
  await a.fill('1');
  await a.press('Enter');
  await waitText(page.locator('.lin-scale'), /— equal/);
  await waitText(page.locator('.lin-verdict'), /breaks L\(p \+ q\) = L\(p\) \+ L\(q\)/);
  lab.expectNoErrors();
});

figTest('bad typed input says what and where, and keeps the last good state', '#fig=linearity', async ({ page, lab }) => {
  const p = page.getByLabel('p (x, y)');
  await p.fill('1, foo');
  await p.press('Enter');
  const msg = page.locator('.lin-fields .dp-message').first();
  await waitText(msg, /^p, y: /);
  assert.equal(await p.getAttribute('aria-invalid'), 'true');
  await p.fill('1, 99');
  await p.press('Enter');
  await waitText(msg, /p, y: 99 is outside the figure: each coordinate must be between −50 and 50/);
  assert.match(await page.locator('.lin-sum').innerText(), /L\(1\.5, 2\)/);   // p is still (1, 0.5)
  await p.fill('1/2, sqrt(4)');
  await p.press('Enter');
  await waitText(page.locator('.lin-sum'), /L\(p \+ q\) = L\(1, 3\.5\)/);
  assert.equal(await msg.isHidden(), true);
  const m = page.getByLabel('L from an expression');
  await m.fill('R(30');
  await m.press('Enter');
  await waitText(page.locator('#lin-m-msg'), /^L: .*the figure keeps H\(0\.5,0\)/);
  const a = page.getByLabel('a (a number)');
  await a.fill('1e9');
  await a.press('Enter');
  await waitText(page.locator('#lin-a-msg'), /a must be between −10 and 10; the figure keeps a = 2/);
  assert.doesNotMatch(await page.locator('.figure-linearity').innerText(), /NaN|Infinity/);
  lab.expectNoErrors();
});

figTest('picture mode shows the transform without its name or matrix', '#fig=linearity&mode=picture&m=Rey', async ({ page, lab }) => {
  const text = await page.locator('#view').innerText();
  assert.doesNotMatch(text, /Rey|reflect|−x|-x|\[/i);
  assert.equal(await page.locator('.lin-picture .me-cell, .lin-picture input').count(), 0);
  const label = await page.locator('.lin-picture canvas').getAttribute('aria-label');
  assert.match(label, /\(1, 0\), \(1, 1\), \(0, 1\) go to \(0, 0\), \(-1, 0\), \(-1, 1\), \(0, 1\)/);
  const s = await stats(page, '.lin-picture canvas');
  assert.ok(s.colours > 20 && s.nonBackground > 0.03, 'drawn');
  lab.expectNoErrors();
});

figTest('worksheet: which maps are linear (translations are the trap), and a picture named', '#ws=linearity&step=2', async ({ page, lab }) => {
  const group = page.getByRole('group', { name: /Choose every answer/ });
  for (const name of ['R45: rotate by 45°', 'S(0.5): scale by 0.5', 'S(0.5,1): scale x by 0.5', 'x′ = −x, y′ = y: reflect', 'x′ = x + 0.5y, y′ = y: shear', 'T(1,1): translate by (1, 1)']) {
    await group.getByLabel(name, { exact: true }).check();
  }
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Not yet/);
  await waitText(feedback(page), /translation is added twice/);
  await group.getByLabel('T(1,1): translate by (1, 1)', { exact: true }).uncheck();
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  // the first picture step: its figure is the picture mode (no editor), and the shear is its answer
  await openStep(page, /Name the transform from its picture \(1\)/);
  const fig = page.locator('.ws-figure[data-figure=linearity]');
  await fig.locator('canvas').waitFor();
  assert.doesNotMatch(await fig.innerText(), /H\(|0\.5y|shear/);
  await page.getByRole('group', { name: /Choose one answer/ }).getByLabel('S(0.5,1)', { exact: true }).check();
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /halves the width/);
  await page.getByRole('group', { name: /Choose one answer/ }).getByLabel('x′ = x + 0.5y', { exact: true }).check();
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});

figTest('worksheet: T(p) + T(q) — the image of the sum is diagnosed as such', '#ws=linearity&step=3', async ({ page, lab }) => {
  // variant 1: T(1,1), p = (1, 2), q = (3, 1): T(p) + T(q) = (6, 5); T(p + q) = (5, 4)
  await page.getByLabel('x′').fill('5');
  await page.getByLabel('y′').fill('4');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /That is T\(p \+ q\)/);
  await page.getByLabel('x′').fill('6');
  await page.getByLabel('y′').fill('5');
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});

figTest('in a worksheet step the handles keep their look and sit on their points; arrow keys work there', '#ws=linearity&step=1', async ({ page, lab }) => {
  const handle = page.getByRole('button', { name: /^p at \(1, 0\.5\)/ });
  await handle.waitFor();
  const look = await handle.evaluate((b) => { const s = getComputedStyle(b); return { r: s.borderTopLeftRadius, w: s.width, bg: s.backgroundColor }; });
  assert.equal(look.r, '50%');
  assert.equal(look.w, '22px');
  assert.notEqual(look.bg, 'rgb(255, 255, 255)');
  const box = await handle.boundingBox();
  const at = await worldToPage(page, '.ws-figure .lin-before canvas', 1, 0.5);
  assert.ok(Math.abs(box.x + box.width / 2 - at.x) < 2 && Math.abs(box.y + box.height / 2 - at.y) < 2, 'the handle is centred on p');
  await handle.focus();
  await page.keyboard.press('ArrowLeft');
  await waitText(page.locator('.ws-figure .lin-sum'), /L\(p \+ q\) = L\(1\.25, 2\)/);
  lab.expectNoErrors();
});

figTest('after the window is resized the handles are back on their points', '#fig=linearity', async ({ page, lab }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(400);
  for (const [name, x, y] of [['p', 1, 0.5], ['q', 0.5, 1.5]]) {
    const box = await page.getByRole('button', { name: new RegExp(`^${name} at`) }).boundingBox();
    const at = await worldToPage(page, BEFORE, x, y);
    assert.ok(Math.abs(box.x + box.width / 2 - at.x) < 2 && Math.abs(box.y + box.height / 2 - at.y) < 2, `${name} is on its point`);
  }
  lab.expectNoErrors();
});

figTest('a projective L that sends p + q to infinity says so, without NaN or undefined', '#fig=linearity&m=' + encodeURIComponent('[1 0 0; 0 1 0; 1 0 -1.5]'), async ({ page, lab }) => {
  // p + q = (1.5, 2): w′ = 1.5 − 1.5 = 0
  const sum = await page.locator('.lin-sum').innerText();
  assert.match(sum, /L\(p \+ q\) = L\(1\.5, 2\) = a point at infinity/);
  assert.match(await page.locator('.lin-verdict').innerText(), /not linear/);
  assert.doesNotMatch(await page.locator('.figure-linearity').innerText(), /NaN|Infinity|undefined/);
  lab.expectNoErrors();
});
