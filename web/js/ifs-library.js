// ifs-library.js — the IFS library (worksheets/ifs/*.ifs, fetched with relative URLs and parsed by the
// core's .ifs reader) plus the entries the user imported this session (shared by the 2D and 3D pages).
//
//   await loadLibrary(core)   -> [{ name, dim, rows, source: 'library' | file name, warnings }]
//   addImported(entries, source)          imported entries (replacing same-named earlier imports)
//   allEntries(dim)                       library + imported entries of that dimension
//   findEntry(name, dim)                  by name: case-insensitive, ignoring spaces/_/-, or an alias
import { fromCore } from './core-json.js';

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
