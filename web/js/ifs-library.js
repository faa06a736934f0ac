// ifs-library.js — the IFS library (worksheets/ifs/*.ifs, fetched with relative URLs and parsed by the
// core's .ifs reader) plus the entries the user imported this session (shared by the 2D and 3D pages).
//
//   await loadLibrary(core)   -> [{ name, dim, rows, source: 'library' | file name, warnings }]
//   addImported(entries, source)          imported entries (replacing same-named earlier imports)
//   allEntries(dim)                       library + imported entries of that dimension
//   findEntry(name, dim)                  by name: case-insensitive, ignoring spaces/_/-, or an alias
//   ifsLimits(core)                       the caps the core states (ifsLimits in bindings_ifs.cpp), read once
//   importSizeError(core, bytes, source)  null, or the message refusing an .ifs text of that many bytes
//   textBytes(text)                       the UTF-8 size of a string (what the core would be handed)
//   parseImport(core, task, text)         the core's reading of an .ifs text, off the page thread when a
//                                         worker is there (IfsTask): { ok, entries, … } or { cancelled }
// Every way text gets in (file picker, paste, drop; 2D and 3D) checks importSizeError before the text
// reaches the core: one limit, max_import_bytes, stated by the core.
import { fromCore } from './core-json.js';
import { fmtBytes } from './ifs/format.js';

export const LIBRARY_FILES = ['worksheets/ifs/classic.ifs', 'worksheets/ifs/classic3d.ifs'];

// Short deep-link names → names that may appear in the library.
const ALIASES = {
  fern: ['barnsleyfern', 'barnsley'], sierpinski: ['sierpinskitriangle', 'triangle', 'gasket'],
  dragon: ['heighwaydragon'], levy: ['levyc', 'levyccurve', 'lévyc'], koch: ['kochcurve'],
  carpet: ['sierpinskicarpet'], cantor: ['cantordust'], maple: ['mapleleaf', 'leaf'],
  spiral: ['spiral'], tetrahedron: ['sierpinskitetrahedron', 'tetra'], menger: ['mengersponge', 'sponge'],
  fern3d: ['3dfern', 'fern3d', 'barnsleyfern3d'],
};

let library = null;
const imported = [];

const norm = (s) => String(s).toLowerCase().normalize('NFD').replace(/[\u0300-\u036f]/g, '').replace(/[^a-z0-9]/g, '');

export async function loadLibrary(core) {
  if (library) return library;
  const out = [];
  for (const file of LIBRARY_FILES) {
    const res = await fetch(new URL(`../${file}`, import.meta.url));
    if (!res.ok) throw new Error(`the IFS library ${file} could not be loaded (HTTP ${res.status})`);
    const parsed = fromCore(core.ifsParse(await res.text()));
    if (!parsed.ok) throw new Error(`the IFS library ${file} does not parse: ${parsed.error}`);
    for (const e of parsed.entries) out.push({ ...e, source: 'library' });
  }
  library = out;
  return library;
}

export function addImported(entries, source) {
  for (const e of entries) {
    const i = imported.findIndex((x) => norm(x.name) === norm(e.name) && x.dim === e.dim);
    const item = { ...e, source };
    if (i >= 0) imported[i] = item; else imported.push(item);
  }
}

export function allEntries(dim) {
  return [...(library || []), ...imported].filter((e) => e.dim === dim);
}

// An entry by deep-link name: exact, then an alias, then (unless { prefix: false }) the start of
// exactly one entry name.
export function findEntry(name, dim, { prefix = true } = {}) {
  const list = allEntries(dim);
  const n = norm(name);
  let hit = list.find((e) => norm(e.name) === n);
  if (hit) return hit;
  const alias = ALIASES[n] || [];
  hit = list.find((e) => alias.includes(norm(e.name)));
  if (hit || !prefix) return hit || null;
  // a deep-link name that is the start of exactly one entry name ("sierp" → "sierpinski_triangle")
  const starts = list.filter((e) => norm(e.name).startsWith(n));
  return n.length >= 3 && starts.length === 1 ? starts[0] : null;
}

// Human names for the entry menu: "barnsley_fern" → "Barnsley fern".
export function displayName(name) {
  const s = String(name).replace(/[_-]+/g, ' ').trim();
  return s.charAt(0).toUpperCase() + s.slice(1);
}

let limits = null;
export function ifsLimits(core) {
  if (!limits) limits = fromCore(core.ifsLimits());
  return limits;
}

// UTF-8 bytes of a string without building the bytes (a surrogate pair is 4, other units 1..3).
export function textBytes(text) {
  let n = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x80) n += 1;
    else if (c < 0x800) n += 2;
    else if (c >= 0xd800 && c < 0xdc00 && i + 1 < text.length) { n += 4; i += 1; } else n += 3;
  }
  return n;
}

export function importSizeError(core, bytes, source) {
  const max = ifsLimits(core).max_import_bytes;
  if (bytes <= max) return null;
  return `“${source}” is ${fmtBytes(bytes)}: more than the ${fmtBytes(max)} an .ifs import may be, so it was not read. The previous IFS is kept.`;
}

export async function parseImport(core, task, text) {
  if (task && task.available) {
    const r = await task.run({ type: 'parse', text });
    if (!r.unavailable) return r.type === 'error' ? { ok: false, error: r.error } : r;
  }
  return fromCore(core.ifsParse(text));
}
