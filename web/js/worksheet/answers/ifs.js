// ifs.js — the answer of an "ifs" step: a list of maps (one transform expression each) and a live
// preview of their attractor over the target's (ifs-preview.js: the core's seeded engine).
//
// Section index
//   1. build(form, ctx) -> { collect, empty }
//   2. The preview and its caption
import { evalTransform } from '../../core.js';
import { h } from '../dom.js';
import { drawIfsPreview } from '../ifs-preview.js';

// ---- 1. The input -------------------------------------------------------------------------------------
// ctx: { step, saved, core, index, scheduleSave() }
export function build(form, { step: st, saved, core, index, scheduleSave }) {
  const min = Math.max(1, st.min_maps || 1), max = Math.max(min, st.max_maps || 8);
  const maps = Array.isArray(saved.maps) && saved.maps.length ? saved.maps.slice(0, max) : Array(min).fill('');
  const list = h('ol', { class: 'ws-maps' });
  const set = h('fieldset', { class: 'ws-ifs' }, h('legend', { text: `Your maps (${min === max ? min : `${min} to ${max}`}), one transform expression each` }), list);
  const addBtn = h('button', { type: 'button', text: 'Add a map' });
  const render = (focusLast = false) => {
    list.replaceChildren();
    maps.forEach((m, k) => {
      const id = `ws-map-${index}-${k}`;
      const input = h('input', { type: 'text', id, class: 'ws-map-input', autocomplete: 'off', spellcheck: 'false', placeholder: 'e.g. T(0.5,0) S(0.5)' });
      input.value = m;
      input.addEventListener('input', () => { maps[k] = input.value; });
      const rm = h('button', { type: 'button', text: 'Remove', 'aria-label': `Remove map ${k + 1}`, disabled: maps.length <= min,
        onclick: () => { maps.splice(k, 1); render(); preview(); scheduleSave(); } });
      list.append(h('li', {}, h('label', { for: id, text: `Map ${k + 1}` }), input, rm));
    });
    addBtn.disabled = maps.length >= max;
    if (focusLast) list.querySelector('li:last-child input').focus();
  };
  addBtn.addEventListener('click', () => { maps.push(''); render(true); preview(); });
  set.append(addBtn);
  form.append(set);

  // ---- 2. Preview -------------------------------------------------------------------------------------
  const canvas = h('canvas', { width: '360', height: '360', class: 'ws-ifs-preview', role: 'img',
    'aria-label': 'preview: the target attractor in orange, the attractor of your maps in blue' });
  const caption = h('p', { class: 'ws-help', 'aria-live': 'polite' });
  form.append(h('div', { class: 'ws-ifs-preview-box' }, canvas, caption));
  const targets = (st.target_maps || []).map((m) => (Array.isArray(m[0]) ? m.flat() : m));
  const preview = () => {
    const mine = [];
    let bad = '';
    maps.forEach((t, k) => {
      if (!t.trim()) return;
      const r = evalTransform(core, t.trim());
      if (r.ok) mine.push(r.matrix); else if (!bad) bad = `Map ${k + 1}: ${r.error}`;
    });
    const res = drawIfsPreview(core, canvas, targets, mine);
    const n = res.drawn;
    if (bad) caption.textContent = `${bad} (not drawn).`;
    else if (res.error) caption.textContent = `Your maps cannot be drawn: ${res.error}.`;
    else if (res.skipped.length) caption.textContent = `Map ${res.skipped[0] + 1} is not affine (its bottom row is not 0 0 1), so it is not drawn.`;
    else caption.textContent = n ? `Blue: the attractor of your ${n} map${n === 1 ? '' : 's'}; orange: the target.`
      : 'Orange: the target. Type your maps to see their attractor in blue.';
  };
  let timer = null;
  list.addEventListener('input', () => { clearTimeout(timer); timer = setTimeout(preview, 150); });
  render();
  preview();
  return {
    collect: () => ({ maps: maps.map((m) => m.trim()) }),
    empty: (answer) => (answer.maps.some((m) => m === '') ? 'Every map needs an expression (or remove the empty ones).' : ''),
    destroy: () => clearTimeout(timer),
  };
}
