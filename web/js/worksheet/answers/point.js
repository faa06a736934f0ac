// point.js — the answer of a "point" step: the image point's coordinates (x′, y′, and w′ when the
// step is homogeneous; in a 3D sheet x′, y′, z′ and w′ when homogeneous), one text field each.
//
// Section index
//   1. build(form, ctx) -> { collect, empty }
import { h } from '../dom.js';

// ---- 1. The input -------------------------------------------------------------------------------------
export function build(form, { step: st, saved, index, space = '2d', check }) {
  const axes = space === '3d' ? ['x′', 'y′', 'z′'] : ['x′', 'y′'];
  const names = st.homogeneous ? [...axes, 'w′'] : axes;
  const inputs = [];
  const row = h('div', { class: 'ws-point' }, h('span', { class: 'ws-paren', 'aria-hidden': 'true', text: '(' }));
  names.forEach((n, k) => {
    const id = `ws-pt-${index}-${k}`;
    const input = h('input', { type: 'text', id, class: 'ws-point-input', autocomplete: 'off', spellcheck: 'false', placeholder: '?' });
    if (Array.isArray(saved.point) && saved.point[k] !== undefined) input.value = String(saved.point[k]);
    inputs.push(input);
    if (k) row.append(h('span', { class: 'ws-comma', 'aria-hidden': 'true', text: ',' }));
    row.append(h('span', { class: 'ws-point-cell' }, h('label', { for: id, text: n }), input));
  });
  row.append(h('span', { class: 'ws-paren', 'aria-hidden': 'true', text: ')' }));
  // 3D: Enter moves to the next coordinate and checks in the last one (a 2D point keeps the form's Enter)
  if (space === '3d' && check) {
    row.addEventListener('keydown', (e) => {
      const k = inputs.indexOf(e.target);
      if (e.key !== 'Enter' || e.altKey || e.shiftKey || k < 0) return;
      e.preventDefault();
      if (e.ctrlKey || e.metaKey || k === inputs.length - 1) check(); else inputs[k + 1].focus();
    });
  }
  const from = Array.isArray(st.from) ? `(${st.from.join(', ')})` : 'the point';
  form.append(h('fieldset', { class: 'ws-point-set' }, h('legend', { text: `Where does ${from} go? Its image:` }), row));
  return {
    collect: () => ({ point: inputs.map((x) => x.value.trim()) }),
    empty: (answer) => (answer.point.some((v) => v === '') ? 'Fill in every coordinate of the image point first.' : ''),
  };
}
