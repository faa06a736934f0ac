// progress-decode.js — the one decoder of progress records (localStorage and export files). Pure: no
// DOM, no storage; imported by progress.js and by the node property tests (tests/e2e/decoders.property.spec.mjs).
//
// Every function takes any value (anything JSON.parse can return, or any string) and never throws. It
// returns { ok: true, value, warnings } or { ok: false, error: { code, field, message } }:
//   code     one of ERR (below); tests and callers branch on it, never on the message
//   field    the path of the bad field ("worksheets.composition.steps.3.attempts"; '' for the whole)
//   message  the sentence shown to the student (names the field and the limit)
// `warnings` are problems that lose only a saved answer: the answer is left out (and `correct` cleared),
// the rest of the record is kept, and each warning names the step and why.
//
// `correct` from a file or storage is never shown as a verdict: the step re-checks a saved answer with
// the core when it is shown (step.js, replay) and clears `correct` when the core disagrees. The caps
// below bound what such a re-check can cost.

// ---- Limits (one place; reported in README "hostile inputs") ---------------------------------------
export const LIMITS = Object.freeze({
  MAX_IMPORT_CHARS: 1_000_000,     // a progress file longer than this is refused before parsing
  MAX_RECORD_CHARS: 200_000,       // one stored record longer than this is unreadable
  MAX_WORKSHEETS: 100,             // worksheets in one progress file
  MAX_ID_CHARS: 64,                // a worksheet id
  MAX_STEPS: 200,                  // step indices 0..MAX_STEPS-1 (a worksheet has far fewer)
  MAX_COUNT: 1_000_000,            // attempts, hints
  MAX_SEED: 4294967295,            // variant numbers 1..2^32-1 (the core's seed type)
  MAX_TIME_CHARS: 40,              // "updated" / "exported" time stamps
  MAX_CELL_CHARS: 200,             // one matrix cell, point coordinate or choice value
  MAX_EXPRESSION_CHARS: 500,       // an expression answer or one IFS map
  MAX_MATRIX_SIZE: 4,              // rows and columns of a cells answer
  MAX_LIST: 32,                    // choices, IFS maps, point coordinates
});

export const ERR = Object.freeze({
  NOT_TEXT: 'not_text',
  TOO_LARGE: 'too_large',
  NOT_JSON: 'not_json',
  NOT_PROGRESS: 'not_progress',
  SCHEMA: 'schema',
  EMPTY: 'empty',
  BAD_FIELD: 'bad_field',
  UNKNOWN_FIELD: 'unknown_field',
  WRONG_WORKSHEET: 'wrong_worksheet',
});

export const SCHEMA = 1;
export const FORMAT = 'transformlab-progress';
export const ID_RE = /^[a-z0-9-]+$/;

const RECORD_KEYS = new Set(['schema', 'worksheet', 'seed', 'step', 'updated', 'steps']);
const STEP_KEYS = new Set(['answer', 'attempts', 'correct', 'completed', 'seed', 'hints', 'solution']);
const DOC_KEYS = new Set(['format', 'schema', 'exported', 'worksheets']);
const ANSWER_FORMS = new Set(['matrix', 'expression']);

const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const isCount = (v, max) => Number.isInteger(v) && v >= 0 && v <= max;
const own = (o, k) => Object.prototype.hasOwnProperty.call(o, k);

class Bad {
  constructor(code, field, message) { this.error = { code, field, message }; }
}
const fail = (code, field, message) => { throw new Bad(code, field, message); };
const where = (field) => (field ? `“${field}”` : 'it');

function checkKeys(o, known, field) {
  for (const k of Object.keys(o)) {
    if (!known.has(k)) fail(ERR.UNKNOWN_FIELD, field ? `${field}.${k}` : k, `${where(field ? `${field}.${k}` : k)} is not a field this lab knows`);
  }
}

function text(v, max, field) {
  if (typeof v !== 'string') fail(ERR.BAD_FIELD, field, `${where(field)} must be text`);
  if (v.length > max) fail(ERR.BAD_FIELD, field, `${where(field)} is ${v.length} characters long; this lab reads at most ${max}`);
  return v;
}

function list(v, max, field) {
  if (!Array.isArray(v)) fail(ERR.BAD_FIELD, field, `${where(field)} must be a list`);
  if (v.length > max) fail(ERR.BAD_FIELD, field, `${where(field)} has ${v.length} items; this lab reads at most ${max}`);
  return v;
}

// A saved answer (the forms of answers/*.js: cells|expression, point, choice, maps, matrix; a 3D sheet's
// quaternion, euler, axis_angle, rotation_vector, number: lists of at most 4 cells). Throws Bad.
function decodeAnswer(a, field) {
  const L = LIMITS;
  if (!isObj(a)) fail(ERR.BAD_FIELD, field, `${where(field)} must be an object`);
  const out = {};
  for (const [k, v] of Object.entries(a)) {
    const f = `${field}.${k}`;
    if (k === 'form') {
      if (!ANSWER_FORMS.has(v)) fail(ERR.BAD_FIELD, f, `${where(f)} must be "matrix" or "expression"`);
      out.form = v;
    } else if (k === 'expression') {
      out.expression = text(v, L.MAX_EXPRESSION_CHARS, f);
    } else if (k === 'cells') {
      out.cells = list(v, L.MAX_MATRIX_SIZE, f).map((row, r) =>
        list(row, L.MAX_MATRIX_SIZE, `${f}.${r}`).map((c, j) => text(c, L.MAX_CELL_CHARS, `${f}.${r}.${j}`)));
    } else if (k === 'point') {
      out.point = list(v, 4, f).map((c, j) => {
        if (typeof c === 'number') {
          if (!Number.isFinite(c)) fail(ERR.BAD_FIELD, `${f}.${j}`, `${where(`${f}.${j}`)} must be a finite number`);
          return c;
        }
        return text(c, L.MAX_CELL_CHARS, `${f}.${j}`);
      });
    } else if (k === 'quaternion' || k === 'euler' || k === 'axis_angle' || k === 'rotation_vector' || k === 'number') {
      out[k] = list(v, 4, f).map((c, j) => text(c, L.MAX_CELL_CHARS, `${f}.${j}`));
    } else if (k === 'choice') {
      out.choice = list(v, L.MAX_LIST, f).map((c, j) => text(c, L.MAX_CELL_CHARS, `${f}.${j}`));
    } else if (k === 'maps') {
      out.maps = list(v, L.MAX_LIST, f).map((c, j) => text(c, L.MAX_EXPRESSION_CHARS, `${f}.${j}`));
    } else if (k === 'matrix') {
      out.matrix = list(v, 3, f).map((row, r) => list(row, 3, `${f}.${r}`).map((c, j) => {
        if (typeof c !== 'number' || !Number.isFinite(c)) fail(ERR.BAD_FIELD, `${f}.${r}.${j}`, `${where(`${f}.${r}.${j}`)} must be a finite number`);
        return c;
      }));
    } else {
      fail(ERR.UNKNOWN_FIELD, f, `${where(f)} is not a field this lab knows`);
    }
  }
  return out;
}

// One record (throws Bad). `field` prefixes the paths ('' for a stored record).
function decodeRecordInner(rec, id, field, warnings) {
  const L = LIMITS;
  const p = (k) => (field ? `${field}.${k}` : k);
  if (!isObj(rec)) fail(ERR.BAD_FIELD, field, `${where(field)} is not an object`);
  checkKeys(rec, RECORD_KEYS, field);
  if (rec.schema !== SCHEMA) fail(ERR.SCHEMA, p('schema'), `${where(p('schema'))} is ${JSON.stringify(rec.schema) ?? 'missing'}; this lab reads schema ${SCHEMA}`);
  const ws = rec.worksheet;
  if (typeof ws !== 'string' || ws.length > L.MAX_ID_CHARS || !ID_RE.test(ws)) {
    fail(ERR.BAD_FIELD, p('worksheet'), `${where(p('worksheet'))} must be a worksheet id such as "composition" (lower-case letters, digits, dashes; at most ${L.MAX_ID_CHARS})`);
  }
  if (id !== undefined && ws !== id) fail(ERR.WRONG_WORKSHEET, p('worksheet'), `${where(p('worksheet'))} is “${ws}”, not “${id}”`);
  if (!Number.isInteger(rec.seed) || rec.seed < 1 || rec.seed > L.MAX_SEED) fail(ERR.BAD_FIELD, p('seed'), `${where(p('seed'))} must be a whole number from 1 to ${L.MAX_SEED}`);
  if (!isCount(rec.step, L.MAX_STEPS - 1)) fail(ERR.BAD_FIELD, p('step'), `${where(p('step'))} must be a whole number from 0 to ${L.MAX_STEPS - 1}`);
  const out = { schema: SCHEMA, worksheet: ws, seed: rec.seed, step: rec.step, steps: {} };
  if (rec.updated !== undefined) out.updated = text(rec.updated, L.MAX_TIME_CHARS, p('updated'));
  if (!isObj(rec.steps)) fail(ERR.BAD_FIELD, p('steps'), `${where(p('steps'))} must be an object`);
  const keys = Object.keys(rec.steps);
  if (keys.length > L.MAX_STEPS) fail(ERR.BAD_FIELD, p('steps'), `${where(p('steps'))} has ${keys.length} steps; this lab reads at most ${L.MAX_STEPS}`);
  for (const k of keys) {
    const f = p(`steps.${k}`);
    if (!/^\d{1,3}$/.test(k) || Number(k) >= L.MAX_STEPS) fail(ERR.BAD_FIELD, f, `steps key “${k}” is not a step index (0 to ${L.MAX_STEPS - 1})`);
    const s = rec.steps[k];
    if (!isObj(s)) fail(ERR.BAD_FIELD, f, `${where(f)} is not an object`);
    checkKeys(s, STEP_KEYS, f);
    const o = {};
    for (const c of ['attempts', 'hints']) {
      if (s[c] === undefined) continue;
      if (!isCount(s[c], L.MAX_COUNT)) fail(ERR.BAD_FIELD, `${f}.${c}`, `${where(`${f}.${c}`)} must be a whole number from 0 to ${L.MAX_COUNT}`);
      o[c] = s[c];
    }
    for (const b of ['correct', 'completed', 'solution']) {
      if (s[b] === undefined) continue;
      if (typeof s[b] !== 'boolean') fail(ERR.BAD_FIELD, `${f}.${b}`, `${where(`${f}.${b}`)} must be true or false`);
      o[b] = s[b];
    }
    if (s.seed !== undefined) {
      if (!Number.isInteger(s.seed) || s.seed < 1 || s.seed > L.MAX_SEED) fail(ERR.BAD_FIELD, `${f}.seed`, `${where(`${f}.seed`)} must be a whole number from 1 to ${L.MAX_SEED}`);
      o.seed = s.seed;
    }
    if (s.answer !== undefined) {
      try { o.answer = decodeAnswer(s.answer, `${f}.answer`); } catch (e) {
        if (!(e instanceof Bad)) throw e;
        o.correct = false;
        warnings.push({ code: e.error.code, field: e.error.field, step: Number(k),
          message: `The saved answer of step ${Number(k) + 1} was left out: ${e.error.message}.` });
      }
    }
    out.steps[String(Number(k))] = o;
  }
  return out;
}

function run(fn) {
  try { return fn(); } catch (e) {
    if (e instanceof Bad) return { ok: false, error: e.error };
    // a bug here must not take the page down: report it as a structured error
    return { ok: false, error: { code: ERR.BAD_FIELD, field: '', message: `could not be read (${e && e.name ? e.name : 'error'})` } };
  }
}

// A record (already parsed) for worksheet `id` (optional). { ok, value, warnings } | { ok: false, error }.
export function decodeRecord(rec, id) {
  return run(() => {
    const warnings = [];
    const value = decodeRecordInner(rec, id, '', warnings);
    return { ok: true, value, warnings };
  });
}

// A stored record's text (localStorage). Same result shape.
export function decodeStoredText(t, id) {
  return run(() => {
    if (typeof t !== 'string') fail(ERR.NOT_TEXT, '', 'is not text');
    if (t.length > LIMITS.MAX_RECORD_CHARS) fail(ERR.TOO_LARGE, '', `is ${t.length} characters long; this lab reads at most ${LIMITS.MAX_RECORD_CHARS}`);
    let rec;
    try { rec = JSON.parse(t); } catch (e) { fail(ERR.NOT_JSON, '', 'is damaged (not JSON)'); }
    const warnings = [];
    const value = decodeRecordInner(rec, id, '', warnings);
    return { ok: true, value, warnings };
  });
}

// A progress file's text. { ok: true, value: { worksheets: {id: record} }, warnings } | { ok: false, error }.
export function decodeImport(t) {
  return run(() => {
    if (typeof t !== 'string') fail(ERR.NOT_TEXT, '', 'This file is not a progress file: it is not text.');
    if (t.length > LIMITS.MAX_IMPORT_CHARS) {
      fail(ERR.TOO_LARGE, '', `This file is ${t.length} characters long; a progress file has at most ${LIMITS.MAX_IMPORT_CHARS}.`);
    }
    let doc;
    try { doc = JSON.parse(t); } catch (e) {
      fail(ERR.NOT_JSON, '', `This file is not a progress file: it is not valid JSON (${e && e.message ? e.message : 'parse error'}).`);
    }
    if (!isObj(doc) || doc.format !== FORMAT) fail(ERR.NOT_PROGRESS, 'format', `This file is not a transformlab progress file: "format" must be "${FORMAT}".`);
    if (doc.schema !== SCHEMA) fail(ERR.SCHEMA, 'schema', `This progress file has schema ${JSON.stringify(doc.schema) ?? 'missing'}; this lab reads schema ${SCHEMA}.`);
    try { checkKeys(doc, DOC_KEYS, ''); } catch (e) { e.error.message = `This progress file is damaged: ${e.error.message}.`; throw e; }
    if (doc.exported !== undefined) {
      try { text(doc.exported, LIMITS.MAX_TIME_CHARS, 'exported'); } catch (e) { e.error.message = `This progress file is damaged: ${e.error.message}.`; throw e; }
    }
    if (!isObj(doc.worksheets) || Object.keys(doc.worksheets).length === 0) {
      fail(ERR.EMPTY, 'worksheets', 'This progress file holds no worksheets ("worksheets" is empty or missing).');
    }
    const ids = Object.keys(doc.worksheets);
    if (ids.length > LIMITS.MAX_WORKSHEETS) {
      fail(ERR.TOO_LARGE, 'worksheets', `This progress file holds ${ids.length} worksheets; this lab reads at most ${LIMITS.MAX_WORKSHEETS}.`);
    }
    const worksheets = {};
    const warnings = [];
    for (const id of ids) {
      const shown = id.length > LIMITS.MAX_ID_CHARS ? `${id.slice(0, LIMITS.MAX_ID_CHARS)}…` : id;
      if (id.length > LIMITS.MAX_ID_CHARS || !ID_RE.test(id)) {
        fail(ERR.BAD_FIELD, 'worksheets', `This progress file is damaged: “${shown}” is not a worksheet id.`);
      }
      const w = [];
      try { worksheets[id] = decodeRecordInner(doc.worksheets[id], id, `worksheets.${id}`, w); } catch (e) {
        if (e instanceof Bad) e.error.message = `This progress file is damaged: the entry for “${id}”: ${e.error.message}.`;
        throw e;
      }
      const size = JSON.stringify(worksheets[id]).length;
      if (size > LIMITS.MAX_RECORD_CHARS) {
        fail(ERR.TOO_LARGE, `worksheets.${id}`, `This progress file is damaged: the entry for “${id}” is ${size} characters long; this lab keeps at most ${LIMITS.MAX_RECORD_CHARS} per worksheet.`);
      }
      for (const x of w) warnings.push(Object.assign(x, { worksheet: id, message: `${id}: ${x.message}` }));
    }
    return { ok: true, value: { worksheets }, warnings };
  });
}

// Fit a decoded record to a worksheet of `count` steps (pure; returns a new record and notes): step
// entries past the end are dropped and the current step is clamped, each with a note.
export function fitToWorksheet(rec, count) {
  const out = Object.assign({}, rec, { steps: {} });
  const notes = [];
  const n = Number.isInteger(count) && count > 0 ? count : 1;
  for (const [k, s] of Object.entries(rec.steps || {})) {
    if (Number(k) < n) out.steps[k] = s;
    else notes.push(`The saved progress names step ${Number(k) + 1}, but this worksheet has ${n} steps: that entry was left out.`);
  }
  if (!(rec.step < n)) {
    notes.push(`The saved progress was on step ${rec.step + 1}, but this worksheet has ${n} steps: showing step ${n}.`);
    out.step = n - 1;
  }
  return { value: out, notes };
}
