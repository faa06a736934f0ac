// display.spec.mjs — web/js/display.js, the page's one number formatter, read as the figures use it:
// no NaN or Infinity ever shown, -0 shows 0, each use keeps its digits (matrix entries 4 decimals, plot
// labels 2, worked solutions 6 significant, matrix cells the exact spelling or 5 significant), and the
// old names (mathml.formatEntry, plot.fmt/fmtPoint) give the same strings. Plain Node: no browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const WEB = path.join(process.env.TL_SOURCE_DIR || path.resolve('../..'), 'web', 'js');
const load = (name) => import(pathToFileURL(path.join(WEB, name)).href);

test('values that are not finite numbers show as words, never NaN or Infinity', async () => {
  const d = await load('display.js');
  const bad = [NaN, Infinity, -Infinity, undefined, null, '3', {}];
  for (const x of bad) {
    for (const s of [d.formatEntry(x), d.formatCoordinate(x), d.formatValue(x), d.formatCell(x), d.formatNumber(x, { significant: 3 })]) {
      assert.doesNotMatch(s, /NaN|Infinity/, `${String(x)} -> ${s}`);
      assert.ok(s === d.NOT_A_NUMBER || s === d.TOO_LARGE, `${String(x)} -> ${s}`);
    }
  }
  assert.equal(d.formatEntry(Infinity), 'too large');
  assert.equal(d.formatEntry(NaN), 'undefined');
  assert.doesNotMatch(d.formatPoint({ x: NaN, y: 1 }), /NaN/);
});

test('-0 and values that round to -0 show as 0', async () => {
  const d = await load('display.js');
  assert.equal(d.formatEntry(-0), '0');
  assert.equal(d.formatCoordinate(-0.001), '0');
  assert.equal(d.formatCoordinate(-1e-12), '0');
  assert.equal(d.formatValue(-0), '0');
  assert.equal(d.formatCell(-0, '-0'), '0');
  assert.equal(d.formatNumber(-0.00004, { decimals: 4, scientific: false }), '0');
});

test('each use keeps its digits', async () => {
  const d = await load('display.js');
  // matrix entries: 4 decimals, trailing zeros trimmed, exponent form when huge or tiny
  assert.equal(d.formatEntry(Math.SQRT1_2), '0.7071');
  assert.equal(d.formatEntry(0.5), '0.5');
  assert.equal(d.formatEntry(3), '3');
  assert.equal(d.formatEntry(2.0000000000001), '2');
  assert.equal(d.formatEntry(1234567.5), '1.235e+6');
  assert.equal(d.formatEntry(0.00001234), '0.00001234', 'not rounded to 0');
  assert.equal(d.formatEntry(1.234e-9), '1.234e-9');
  assert.equal(d.formatEntry(-1 / 3, 2), '-0.33');
  // plot labels: 2 decimals, no exponent form
  assert.equal(d.formatCoordinate(1 / 3), '0.33');
  assert.equal(d.formatCoordinate(2.999999999999), '3');
  assert.equal(d.formatCoordinate(-1.5), '-1.5');
  assert.equal(d.formatCoordinate(1 / 3, 4), '0.3333');
  assert.equal(d.formatPoint({ x: 5, y: 3 }), '(5, 3)');
  assert.equal(d.formatPoint({ atInfinity: true, dx: 1, dy: 0.5 }), '∞ (direction 1, 0.5)');
  // worked solutions: 6 significant digits
  assert.equal(d.formatValue(Math.PI), '3.14159');
  assert.equal(d.formatValue(7), '7');
  // matrix cells: the spelling of the matrix entries beside them (formatEntry), so the two always agree
  assert.equal(d.formatCell(0.5, '0.5'), '0.5');
  assert.equal(d.formatCell(Math.SQRT1_2, '0.7071067811865476'), '0.7071');
  assert.equal(d.formatCell(Math.sqrt(3) / 2), '0.866');
  assert.equal(d.formatCell(123456789, '123456789'), '123456789');
  for (const x of [0.5, Math.SQRT1_2, -1 / 3, 123456789, 1e-7, 2.0000000000001, -0]) assert.equal(d.formatCell(x), d.formatEntry(x));
});

test('a matrix is formatted entry by entry, from rows or a flat list', async () => {
  const d = await load('display.js');
  assert.deepEqual(d.formatMatrix([1, 0, 0.5, 0, -0, 1 / 3, 0, 0, 1]), [['1', '0', '0.5'], ['0', '0', '0.3333'], ['0', '0', '1']]);
  assert.deepEqual(d.formatMatrix([[2, 0], [0, NaN]], { digits: 2 }), [['2', '0'], ['0', 'undefined']]);
});

test('the old names in mathml.js and plot.js are display.js', async () => {
  const d = await load('display.js');
  const m = await load('mathml.js');
  assert.equal(m.formatEntry, d.formatEntry);
  // plot.js needs no DOM to be imported
  const p = await load('plot.js');
  assert.equal(p.fmt, d.formatCoordinate);
  assert.equal(p.fmtPoint, d.formatPoint);
  assert.doesNotMatch(m.matrixToMathML([NaN, 1, 2, 3, 4, 5, 6, 7, Infinity]), /NaN|Infinity/);
});
