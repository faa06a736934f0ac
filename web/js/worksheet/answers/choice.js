// choice.js — the answer of a "choice" step: radio buttons (one answer) or checkboxes (several).
//
// Section index
//   1. build(form, ctx) -> { collect, empty }
import { h, renderSegments } from '../dom.js';

// ---- 1. The input -------------------------------------------------------------------------------------
export function build(form, { step: st, saved, index }) {
  const chosen = new Set(Array.isArray(saved.choice) ? saved.choice : []);
  const type = st.multiple ? 'checkbox' : 'radio';
  const set = h('fieldset', { class: 'ws-choice' }, h('legend', { text: st.multiple ? 'Choose every answer that is right' : 'Choose one answer' }));
  const inputs = [];
  (st.options || []).forEach((o, k) => {
    const id = `ws-opt-${index}-${k}`;
    const input = h('input', { type, name: `ws-choice-${index}`, id, value: o.id, checked: chosen.has(o.id) });
    inputs.push(input);
    const label = h('label', { for: id });
    renderSegments(label, o.label || o.label_text || o.id);
    set.append(h('div', { class: 'ws-option' }, input, label));
  });
  form.append(set);
  return {
    collect: () => ({ choice: inputs.filter((x) => x.checked).map((x) => x.value) }),
    empty: (answer) => (answer.choice.length === 0 ? (st.multiple ? 'Tick at least one answer first.' : 'Choose an answer first.') : ''),
  };
}
