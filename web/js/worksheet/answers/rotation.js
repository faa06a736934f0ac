// rotation.js — the answers of the 3D rotation steps (fetched only for a 3D sheet, by space3d.js): a row of
// labelled number cells per kind, sent to the core as
//   quaternion       {"quaternion": [w, x, y, z]}          four cells, typed in the order chosen beside them:
//                                                          w x y z (scalar first, the default) or x y z w
//                                                          (scalar last); the legend and the labels say which,
//                                                          and the core (quaternionOrder, 3D module) says where
//                                                          each component stands, so what is sent and saved is
//                                                          always scalar first
//   euler            {"euler": [a, b, c]}                  three angles in degrees, in the step's order
//   axis_angle       {"axis_angle": [x, y, z, angle]}      the axis (normalized by the core) and degrees
//                    {"rotation_vector": [x, y, z]}        when the step asks for the rotation vector (its
//                                                          "cells" are three)
//   number           {"number": [a]}                       one number (an angle in degrees)
// Every cell is a text field with its own accessible name ("w", "angle a about X, in degrees"); cells take
// what the matrix cells take (1/2, sqrt(2)/2, cos(45)). Enter moves to the next cell; in the last cell, or
// with Ctrl+Enter anywhere, it checks. The core names wrong cells by index (wrong_values) and unreadable
// ones (cell_errors); those get aria-invalid until edited. (The core also reads {"values": [...]}.)
//
// Section index
//   1. The Euler order in words
//   2. cellRow(): the labelled cells, keyboard, marks
//   3. The kinds: quaternion, euler, axis_angle (or rotation_vector), number
import { h } from '../dom.js';
import { loadCore3d } from '../../wasm3d.js';
import { quaternionOrder } from '../../core3d.js';

// The two orders a quaternion may be typed in, each as the core places its components (read once: the
// places never change, so a later restart of the 3D module does not matter here).
const core3d = await loadCore3d();
const QUAT_ORDERS = {
  wxyz: { option: 'w x y z (scalar first)', legend: 'Your unit quaternion q in the order (w, x, y, z), scalar first', ...quaternionOrder(core3d, 'wxyz') },
  xyzw: { option: 'x y z w (scalar last)', legend: 'Your unit quaternion q in the order (x, y, z, w), scalar last', ...quaternionOrder(core3d, 'xyzw') },
};

// ---- 1. The Euler order ------------------------------------------------------------------------------------
// SciPy's convention: upper case intrinsic, "XYZ" = Rx(a) Ry(b) Rz(c); lower case extrinsic,
// "xyz" = Rz(c) Ry(b) Rx(a) (the first letter's rotation is applied first, about the fixed axes).
export function eulerOrderText(order) {
  const o = String(order || '');
  if (!/^([XYZ]{3}|[xyz]{3})$/.test(o)) return o;
  const up = o.toUpperCase();
  const names = ['a', 'b', 'c'];
  const factors = [...up].map((L, k) => `R${L.toLowerCase()}(${names[k]})`);
  if (o === up) return `${o} (intrinsic: ${factors.join(' ')})`;
  return `${o} (extrinsic: ${factors.reverse().join(' ')})`;
}

// ---- 2. A row of cells ----------------------------------------------------------------------------------------
// cells: [{ label, name }] — label shown, name the accessible name. at(k) (optional): which input holds
// the core's value k (the quaternion typed x y z w); the core's indices (saved, marks) are its own order.
function cellRow(form, { index, legend, help, cells, saved, check, className, at = (k) => k }) {
  const inputs = [];
  const row = h('div', { class: `ws-point ws-rot-cells ${className || ''}` });
  cells.forEach((c, k) => {
    const id = `ws-rot-${index}-${k}`;
    const input = h('input', { type: 'text', id, class: 'ws-point-input', autocomplete: 'off', spellcheck: 'false',
      placeholder: '?', 'aria-label': c.name });
    inputs.push(input);
    row.append(h('span', { class: 'ws-point-cell' }, h('label', { for: id, text: c.label }), input));
  });
  cells.forEach((c, k) => { const v = saved[k]; if (v !== undefined && v !== null) inputs[at(k)].value = String(v); });
  const legendEl = h('legend', { text: legend });
  const set = h('fieldset', { class: 'ws-point-set' }, legendEl, row);
  if (help) set.append(h('p', { class: 'ws-help', text: help }));
  form.append(set);
  row.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter' || e.altKey || e.shiftKey) return;
    const k = inputs.indexOf(e.target);
    if (k < 0) return;
    e.preventDefault();
    if (e.ctrlKey || e.metaKey || k === inputs.length - 1) check();
    else inputs[k + 1].focus();
  });
  const values = () => cells.map((c, k) => inputs[at(k)].value.trim());
  const clear = () => { for (const x of inputs) { x.classList.remove('ws-cell-wrong'); x.removeAttribute('aria-invalid'); } };
  const mark = (v, res) => {
    clear();
    // an unreadable cell (input_error: cell_errors {row, col, message}) or a wrong one (wrong_cells / wrong_coords)
    const list = v.solved ? [] : v.status === 'input_error' ? v.cellErrors
      : [res.wrong_values, res.wrong_cells, res.wrong_coords].find(Array.isArray) || [];
    const wrong = list.map((c) => (Array.isArray(c) ? c[c.length - 1] : c && typeof c === 'object' ? c.col : c)).filter((k) => Number.isInteger(k) && k >= 0 && k < inputs.length);
    for (const k of wrong) { inputs[at(k)].classList.add('ws-cell-wrong'); inputs[at(k)].setAttribute('aria-invalid', 'true'); }
    if (v.status === 'input_error') return '';
    return wrong.length ? `Wrong: ${wrong.map((k) => cells[k].name).join(', ')}.` : '';
  };
  const edited = (target) => {
    if (inputs.includes(target)) { target.classList.remove('ws-cell-wrong'); target.removeAttribute('aria-invalid'); }
  };
  const blank = (vals) => vals.findIndex((x) => x === '');
  return { inputs, values, mark, clear, edited, blank, set, legend: legendEl, row };
}

const emptyMessage = (cells, k) => `Fill in every cell first: “${cells[k].name}” is empty. This did not count as an attempt.`;

// ---- 3. The kinds --------------------------------------------------------------------------------------------
const QUAT_CELLS = [
  { label: 'w', name: 'w' }, { label: 'x', name: 'x' }, { label: 'y', name: 'y' }, { label: 'z', name: 'z' },
];

export const quaternion = {
  build(form, { step: st, saved, index, check }) {
    let order = QUAT_ORDERS.wxyz;
    // cells[k] is the component k of (w, x, y, z); the input it is typed in is order.wxyzAt[k]
    const r = cellRow(form, { index, check, cells: QUAT_CELLS, className: 'ws-quat', at: (k) => order.wxyzAt[k],
      saved: Array.isArray(saved.quaternion) ? saved.quaternion : [],
      legend: order.legend,
      help: 'w is the scalar part: q = w + x i + y j + z k, with w = cos(θ/2) for a rotation by θ. q and −q are the same rotation.' });
    // the order choice: what is typed stays where it is and is read in the order chosen (a student who has
    // the scalar last says so here), the labels and the legend follow
    const selId = `ws-rot-${index}-order`;
    const sel = h('select', { id: selId, class: 'ws-quat-order' });
    for (const [k, o] of Object.entries(QUAT_ORDERS)) sel.append(h('option', { value: k, text: o.option }));
    r.row.before(h('p', { class: 'ws-quat-order-row' }, h('label', { for: selId, text: 'Order of the cells ' }), sel));
    const relabel = () => {
      r.legend.textContent = order.legend;
      r.inputs.forEach((input, i) => {
        const c = order.components[i];
        input.setAttribute('aria-label', c);
        input.previousElementSibling.textContent = c;
      });
      r.set.dataset.order = order.order;
    };
    sel.addEventListener('change', () => { order = QUAT_ORDERS[sel.value] || QUAT_ORDERS.wxyz; r.clear(); relabel(); });
    relabel();
    return {
      collect: () => ({ quaternion: r.values() }),
      empty: (a) => { const k = r.blank(a.quaternion); return k < 0 ? '' : emptyMessage(QUAT_CELLS, k); },
      mark: r.mark, clear: r.clear, edited: r.edited,
    };
  },
};

export const euler = {
  build(form, { step: st, saved, index, check }) {
    const order = String(st.order || '');
    const letters = /^([XYZ]{3}|[xyz]{3})$/.test(order) ? [...order.toUpperCase()] : ['first', 'second', 'third'];
    const known = letters.length === 3 && letters[0].length === 1;
    const cells = ['a', 'b', 'c'].map((n, k) => ({ label: known ? `${n} (about ${letters[k]})` : n,
      name: known ? `angle ${n} about ${letters[k]}, in degrees` : `angle ${n}, in degrees`, unit: '°' }));
    const r = cellRow(form, { index, check, cells, className: 'ws-euler',
      saved: Array.isArray(saved.euler) ? saved.euler : [],
      legend: `Your Euler angles in degrees, order ${eulerOrderText(order)}`,
      help: order === order.toUpperCase()
        ? 'Upper-case letters: intrinsic (each turn about the axes as they are after the turns before).'
        : 'Lower-case letters: extrinsic (each turn about the fixed world axes; the first letter is applied first).' });
    return {
      collect: () => ({ euler: r.values() }),
      empty: (a) => { const k = r.blank(a.euler); return k < 0 ? '' : emptyMessage(cells, k); },
      mark: r.mark, clear: r.clear, edited: r.edited,
    };
  },
};

// the core lists a step's cells: three for a rotation vector, four for axis + angle
const rotvecStep = (st) => Array.isArray(st.cells) && st.cells.length === 3;

export const axis_angle = {
  build(form, { step: st, saved, index, check }) {
    if (rotvecStep(st)) {
      const cells = ['x', 'y', 'z'].map((n) => ({ label: n, name: `rotation vector ${n}, in degrees` }));
      const r = cellRow(form, { index, check, cells, className: 'ws-rotvec',
        saved: Array.isArray(saved.rotation_vector) ? saved.rotation_vector : [],
        legend: 'Your rotation vector θ k (the unit axis k times the angle θ in degrees)',
        help: 'Its direction is the axis, its length the angle in degrees.' });
      return {
        collect: () => ({ rotation_vector: r.values() }),
        empty: (a) => { const k = r.blank(a.rotation_vector); return k < 0 ? '' : emptyMessage(cells, k); },
        mark: r.mark, clear: r.clear, edited: r.edited,
      };
    }
    const cells = [...['x', 'y', 'z'].map((n) => ({ label: `axis ${n}`, name: `axis ${n}` })),
      { label: 'angle θ', name: 'angle θ, in degrees', unit: '°' }];
    const r = cellRow(form, { index, check, cells, className: 'ws-axis-angle',
      saved: Array.isArray(saved.axis_angle) ? saved.axis_angle : [],
      legend: 'Your axis k (x, y, z) and angle θ in degrees',
      help: 'The axis need not be a unit vector: it is normalized for you. (k, θ) and (−k, −θ) are the same rotation; the turn is counter-clockwise seen from the tip of k (the right-hand rule).' });
    return {
      collect: () => ({ axis_angle: r.values() }),
      empty: (a) => { const k = r.blank(a.axis_angle); return k < 0 ? '' : emptyMessage(cells, k); },
      mark: r.mark, clear: r.clear, edited: r.edited,
    };
  },
};

export const number = {
  build(form, { step: st, saved, index, check }) {
    const unit = st.unit === undefined ? 'degrees' : String(st.unit);
    const cells = [{ label: st.label || 'angle θ', name: unit ? `${st.label || 'angle θ'}, in ${unit}` : (st.label || 'the number'), unit: unit === 'degrees' ? '°' : '' }];
    const r = cellRow(form, { index, check, cells, className: 'ws-number',
      saved: Array.isArray(saved.number) ? saved.number : [],
      legend: unit === 'degrees' ? 'Your answer, in degrees' : 'Your answer' });
    return {
      collect: () => ({ number: r.values() }),
      empty: (a) => (a.number[0] === '' ? 'Type the number first. This did not count as an attempt.' : ''),
      mark: r.mark, clear: r.clear, edited: r.edited,
    };
  },
};
