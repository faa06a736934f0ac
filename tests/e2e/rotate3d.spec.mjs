// rotate3d.spec.mjs — the Rotations in 3D figure (#fig=rotate3d) driven as a person would: type Euler
// angles, pick an order, reach gimbal lock at a middle angle of 90° and read the lock message, turn the
// object with the arrow keys and by dragging, edit the quaternion and read the Euler angles back, compare
// the two orders of Rx(90) and Ry(90). Every number read here was computed by the core (transformlab3d).
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText, feedback, press } from './worksheet-util.mjs';

const CANVAS = '.rot3-panel canvas';
const view = (page) => page.getByRole('application', { name: /letter F/ });
const typedAngle = (page, i) => page.getByLabel(`${['first', 'second', 'third'][i]} angle typed (degrees)`);
async function typeAngle(page, i, v) {
  const f = typedAngle(page, i);
  await f.fill(String(v));
  await f.press('Enter');
}
const matrix = (page) => page.$$eval('.rot3-rep-matrix input', (ins) => ins.map((i) => Number(i.value)));
const field = (page, label) => page.getByLabel(label, { exact: true });
const close = (a, b, tol = 2e-4) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= tol);

figTest('default: XYZ(30, 20, 10) drawn, every representation shown, no lock', '#fig=rotate3d', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  const s = await stats(page, CANVAS);
  assert.ok(s.colours > 20 && s.nonBackground > 0.03, `drawn: ${JSON.stringify(s)}`);
  assert.equal(await typedAngle(page, 0).inputValue(), '30');
  assert.equal(await page.getByLabel('Euler order').inputValue(), 'XYZ');
  // Rx(30) Ry(20) Rz(10): r13 = sin 20 = 0.342, r33 = cos 30 cos 20 = 0.8138
  const m = await matrix(page);
  assert.ok(Math.abs(m[2] - 0.342) < 1e-4 && Math.abs(m[8] - 0.8138) < 1e-4, `matrix ${m}`);
  assert.equal(await field(page, 'quaternion w (scalar part)').inputValue(), '0.9437');
  assert.match(await page.locator('.rot3-lock').innerText(), /^No gimbal lock/);
  assert.match(await page.locator('.rot3-formula').innerText(), /R = Rx\(30°\) Ry\(20°\) Rz\(10°\)/);
  lab.expectNoErrors();
});

figTest('typing an angle turns the object; a bad angle is refused and the rotation kept', '#fig=rotate3d&e=0,0,0', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  await snap(page, CANVAS, 'identity');
  assert.ok(close(await matrix(page), [1, 0, 0, 0, 1, 0, 0, 0, 1]), 'starts at the identity');
  await typeAngle(page, 2, 90);                       // Rz(90): x -> y
  await waitText(page.locator('.rot3-formula'), /Rz\(90°\)/);
  assert.ok(close(await matrix(page), [0, -1, 0, 1, 0, 0, 0, 0, 1]), `Rz(90): ${await matrix(page)}`);
  assert.equal(await field(page, 'angle about the axis (degrees)').inputValue(), '90');
  assert.equal(await field(page, 'axis z').inputValue(), '1');
  assert.ok(await diff(page, CANVAS, 'identity') > 0.01, 'the picture changed');
  await typeAngle(page, 1, 'sin(');
  await waitText(page.locator('.rot3-euler .dp-message'), /^second angle typed \(degrees\): .*the figure keeps 0°/);
  await typeAngle(page, 1, 120);
  await waitText(page.locator('.rot3-euler .dp-message'), /120° is outside -90…90 for XYZ/);
  assert.ok(close(await matrix(page), [0, -1, 0, 1, 0, 0, 0, 0, 1]), 'the last good rotation stays');
  lab.expectNoErrors();
});

figTest('gimbal lock at a middle angle of 90: the message names the aligned rings, first and third do the same', '#fig=rotate3d&e=0,0,0', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  await snap(page, CANVAS, 'before');
  await typeAngle(page, 1, 90);
  await waitText(page.locator('.rot3-lock'), /^Gimbal lock: the middle angle is 90°, so the outer ring \(about x\) and the inner ring \(about z\) turn about the same axis/);
  assert.equal(await page.locator('.figure-rotate3d').getAttribute('data-locked'), 'true');
  assert.ok(await diff(page, CANVAS, 'before') > 0.01, 'the rings and the object moved');
  // XYZ at b = 90: Rx(a) Ry(90) Rz(c) = Rx(a + c) Ry(90): the first and the third slider do the same thing
  await typeAngle(page, 0, 30);
  await waitText(page.locator('.rot3-lock'), /first \+ third = 30°/);
  const a = await matrix(page);
  await typeAngle(page, 0, 0);
  await typeAngle(page, 2, 30);
  await waitText(page.locator('.rot3-formula'), /Rx\(0°\) Ry\(90°\) Rz\(30°\)/);
  assert.ok(close(await matrix(page), a), `same matrix: ${a} vs ${await matrix(page)}`);
  // the slider, by keyboard, away from the lock
  const middle = page.getByLabel('second (middle) angle, about the body y axis');
  await middle.focus();
  await page.keyboard.press('ArrowLeft');
  await waitText(page.locator('.rot3-lock'), /^No gimbal lock/);
  assert.equal(await typedAngle(page, 1).inputValue(), '89');
  lab.expectNoErrors();
});

figTest('picking an order keeps the rotation and reads its angles again; proper orders lock at 0', '#fig=rotate3d&order=XYZ&e=30,20,10', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  const m = await matrix(page);
  await page.getByLabel('Euler order').selectOption('ZYX');
  await waitText(page.locator('.rot3-formula'), /^ZYX: R = Rz\(/);
  assert.ok(close(await matrix(page), m), 'the same rotation');
  assert.notEqual(await typedAngle(page, 0).inputValue(), '30');
  await page.getByLabel('the fixed world axes (extrinsic, lower case)').check();
  await waitText(page.locator('.rot3-formula'), /^zyx: R = Rx\(.*the same as the intrinsic XYZ/);
  // extrinsic zyx = intrinsic XYZ with the angles reversed: back to 10, 20, 30 read as (c, b, a)
  assert.equal(await typedAngle(page, 0).inputValue(), '10');
  assert.equal(await typedAngle(page, 2).inputValue(), '30');
  await page.getByLabel('the body\'s own axes (intrinsic, upper case)').check();
  await page.getByLabel('Euler order').selectOption('ZXZ');
  await typeAngle(page, 1, 0);
  await waitText(page.locator('.rot3-lock'), /^Gimbal lock: the middle angle is 0°/);
  assert.equal(await page.getByLabel('second (middle) angle, about the body x axis').getAttribute('min'), '0');
  lab.expectNoErrors();
});

figTest('editing the quaternion: the Euler angles and the quaternion follow; a zero quaternion is refused', '#fig=rotate3d&e=0,0,0', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  const set = async (label, v) => { const f = field(page, label); await f.fill(String(v)); await f.press('Enter'); };
  await set('quaternion z', 1);      // q = (1, 0, 0, 1): scaled to length 1, a quarter turn about z
  await waitText(page.locator('.rot3-formula'), /Rz\(90°\)/);
  assert.equal(await typedAngle(page, 0).inputValue(), '0');
  assert.equal(await typedAngle(page, 1).inputValue(), '0');
  assert.equal(await typedAngle(page, 2).inputValue(), '90');
  assert.equal(await field(page, 'quaternion w (scalar part)').inputValue(), '0.7071');
  assert.equal(await field(page, 'quaternion z').inputValue(), '0.7071');
  await set('quaternion w (scalar part)', 0);   // (0, 0, 0, 0.7071): a half turn about z
  await waitText(page.locator('.rot3-formula'), /Rz\(180°\)/);
  assert.equal(await field(page, 'quaternion z').inputValue(), '1');
  await set('quaternion z', 0);                  // (0, 0, 0, 0): not a rotation
  await waitText(page.locator('.rot3-rep-quat .dp-message'), /\(0, 0, 0, 0\).*the figure keeps the last rotation/);
  assert.equal(await typedAngle(page, 2).inputValue(), '180');
  // axis and angle, typed
  await set('angle about the axis (degrees)', 'abc');
  await waitText(page.locator('.rot3-rep-axis .dp-message'), /^angle about the axis \(degrees\): /);
  lab.expectNoErrors();
});

// The quaternion's order: w x y z (scalar first, the default) or x y z w (scalar last), chosen beside the
// fields; the same rotation typed in either order gives the same matrix, and the legend and labels say which.
figTest('the quaternion typed x y z w (scalar last) gives the same matrix as w x y z; the legend and labels say the order', '#fig=rotate3d&e=0,0,0', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  const quatInputs = () => page.$$eval('.rot3-rep-quat input', (ins) => ins.map((i) => ({ label: i.previousElementSibling.textContent, name: i.getAttribute('aria-label'), value: i.value })));
  const set = async (label, v) => { const f = field(page, label); await f.fill(String(v)); await f.press('Enter'); };
  const legend = page.locator('.rot3-rep-quat legend');
  const order = page.getByLabel('Order', { exact: true });
  assert.match(await legend.textContent(), /\(w, x, y, z\): scalar first/);
  assert.equal(await order.inputValue(), 'wxyz');
  // each field applies when it changes: from the identity, z = 1 typed w x y z gives (1, 0, 0, 1)/√2 = Rz(90)
  await set('quaternion z', 1);
  await waitText(page.locator('.rot3-formula'), /Rz\(90°\)/);
  const m1 = await matrix(page);
  // the order x y z w: the legend and the labels say it, the same rotation is shown in that order
  await order.selectOption('xyzw');
  await waitText(legend, /\(x, y, z, w\): scalar last/);
  assert.equal(await page.locator('.figure-rotate3d').getAttribute('data-quat-order'), 'xyzw');
  let shown = await quatInputs();
  assert.deepEqual(shown.map((q) => q.label), ['x', 'y', 'z', 'w']);
  assert.deepEqual(shown.map((q) => q.name), ['quaternion x', 'quaternion y', 'quaternion z', 'quaternion w (scalar part)']);
  assert.deepEqual(shown.map((q) => q.value), ['0', '0', '0.7071', '0.7071'], 'the same rotation, w last');
  // back to the identity: (0, 0, 0, 1) in this order
  for (let i = 0; i < 3; i++) await typeAngle(page, i, 0);
  shown = await quatInputs();
  assert.deepEqual(shown.map((q) => q.value), ['0', '0', '0', '1'], 'the identity, w last');
  // the same typing as before, in this order: the third field is z; (0, 0, 1, 1) read x y z w = Rz(90) again
  const nth = (i) => page.locator('.rot3-rep-quat input').nth(i);
  await nth(2).fill('1');
  await nth(2).press('Enter');
  await waitText(page.locator('.rot3-formula'), /Rz\(90°\)/);
  assert.ok(close(await matrix(page), m1), `the same matrix: ${m1} vs ${await matrix(page)}`);
  // the first field is x now (in w x y z it would be w): 0.5 there turns about an axis with an x part
  for (let i = 0; i < 3; i++) await typeAngle(page, i, 0);
  await nth(0).fill('1');
  await nth(0).press('Enter');          // (x, y, z, w) = (1, 0, 0, 1): Rx(90)
  await waitText(page.locator('.rot3-formula'), /Rx\(90°\) Ry\(0°\) Rz\(0°\)/);
  assert.equal(await field(page, 'axis x').inputValue(), '1');
  // back to w x y z: the labels follow and the first field is w again
  await order.selectOption('wxyz');
  await waitText(legend, /\(w, x, y, z\): scalar first/);
  assert.deepEqual((await quatInputs()).map((q) => q.label), ['w', 'x', 'y', 'z']);
  assert.equal(await nth(0).inputValue(), '0.7071');
  lab.expectNoErrors();
});

// The worksheet's quaternion answer has the same choice: cells typed x y z w are read in that order.
figTest('worksheet quaternion answer: typed x y z w with that order chosen is correct; the legend, labels and marks follow the order', '#ws=quaternions&step=1&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /^Step 1 of 7/ }).waitFor({ timeout: 20000 });
  const legend = page.locator('.ws-quat').locator('xpath=..').locator('legend');
  assert.match(await legend.textContent(), /\(w, x, y, z\), scalar first/);
  const order = page.getByLabel('Order of the cells');
  await order.selectOption('xyzw');
  assert.match(await legend.textContent(), /\(x, y, z, w\), scalar last/);
  const labels = await page.$$eval('.ws-quat label', (ls) => ls.map((l) => l.textContent));
  assert.deepEqual(labels, ['x', 'y', 'z', 'w']);
  const cells = page.locator('.ws-quat input');
  const typeAll = async (vals) => { for (let i = 0; i < 4; i++) await cells.nth(i).fill(String(vals[i])); };
  // an unreadable w (typed last) is marked where it was typed
  await typeAll(['0.5', '0.5', '0', '1+']);
  await press(page, 'button', 'Check');
  await page.waitForFunction(() => document.getElementById('ws-feedback').dataset.status === 'input_error', null, { timeout: 8000 });
  assert.equal(await cells.nth(3).getAttribute('aria-invalid'), 'true', 'the w cell (last) is marked');
  assert.equal(await cells.nth(0).getAttribute('aria-invalid'), null);
  // 90° about (1, 1, 0): (w, x, y, z) = (√2/2, 1/2, 1/2, 0), typed scalar last
  await typeAll(['1/2', '1/2', '0', 'sqrt(2)/2']);
  await press(page, 'button', 'Check');
  await waitText(feedback(page), /Correct/, 15000);
  lab.expectNoErrors();
});

figTest('a reflection typed as the matrix is refused, naming det = -1; the rotation is kept', '#fig=rotate3d&e=0,0,0', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  const f = field(page, 'matrix R row 1, column 1');
  await f.fill('-1');
  await f.press('Enter');
  await waitText(page.locator('.rot3-rep-matrix .dp-message'), /det = -1.*reflection.*the figure keeps the last rotation/);
  assert.equal(await field(page, 'angle about the axis (degrees)').inputValue(), '0');
  assert.equal(await typedAngle(page, 0).inputValue(), '0');
  lab.expectNoErrors();
});

figTest('the arrow keys on the view and a drag turn the object (arcball)', '#fig=rotate3d&e=0,0,0', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  await snap(page, CANVAS, 'start');
  const v = view(page);
  await v.focus();
  for (let i = 0; i < 3; ++i) await page.keyboard.press('ArrowRight');
  assert.equal(await field(page, 'angle about the axis (degrees)').inputValue(), '15');
  await page.keyboard.press('Shift+ArrowRight');
  assert.equal(await field(page, 'angle about the axis (degrees)').inputValue(), '16');
  assert.ok(await diff(page, CANVAS, 'start') > 0.005, 'the keys turned the picture');
  await snap(page, CANVAS, 'keys');
  const box = await v.boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let i = 1; i <= 8; ++i) await page.mouse.move(cx - 10 * i, cy + 6 * i);
  await page.mouse.up();
  await page.waitForTimeout(100);
  assert.notEqual(await field(page, 'angle about the axis (degrees)').inputValue(), '16');
  assert.ok(await diff(page, CANVAS, 'keys') > 0.01, 'the drag turned the picture');
  lab.expectNoErrors();
});

figTest('Rx(90) then Ry(90) against the other order: two different results side by side', '#fig=rotate3d', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  await snap(page, CANVAS, 'single');
  const b = page.getByRole('button', { name: 'Compare Rx(90) then Ry(90) with Ry(90) then Rx(90)' });
  await b.click();
  assert.equal(await b.getAttribute('aria-pressed'), 'true');
  const t = await page.locator('.rot3-compare-text').innerText();
  // Ry(90)·Rx(90) = q (0.5, 0.5, 0.5, −0.5); Rx(90)·Ry(90) = (0.5, 0.5, 0.5, 0.5): both 120°, different axes
  assert.match(t, /Rx\(90\) then Ry\(90\) = Ry\(90\)·Rx\(90\): quaternion \(w, x, y, z\) = \(0\.5, 0\.5, 0\.5, -0\.5\)/);
  assert.match(t, /Ry\(90\) then Rx\(90\) = Rx\(90\)·Ry\(90\): quaternion \(w, x, y, z\) = \(0\.5, 0\.5, 0\.5, 0\.5\)/);
  assert.ok(await diff(page, CANVAS, 'single') > 0.02, 'two objects drawn');
  await b.click();
  assert.equal(await b.getAttribute('aria-pressed'), 'false');
  lab.expectNoErrors();
});

figTest('deep links: q= sets the rotation, a bad order is named and XYZ used', '#fig=rotate3d&order=XYW&q=1,0,0,1', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  await waitText(page.locator('.rot3-problem'), /order=XYW is not one of the 12 orders/);
  assert.equal(await page.getByLabel('Euler order').inputValue(), 'XYZ');
  assert.equal(await typedAngle(page, 2).inputValue(), '90');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /^#fig=rotate3d&order=XYZ&e=0,0,90$/);
  lab.expectNoErrors();
});

figTest('a trap in the 3D module: a fresh 3D module, the view shown again with its angles, the old one refuses', '#fig=rotate3d&e=0,0,0', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  await typeAngle(page, 0, 25);
  await waitText(page.locator('.rot3-formula'), /Rx\(25°\)/);
  const thrown = await page.evaluate(async () => {
    const { loadCore3d } = await import('./js/wasm3d.js');
    window.__old3d = await loadCore3d();
    try { window.__old3d.debugTrap(); return 'no error'; } catch (e) { return e instanceof WebAssembly.RuntimeError ? 'RuntimeError' : `other: ${e}`; }
  });
  assert.equal(thrown, 'RuntimeError');
  await page.waitForFunction(() => window.transformlabCoreRestarts === 1 && window.transformlabReady === true, null, { timeout: 30000 });
  await waitText(page.locator('.rot3-formula'), /Rx\(25°\) Ry\(0°\) Rz\(0°\)/);
  assert.equal(await typedAngle(page, 0).inputValue(), '25');
  const after = await page.evaluate(async () => {
    const { loadCore3d } = await import('./js/wasm3d.js');
    const c = await loadCore3d();
    let old = '';
    try { window.__old3d.eulerOrdersJson(); old = 'answered'; } catch (e) { old = e.name; }
    return { fresh: c !== window.__old3d, orders: JSON.parse(c.eulerOrdersJson()).orders.length, old };
  });
  assert.deepEqual(after, { fresh: true, orders: 24, old: 'CoreStoppedError' });
  await typeAngle(page, 1, 45);
  await waitText(page.locator('.rot3-formula'), /Ry\(45°\)/);
  assert.deepEqual(lab.errors.filter((e) => !e.includes('the core trapped')), []);
});

// The renderer's JS API on its own canvas: bad input adds nothing, project/unproject agree, pixels appear
// where a mesh is drawn, and a lost WebGL context is drawn again from the kept scene.
figTest('Plot3D: add* refuse bad input, project/unproject agree, the scene survives a context loss', '#fig=rotate3d', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  const r = await page.evaluate(async () => {
    const { loadCore3d } = await import('./js/wasm3d.js');
    const { createPlot3d, colour, model4 } = await import('./js/plot3d.js');
    const core3d = await loadCore3d();
    const box = document.createElement('div');
    box.style.cssText = 'width: 300px; height: 200px';
    document.getElementById('view').prepend(box);
    const plot = createPlot3d(box, core3d, { label: 'test view' });
    plot.element.style.height = '200px';
    const p = plot.gl;
    const bad = [
      p.addMesh('teapot', model4(), 1, 0, 0, 1, true), p.addMesh('box', [1, 2, 3], 1, 0, 0, 1, true),
      p.addMesh('box', model4().map((x, i) => (i === 5 ? NaN : x)), 1, 0, 0, 1, true),
      p.addLines([0, 0, 0, 1, 1], 0, 0, 0, 1, 2), p.addLines([0, 0, 0, 1, 1, Infinity], 0, 0, 0, 1, 2),
      p.addSegments([0, 0, 0, 1, 1, 1, 2, 2, 2], 0, 0, 0, 1, 2), p.addPoint(0, 0, NaN, 5, 0, 0, 0, 1),
      p.addRing(model4(), 0, 2, 0, 0, 0, 1), p.addArrow(0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 1), p.addLines([0, 0, 0, 1, 0, 0], 0, 0, 0, 1, -1),
    ];
    const pixel = (x, y) => {
      const cv = document.createElement('canvas'); cv.width = plot.canvas.width; cv.height = plot.canvas.height;
      const g = cv.getContext('2d'); g.drawImage(plot.canvas, 0, 0);
      return Array.from(g.getImageData(Math.round(x), Math.round(y), 1, 1).data.slice(0, 3));
    };
    plot.draw((g) => {
      g.setView(0, 0, 4, 45, false);
      g.addMesh('box', model4(undefined, [0, 0, 0], 1), 0, 0, 1, 1, false);
    });
    const centre = plot.project(0, 0, 0), corner = pixel(5, 5), mid = pixel(centre[0], centre[1]);
    const ray = plot.unproject(centre[0], centre[1]);
    const behind = plot.project(0, 0, 10);   // the eye is at z = 4
    // context loss and restore
    const ext = plot.canvas.getContext('webgl2').getExtension('WEBGL_lose_context');
    ext.loseContext();
    await new Promise((res) => setTimeout(res, 50));
    const lost = p.contextLost();
    ext.restoreContext();
    await new Promise((res) => setTimeout(res, 300));
    const restored = pixel(centre[0], centre[1]);
    const out = { bad, centre, corner, mid, ray, behind, lost, restored, samples: p.msaaSamples(), view: p.view() };
    plot.destroy();
    return out;
  });
  assert.deepEqual(r.bad, Array(10).fill(false));
  assert.ok(Math.abs(r.centre[0] - 150) < 0.01 && Math.abs(r.centre[1] - 100) < 0.01 && r.centre[2] > 0 && r.centre[2] < 1, `centre ${r.centre}`);
  assert.deepEqual(r.corner, [255, 255, 255]);
  assert.deepEqual(r.mid, [0, 0, 255]);   // unlit blue box at the centre
  assert.ok(Math.abs(r.ray.origin[0]) < 1e-6 && Math.abs(r.ray.direction[2] + 1) < 1e-6, `ray ${JSON.stringify(r.ray)}`);
  assert.equal(r.behind[2], -1);
  assert.equal(r.lost, true);
  assert.deepEqual(r.restored, [0, 0, 255], 'drawn again after the context came back');
  assert.deepEqual(r.view, { yaw: 0, pitch: 0, distance: 4, fovy: 45, ortho: false, target: [0, 0, 0] });
  lab.expectNoErrors();
});

// The rotation bindings the other 3D figures use (core3d.js): answers from the core, errors as data.
figTest('core3d: slerp, Rodrigues terms, matrix -> Euler by order name; bad arguments answered with errors', '#fig=rotate3d', async ({ page, lab }) => {
  await page.waitForSelector(CANVAS);
  const r = await page.evaluate(async () => {
    const { loadCore3d } = await import('./js/wasm3d.js');
    const c3 = await import('./js/core3d.js');
    const core3d = await loadCore3d();
    const s = Math.SQRT1_2;
    return {
      half: c3.slerp(core3d, [1, 0, 0, 0], [s, 0, 0, s], 0.5),
      badT: c3.slerp(core3d, [1, 0, 0, 0], [s, 0, 0, s], 2),
      zeroQ: c3.slerp(core3d, [0, 0, 0, 0], [1, 0, 0, 0], 0.5),
      terms: c3.rodriguesTerms(core3d, 90, [0, 0, 2]),
      zeroAxis: c3.rodriguesTerms(core3d, 90, [0, 0, 0]),
      euler: c3.toEuler(core3d, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], 'zyx'),   // Rz(90): extrinsic zyx turns about z first
      badOrder: c3.toEuler(core3d, [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'XyZ'),
      notRotation: c3.toEuler(core3d, [[2, 0, 0], [0, 2, 0], [0, 0, 2]], 'XYZ'),
      orders: c3.eulerOrders(core3d),
      vector: c3.fromRotationVector(core3d, [0, 90, 0]),
    };
  });
  const near = (a, b) => a.every((x, i) => Math.abs(x - b[i]) < 1e-12);
  assert.ok(r.half.ok && near(r.half.quaternion, [Math.cos(Math.PI / 8), 0, 0, Math.sin(Math.PI / 8)]), JSON.stringify(r.half));
  assert.ok(Math.abs(r.half.angleBetween - 90) < 1e-9);
  assert.equal(r.badT.ok, false);
  assert.equal(r.zeroQ.ok, false);
  assert.match(r.zeroQ.error, /\(0, 0, 0, 0\)/);
  assert.ok(r.terms.ok && near(r.terms.axis, [0, 0, 1]) && near(r.terms.matrix.flat(), [0, -1, 0, 1, 0, 0, 0, 0, 1]), JSON.stringify(r.terms));
  assert.ok(near(r.terms.axisTerm.flat(), [0, 0, 0, 0, 0, 0, 0, 0, 1]) && near(r.terms.crossTerm.flat(), [0, -1, 0, 1, 0, 0, 0, 0, 0]));
  assert.equal(r.zeroAxis.ok, false);
  assert.ok(r.euler.ok && r.euler.order === 'zyx' && near(r.euler.angles, [90, 0, 0]) && !r.euler.locked, JSON.stringify(r.euler));
  assert.equal(r.badOrder.ok, false);
  assert.match(r.badOrder.error, /XYZ.*xyz/);
  assert.equal(r.notRotation.ok, false);
  assert.equal(r.orders.length, 24);
  assert.equal(r.orders[0], 'XYZ');
  assert.ok(r.vector.ok && Math.abs(r.vector.matrix[0][2] - 1) < 1e-12, JSON.stringify(r.vector.matrix));
  lab.expectNoErrors();
});
