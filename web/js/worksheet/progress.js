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
//   "worksheets": { "<id>": <record above> } }. Import validates everything before writing anything
//   (progress-decode.js: types, sizes and known keys, with its LIMITS); every save is checked.
//
// Storage may be unavailable (private mode, quota, sandboxed iframe): every call then falls back to
// an in-memory copy and `storageProblem()` says why, so the page can tell the student.

import { SCHEMA, FORMAT, decodeStoredText, decodeImport, ERR } from './progress-decode.js';

export { SCHEMA, FORMAT };
const PREFIX = 'transformlab.progress.';
// Stored progress that could not be read is moved here (same id) and kept until the student downloads
// or discards it (never under PREFIX, so storedIds() and export do not see it).
const UNREADABLE_PREFIX = 'transformlab.unreadable.';
const memory = new Map();  // fallback when localStorage throws
const held = new Set();    // ids whose unreadable data could not be copied: saves go to memory only
let problem = '';

function storage() {
  try {
    const s = window.localStorage;
    const probe = PREFIX + '__probe';
    s.setItem(probe, '1');
    s.removeItem(probe);
    return s;
  } catch (e) {
    // full: still readable, and every save says when it fails
    if (isQuota(e)) { try { return window.localStorage; } catch (e2) { /* fall through */ } }
    problem = isQuota(e)
      ? 'This browser\'s storage for the lab is full: progress lasts until the page is closed (export it to keep it).'
      : `Progress cannot be saved in this browser (${e && e.name ? e.name : 'no storage'}); it lasts until the page is closed.`;
    return null;
  }
}

// A storage quota error, by name or legacy code (never by its message).
export function isQuota(e) {
  return !!e && (e.name === 'QuotaExceededError' || e.name === 'NS_ERROR_DOM_QUOTA_REACHED' || e.code === 22 || e.code === 1014);
}

// Why progress is not persistent ('' when it is).
export function storageProblem() { problem = ''; storage(); return problem; }

// A fresh record for worksheet `id` on variant `seed`.
export function emptyProgress(id, seed = 1) {
  return { schema: SCHEMA, worksheet: id, seed, step: 0, updated: new Date().toISOString(), steps: {} };
}

// Keep `text` (stored progress that cannot be read) under the unreadable key. Returns true when it is
// safe (copied, or a copy is there already).
function keepUnreadable(s, id, text) {
  try {
    if (s.getItem(UNREADABLE_PREFIX + id) === null) s.setItem(UNREADABLE_PREFIX + id, text);
    return true;
  } catch (e) { return false; }
}

// The stored record of worksheet `id`, or null when there is none or it cannot be read. Problems are
// reported through `onProblem(message, { unreadable })` (never thrown): a record that cannot be read is
// kept (see unreadableData) and `unreadable` is true; a saved answer that cannot be shown is left out
// of the returned record with a message naming the step.
export function loadProgress(id, onProblem = () => {}) {
  const s = storage();
  // what could not be saved (memory) is newer than what is stored
  let text = memory.has(id) ? memory.get(id) : null;
  if (text === null && s) { try { text = s.getItem(PREFIX + id); } catch (e) { text = null; } }
  if (text === null) return null;
  const res = decodeStoredText(text, id);
  if (!res.ok) {
    let kept = false;
    if (s) {
      kept = keepUnreadable(s, id, text);
      if (!kept) held.add(id);
    }
    const why = res.error.code === ERR.NOT_JSON ? 'is damaged (not JSON)' : res.error.message;
    onProblem(`The saved progress of “${id}” ${why}, so it is not used. It is kept until you download or discard it${kept ? '' : ' (the browser\'s storage is full: nothing new is saved for this worksheet until then)'}.`,
      { unreadable: true });
    return null;
  }
  for (const w of res.warnings) onProblem(w.message, { unreadable: false });
  return res.value;
}

// The kept text of worksheet `id`'s unreadable progress, or null.
export function unreadableData(id) {
  const s = storage();
  if (!s) return null;
  try {
    const t = s.getItem(UNREADABLE_PREFIX + id);
    if (t !== null) return t;
    return held.has(id) ? s.getItem(PREFIX + id) : null;
  } catch (e) { return null; }
}

// Forget the unreadable progress of `id` (the student chose to discard it).
export function discardUnreadable(id) {
  const s = storage();
  held.delete(id);
  if (s) { try { s.removeItem(UNREADABLE_PREFIX + id); } catch (e) { /* nothing kept */ } }
}

// Save the record (stamps `updated`). Returns '' or a message when it could not be saved.
export function saveProgress(rec) {
  rec.updated = new Date().toISOString();
  const text = JSON.stringify(rec);
  const s = storage();
  if (!s) { memory.set(rec.worksheet, text); return problem; }
  if (held.has(rec.worksheet)) {
    memory.set(rec.worksheet, text);
    return `Progress on “${rec.worksheet}” is not saved: the unreadable saved data is kept until you download or discard it.`;
  }
  try { s.setItem(PREFIX + rec.worksheet, text); memory.delete(rec.worksheet); return ''; } catch (e) {
    memory.set(rec.worksheet, text);
    return isQuota(e)
      ? `Progress on “${rec.worksheet}” could not be saved: this browser's storage for the lab is full. It lasts until the page is closed; export it to keep it.`
      : `Progress on “${rec.worksheet}” could not be saved (${e && e.name ? e.name : 'storage error'}); it lasts until the page is closed.`;
  }
}

// Forget the progress of worksheet `id`.
export function clearProgress(id) {
  memory.delete(id);
  const s = storage();
  if (s && !held.has(id)) { try { s.removeItem(PREFIX + id); } catch (e) { /* nothing stored */ } }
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

// Parse and validate an export file's text (progress-decode.js). Returns { ok: true, worksheets: {id: rec},
// warnings: [message] } or { ok: false, message, code, field }; nothing is written either way.
export function parseImport(text) {
  const res = decodeImport(text);
  if (!res.ok) return { ok: false, message: res.error.message, code: res.error.code, field: res.error.field };
  return { ok: true, worksheets: res.value.worksheets, warnings: res.warnings.map((w) => w.message) };
}

// Write validated imported records (from parseImport). Returns { saved: [ids], failed: [{ id, message }] }.
export function applyImport(worksheets) {
  const saved = [];
  const failed = [];
  for (const [id, rec] of Object.entries(worksheets)) {
    const copy = JSON.parse(JSON.stringify(rec));
    const msg = saveProgress(copy);
    if (msg) failed.push({ id, message: msg }); else saved.push(id);
  }
  return { saved, failed };
}

// Offer `doc` as a downloaded JSON file (an <a download> with a blob: URL; allowed by the CSP).
export function downloadJson(doc, filename) { downloadText(JSON.stringify(doc, null, 2) + '\n', filename); }

// Offer `text` as a downloaded file (as it is: the unreadable data is given back unchanged).
export function downloadText(text, filename) {
  const blob = new Blob([text], { type: 'application/json' });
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
