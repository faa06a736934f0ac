// display.js — numbers, points and matrices as people read them on the page (labels, MathML entries,
// matrix cells, worked solutions). Pure functions, no DOM; every figure and the worksheets use them.
//
// Section index
//   1. Rules (what every function here promises)
//   2. formatNumber: the one formatter, by decimals or by significant digits
//   3. Named uses: matrix entries, plot coordinates, points, solution values, matrix cells
//   4. Matrices: entries as a grid of strings
//
// ---- 1. Rules --------------------------------------------------------------------------------------
// * Never "NaN" or "Infinity": a value that is not a finite number shows as a word ("undefined" for
//   NaN or a non-number, "too large" for ±Infinity). Callers should not pass such values at all; the
//   word is there so a slip reads as a plain statement instead of a JavaScript error token.
// * -0 shows as 0 (also when rounding makes it -0, e.g. -0.0001 at 2 decimals).
// * A value within `snap` of a whole number shows as that whole number (floating residue such as
//   2.0000000000004 reads 2).
// * Each use keeps the digits it always had (a parameter), so a figure looks the same as before.

export const NOT_A_NUMBER = 'undefined';
export const TOO_LARGE = 'too large';

// ---- 2. formatNumber --------------------------------------------------------------------------------
// formatNumber(x, { decimals, significant, snap = 1e-12, scientific = true })
//   decimals    at most this many decimals, trailing zeros trimmed (default 4)
//   significant instead of decimals: this many significant digits (shortest spelling of the rounded value)
//   snap        whole numbers within this distance show exactly (|x| < 1e15)
//   scientific  with `decimals`: very large (>= 1e6) or very small (< 10^-decimals, not 0) values show
//               in exponent form with `decimals` significant digits, instead of being rounded to 0
export function formatNumber(x, { decimals = 4, significant, snap = 1e-12, scientific = true } = {}) {
  if (typeof x !== 'number' || Number.isNaN(x)) return NOT_A_NUMBER;
  if (!Number.isFinite(x)) return TOO_LARGE;
  const r = Math.round(x);
  if (Math.abs(x - r) < snap && Math.abs(x) < 1e15) return String(r === 0 ? 0 : r);
  let s;
  if (significant !== undefined) {
    s = String(Number(x.toPrecision(Math.max(1, Math.min(21, significant)))));
  } else {
    const d = Math.max(0, Math.min(20, decimals));
    if (scientific && (Math.abs(x) >= 1e6 || Math.abs(x) < Math.pow(10, -d))) {
      s = x.toPrecision(Math.max(1, d)).replace(/\.?0+e/, 'e');
    } else {
      s = x.toFixed(d);
      if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
    }
  }
  return /^-0(\.0*)?$/.test(s) ? '0' : s;
}

// ---- 3. Named uses ------------------------------------------------------------------------------------
// A matrix entry (MathML matrices): up to `digits` decimals, exponent form when huge or tiny.
export const formatEntry = (x, digits = 4) => formatNumber(x, { decimals: digits });

// A coordinate in a figure's labels and mapping lines: up to `digits` decimals (2), no exponent form.
export const formatCoordinate = (x, digits = 2) => formatNumber(x, { decimals: digits, snap: 1e-9, scientific: false });

// A point {x, y} or one at infinity {atInfinity, dx, dy} (core.applyPoint's answer), as "(x, y)".
export function formatPoint(p, digits = 2) {
  if (!p) return NOT_A_NUMBER;
  const c = (v) => formatCoordinate(v, digits);
  return p.atInfinity ? `∞ (direction ${c(p.dx)}, ${c(p.dy)})` : `(${c(p.x)}, ${c(p.y)})`;
}

// A value in a worked solution (vectors of the point computation): 6 significant digits.
export const formatValue = (x, significant = 6) => formatNumber(x, { significant });

// A value written into a matrix cell for the student to read and edit: the same spelling as the
// matrices beside it (formatEntry: up to 4 decimals, exponent form when huge or tiny), so a cell and the
// MathML matrix of the same value always read the same (the editor keeps the exact value until the cell
// is edited; its tooltip shows all digits). `exact` (the core's shortest spelling) is no longer needed.
export function formatCell(x, exact = '', { digits = 4 } = {}) {   // eslint-disable-line no-unused-vars
  if (typeof x !== 'number' || !Number.isFinite(x)) return formatNumber(x);
  return formatEntry(Object.is(x, -0) ? 0 : x, digits);
}

// ---- 4. Matrices --------------------------------------------------------------------------------------
// rows: an array of row arrays, or a flat list (n*n, or `size` per row). Returns rows of strings.
export function matrixRows(rows, size) {
  if (Array.isArray(rows) && rows.length && Array.isArray(rows[0])) return rows;
  const flat = Array.isArray(rows) || ArrayBuffer.isView(rows) ? Array.from(rows) : [];
  const n = size || Math.max(1, Math.round(Math.sqrt(flat.length)));
  const out = [];
  for (let r = 0; r < flat.length / n; r++) out.push(flat.slice(r * n, r * n + n));
  return out;
}

export function formatMatrix(rows, { digits = 4, size } = {}) {
  return matrixRows(rows, size).map((row) => row.map((x) => formatEntry(x, digits)));
}
