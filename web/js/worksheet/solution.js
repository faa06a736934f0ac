// solution.js — the worked solution of a step (wsSolution's answer): the answer matrix, the
// explanation, each product entry by entry, the equations of a solve step, the point computation.
//
// Section index
//   1. renderSolution(box, res)
//   2. matrixInner(): a matrix's MathML without its <math> wrapper (to build equations)
import { h, vh, renderSegments } from './dom.js';
import { matrixToMathML, pointToMathML as point2ToMathML, escapeXml } from '../mathml.js';
import { formatValue } from '../display.js';

// ---- 1. The worked solution ----------------------------------------------------------------------------
// The worked solution: answer matrix, explanation, each product entry by entry, the point computation.
// space '3d': a point has three coordinates (and w when homogeneous)
export function renderSolution(box, res, { space = '2d' } = {}) {
  const ans = res.answer || {};
  if (ans.mathml || ans.matrix) {
    const p = h('div', { class: 'ws-sol-answer' });
    p.innerHTML = ans.mathml || matrixToMathML(ans.matrix, {});
    box.append(p);
  }
  if (ans.expression) box.append(h('p', {}, 'As an expression: ', h('code', { text: ans.expression })));
  if (ans.point) box.append(h('p', {}, 'The image point: ', h('span', { class: 'ws-math', html: space === '3d' ? pointToMathML(ans.point, {}) : point2ToMathML(ans.point, {}) })));
  // the rotation answers of a 3D sheet (quaternion scalar first, Euler angles in the step's order, axis-angle)
  if (Array.isArray(ans.quaternion)) box.append(h('p', {}, 'The unit quaternion (w, x, y, z), scalar first: ', h('span', { class: 'ws-math', html: pointToMathML(ans.quaternion, { label: 'q' }) }), ' (or −q: the same rotation)'));
  if (Array.isArray(ans.euler)) box.append(h('p', {}, `The angles (a, b, c) in degrees${ans.order ? `, order ${ans.order}` : ''}: `, h('span', { class: 'ws-math', html: pointToMathML(ans.euler, {}) })));
  if (Array.isArray(ans.second)) box.append(h('p', {}, 'Another triple of the same matrix: ', h('span', { class: 'ws-math', html: pointToMathML(ans.second, {}) })));
  if (Array.isArray(ans.axis)) box.append(h('p', {}, 'The axis: ', h('span', { class: 'ws-math', html: pointToMathML(ans.axis, { label: 'k' }) }), ans.angle !== undefined ? `, the angle: ${formatValue(ans.angle)}°` : ''));
  else if (typeof ans.angle === 'number') box.append(h('p', { text: `The angle: ${formatValue(ans.angle)}°` }));
  if (Array.isArray(ans.rotation_vector)) box.append(h('p', {}, 'The rotation vector θ k (degrees): ', h('span', { class: 'ws-math', html: pointToMathML(ans.rotation_vector, {}) })));
  if (typeof ans.number === 'number') box.append(h('p', { text: `The answer: ${formatValue(ans.number)}` }));
  if (ans.choice) box.append(h('p', { text: `The right answer${ans.choice.length > 1 ? 's' : ''}: ${(ans.labels || ans.choice).join(', ')}` }));
  if (ans.maps) { const ul = h('ul'); ans.maps.forEach((m) => ul.append(h('li', {}, h('code', { text: typeof m === 'string' ? m : JSON.stringify(m) })))); box.append(ul); }
  if (res.summary) box.append(h('p', { text: res.summary }));
  // a 3D step: the formula lines (the Euler composition and extraction, θ from the trace), the Hamilton
  // product term by term, the slerp's dot product and sign flip
  if (Array.isArray(res.formula) && res.formula.length) {
    const ol = h('ol', { class: 'ws-equations' });
    for (const f of res.formula) ol.append(h('li', {}, h('code', { text: String(f) })));
    box.append(ol);
  }
  for (const qp of Array.isArray(res.quaternion_products) ? res.quaternion_products : []) {
    const ul = h('ul', { class: 'ws-equations' });
    for (const t of qp.terms || []) ul.append(h('li', {}, h('code', { text: `${t.component}: ${t.text}` })));
    box.append(h('p', { text: `${qp.left_label} · ${qp.right_label} (the right one turns first), component by component:` }), ul);
  }
  if (res.slerp && typeof res.slerp.dot === 'number') {
    box.append(h('p', { text: `a · b = ${formatValue(res.slerp.dot)}${res.slerp.flipped ? ' < 0: b is replaced by −b (the shorter arc)' : ' ≥ 0: the shorter arc goes from a to b'}.` }));
  }
  if (res.text && res.text.length) box.append(renderSegments(h('p', { class: 'ws-sol-text' }), res.text));
  if (Array.isArray(res.equations) && res.equations.length) {
    box.append(h('p', { text: 'Each point pair gives two equations in the unknown entries a … f (or a … h):' }));
    const ol = h('ol', { class: 'ws-equations' });
    for (const e of res.equations) ol.append(h('li', {}, h('code', { text: e })));
    box.append(ol);
  }
  for (const prod of res.products || []) {
    const fig = h('figure', { class: 'ws-product' });
    const eq = h('div', { class: 'ws-product-eq' });
    eq.innerHTML = `<math display="block"><mrow>${matrixInner(prod.left)}<mo>·</mo>${matrixInner(prod.right)}<mo>=</mo>${matrixInner(prod.result)}</mrow></math>`;
    fig.append(h('figcaption', {}, `${prod.left_label} · ${prod.right_label}: `, h('span', { text: 'the right factor is applied first. Entry (i, j) is row i of the left matrix times column j of the right one.' })), eq);
    const n = prod.result ? prod.result.length : 3;
    const table = h('table', { class: 'ws-entries' });
    table.append(h('caption', { text: 'Entry by entry' }));
    const thead = h('tr', {}, h('th', { scope: 'col' }, vh('row')));
    for (let c = 0; c < n; c++) thead.append(h('th', { scope: 'col', text: `column ${c + 1}` }));
    table.append(h('thead', {}, thead));
    const tbody = h('tbody');
    for (let r = 0; r < n; r++) {
      const tr = h('tr', {}, h('th', { scope: 'row', text: `row ${r + 1}` }));
      for (let c = 0; c < n; c++) {
        const e = (prod.entries || []).find((x) => x.row === r && x.col === c);
        tr.append(h('td', { text: e ? e.text : '' }));
      }
      tbody.append(tr);
    }
    table.append(tbody);
    fig.append(table);
    box.append(fig);
  }
  const pt = res.point;
  if (pt && pt.matrix) {
    const fig = h('figure', { class: 'ws-product' });
    const eq = h('div');
    const col = (v) => `<mrow><mo>[</mo><mtable>${v.map((x) => `<mtr><mtd><mn>${escapeXml(formatValue(x))}</mn></mtd></mtr>`).join('')}</mtable><mo>]</mo></mrow>`;
    eq.innerHTML = `<math display="block"><mrow>${matrixInner(pt.matrix)}<mo>·</mo>${col(pt.from || [])}<mo>=</mo>${col(pt.result || [])}</mrow></math>`;
    fig.append(h('figcaption', { text: 'The point in homogeneous coordinates (w = 1), multiplied by the matrix:' }), eq);
    const ol = h('ol', { class: 'ws-point-entries' });
    for (const e of pt.entries || []) ol.append(h('li', { text: e.text || '' }));
    fig.append(ol);
    box.append(fig);
  }
}

// A 3D sheet's tuple — (x, y, z), (x, y, z, w), (w, x, y, z) — inline, with an optional label (mathml.js
// pointToMathML takes (x, y); this one stays out of the 2D figures' download).
function pointToMathML(coords, { label = '' } = {}) {
  const mn = (x) => { const s = formatValue(x); return s.startsWith('-') ? `<mrow><mo form="prefix">−</mo><mn>${escapeXml(s.slice(1))}</mn></mrow>` : `<mn>${escapeXml(s)}</mn>`; };
  const lhs = label ? `<mi>${escapeXml(label)}</mi><mo>=</mo>` : '';
  return `<math display="inline"><mrow>${lhs}<mo>(</mo>${coords.map(mn).join('<mo>,</mo>')}<mo>)</mo></mrow></math>`;
}

// ---- 2. Matrices inside equations -----------------------------------------------------------------------
function matrixInner(rows) {
  const m = matrixToMathML(rows || [[0]], {});
  return m.replace(/^<math[^>]*><mrow>/, '').replace(/<\/mrow><\/math>$/, '');
}
