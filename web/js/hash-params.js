// hash-params.js — the one decoder of the page's URL hash (deep links). Pure: no DOM, no location;
// imported by app.js (which shows the problems in the route message), by figure modules for their
// defaults, and by the node property tests (tests/e2e/decoders.property.spec.mjs).
//
// decodeHash(hash) never throws. It returns
//   { ok: true, value: { view, name, params }, problems: [{ code, param, value, message }] }
//     view    'home' | 'figure' | 'worksheet'
//     name    the figure name (view 'figure') or the worksheet id as written (view 'worksheet'), else ''
//     params  [[key, value], …] to hand to the view (bad values are left out: the view uses its default)
//   every problem names the parameter, the value as given (shortened) and what is used instead; `code`
//   is one of HASH_ERR (callers branch on it, never on the message).
// Worksheet ids, step and seed numbers are checked by the player against the worksheet itself; IFS entry
// names by the IFS views against the library (both say what they show instead).

import { formatPoint } from './display.js';

export const HASH_LIMITS = Object.freeze({
  MAX_HASH_CHARS: 8000,     // a longer hash is not read at all: the home page is shown
  MAX_VALUE_CHARS: 1000,    // a longer parameter value is left out (the view's default is used)
  MAX_SHOWN_CHARS: 40,      // a value is quoted in a message up to this many characters
  POINT_MAX_ABS: 1000,      // compose's point=x,y: each coordinate within ±this
  CHAIN_MAX_FACTORS: 8,     // compose's chain=: at most this many factors (more: the link's chain is left out)
});

export const HASH_ERR = Object.freeze({
  TOO_LONG: 'too_long',
  UNKNOWN_FIGURE: 'unknown_figure',
  UNKNOWN_ROUTE: 'unknown_route',
  UNKNOWN_PARAM: 'unknown_param',
  REPEATED: 'repeated',
  BAD_VALUE: 'bad_value',
  NOT_TEXT: 'not_text',
});

// The figures and the parameters each reads (besides `fig`). A worksheet reads ws, step, seed.
export const FIGURE_PARAMS = Object.freeze({
  compose: ['first', 'then', 'point', 'chain'],
  invert: ['m'],
  classify: ['m', 'decomp'],
  ifs: ['entry'],
  ifs3d: ['entry'],
  frame: ['m', 'mark', 'hide'],
  interpret: ['seq', 'at', 'reading', 'blind'],
  linearity: ['m', 'p', 'q', 'a', 'mode'],
  reflect: ['across', 'angle', 'p'],
  vectors: ['a', 'at', 'b', 'bt', 'op', 'k'],
  solve: ['mode', 'from', 'to', 'mark'],
  rotate3d: ['order', 'e', 'q'],
  rodrigues: ['k', 'a', 'v'],
  slerp: ['from', 'to', 't', 'flip', 'order'],
  hierarchy: ['pose', 'preset', 'step', 'flat'],
  projection: ['d', 'pt'],
  vanishing: ['preset', 'yaw', 'pitch', 'zoom'],
  pipeline: ['stage', 'vertex', 'm', 'eye', 'target', 'up', 'fovy', 'near', 'far', 'w', 'h'],
  ffd: ['n', 'p'],
  camera: ['kind', 'eye', 'target', 'up', 'fovy', 'aspect', 'near', 'far', 'lrbt', 't'],
});
export const WORKSHEET_PARAMS = Object.freeze(['ws', 'step', 'seed']);
export const COMPOSE_DEFAULT_POINT = Object.freeze([1, 1]);
export const DECOMP_MODES = Object.freeze(['svd', 'polar', 'eigen']);
// #fig=vanishing's presets and bounds (yaw, pitch as the core's kVanishingMaxYaw/MaxPitch); one param -> { ok, value } | { ok, error }
export const VANISHING_PARAMS = Object.freeze({ preset: ['one', 'two', 'three'], yaw: [-180, 180], pitch: [-60, 60], zoom: [1, 8] });
export function decodeVanishingParam(k, v) {
  const r = VANISHING_PARAMS[k], x = r && /^[+-]?(\d+\.?\d*|\.\d+)$/.test(v) ? Number(v) : NaN;
  if (k === 'preset' ? r.includes(v) : !r || (x >= r[0] && x <= r[1])) return { ok: true, value: k === 'preset' || !r ? v : x + 0 };
  return { ok: false, error: { code: HASH_ERR.BAD_VALUE, message: k === 'preset' ? `is not one of ${r.join(', ')}` : `is not ${k === 'zoom' ? 'a zoom' : 'an angle in degrees'} from ${r[0]} to ${r[1]}` } };
}

export function shown(v) {
  const s = String(v);
  return s.length > HASH_LIMITS.MAX_SHOWN_CHARS ? `${s.slice(0, HASH_LIMITS.MAX_SHOWN_CHARS)}…` : s;
}

// "x,y" -> { ok: true, value: [x, y] } | { ok: false, error: { code, message } } (message without the
// parameter name: "is not a point …"). Coordinates are decimal numbers (1.5, -2, 1e2) within ±POINT_MAX_ABS.
export function decodePoint(text) {
  if (typeof text !== 'string') return { ok: false, error: { code: HASH_ERR.NOT_TEXT, message: 'is not text' } };
  const m = /^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*,\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*$/.exec(text);
  const lim = HASH_LIMITS.POINT_MAX_ABS;
  if (!m) return { ok: false, error: { code: HASH_ERR.BAD_VALUE, message: 'is not a point: write two numbers separated by a comma, e.g. point=1,2' } };
  const p = [Number(m[1]), Number(m[2])];
  if (!p.every((x) => Number.isFinite(x) && Math.abs(x) <= lim)) {
    return { ok: false, error: { code: HASH_ERR.BAD_VALUE, message: `is outside the plane the figure shows: each coordinate must be between −${lim} and ${lim}` } };
  }
  return { ok: true, value: p.map((x) => (x === 0 ? 0 : x)) };  // no -0
}

// "x,y,z" (n numbers separated by commas, each decimal and within ±maxAbs) -> { ok: true, value: [..] } |
// { ok: false, error } (the text without the parameter name: "is not 3 numbers …"); #fig=camera's eye, target,
// up, lrbt and its single numbers (n = 1). The core checks what they mean (near > 0, up not along the view …).
export function decodeNumberList(text, n, maxAbs) {
  if (typeof text !== 'string') return { ok: false, error: 'is not text' };
  const parts = text.split(',');
  const re = /^\s*[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\s*$/;
  if (parts.length !== n || !parts.every((p) => re.test(p))) {
    return { ok: false, error: n === 1 ? 'is not a number' : `is not ${n} numbers separated by commas` };
  }
  const v = parts.map(Number);
  if (!v.every((x) => Number.isFinite(x) && Math.abs(x) <= maxAbs)) return { ok: false, error: `has a number outside −${maxAbs}…${maxAbs}` };
  return { ok: true, value: v.map((x) => (x === 0 ? 0 : x)) };
}

// chain=F1;F2;…: the factors as written (leftmost first), split at semicolons outside brackets (a matrix
// literal is one factor); each factor is checked by the core when shown -> { ok, value } | { ok, error }.
export function decodeChain(text) {
  const out = [''];
  let depth = 0;
  for (const ch of String(text)) {
    depth += (ch === '(' || ch === '[') - (ch === ')' || ch === ']');
    if (depth < 0) break;
    if (ch === ';' && !depth) out.push(''); else out[out.length - 1] += ch;
  }
  const n = out.length, max = HASH_LIMITS.CHAIN_MAX_FACTORS, empty = out.findIndex((f) => !f.trim()) + 1;
  const message = depth ? 'has unbalanced brackets' : empty ? `has no factor at position ${empty} (write R(45);T(1,0))`
    : n > max ? `has ${n} factors, more than ${max}` : '';
  return message ? { ok: false, error: { code: HASH_ERR.BAD_VALUE, message } } : { ok: true, value: out.map((f) => f.trim()) };
}

function splitPairs(raw) {
  // URLSearchParams never throws on a string (bad % escapes are kept as they are)
  return [...new URLSearchParams(raw)];
}

export function decodeHash(hash) {
  const problems = [];
  const home = () => ({ ok: true, value: { view: 'home', name: '', params: [] }, problems });
  try {
    if (typeof hash !== 'string') {
      problems.push({ code: HASH_ERR.NOT_TEXT, param: '', value: '', message: 'The link could not be read. Showing the home page.' });
      return home();
    }
    const raw = hash.replace(/^#/, '');
    if (raw.length > HASH_LIMITS.MAX_HASH_CHARS) {
      problems.push({ code: HASH_ERR.TOO_LONG, param: '', value: shown(raw),
        message: `The link is ${raw.length} characters long; this lab reads links of at most ${HASH_LIMITS.MAX_HASH_CHARS}. Showing the home page.` });
      return home();
    }
    const pairs = splitPairs(raw);
    if (pairs.length === 0) return home();
    const first = new Map();
    for (const [k, v] of pairs) {
      if (first.has(k)) {
        problems.push({ code: HASH_ERR.REPEATED, param: k, value: shown(v),
          message: `The link gives “${shown(k)}” more than once: the first, ${shown(k)}=${shown(first.get(k))}, is used.` });
      } else first.set(k, v);
    }
    let view;
    let name;
    let known;
    if (first.has('fig')) {
      name = first.get('fig');
      if (!Object.prototype.hasOwnProperty.call(FIGURE_PARAMS, name)) {
        problems.push({ code: HASH_ERR.UNKNOWN_FIGURE, param: 'fig', value: shown(name),
          message: `There is no figure called “${shown(name)}”. Known figures: ${Object.keys(FIGURE_PARAMS).join(', ')}. Showing the home page.` });
        return home();
      }
      view = 'figure';
      known = new Set(['fig', ...FIGURE_PARAMS[name]]);
    } else if (first.has('ws')) {
      view = 'worksheet';
      name = first.get('ws');
      known = new Set(WORKSHEET_PARAMS);
    } else {
      problems.push({ code: HASH_ERR.UNKNOWN_ROUTE, param: '', value: shown(raw),
        message: `The link “#${shown(raw)}” names nothing known: use #fig=<figure> or #ws=<worksheet>. Showing the home page.` });
      return home();
    }
    const params = [];
    for (const [k, v] of first) {
      if (!known.has(k)) {
        problems.push({ code: HASH_ERR.UNKNOWN_PARAM, param: k, value: shown(v),
          message: `The link's “${shown(k)}” is not a setting of this ${view === 'figure' ? 'figure' : 'worksheet'} (it reads ${[...known].join(', ')}); it was ignored.` });
        continue;
      }
      if (v.length > HASH_LIMITS.MAX_VALUE_CHARS) {
        problems.push({ code: HASH_ERR.TOO_LONG, param: k, value: shown(v),
          message: `The link's ${k}= is ${v.length} characters long; this lab reads at most ${HASH_LIMITS.MAX_VALUE_CHARS}, so it was ignored and the default is used.` });
        continue;
      }
      if (view === 'figure' && name === 'compose' && k === 'point') {
        const p = decodePoint(v);
        if (!p.ok) {
          problems.push({ code: p.error.code, param: k, value: shown(v),
            message: `The link's point=${shown(v)} ${p.error.message}; the point ${formatPoint({ x: COMPOSE_DEFAULT_POINT[0], y: COMPOSE_DEFAULT_POINT[1] })} is used instead.` });
          continue;
        }
      }
      const check = k === 'chain' ? decodeChain(v).error
        : k === 'decomp' && !DECOMP_MODES.includes(v) && { code: HASH_ERR.BAD_VALUE, message: `is not one of ${DECOMP_MODES}` }
        || (name === 'vanishing' && view === 'figure' && decodeVanishingParam(k, v).error);
      if (check) {
        problems.push({ code: check.code, param: k, value: shown(v), message: `The link's ${k}=${shown(v)} ${check.message}; it was ignored.` });
        continue;
      }
      params.push([k, v]);
    }
    return { ok: true, value: { view, name, params }, problems };
  } catch (e) {
    // a bug here must not take the page down
    problems.push({ code: HASH_ERR.NOT_TEXT, param: '', value: '', message: 'The link could not be read. Showing the home page.' });
    return home();
  }
}
