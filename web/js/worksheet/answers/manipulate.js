// manipulate.js — the answer of a "manipulate" step: the figure above is the input
// (worksheet-transform.js: drag handles, cells or an expression); Check reads its current matrix.
//
// Section index
//   1. build(form, ctx) -> { collect, empty }
import { h } from '../dom.js';

// ---- 1. The input -------------------------------------------------------------------------------------
// ctx.figure() is the mounted figure's handle (null until it has mounted).
export function build(form, { figure }) {
  form.append(h('p', { class: 'ws-help', text: 'Move the square in the figure above (drag the blue handles, or type in the cells of M), then press Check.' }));
  return {
    collect: () => {
      const hnd = figure();
      if (!hnd || typeof hnd.getMatrix !== 'function') return { missing: true };
      const m = hnd.getMatrix();
      return { matrix: [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)] };
    },
    empty: (answer) => (answer.missing ? 'The figure of this step is not ready yet; wait a moment and press Check again.' : ''),
  };
}
