// decoders.property.spec.mjs — property tests (fast-check, fixed seed, node only: no browser) of the
// page's two decoders of outside data: the progress decoder (web/js/worksheet/progress-decode.js: files
// and localStorage) and the URL-hash decoder (web/js/hash-params.js). For arbitrary input they never
// throw and always return either a valid value or a structured error { code, field|param, message }.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fc from 'fast-check';
import {
  decodeImport, decodeStoredText, decodeRecord, fitToWorksheet, LIMITS, ERR, FORMAT, SCHEMA,
} from '../../web/js/worksheet/progress-decode.js';
import { decodeHash, decodePoint, HASH_ERR, HASH_LIMITS, FIGURE_PARAMS, WORKSHEET_PARAMS } from '../../web/js/hash-params.js';

const RUNS = { numRuns: 400, seed: 20261216 };
const ERR_CODES = new Set(Object.values(ERR));
const HASH_CODES = new Set(Object.values(HASH_ERR));
const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

// A decoded record obeys every cap (this is what the page relies on).
function assertValidRecord(r, id) {
  assert.ok(isObj(r));
  assert.equal(r.schema, SCHEMA);
  if (id !== undefined) assert.equal(r.worksheet, id);
  assert.ok(Number.isInteger(r.seed) && r.seed >= 1 && r.seed <= LIMITS.MAX_SEED);
  assert.ok(Number.isInteger(r.step) && r.step >= 0 && r.step < LIMITS.MAX_STEPS);
  assert.ok(isObj(r.steps));
  for (const [k, s] of Object.entries(r.steps)) {
    assert.match(k, /^\d+$/);
    assert.ok(Number(k) < LIMITS.MAX_STEPS);
    for (const c of ['attempts', 'hints']) if (c in s) assert.ok(Number.isInteger(s[c]) && s[c] >= 0 && s[c] <= LIMITS.MAX_COUNT);
    for (const b of ['correct', 'completed', 'solution']) if (b in s) assert.equal(typeof s[b], 'boolean');
    if (s.answer !== undefined) {
      const strings = JSON.stringify(s.answer).length;
      assert.ok(strings < 50_000, 'a decoded answer is small');
      if ('expression' in s.answer) assert.ok(s.answer.expression.length <= LIMITS.MAX_EXPRESSION_CHARS);
      for (const row of s.answer.cells || []) for (const c of row) assert.ok(typeof c === 'string' && c.length <= LIMITS.MAX_CELL_CHARS);
      for (const row of s.answer.matrix || []) for (const c of row) assert.ok(Number.isFinite(c));
    }
  }
}

function assertResult(res, validate) {
  assert.ok(isObj(res));
  if (res.ok) { validate(res.value); assert.ok(Array.isArray(res.warnings)); return; }
  assert.equal(res.ok, false);
  assert.ok(ERR_CODES.has(res.error.code), `known code ${res.error.code}`);
  assert.equal(typeof res.error.message, 'string');
  assert.ok(res.error.message.length > 0 && res.error.message.length < 2000);
  assert.equal(typeof res.error.field, 'string');
}

// Records close to valid ones (so that the properties reach deep into the decoder), with hostile leaves.
const leaf = fc.oneof(fc.string({ maxLength: 30 }), fc.integer(), fc.double(), fc.boolean(), fc.constant(null),
  fc.constant(1e308), fc.constant(-0), fc.constant('1+'.repeat(400)), fc.string({ minLength: 190, maxLength: 600 }));
// mostly a good value, sometimes a hostile leaf
const mostly = (good) => fc.oneof({ weight: 8, arbitrary: good }, { weight: 1, arbitrary: leaf });
const answer = fc.oneof(
  fc.record({ form: fc.constantFrom('matrix', 'expression', 'x'), expression: fc.oneof(fc.string({ maxLength: 600 }), leaf) }, { requiredKeys: [] }),
  fc.record({ form: fc.constant('matrix'), cells: fc.array(fc.array(fc.oneof(fc.string({ maxLength: 5 }), leaf), { maxLength: 5 }), { maxLength: 5 }) }),
  fc.record({ point: fc.array(fc.oneof(fc.string({ maxLength: 5 }), fc.double(), leaf), { maxLength: 5 }) }),
  fc.record({ choice: fc.array(fc.oneof(fc.string({ maxLength: 5 }), leaf), { maxLength: 40 }) }),
  fc.record({ maps: fc.array(fc.oneof(fc.string({ maxLength: 50 }), leaf), { maxLength: 40 }) }),
  fc.record({ matrix: fc.array(fc.array(fc.oneof(fc.double(), leaf), { maxLength: 4 }), { maxLength: 4 }) }),
  fc.dictionary(fc.string({ maxLength: 8 }), leaf, { maxKeys: 3 }),
  leaf);
const stepRec = fc.record({
  answer, attempts: mostly(fc.nat({ max: 9 })), correct: mostly(fc.boolean()), completed: mostly(fc.boolean()),
  seed: mostly(fc.integer({ min: 1, max: 5 })), hints: mostly(fc.nat({ max: 4 })), solution: mostly(fc.boolean()),
}, { requiredKeys: [] });
const record = (id) => fc.record({
  schema: mostly(fc.constant(1)), worksheet: mostly(fc.constant(id)), seed: mostly(fc.integer({ min: 1, max: 9 })),
  step: mostly(fc.nat({ max: 300 })), updated: mostly(fc.date({ noInvalidDate: true }).map((d) => d.toISOString())),
  steps: mostly(fc.dictionary(fc.oneof({ weight: 8, arbitrary: fc.nat({ max: 250 }).map(String) }, { weight: 1, arbitrary: fc.string({ maxLength: 4 }) }), stepRec, { maxKeys: 4 })),
}, { requiredKeys: ['schema', 'worksheet', 'seed', 'step', 'steps'] });
const progressDoc = fc.record({
  format: mostly(fc.constant(FORMAT)), schema: mostly(fc.constant(1)),
  worksheets: mostly(fc.oneof(
    { weight: 6, arbitrary: record('composition').map((r) => ({ composition: r })) },
    { weight: 1, arbitrary: fc.dictionary(fc.constantFrom('composition', 'inverse', 'Bad Id', '__proto__', 'constructor'), record('composition'), { maxKeys: 3 }) })),
}, { requiredKeys: ['format', 'schema', 'worksheets'] });

test('decodeImport: any text never throws, gives a capped record or a structured error', () => {
  fc.assert(fc.property(fc.oneof(fc.string({ maxLength: 200 }), fc.json(), progressDoc.map((d) => JSON.stringify(d))), (t) => {
    const res = decodeImport(t);
    assertResult(res, (v) => {
      assert.ok(isObj(v.worksheets));
      for (const [id, r] of Object.entries(v.worksheets)) assertValidRecord(r, id);
    });
  }), RUNS);
});

test('decodeImport: near-valid documents reach the record checks and keep their caps', () => {
  let okCount = 0;
  fc.assert(fc.property(progressDoc, (d) => {
    const res = decodeImport(JSON.stringify(d));
    if (res.ok) okCount++;
    assertResult(res, (v) => { for (const [id, r] of Object.entries(v.worksheets)) assertValidRecord(r, id); });
    for (const w of res.ok ? res.warnings : []) {
      assert.ok(ERR_CODES.has(w.code));
      assert.ok(Number.isInteger(w.step));
      const s = res.value.worksheets[w.worksheet].steps[String(w.step)];
      assert.equal(s.answer, undefined, 'an answer with a problem is left out');
      assert.equal(s.correct, false, 'and is not counted as correct');
    }
  }), RUNS);
  assert.ok(okCount > 0, 'some generated documents are valid');
});

test('decodeRecord / decodeStoredText: any JSON value or text never throws', () => {
  fc.assert(fc.property(fc.oneof(fc.jsonValue(), record('composition'), fc.anything()), (v) => {
    assertResult(decodeRecord(v, 'composition'), (r) => assertValidRecord(r, 'composition'));
    let t;
    try { t = JSON.stringify(v); } catch (e) { t = String(e); }
    assertResult(decodeStoredText(t, 'composition'), (r) => assertValidRecord(r, 'composition'));
    assertResult(decodeStoredText(v, 'composition'), (r) => assertValidRecord(r, 'composition'));
  }), RUNS);
});

test('decodeImport: the caps hold at their edges', () => {
  const doc = (expression) => JSON.stringify({ format: FORMAT, schema: 1, worksheets: { composition: {
    schema: 1, worksheet: 'composition', seed: 1, step: 0, steps: { 0: { answer: { form: 'expression', expression }, correct: true } } } } });
  const atCap = decodeImport(doc('x'.repeat(LIMITS.MAX_EXPRESSION_CHARS)));
  assert.equal(atCap.ok, true);
  assert.equal(atCap.value.worksheets.composition.steps[0].correct, true);
  const over = decodeImport(doc(`${'1+'.repeat(10000)}1`));
  assert.equal(over.ok, true);
  assert.equal(over.warnings.length, 1);
  assert.equal(over.warnings[0].field, 'worksheets.composition.steps.0.answer.expression');
  assert.equal(over.value.worksheets.composition.steps[0].answer, undefined);
  assert.equal(over.value.worksheets.composition.steps[0].correct, false);
  const huge = decodeImport(' '.repeat(LIMITS.MAX_IMPORT_CHARS + 1));
  assert.equal(huge.ok, false);
  assert.equal(huge.error.code, ERR.TOO_LARGE);
  const unknown = decodeImport(JSON.stringify({ format: FORMAT, schema: 1, worksheets: { composition: {
    schema: 1, worksheet: 'composition', seed: 1, step: 0, steps: {}, extra: 1 } } }));
  assert.equal(unknown.ok, false);
  assert.equal(unknown.error.code, ERR.UNKNOWN_FIELD);
  assert.equal(unknown.error.field, 'worksheets.composition.extra');
});

test('fitToWorksheet: steps past the end are dropped with a note', () => {
  fc.assert(fc.property(record('composition'), fc.integer({ min: 1, max: 20 }), (r, n) => {
    const d = decodeRecord(r, 'composition');
    if (!d.ok) return;
    const { value, notes } = fitToWorksheet(d.value, n);
    assert.ok(value.step < n);
    for (const k of Object.keys(value.steps)) assert.ok(Number(k) < n);
    const dropped = Object.keys(d.value.steps).filter((k) => Number(k) >= n).length + (d.value.step >= n ? 1 : 0);
    assert.equal(notes.length, dropped);
  }), RUNS);
});

// ---- the URL hash ------------------------------------------------------------------------------------
const hashPart = fc.oneof(
  fc.string({ maxLength: 40 }),
  fc.constantFrom('fig=compose', 'fig=invert', 'fig=ifs', 'fig=nope', 'ws=composition', 'ws=index', 'step=2', 'seed=x',
    'point=1e308,-1e308', 'point=NaN', 'point=2,3', 'point=', 'm=R(30)', 'entry=fern', 'fig=__proto__', 'fig=constructor', '%', '%zz', '&&', '='),
  fc.string({ maxLength: 10 }).map((s) => `point=${s}`),
  fc.constant(`m=${'1+'.repeat(600)}1`));
const hashArb = fc.oneof(fc.string({ maxLength: 100 }), fc.array(hashPart, { maxLength: 6 }).map((a) => `#${a.join('&')}`),
  fc.constant(`#fig=compose&m=${'x'.repeat(HASH_LIMITS.MAX_HASH_CHARS)}`));

test('decodeHash: any string never throws, gives a known view with allowed params and structured problems', () => {
  fc.assert(fc.property(fc.oneof(hashArb, fc.anything()), (h) => {
    const res = decodeHash(h);
    assert.equal(res.ok, true);
    const { view, name, params } = res.value;
    assert.ok(['home', 'figure', 'worksheet'].includes(view));
    if (view === 'figure') assert.ok(Object.prototype.hasOwnProperty.call(FIGURE_PARAMS, name));
    const allowed = view === 'figure' ? ['fig', ...FIGURE_PARAMS[name]] : view === 'worksheet' ? WORKSHEET_PARAMS : [];
    const keys = params.map(([k]) => k);
    assert.equal(new Set(keys).size, keys.length, 'each parameter once');
    for (const [k, v] of params) {
      assert.ok(allowed.includes(k), `${k} is read by ${view} ${name}`);
      assert.equal(typeof v, 'string');
      assert.ok(v.length <= HASH_LIMITS.MAX_VALUE_CHARS);
      if (k === 'point') assert.equal(decodePoint(v).ok, true, 'a point handed on is a good one');
    }
    for (const p of res.problems) {
      assert.ok(HASH_CODES.has(p.code));
      assert.equal(typeof p.param, 'string');
      assert.equal(typeof p.message, 'string');
      assert.ok(p.message.length > 0 && p.message.length < 1000, 'messages quote values shortened');
      assert.ok(!/NaN|Infinity/.test(p.message.replace(String(p.value), '')), 'no NaN/Infinity of our own');
    }
  }), RUNS);
});

test('decodePoint: only finite points within the cap are accepted', () => {
  fc.assert(fc.property(fc.oneof(fc.string({ maxLength: 30 }), fc.tuple(fc.double(), fc.double()).map(([a, b]) => `${a},${b}`), fc.anything()), (t) => {
    const r = decodePoint(t);
    if (r.ok) {
      assert.equal(r.value.length, 2);
      for (const x of r.value) assert.ok(Number.isFinite(x) && Math.abs(x) <= HASH_LIMITS.POINT_MAX_ABS && !Object.is(x, -0));
    } else {
      assert.ok(HASH_CODES.has(r.error.code));
      assert.equal(typeof r.error.message, 'string');
    }
  }), RUNS);
  for (const bad of ['1e308,-1e308', 'NaN', 'NaN,1', 'Infinity,0', '1,', '']) assert.equal(decodePoint(bad).ok, false, bad);
  assert.deepEqual(decodePoint(' 2.5 , -1e2 ').value, [2.5, -100]);
});
