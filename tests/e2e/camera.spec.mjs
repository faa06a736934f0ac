// camera.spec.mjs — #fig=camera driven as a person would: type the eye and fovy/aspect and read V, P and P·V
// against the gluLookAt / gluPerspective formulas; switch to orthographic (P's last row 0 0 0 1, the camera's
// picture changes); move the morph slider by keys and see the NDC view change; click the sphere in the camera's
// picture and read its name with the ray drawn in the world view; pick by keyboard (crosshair, arrows, Enter);
// a bad near and an up along the view refused by name with the last good state kept; a deep link read; the
// phone layout has no horizontal scroll. One page load.
import assert from 'node:assert/strict';
import { figTest, stats, snap, diff } from './figures_util.mjs';
import { waitText } from './worksheet-util.mjs';

const CW = '.cam-world canvas', CC = '.cam-cam canvas', CN = '.cam-ndc canvas';
const cells = async (page, cls) => (await page.locator(`table.${cls} td`).allInnerTexts()).map((t) => Number(t.trim().replace('−', '-')));
const near = (a, b, tol, what) => a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) <= tol, `${what}[${i}]: ${x} vs ${b[i]} (${a} vs ${b})`));
const sub = (a, b) => a.map((x, i) => x - b[i]);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const unit = (a) => { const n = Math.hypot(...a); return a.map((x) => x / n); };
// gluLookAt, 4 rows flat
function lookAt(eye, target, up) {
  const w = unit(sub(eye, target)), u = unit(cross(up, w)), v = cross(w, u);
  return [...u, -dot(u, eye), ...v, -dot(v, eye), ...w, -dot(w, eye), 0, 0, 0, 1];
}
function perspective(fovy, aspect, n, f) {
  const c = 1 / Math.tan((fovy * Math.PI) / 360);
  return [c / aspect, 0, 0, 0, 0, c, 0, 0, 0, 0, (f + n) / (n - f), (2 * f * n) / (n - f), 0, 0, -1, 0];
}
const mul = (a, b) => { const o = []; for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) { let s = 0; for (let k = 0; k < 4; k++) s += a[r * 4 + k] * b[k * 4 + c]; o.push(s); } return o; };
async function typeIn(page, sel, v) { const t = page.locator(sel); await t.fill(String(v)); await t.press('Enter'); }
async function typed(page, label, v) { const t = page.getByLabel(`${label} typed`, { exact: true }); await t.fill(String(v)); await t.press('Enter'); }
// The canvas px (CSS, from the top-left) where the world point p lands, from the P·V table.
async function pixelOf(page, p) {
  const pv = await cells(page, 'cam-m-pv');
  const c = [0, 1, 2, 3].map((r) => pv[r * 4] * p[0] + pv[r * 4 + 1] * p[1] + pv[r * 4 + 2] * p[2] + pv[r * 4 + 3]);
  const box = await page.locator(CC).boundingBox();
  return { x: ((c[0] / c[3] + 1) / 2) * box.width, y: (1 - (c[1] / c[3] + 1) / 2) * box.height, box };
}

figTest('camera: typed eye and fovy give gluLookAt and gluPerspective, kinds switch, the morph moves, click and keyboard picks, bad near refused, phone layout', '#fig=camera', async ({ page, lab }) => {
  for (const sel of [CW, CC, CN, '.cam-depth canvas']) {
    const s = await stats(page, sel);
    assert.ok(s.colours > 10 && s.nonBackground > 0.01, `${sel} drawn (${JSON.stringify(s)})`);
  }
  // at the defaults (eye (4, 3, 5), fovy 60): click the sphere in the camera's picture: named, the ray drawn in the world view
  await snap(page, CW, 'w0');
  const s = await pixelOf(page, [1.3, 0.7, -0.4]);
  await page.locator(CC).click({ position: { x: s.x, y: s.y } });
  await waitText(page.locator('.cam-pick'), /Picked: the blue sphere \(a sphere\)/);
  assert.match(await page.locator('.cam-pick').innerText(), /unprojected near point \(.*\), far point \(/);
  assert.ok(await diff(page, CW, 'w0') > 0.002, 'the ray is drawn in the world view');
  // the keyboard pick: the crosshair moved from where the click put it onto the box, then Enter
  const b = await pixelOf(page, [-1.6, 0.6, -0.8]);
  await page.locator(CC).focus();
  const steps = (d) => Math.round(d / 8);
  const kx = steps(b.x - s.x), ky = steps(b.y - s.y);
  for (let i = 0; i < Math.abs(kx); i++) await page.keyboard.press(kx > 0 ? 'ArrowRight' : 'ArrowLeft');
  for (let i = 0; i < Math.abs(ky); i++) await page.keyboard.press(ky > 0 ? 'ArrowDown' : 'ArrowUp');
  await page.keyboard.press('Enter');
  await waitText(page.locator('.cam-pick'), /Picked: the red box/);
  // the sky (the top-left corner) picks nothing
  await page.locator(CC).click({ position: { x: 3, y: 3 } });
  await waitText(page.locator('.cam-pick'), /Picked: nothing/);

  // the eye typed: V is gluLookAt((2, 3, 6), 0, y)
  const eye = [2, 3, 6];
  for (let i = 0; i < 3; i++) await typeIn(page, `#cam-eye-${i}`, eye[i]);
  near(await cells(page, 'cam-m-view'), lookAt(eye, [0, 0, 0], [0, 1, 0]), 1e-4, 'V');
  // fovy 90 and aspect 2 typed: P is gluPerspective(90, 2, 1, 20); P·V is their product
  await snap(page, CC, 'c0');
  await typed(page, 'fovy (degrees)', 90);
  await typed(page, 'aspect (width / height)', 2);
  const P = perspective(90, 2, 1, 20);
  near(await cells(page, 'cam-m-proj'), P, 1e-4, 'P');
  near(await cells(page, 'cam-m-pv'), mul(P, lookAt(eye, [0, 0, 0], [0, 1, 0])), 2e-4, 'P·V');
  assert.ok(await diff(page, CC, 'c0') > 0.01, 'the camera picture changed with fovy');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /eye=2,3,6&.*fovy=90&aspect=2&near=1&far=20/);

  // a bad near: refused by name, P kept
  await typed(page, 'near n', 0);
  await waitText(page.locator('#cam-msg'), /^near: .*near must be positive.*keeps the last good camera/);
  near(await cells(page, 'cam-m-proj'), P, 1e-4, 'P kept');
  assert.equal(await page.getByLabel('near n typed', { exact: true }).inputValue(), '1');
  // the eye straight above the target: up (0, 1, 0) is along the view, refused by name, V kept
  await typeIn(page, '#cam-eye-0', 0);
  await typeIn(page, '#cam-eye-2', 0);
  await waitText(page.locator('#cam-msg'), /^up: .*parallel to the view direction/);
  near(await cells(page, 'cam-m-view'), lookAt([0, 3, 6], [0, 0, 0], [0, 1, 0]), 1e-4, 'V kept');
  assert.equal(await page.locator('#cam-eye-2').inputValue(), '6');
  await typeIn(page, '#cam-eye-0', 2);
  assert.ok(await page.locator('#cam-msg').isHidden(), 'a good eye clears the message');

  // the morph by keys: t = 0 (the world) and t = 1 (the cube) differ
  const t = page.getByLabel('morph t (0: world, 1: NDC)', { exact: true });
  await snap(page, CN, 'n1');
  await t.focus();
  await page.keyboard.press('Home');
  assert.equal(await page.getByLabel('morph t (0: world, 1: NDC) typed').inputValue(), '0');
  assert.ok(await diff(page, CN, 'n1') > 0.01, 'the NDC view changed with t');
  await snap(page, CN, 'n0');
  await page.keyboard.press('PageUp');
  assert.ok(await diff(page, CN, 'n0') > 0.002, 'a small step of t moves the picture');

  // orthographic: P's last row is 0 0 0 1 and the picture changes
  await snap(page, CC, 'c1');
  await page.getByLabel('Projection', { exact: true }).selectOption('orthographic');
  const po = await cells(page, 'cam-m-proj');
  near(po.slice(12), [0, 0, 0, 1], 0, 'ortho row 4');
  assert.ok(po[0] > 0 && po[11] !== 0, `glOrtho ${po}`);
  assert.ok(await diff(page, CC, 'c1') > 0.01, 'the orthographic picture differs');
  assert.match(await page.locator('a.deeplink').getAttribute('href'), /kind=orthographic&.*lrbt=/);
  await page.getByLabel('Projection', { exact: true }).selectOption('frustum');
  assert.equal((await cells(page, 'cam-m-proj'))[14], -1);
  assert.doesNotMatch(await page.locator('.figure-camera').innerText(), /NaN|Infinity/);

  // a deep link (same page) is read; a bad parameter is named and its default used
  await page.evaluate(() => { location.hash = '#fig=camera&kind=perspective&eye=0,2,8&fovy=40&near=abc&t=0.5'; });
  await waitText(page.locator('.cam-problem'), /near=abc is not a number/);
  await page.waitForFunction(() => document.querySelector('#cam-eye-2') && document.querySelector('#cam-eye-2').value === '8');
  near(await cells(page, 'cam-m-view'), lookAt([0, 2, 8], [0, 0, 0], [0, 1, 0]), 1e-4, 'V from the link');
  near(await cells(page, 'cam-m-proj'), perspective(40, 1.5, 1, 20), 1e-4, 'P from the link');

  // the phone layout: no horizontal scroll, every view still drawn
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  const sw = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(sw <= 390, `no horizontal scroll at 390 px (scrollWidth ${sw})`);
  for (const sel of [CW, CC, CN]) assert.ok((await stats(page, sel)).nonBackground > 0.01, `${sel} drawn on a phone`);
  lab.expectNoErrors();
});
