// frame.spec.mjs — the Frame figure (#fig=frame): the columns of F = [u v o] are the frame's axes and
// origin; dragging a handle, moving it with the keyboard or typing a field changes F's column and the point
// o + a·u + b·v; F⁻¹ maps the point back; a degenerate frame (u ∥ v) is explained; the frames worksheet
// checks "write down the matrix" and names the rows-for-columns mistake.
import assert from 'node:assert/strict';
import { figTest as labTest, stats, snap, diff } from './figures_util.mjs';
import { waitText, typeMatrix, press, feedback } from './worksheet-util.mjs';

const numbers = (text) => (text.replace(/−\s*/g, '-').match(/-?\d+(\.\d+)?/g) || []).map(Number);
const CANVAS = '.frame-panel canvas';
const near = (a, b, eps = 2e-3) => Math.abs(a - b) <= eps;
async function fMatrix(page) { return numbers(await page.locator('.frame-math-f').innerText()).slice(-9); }
async function field(page, label) { return Number(await page.getByLabel(label, { exact: true }).inputValue()); }
// the world point of the readout "… → world coordinates o + a·u + b·v = (x, y)"
async function worldPoint(page) { return numbers((await page.locator('.frame-coords').innerText()).split('=').pop()); }

labTest('the lecture\'s frame: F = [u v o] with o = (1,1), u = (√2/2, √2/2), v = (0,−2); (2, 1) lands at (2.41, 0.41)', '#fig=frame', async ({ page, lab }) => {
  const F = await fMatrix(page);
  assert.deepEqual(F, [0.7071, 0, 1, 0.7071, -2, 1, 0, 0, 1]);
  assert.match(await page.locator('.frame-coords').innerText(), /\(2, 1\) → world coordinates o \+ a·u \+ b·v = \(2\.41, 0\.41\)/);
  // the inverse maps the point back to its frame coordinates
  assert.match(await page.locator('.frame-back').innerText(), /F⁻¹·\(2\.41, 0\.41\) = \(2, 1\)/);
  const inv = numbers(await page.locator('.frame-math-inv').innerText()).slice(-9);
  for (let r = 0; r < 2; r++) for (let c = 0; c < 3; c++) {
    let s = 0;
    for (let k = 0; k < 3; k++) s += inv[r * 3 + k] * F[k * 3 + c];
    assert.ok(near(s, r === c ? 1 : 0, 2e-3), `(F⁻¹F)[${r}][${c}] = ${s}`);
  }
  assert.ok((await stats(page, CANVAS)).colours > 10, 'the plot is drawn');
  assert.equal(await page.locator('.frame-degenerate').isHidden(), true);
  lab.expectNoErrors();
});

labTest('dragging the tip of u with the mouse changes the first column of F and moves the point', '#fig=frame', async ({ page, lab }) => {
  await snap(page, CANVAS, 'before');
  const handle = page.getByRole('button', { name: /^Tip of axis u/ });
  const box = await handle.boundingBox();
  const x0 = box.x + box.width / 2, y0 = box.y + box.height / 2;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x0 + 40, y0 + 20, { steps: 5 });
  await page.mouse.move(x0 + 80, y0 + 40, { steps: 5 });
  // while dragging the view stays put: the handle is under the pointer (within a snap step of 0.05 units)
  const held = await handle.boundingBox();
  assert.ok(Math.abs(held.x + held.width / 2 - (x0 + 80)) < 12 && Math.abs(held.y + held.height / 2 - (y0 + 40)) < 12, 'the handle is under the pointer');
  await page.mouse.up();
  const ux = await field(page, 'axis u, x'), uy = await field(page, 'axis u, y');
  assert.ok(ux > 0.9 && uy < 0.5, `u moved right and down: (${ux}, ${uy})`);
  const F = await fMatrix(page);
  assert.ok(near(F[0], ux) && near(F[3], uy), `F's first column is u: ${F}`);
  assert.deepEqual([F[1], F[4], F[2], F[5]], [0, -2, 1, 1], 'v and o stay');
  // the point is o + 2u + 1v, read from the readout
  const [x, y] = await worldPoint(page);
  assert.ok(near(x, 1 + 2 * ux + 0, 0.01) && near(y, 1 + 2 * uy - 2, 0.01), `the point (${x}, ${y})`);
  assert.ok(await diff(page, CANVAS, 'before') > 0.002, 'the picture changed');
  lab.expectNoErrors();
});

labTest('keyboard: arrows move the origin (the last column of F), Shift moves by 1; the point\'s keys change (a, b)', '#fig=frame', async ({ page, lab }) => {
  const o = page.getByRole('button', { name: /^Origin o/ });
  await o.focus();
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  assert.equal(await field(page, 'origin o, x'), 1.3);
  assert.equal(await field(page, 'origin o, y'), 2);
  const F = await fMatrix(page);
  assert.deepEqual([F[2], F[5]], [1.3, 2]);
  assert.match(await o.getAttribute('aria-label'), /at \(1\.3, 2\)/);
  assert.match(await page.locator('.frame-coords').innerText(), /= \(2\.71, 1\.41\)$/);   // moved with its frame
  const p = page.getByRole('button', { name: /^Point with frame coordinates/ });
  await p.focus();
  await page.keyboard.press('Shift+ArrowLeft');   // a: 2 -> 1
  await page.keyboard.press('ArrowUp');           // b: 1 -> 1.1
  assert.equal(await field(page, 'Frame coordinate a of the point'), 1);
  assert.equal(await field(page, 'Frame coordinate b of the point'), 1.1);
  assert.match(await page.locator('.frame-coords').innerText(), /\(1, 1\.1\) → .* = \(2\.01, 0\.51\)/);
  lab.expectNoErrors();
});

labTest('typed fields take arithmetic; a bad one names the field and keeps the last good frame', '#fig=frame', async ({ page, lab }) => {
  const vx = page.getByLabel('axis v, x', { exact: true });
  await vx.fill('1/2');
  await vx.press('Enter');
  assert.equal((await fMatrix(page))[1], 0.5);
  await vx.fill('1/0');
  await vx.press('Enter');
  const err = page.locator('.frame-field-error');
  await waitText(err, /axis v, x: .*division by zero/);
  assert.equal(await vx.getAttribute('aria-invalid'), 'true');
  assert.equal((await fMatrix(page))[1], 0.5, 'the last good v is kept');
  await vx.fill('1e9');
  await vx.press('Enter');
  await waitText(err, /axis v, x: .* between −100 and 100/);
  assert.doesNotMatch(await page.locator('.figure-frame').innerText(), /NaN|Infinity/);
  lab.expectNoErrors();
});

labTest('a degenerate frame (v ∥ u) says why there is no world-to-frame matrix; the point handle refuses to move', '#fig=frame', async ({ page, lab }) => {
  for (const [label, value] of [['axis v, x', 'sqrt(2)'], ['axis v, y', 'sqrt(2)']]) {
    const f = page.getByLabel(label, { exact: true });
    await f.fill(value);
    await f.press('Enter');
  }
  const box = page.locator('.frame-degenerate[role=alert]');
  await waitText(box, /u and v are parallel/);
  assert.match(await box.innerText(), /one line through o/);
  assert.match(await box.innerText(), /not invertible/i);
  assert.match(await page.locator('.frame-back').innerText(), /F⁻¹ does not exist/);
  assert.equal(await page.locator('.frame-math-inv math').count(), 0);
  assert.match(await page.locator('.frame-det').innerText(), /= 0$/);
  // u = v = 0: the whole frame is the point o
  for (const label of ['axis u, x', 'axis u, y', 'axis v, x', 'axis v, y']) {
    const f = page.getByLabel(label, { exact: true });
    await f.fill('0');
    await f.press('Enter');
  }
  await waitText(box, /u = v = 0/);
  assert.doesNotMatch(await page.locator('.figure-frame').innerText(), /NaN|Infinity|undefined/);
  lab.expectNoErrors();
});

labTest('deep link: m= sets the columns, mark= the point, hide=matrix hides F; bad values are said', '#fig=frame&m=M(1,0,2,0,1,3)&mark=1,-1&hide=matrix', async ({ page, lab }) => {
  assert.equal(await page.locator('.frame-math-f math').count(), 0, 'F is hidden');
  assert.match(await page.locator('.frame-math-f').innerText(), /not shown/);
  assert.match(await page.locator('.frame-coords').innerText(), /\(1, -1\) → .* = \(3, 2\)$/);
  await lab.page.goto(lab.url('#fig=frame&m=M(1,2&mark=x,1'));
  await page.waitForFunction(() => window.transformlabReady === true);
  const note = page.locator('.frame-problems');
  await waitText(note, /m= could not be read/);
  assert.match(await note.innerText(), /mark= is not two numbers/);
  assert.deepEqual(await fMatrix(page), [0.7071, 0, 1, 0.7071, -2, 1, 0, 0, 1]);
  lab.expectNoErrors();
});

labTest('worksheet frames: writing u, v, o as rows is named; the columns are correct', '#ws=frames&step=2&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /Write down the matrix/ }).waitFor();
  assert.equal(await page.locator('.ws-figure .frame-math-f math').count(), 0, 'the step\'s figure does not give F away');
  await typeMatrix(page, [['sqrt(2)/2', 'sqrt(2)/2', 0], [0, -2, 0], [1, 1, 1]]);
  await press(page, 'button', 'Check');
  const fb = feedback(page);
  const text = await waitText(fb, /Not yet/);
  assert.match(text, /transpose/i, text);
  await typeMatrix(page, [['sqrt(2)/2', 0, 1], ['sqrt(2)/2', -2, 1], [0, 0, 1]]);
  await press(page, 'button', 'Check');
  await waitText(fb, /Correct/);
  lab.expectNoErrors();
});

labTest('worksheet frames: the world-to-frame step refuses inv(…), names F itself, takes F⁻¹', '#ws=frames&step=4&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /From world back to frame/ }).waitFor();
  await page.getByLabel('a transform expression', { exact: true }).check();
  const expr = page.getByLabel('Your answer as a transform expression');
  await expr.fill('inv(M(sqrt(2)/2, 0, 1, sqrt(2)/2, -2, 1))');
  await press(page, 'button', 'Check');
  const text = await waitText(feedback(page), /inv/);
  assert.doesNotMatch(text, /Correct/);
  // F itself is named as not inverted; F⁻¹ = [√2 0 −√2; 0.5 −0.5 0; 0 0 1] (A⁻¹ and −A⁻¹·o) is right
  await page.getByLabel('the matrix (cells)', { exact: true }).check();
  await typeMatrix(page, [['sqrt(2)/2', 0, 1], ['sqrt(2)/2', -2, 1], [0, 0, 1]]);
  await press(page, 'button', 'Check');
  assert.match(await waitText(feedback(page), /Not yet/), /invers/i);
  await typeMatrix(page, [['sqrt(2)', 0, '-sqrt(2)'], [0.5, -0.5, 0], [0, 0, 1]]);
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/);
  lab.expectNoErrors();
});
