// progress.js — a student's progress on the worksheets, kept in localStorage.
//
// One localStorage key per worksheet: "transformlab.progress.<id>", holding (schema 1):
//   { "schema": 1, "worksheet": "composition", "seed": 1, "step": 0, "updated": "<ISO time>",
//     "steps": { "<step index>": { "answer": <form-specific>, "attempts": 2, "correct": true,
//                                  "completed": true, "seed": 1, "hints": 1, "solution": false } } }
//   seed       the variant the student works on (1 = the lecture's numbers)
//   step       the step last shown (0-based)
//   answer     what the student typed/chose (kept so a reload shows it again), for `seed`
//   attempts   wrong + right checks for `seed`; correct: the last check was right for `seed`
//   completed  the step was solved at least once (in any variant): the ✓ in the step list
//   hints      how many hints are revealed; solution: the worked solution was revealed
// Export/import: a JSON file { "format": "transformlab-progress", "schema": 1, "exported": ISO,
//   "worksheets": { "<id>": <record above> } }. Import validates everything before writing anything.
//
// Storage may be unavailable (private mode, quota, sandboxed iframe): every call then falls back to
// an in-memory copy and `storageProblem()` says why, so the page can tell the student.

export const SCHEMA = 1;
export const FORMAT = 'transformlab-progress';
const PREFIX = 'transformlab.progress.';
const memory = new Map();  // fallback when localStorage throws
let problem = '';

function storage() {
  try {
    const s = window.localStorage;
    const probe = PREFIX + '__probe';
    s.setItem(probe, '1');
    s.removeItem(probe);
    return s;
  } catch (e) {
    problem = `Progress cannot be saved in this browser (${e && e.name ? e.name : e}); it lasts until the page is closed.`;
    return null;
  }
}

// Why progress is not persistent ('' when it is).
export function storageProblem() { storage(); return problem; }

// A fresh record for worksheet `id` on variant `seed`.
export function emptyProgress(id, seed = 1) {
  return { schema: SCHEMA, worksheet: id, seed, step: 0, updated: new Date().toISOString(), steps: {} };
}

const isInt = (v) => Number.isInteger(v);
const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

// Check a record read from storage or a file. Returns '' when valid, else a message naming the field.
export function validateRecord(rec, id) {
  if (!isObj(rec)) return 'is not an object';
  if (rec.schema !== SCHEMA) return `has schema ${JSON.stringify(rec.schema)}, this lab reads schema ${SCHEMA}`;
  if (typeof rec.worksheet !== 'string' || !/^[a-z0-9-]+$/.test(rec.worksheet)) return '"worksheet" must be a worksheet id such as "composition"';
  if (id !== undefined && rec.worksheet !== id) return `is for worksheet "${rec.worksheet}", not "${id}"`;
  if (!isInt(rec.seed) || rec.seed < 1) return '"seed" must be a whole number ≥ 1';
  if (!isInt(rec.step) || rec.step < 0) return '"step" must be a whole number ≥ 0';
  if (!isObj(rec.steps)) return '"steps" must be an object';
  for (const [k, s] of Object.entries(rec.steps)) {
    if (!/^\d+$/.test(k)) return `steps key "${k}" is not a step index`;
    if (!isObj(s)) return `steps["${k}"] is not an object`;
    if (s.attempts !== undefined && (!isInt(s.attempts) || s.attempts < 0)) return `steps["${k}"].attempts must be a whole number ≥ 0`;
    if (s.hints !== undefined && (!isInt(s.hints) || s.hints < 0)) return `steps["${k}"].hints must be a whole number ≥ 0`;
    for (const b of ['correct', 'completed', 'solution']) {
      if (s[b] !== undefined && typeof s[b] !== 'boolean') return `steps["${k}"].${b} must be true or false`;
    }
    if (s.seed !== undefined && (!isInt(s.seed) || s.seed < 1)) return `steps["${k}"].seed must be a whole number ≥ 1`;
  }
  return '';
}

// The stored record of worksheet `id`, or null when there is none. A damaged record is reported
// through `onProblem(message)` and ignored (never thrown).
export function loadProgress(id, onProblem = () => {}) {
  const s = storage();
  let text = null;
  if (s) { try { text = s.getItem(PREFIX + id); } catch (e) { text = null; } }
  else text = memory.get(id) || null;
  if (text === null) return null;
  let rec;
  try { rec = JSON.parse(text); } catch (e) { onProblem(`The saved progress of “${id}” is damaged (not JSON) and was ignored.`); return null; }
  const why = validateRecord(rec, id);
  if (why) { onProblem(`The saved progress of “${id}” ${why}; it was ignored.`); return null; }
  return rec;
}

// Save the record (stamps `updated`). Returns '' or a message when it could not be saved.
export function saveProgress(rec) {
  rec.updated = new Date().toISOString();
  const text = JSON.stringify(rec);
  const s = storage();
  if (!s) { memory.set(rec.worksheet, text); return problem; }
  try { s.setItem(PREFIX + rec.worksheet, text); return ''; }
  catch (e) { memory.set(rec.worksheet, text); return `Progress could not be saved (${e.name || e}).`; }
}

// Forget the progress of worksheet `id`.
export function clearProgress(id) {
  memory.delete(id);
  const s = storage();
  if (s) { try { s.removeItem(PREFIX + id); } catch (e) { /* nothing stored */ } }
}

// Ids of every worksheet with stored progress.
export function storedIds() {
  const ids = new Set(memory.keys());
  const s = storage();
  if (s) {
    for (let i = 0; i < s.length; i++) {
      const k = s.key(i);
      if (k && k.startsWith(PREFIX) && !k.endsWith('__probe')) ids.add(k.slice(PREFIX.length));
    }
  }
  return [...ids].sort();
}

// The export document for the given ids (default: all stored worksheets).
export function exportDocument(ids = storedIds()) {
  const worksheets = {};
  for (const id of ids) {
    const rec = loadProgress(id);
    if (rec) worksheets[id] = rec;
  }
  return { format: FORMAT, schema: SCHEMA, exported: new Date().toISOString(), worksheets };
}

// Parse and validate an export file's text. Returns { ok: true, worksheets: {id: rec} } or
// { ok: false, message } naming the problem; nothing is written either way.
export function parseImport(text) {
  let doc;
  try { doc = JSON.parse(text); } catch (e) {
    return { ok: false, message: `This file is not a progress file: it is not valid JSON (${e.message}).` };
  }
  if (!isObj(doc) || doc.format !== FORMAT) {
    return { ok: false, message: `This file is not a transformlab progress file: "format" must be "${FORMAT}".` };
  }
  if (doc.schema !== SCHEMA) {
    return { ok: false, message: `This progress file has schema ${JSON.stringify(doc.schema)}; this lab reads schema ${SCHEMA}.` };
  }
  if (!isObj(doc.worksheets) || Object.keys(doc.worksheets).length === 0) {
    return { ok: false, message: 'This progress file holds no worksheets ("worksheets" is empty or missing).' };
  }
  for (const [id, rec] of Object.entries(doc.worksheets)) {
    const why = validateRecord(rec, id);
    if (why) return { ok: false, message: `This progress file is damaged: the entry for “${id}” ${why}.` };
  }
  return { ok: true, worksheets: doc.worksheets };
}

// Write validated imported records (from parseImport). Returns the ids written.
export function applyImport(worksheets) {
  const ids = [];
  for (const [id, rec] of Object.entries(worksheets)) {
    const copy = JSON.parse(JSON.stringify(rec));
    saveProgress(copy);
    ids.push(id);
  }
  return ids;
}

// Offer `doc` as a downloaded JSON file (an <a download> with a blob: URL; allowed by the CSP).
export function downloadJson(doc, filename) {
  const blob = new Blob([JSON.stringify(doc, null, 2) + '\n'], { type: 'application/json' });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.hidden = true;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}
