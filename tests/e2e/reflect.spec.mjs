// reflect.spec.mjs — the Reflect figure (#fig=reflect) driven as a person would: choose the mirror with
// the keyboard, turn the line with the slider and the typed field, drag p and move it with the arrow
// keys; det, orientation and p′ are read from the page. The reflections worksheet's matrix step names
// the rotation-for-reflection mistake.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff, worldToPage } from './figures_util.mjs';
import { waitText, typeMatrix, press, feedback } from './worksheet-util.mjs';

const CANVAS = '.ref-panel canvas';

figTest('default: across the y axis (x′ = −x), det = −1, orientation reversed, p′ = (−1.5, 0.5)', '#fig=reflect', async ({ page, lab }) => {
  assert.equal(await page.getByLabel('the y axis (Rey: x′ = −x)').isChecked(), true);
  assert.match(await page.locator('.ref-det').innerText(), /^det = -1 < 0$/);
  assert.match(await page.locator('.ref-orient').innerText(), /Orientation is reversed/);
  assert.match(await page.locator('.ref-point').innerText(), /p = \(1\.5, 0\.5\) ↦ p′ = \(-1\.5, 0\.5\)/);
  assert.match(await page.locator('.ref-math').innerText(), /=\s*\[\s*−\s*1\s+0\s+0\s+0\s+1\s+0/);
  const s = await stats(page, CANVAS);
  assert.ok(s.colours > 20 && s.nonBackground > 0.03, 'drawn');
  lab.expectNoErrors();
});

figTest('keyboard: the x axis by radio, then the line at 45° typed; p′ follows, det stays −1', '#fig=reflect', async ({ page, lab }) => {
  const x = page.getByLabel('the x axis (Rex)');
  await x.focus();
  await page.keyboard.press('Space');
  await waitText(page.locator('.ref-point'), /p′ = \(1\.5, -0\.5\)/);
  await page.getByLabel('the line at angle θ (Rl(θ))').check();
  const t = page.getByLabel('θ typed');
  await t.fill('45');
  await t.press('Enter');
  // across y = x: (1.5, 0.5) -> (0.5, 1.5)
  await waitText(page.locator('.ref-point'), /p′ = \(0\.5, 1\.5\)/);
  assert.match(await page.locator('.ref-title').innerText(), /θ = 45°: Rl\(45\)/);
  assert.match(await page.locator('.ref-det').innerText(), /det = -1/);
  await t.fill('cos(');
  await t.press('Enter');
  await waitText(page.locator('#ref-angle-msg'), /^θ: .*the figure keeps θ = 45°/);
  assert.match(await page.locator('.ref-point').innerText(), /p′ = \(0\.5, 1\.5\)/);
  lab.expectNoErrors();
});

figTest('the slider turns the line by 5° per arrow key and switches to "the line"', '#fig=reflect', async ({ page, lab }) => {
  await snap(page, CANVAS, 'y-axis');
  const range = page.getByLabel('θ (degrees)');
  await range.focus();
  await page.keyboard.press('ArrowRight');   // 30 -> 35
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');    // 25
  assert.equal(await page.getByLabel('the line at angle θ (Rl(θ))').isChecked(), true);
  assert.equal(await page.getByLabel('θ typed').inputValue(), '25');
  // Rl(25): [cos 50, sin 50; sin 50, −cos 50]·(1.5, 0.5) = (1.347, 0.828)
  await waitText(page.locator('.ref-point'), /p′ = \(1\.35, 0\.83\)/);
  assert.ok(await diff(page, CANVAS, 'y-axis') > 0.01, 'the picture changed');
  lab.expectNoErrors();
});

figTest('p moves by arrow keys and by dragging; p′ is its mirror image', '#fig=reflect', async ({ page, lab }) => {
  const handle = page.getByRole('button', { name: /^p at/ });
  await handle.focus();
  await page.keyboard.press('ArrowUp');
  await waitText(page.locator('.ref-point'), /p = \(1\.5, 0\.75\) ↦ p′ = \(-1\.5, 0\.75\)/);
  const b = await handle.boundingBox();
  const to = await worldToPage(page, CANVAS, 2.03, -1.02);
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await page.mouse.up();
  await waitText(page.locator('.ref-point'), /p = \(2, -1\) ↦ p′ = \(-2, -1\)/);
  assert.equal(await page.getByLabel('p (x, y)').inputValue(), '2, -1');
  lab.expectNoErrors();
});

figTest('a bad link is said and the defaults are used', '#fig=reflect&across=z&angle=1e9&p=1,2', async ({ page, lab }) => {
  const msg = await page.locator('.ref-problem').innerText();
  assert.match(msg, /across=z is not one of x, y, line/);
  assert.match(msg, /angle=1e9 is not an angle within ±360°/);
  assert.match(await page.locator('.ref-point').innerText(), /p = \(1, 2\) ↦ p′ = \(-1, 2\)/);
  lab.expectNoErrors();
});

figTest('worksheet: Rl(45) typed is right; R(90) typed is named as a rotation', '#ws=reflections&step=3', async ({ page, lab }) => {
  await typeMatrix(page, [[0, -1, 0], [1, 0, 0], [0, 0, 1]]);   // R(90): the rotation by 2θ
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /rotation by 2θ = 90°/);
  await typeMatrix(page, [[0, 1, 0], [1, 0, 0], [0, 0, 1]]);
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});
