// hostile-expr.spec.mjs — hostile expressions and a trap in the wasm core, in headless Chromium with the
// real module:
//   * 6,000-, 10,000- and 30,000-term sums typed into "First from an expression" (they used to throw
//     RangeError or leave the module corrupted: "memory access out of bounds" on every later call) show
//     the clear length message; R(90) typed afterwards updates the figure; #fig=invert still shows;
//   * after a trap (the test hook debugTrap() of src/web/bindings_core.cpp) the page loads a fresh module,
//     says so in a status notice, re-shows the view with the typed inputs, and the figures work again.
import assert from 'node:assert/strict';
import { figTest as labTest } from './figures_util.mjs';

const numbers = (text) => (text.replace(/−\s*/g, '-').match(/-?\d+(\.\d+)?/g) || []).map(Number);
const mathText = (page, panel) => page.locator(`.panel-${panel} .product-math`).innerText();
const sum = (terms) => `T(${Array(terms).fill('1').join('+')},0)`;
// First R(90), then the default T(3,1): T·R(90) = [0 -1 3; 1 0 1; 0 0 1]
const T_R90 = [0, -1, 3, 1, 0, 1, 0, 0, 1];

async function goto(page, lab, hash) {
  await page.goto(lab.url(hash));
  await page.waitForFunction((want) => window.transformlabReady === true
    && decodeURIComponent(window.transformlabRoutedHash || '') === decodeURIComponent(want), hash, { timeout: 30000 });
}

async function expectInvertShows(page, lab) {
  await goto(page, lab, '#fig=invert');
  assert.equal(await page.locator('#route-message').isHidden(), true, await page.locator('#route-message').innerText());
  assert.equal(await page.getByRole('heading', { name: 'M maps the shape' }).count(), 1);
  assert.match(await page.locator('.check-line').innerText(), /M⁻¹·M = I/);
  const inv = numbers(await page.locator('.math-inv').innerText());
  assert.ok(inv.length >= 9, `M⁻¹ shown: ${inv}`);
}

for (const terms of [6000, 10000, 30000]) {
  labTest(`a ${terms}-term sum shows the length limit; R(90) then updates the figure; #fig=invert shows`, '#fig=compose', async ({ page, lab }) => {
    const input = page.getByLabel('First from an expression');
    const before = numbers(await mathText(page, 'a'));
    await input.fill(sum(terms));
    const alert = page.locator('.me-expr-msg [role=alert]');
    await alert.waitFor();
    const msg = await alert.innerText();
    assert.match(msg, /column 4097: the expression is too long/);
    assert.match(msg, new RegExp(`${2 * terms + 4} characters, more than the 4096 allowed`));
    assert.equal(await input.getAttribute('aria-invalid'), 'true');
    assert.deepEqual(numbers(await mathText(page, 'a')), before, 'the figure keeps its last state');
    assert.doesNotMatch(await page.locator('.figure-compose').innerText(), /NaN|Infinity/);
    await input.fill('R(90)');
    assert.equal(await input.getAttribute('aria-invalid'), null);
    assert.deepEqual(numbers(await mathText(page, 'a')), T_R90);
    await expectInvertShows(page, lab);
    lab.expectNoErrors();
  });
}

labTest('chains over the part and depth limits name them; the module keeps working', '#fig=compose', async ({ page, lab }) => {
  const input = page.getByLabel('First from an expression');
  const alert = page.locator('.me-expr-msg [role=alert]');
  await input.fill(`T(${Array(700).fill('1').join('*')},0)`);
  assert.match(await alert.innerText(), /column 1002: the expression is too large: more than 1000 parts/);
  await input.fill(`T(${Array(300).fill('1').join('-')},0)`);
  assert.match(await alert.innerText(), /nested or chained too deeply: more than 200 levels/);
  await input.fill(`T(${Array(199).fill('1').join('-')},0)`);   // the deepest allowed: 200 levels
  assert.equal(await input.getAttribute('aria-invalid'), null);
  assert.deepEqual(numbers(await mathText(page, 'a')).slice(-9), [1, 0, 3 - 197, 0, 1, 1, 0, 0, 1]);   // after the label T₂·T₁
  await input.fill('R(90)');
  assert.deepEqual(numbers(await mathText(page, 'a')), T_R90);
  lab.expectNoErrors();
});

labTest('after a trap in the core: a fresh module, a notice, the inputs kept, the figures work', '#fig=compose', async ({ page, lab }) => {
  const first = page.getByLabel('First from an expression');
  const then = page.getByLabel('Then from an expression');
  await first.fill('S(3)');
  await then.fill('T(1,0)');
  assert.deepEqual(numbers(await mathText(page, 'a')), [3, 0, 1, 0, 3, 0, 0, 0, 1]);
  // the trap: a call into the module that executes "unreachable"
  const thrown = await page.evaluate(async () => {
    const { loadCore } = await import('./js/wasm.js');
    window.__oldCore = await loadCore();
    try {
      window.__oldCore.debugTrap();
      return 'no error';
    } catch (e) {
      return e instanceof WebAssembly.RuntimeError ? 'RuntimeError' : `other: ${e}`;
    }
  });
  assert.equal(thrown, 'RuntimeError');
  await page.waitForFunction(() => window.transformlabCoreRestarts === 1 && window.transformlabReady === true, null, { timeout: 30000 });
  // the notice
  const notice = page.getByRole('status').filter({ hasText: 'restarted' });
  assert.equal(await notice.count(), 1);
  assert.match(await notice.innerText(), /The lab’s core stopped on an internal error and was restarted; your inputs are kept/);
  // the inputs are kept and applied
  assert.equal(await first.inputValue(), 'S(3)');
  assert.equal(await then.inputValue(), 'T(1,0)');
  assert.deepEqual(numbers(await mathText(page, 'a')), [3, 0, 1, 0, 3, 0, 0, 0, 1]);
  assert.match(await page.locator('.order-words').innerText(), /First S, then T/);
  // a fresh instance: the old one refuses, the new one answers
  const after = await page.evaluate(async () => {
    const { loadCore } = await import('./js/wasm.js');
    const core = await loadCore();
    let old = '';
    try { window.__oldCore.formatNumber(1); old = 'answered'; } catch (e) { old = e.name; }
    return { fresh: core !== window.__oldCore, value: core.formatNumber(0.5), old };
  });
  assert.deepEqual(after, { fresh: true, value: '0.5', old: 'CoreStoppedError' });
  // typing still updates the figure
  await first.fill('R(90)');
  assert.deepEqual(numbers(await mathText(page, 'a')), [0, -1, 1, 1, 0, 0, 0, 0, 1]);   // T(1,0)·R(90)
  assert.doesNotMatch(await page.locator('.figure-compose').innerText(), /NaN|Infinity/);
  await expectInvertShows(page, lab);
  // nothing else went wrong on the page: the only console error is the recovery's own report of the trap
  assert.deepEqual(lab.errors.filter((e) => !e.includes('the core trapped')), []);
});

labTest('a second trap right after a recovery restarts again without looping, and says so', '#fig=compose', async ({ page }) => {
  const trap = () => page.evaluate(async () => {
    const { loadCore } = await import('./js/wasm.js');
    const core = await loadCore();
    try { core.debugTrap(); } catch (e) { return e instanceof WebAssembly.RuntimeError; }
    return false;
  });
  assert.equal(await trap(), true);
  await page.waitForFunction(() => window.transformlabCoreRestarts === 1, null, { timeout: 30000 });
  assert.equal(await trap(), true);
  await page.waitForFunction(() => window.transformlabCoreRestarts === 2 && window.transformlabReady === true, null, { timeout: 30000 });
  assert.match(await page.getByRole('status').filter({ hasText: 'restarted' }).innerText(), /stopped again/);
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => window.transformlabCoreRestarts), 2, 'no further restarts');
  await page.getByLabel('First from an expression').fill('R(90)');
  assert.deepEqual(numbers(await mathText(page, 'a')), T_R90);
});
