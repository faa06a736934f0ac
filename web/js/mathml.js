// mathml.js — matrices as MathML strings (browsers render MathML Core natively; no library, CSP-safe).
//
// API
//   matrixToMathML(rows, { label, digits = 4, display = 'block', size })  -> '<math …>…</math>'
//       rows   : 9 numbers rows first (or 16 for 4x4, or any n*n; pass `size` for non-square lengths)
//                or an array of row arrays [[a,b,c],[d,e,f],[g,h,i]].
//       label  : optional left-hand side, e.g. 'T·S', 'M⁻¹', 'S': letters become <mi>, '·' '=' '×' <mo>,
//                a trailing '⁻¹' becomes <msup>, digits after a letter (M1) become a subscript.
//       digits : decimals shown (trailing zeros trimmed, -0 shown as 0; integers exact).
//   formatEntry(x, digits = 4)                           -> the string used for one entry (display.js)
//   labelToMathML(label)                                 -> the inner MathML of a label (no <math>)
//   pointToMathML([x, y], { label, digits })             -> '(x, y)' as <math>
//   escapeXml(text)                                      -> text safe inside markup
// Every function returns a string for innerHTML; numbers are formatted by display.js (never NaN).
import { formatEntry, matrixRows } from './display.js';

export { formatEntry };

export function escapeXml(text) {
  return String(text).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}

function mn(x, digits) {
  const s = formatEntry(x, digits);
  // a leading minus as an operator reads better ("−2" with a real minus sign)
  if (s.startsWith('-')) return `<mrow><mo form="prefix">−</mo><mn>${escapeXml(s.slice(1))}</mn></mrow>`;
  return `<mn>${escapeXml(s)}</mn>`;
}

// 'T·S' -> <mi>T</mi><mo>·</mo><mi>S</mi>; 'M⁻¹' -> <msup><mi>M</mi><mrow><mo>−</mo><mn>1</mn></mrow></msup>
export function labelToMathML(label) {
  if (!label) return '';
  const out = [];
  const text = String(label);
  let i = 0;
  while (i < text.length) {
    const ch = text[i];
    if (/\s/.test(ch)) { i++; continue; }
    if (/[A-Za-zα-ωΑ-Ω]/.test(ch)) {
      let base = `<mi>${escapeXml(ch)}</mi>`;
      i++;
      let sub = '';
      while (i < text.length && /[0-9₀-₉]/.test(text[i])) { sub += text[i]; i++; }
      if (sub) base = `<msub>${base}<mn>${escapeXml(sub.replace(/[₀-₉]/g, (d) => String(d.charCodeAt(0) - 0x2080)))}</mn></msub>`;
      if (text.startsWith('⁻¹', i)) { base = `<msup>${base}<mrow><mo>−</mo><mn>1</mn></mrow></msup>`; i += 2; }
      out.push(base);
      continue;
    }
    if (/[0-9.]/.test(ch)) {
      let num = '';
      while (i < text.length && /[0-9.]/.test(text[i])) { num += text[i]; i++; }
      out.push(`<mn>${escapeXml(num)}</mn>`);
      continue;
    }
    out.push(`<mo>${escapeXml(ch)}</mo>`);
    i++;
  }
  return out.join('');
}

// The matrix in brackets, with an optional "label =" in front.
export function matrixToMathML(rows, { label = '', digits = 4, display = 'block', size } = {}) {
  const grid = matrixRows(rows, size);
  const body = grid.map((row) => `<mtr>${row.map((x) => `<mtd>${mn(x, digits)}</mtd>`).join('')}</mtr>`).join('');
  const matrix = `<mrow><mo>[</mo><mtable>${body}</mtable><mo>]</mo></mrow>`;
  const lhs = label ? `${labelToMathML(label)}<mo>=</mo>` : '';
  return `<math display="${display}"><mrow>${lhs}${matrix}</mrow></math>`;
}

// (x, y) with an optional label, inline.
export function pointToMathML([x, y], { label = '', digits = 4 } = {}) {
  const lhs = label ? `${labelToMathML(label)}<mo>=</mo>` : '';
  return `<math display="inline"><mrow>${lhs}<mo>(</mo>${mn(x, digits)}<mo>,</mo>${mn(y, digits)}<mo>)</mo></mrow></math>`;
}
