// worksheet-3d.spec.mjs — the 3D worksheets (euler-angles, quaternions, hierarchy) in the page: a sheet
// with "space": "3d" is checked by the 3D module, which a 2D sheet never fetches; each answer kind of
// a 3D sheet typed right is accepted, a named mistake shows its diagnosis (data-mistake = the core's
// mistake id), −q is accepted for q, one step is answered with the keyboard only, and the step fits a
// phone's width. Variant 1 numbers: euler α, β, γ = 30, 45, 60; quaternions θ = 90 about (1, 1, 0),
// q = Rz(90), p = Rx(90), slerp between Rz(±150); hierarchy shoulder 30, elbow 45, wrist 20 (+30).
// The expected answers are computed here from the rotations (not read from the core).
import assert from 'node:assert/strict';
import { labTest } from './harness.mjs';
import { waitText, press, feedback, openStep, typeMatrix } from './worksheet-util.mjs';

// ---- rotations for the expected answers (degrees, column vectors, 4x4 rows) --------------------------
const rad = (d) => (d * Math.PI) / 180;
const mul = (A, B) => A.map((row, i) => B[0].map((_, j) => row.reduce((s, _, k) => s + A[i][k] * B[k][j], 0)));
const I4 = () => [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
const T = (x, y, z) => [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]];
const Rx = (a) => { const c = Math.cos(rad(a)), s = Math.sin(rad(a)); return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]; };
const Ry = (a) => { const c = Math.cos(rad(a)), s = Math.sin(rad(a)); return [[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]]; };
const Rz = (a) => { const c = Math.cos(rad(a)), s = Math.sin(rad(a)); return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]; };
const prod = (...ms) => ms.reduce((a, b) => mul(a, b), I4());
const fmt = (x) => (Math.abs(x) < 1e-12 ? '0' : x.toFixed(6));
const cellsOf = (M, n = M.length) => M.slice(0, n).map((r) => r.slice(0, n).map(fmt));

// Type into the cells named `names` (accessible names, in order) with the keyboard.
async function typeCells(page, names, values) {
  for (let k = 0; k < names.length; k++) {
    const cell = page.getByRole('textbox', { name: names[k], exact: true });
    await cell.focus();
    await page.keyboard.press('Control+A');
    await page.keyboard.type(String(values[k]));
  }
}
const QUAT = ['w', 'x', 'y', 'z'];
const EULER_XYZ = ['angle a about X, in degrees', 'angle b about Y, in degrees', 'angle c about Z, in degrees'];
const verdict = async (page, re) => waitText(feedback(page), re, 15000);
const mistakeShown = async (page, id) => {
  await verdict(page, /Not yet|\S/);
  await page.waitForFunction((want) => document.getElementById('ws-feedback').dataset.mistake === want, id, { timeout: 8000 })
    .catch(async () => assert.fail(`mistake ${id} not diagnosed: data-mistake="${await feedback(page).getAttribute('data-mistake')}", text: ${await feedback(page).textContent()}`));
  const d = feedback(page).locator('.ws-diagnosis');
  assert.equal(await d.isVisible(), true, 'the diagnosis is shown');
  assert.ok(((await d.textContent()) || '').trim().length > 0, 'the diagnosis says something');
  assert.doesNotMatch(await feedback(page).textContent(), /NaN|Infinity|undefined/);
};
const gotoStep = async (page, re) => {
  await openStep(page, re);
  await page.locator('#ws-step-title').filter({ hasText: re }).waitFor({ timeout: 15000 });
};
const checkButton = (page) => press(page, 'button', 'Check');
// Every file this page has fetched since it loaded (resource timing: also what came before the test body ran).
const fetchedNow = (page) => page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));

// ---- the 3D module is fetched only for a 3D sheet -------------------------------------------------------
labTest('a 2D sheet and the list fetch neither the 3D module nor the rotation answers; the list shows the 3D sheets', '#ws=index', async ({ page, lab }) => {
  const list = page.locator('.ws-index');
  await waitText(list, /Quaternions/);
  for (const title of ['Euler angles', 'Quaternions', 'Hierarchical transforms: the arm']) {
    assert.equal(await page.getByRole('link', { name: title, exact: true }).count(), 1, `${title} is listed`);
  }
  assert.match(await list.textContent(), /Quaternions.*7 steps/s);
  await lab.gotoHash('#ws=composition&step=2&seed=1');
  await page.getByRole('heading', { name: /^Step 2 of/ }).waitFor();
  const loaded3d = (await fetchedNow(page)).filter((u) => /transformlab3d|wasm3d\.js|space3d\.js|answers\/rotation\.js/.test(u));
  assert.deepEqual(loaded3d, [], 'nothing 3D is fetched for the list or a 2D sheet');
  // the 2D step still has its 3x3 grid with the homogeneous row
  assert.equal(await page.getByLabel('Answer, row 3, column 3').count(), 1);
  assert.equal(await page.getByLabel('Answer, row 4, column 4').count(), 0);
  lab.expectNoErrors();
});

// ---- euler-angles --------------------------------------------------------------------------------------------
labTest('euler-angles: the 3D module checks the sheet; the 3x3 rotation matrix, the XYZ angles (radians named, then right, by keyboard only), the extrinsic order', '#ws=euler-angles&step=1&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /^Step 1 of 6/ }).waitFor({ timeout: 20000 });
  // step 1: Rx(30) Ry(45) Rz(60) as a 3x3 rotation matrix (no fourth row or column)
  assert.equal(await page.getByLabel('Answer, row 3, column 3').count(), 1);
  assert.equal(await page.getByLabel('Answer, row 4, column 4').count(), 0, 'a size-3 step has a 3x3 grid');
  await typeMatrix(page, cellsOf(prod(Rz(60), Ry(45), Rx(30)), 3));   // the reversed axis order first
  await page.keyboard.press('Control+Enter');
  await mistakeShown(page, 'wrong_axis_order');
  await typeMatrix(page, cellsOf(prod(Rx(30), Ry(45), Rz(60)), 3));
  await page.keyboard.press('Control+Enter');
  await verdict(page, /Correct/);
  assert.ok((await fetchedNow(page)).some((u) => /transformlab3d/.test(u)), 'the 3D module was fetched for the 3D sheet');

  // step 2: the XYZ angles; the order is said in words
  await press(page, 'button', 'Next step →');
  await page.getByRole('heading', { name: /^Step 2 of 6/ }).waitFor();
  const legend = await page.locator('.ws-euler').locator('xpath=..').locator('legend').textContent();
  assert.match(legend, /XYZ \(intrinsic: Rx\(a\) Ry\(b\) Rz\(c\)\)/);
  await typeCells(page, EULER_XYZ, [rad(30), rad(45), rad(60)].map((x) => x.toFixed(6)));
  await checkButton(page);
  await mistakeShown(page, 'radians');
  // keyboard only: first cell focused by Tab order, Enter moves on, Enter in the last cell checks
  const first = page.getByRole('textbox', { name: EULER_XYZ[0], exact: true });
  await first.focus();
  for (const v of ['30', '45', '60']) {
    await page.keyboard.press('Control+A');
    await page.keyboard.type(v);
    await page.keyboard.press('Enter');
  }
  await verdict(page, /Correct/);
  assert.match(await page.getByRole('navigation', { name: 'Steps' }).textContent(), /2 of 6 steps completed/);

  // step 3: the same matrix in the extrinsic order xyz: R = Rz(c) Ry(b) Rx(a) — the XYZ angles are the
  // intrinsic/extrinsic mistake; the right ones come from the matrix
  await press(page, 'button', 'Next step →');
  await page.getByRole('heading', { name: /^Step 3 of 6/ }).waitFor();
  assert.match(await page.locator('.ws-euler').locator('xpath=..').locator('legend').textContent(), /xyz \(extrinsic: Rz\(c\) Ry\(b\) Rx\(a\)\)/);
  const names = EULER_XYZ;   // the cells are labelled by their axis letters in either case
  await typeCells(page, names, ['30', '45', '60']);
  await checkButton(page);
  await mistakeShown(page, 'intrinsic_extrinsic');
  const R = prod(Rx(30), Ry(45), Rz(60));
  const b = -Math.asin(R[2][0]), a = Math.atan2(R[2][1], R[2][2]), c = Math.atan2(R[1][0], R[0][0]);
  await typeCells(page, names, [a, b, c].map((x) => ((x * 180) / Math.PI).toFixed(6)));
  await checkButton(page);
  await verdict(page, /Correct/);
  lab.expectNoErrors();
});

labTest('euler-angles: at gimbal lock another triple of the same matrix is accepted; the lock is a choice', '#ws=euler-angles&step=6&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /^Step 6 of 6/ }).waitFor({ timeout: 20000 });
  await typeCells(page, EULER_XYZ, ['0', '90', '90']);   // α + γ = 30 + 60 with α = 0
  await checkButton(page);
  await verdict(page, /Correct/);
  await gotoStep(page, /gimbal lock\?/);
  await page.getByRole('radio', { name: /30°, 90°, 60°/ }).check();
  await checkButton(page);
  await verdict(page, /Correct/);
  lab.expectNoErrors();
});

// ---- quaternions -------------------------------------------------------------------------------------------
labTest('quaternions: w typed last is named, q·p right, −(q·p) accepted, p·q named; angle, axis-angle, q v q*, slerp', '#ws=quaternions&step=1&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /^Step 1 of 7/ }).waitFor({ timeout: 20000 });
  assert.match(await page.locator('.ws-quat').locator('xpath=..').locator('legend').textContent(), /scalar first/);
  // an unreadable cell is named and marked, and does not count
  await typeCells(page, QUAT, ['1+', '0', '0', '0']);
  await checkButton(page);
  await page.waitForFunction(() => document.getElementById('ws-feedback').dataset.status === 'input_error', null, { timeout: 8000 });
  await waitText(feedback(page), /did not count/);
  assert.equal(await page.getByRole('textbox', { name: 'w', exact: true }).getAttribute('aria-invalid'), 'true', 'the unreadable cell is marked');
  assert.equal(await page.getByRole('textbox', { name: 'x', exact: true }).getAttribute('aria-invalid'), null);
  const h = Math.SQRT1_2;   // 90° about (1,1,0)/√2: (cos 45°, sin 45°/√2, sin 45°/√2, 0)
  await typeCells(page, QUAT, [0.5, 0.5, 0, h].map(fmt));   // the scalar last (the lecture's (z, s))
  await checkButton(page);
  await mistakeShown(page, 'xyzw_order');
  await typeCells(page, QUAT, [h, 0.5, 0.5, 0].map(fmt));
  await checkButton(page);
  await verdict(page, /Correct/);

  // q·p with q = Rz(90), p = Rx(90): (1/2, 1/2, 1/2, 1/2); p·q has the y part negated
  await gotoStep(page, /q · p/);
  await typeCells(page, QUAT, ['0.5', '0.5', '-0.5', '0.5']);
  await checkButton(page);
  await mistakeShown(page, 'reversed_order');
  await typeCells(page, QUAT, ['-0.5', '-0.5', '-0.5', '-0.5']);
  await checkButton(page);
  await verdict(page, /Correct/);   // −q is the same rotation

  await gotoStep(page, /angle of the product/);
  await typeCells(page, ['angle θ, in degrees'], ['120']);
  await checkButton(page);
  await verdict(page, /Correct/);

  await gotoStep(page, /axis and the angle/);
  await typeCells(page, ['axis x', 'axis y', 'axis z', 'angle θ, in degrees'], ['-1', '-1', '-1', '-120']);   // (−k, −θ)
  await checkButton(page);
  await verdict(page, /Correct/);

  await gotoStep(page, /q v q\*/);
  const v = mul(Rz(90), [[1], [2], [3], [1]]).map((r) => fmt(r[0]));
  await typeCells(page, ['x′', 'y′', 'z′'], v.slice(0, 3));
  await checkButton(page);
  await verdict(page, /Correct/);

  await gotoStep(page, /slerp midpoint/);
  await typeCells(page, QUAT, ['1', '0', '0', '0']);   // the long way through the identity
  await checkButton(page);
  await mistakeShown(page, 'slerp_long');
  await typeCells(page, QUAT, ['0', '0', '0', '1']);
  await checkButton(page);
  await verdict(page, /Correct/);
  lab.expectNoErrors();
});

// ---- hierarchy -------------------------------------------------------------------------------------------
labTest('hierarchy: the upper arm as a 4x4 matrix, the hand\'s chain (popped_early named), the wrist, what moves', '#ws=hierarchy&step=1&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /^Step 1 of 6/ }).waitFor({ timeout: 20000 });
  assert.equal(await page.getByLabel('Answer, row 4, column 4').count(), 1, 'a 4x4 grid');
  await typeMatrix(page, cellsOf(prod(T(0, 10, 0), T(-2, 3, 0), Rz(30))));
  await page.keyboard.press('Control+Enter');
  await verdict(page, /Correct/);

  await gotoStep(page, /along the chain/);
  const expr = page.getByLabel('Your answer as a transform expression');
  const formRadio = page.getByRole('radio', { name: 'a transform expression' });
  if (await formRadio.count()) await formRadio.check();
  await expr.fill('T(0,10,0) T(-2,3,0) Rz(30) T(0,-3,0) Rz(20)');
  await checkButton(page);
  await mistakeShown(page, 'popped_early');
  await expr.fill('T(0,10,0) T(-2,3,0) Rz(30) T(0,-3,0) Rz(45) T(0,-3,0) Rz(20)');
  await checkButton(page);
  await verdict(page, /Correct/);

  await gotoStep(page, /Where is the wrist/);
  const wrist = mul(prod(T(0, 10, 0), T(-2, 3, 0), Rz(30), T(0, -3, 0), Rz(45), T(0, -3, 0), Rz(20)), [[0], [0], [0], [1]]);
  await typeCells(page, ['x′', 'y′', 'z′'], wrist.slice(0, 3).map((r) => fmt(r[0])));
  await checkButton(page);
  await verdict(page, /Correct/);

  await gotoStep(page, /elbow turns: what moves/);
  await page.getByRole('checkbox', { name: 'the lower arm' }).check();
  await page.getByRole('checkbox', { name: 'the hand' }).check();
  await checkButton(page);
  await verdict(page, /Correct/);
  lab.expectNoErrors();
});

labTest('a 3D step fits a phone: no sideways scroll at 390 px, the quaternion cells labelled, the typed quaternion kept over a reload', '#ws=quaternions&step=2&seed=1', async ({ page, lab }) => {
  await page.getByRole('heading', { name: /^Step 2 of 7/ }).waitFor({ timeout: 20000 });
  for (const n of QUAT) assert.equal(await page.getByRole('textbox', { name: n, exact: true }).count(), 1, `cell ${n}`);
  const over = await page.evaluate(() => document.scrollingElement.scrollWidth - window.innerWidth);
  assert.ok(over <= 0, `the page scrolls sideways by ${over} px`);
  // what is typed is kept over a reload (the saved 3D answer is read back, not dropped as unknown)
  await typeCells(page, QUAT, ['0.5', '0.5', '0.5', '0.5']);
  await page.waitForFunction(() => {
    const rec = JSON.parse(localStorage.getItem('transformlab.progress.quaternions') || 'null');
    const a = rec && rec.steps && rec.steps['1'] && rec.steps['1'].answer;
    return !!(a && Array.isArray(a.quaternion) && a.quaternion.length === 4);
  }, null, { timeout: 5000 });
  await page.reload();
  await page.getByRole('heading', { name: /^Step 2 of 7/ }).waitFor({ timeout: 20000 });
  for (const n of QUAT) assert.equal(await page.getByRole('textbox', { name: n, exact: true }).inputValue(), '0.5', `cell ${n} after a reload`);
  assert.equal(await page.locator('.ws-notice-warn').filter({ hasText: /left out/ }).count(), 0, 'no saved answer was left out');
  lab.expectNoErrors();
}, { viewport: { width: 390, height: 844 } });
