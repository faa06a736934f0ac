// editor.js — the two ways of editing the maps of the 2D lab: the numeric table (one row per map: the
// coefficients a … f and p as typed text, the probability the core uses, the contraction factor, a
// Remove button; a narrow container stacks each row into a card, ifs.css) and the SVG overlay (drag a
// map's parallelogram, its corners or its knob; keyboard on a focused parallelogram).
// Every edit is one undoable step of the model and one preview frame.
//
//   const ed = createEditor(ctx)    ctx: { core, ui, model, state, render, showMessage, afterModelChange }
//   ed.build()            rebuild the table (the number of maps changed, or undo/redo/load)
//   ed.refreshValues()    write the model's values into the cells (not the focused or an invalid one)
//   ed.refreshInfo()      the core's used p and contraction r per map (state.lastInfo)
//   createMapOverlay(ctx) the drag overlay (overlay.js) wired to the model and the render loop
import { fromCore } from '../core-json.js';
import { evalNumber } from '../core.js';
import { createOverlay } from './overlay.js';
import { COEFFS } from './model.js';
import { fmtNum, esc } from './format.js';

export function createEditor(ctx) {
  const { core, ui, model, state } = ctx;

  // A cell's text: the core's number reader (1/2, sqrt(2)/2, cos(45)) where it is loaded.
  function parseNumber(text) {
    const t = String(text).trim();
    if (t === '') return { ok: false, error: 'empty' };
    const r = evalNumber(core, t);   // the core reads 1/2, sqrt(2)/2, cos(45) as in every cell
    if (r.ok && Number.isFinite(r.value)) return { ok: true, value: r.value };
    return { ok: false, error: r.error || 'not a number' };
  }

  function build() {
    const colours = fromCore(core.ifsMapColours(Math.max(1, model.maps.length)));
    const head = `<thead><tr><th scope="col">map</th>${COEFFS.map((k) => `<th scope="col">${k}</th>`).join('')}
      <th scope="col">used p</th><th scope="col">contraction r</th><th scope="col"><span class="sr-only">remove</span></th></tr></thead>`;
    const body = model.maps.map((m, i) => `<tr data-i="${i}">
      <th scope="row"><span class="ifs-swatch" style="background:${colours[i % colours.length]}"></span> f<sub>${i + 1}</sub></th>
      ${COEFFS.map((k) => `<td><span class="ifs-cell-name" aria-hidden="true">${k}</span><input type="text" inputmode="decimal" size="7" data-k="${k}" aria-label="map ${i + 1} ${k}" value="${esc(fmtNum(m[k]))}"></td>`).join('')}
      <td class="ifs-info-cell"><span class="ifs-cell-name" aria-hidden="true">used p</span> <span class="ifs-used-p"></span></td>
      <td class="ifs-info-cell"><span class="ifs-cell-name" aria-hidden="true">contraction r</span> <span class="ifs-contraction"></span></td>
      <td class="ifs-remove-cell"><button type="button" class="ifs-remove" aria-label="Remove map ${i + 1}" ${model.maps.length <= 1 ? 'disabled' : ''}>Remove</button></td>
    </tr>`).join('');
    ui.editor.innerHTML = head + `<tbody>${body}</tbody>`;
    refreshInfo();
  }

  function refreshValues() {
    if (ui.editor.querySelectorAll('tbody tr').length !== model.maps.length) { build(); return; }
    ui.editor.querySelectorAll('tbody tr').forEach((tr, i) => {
      tr.querySelectorAll('input').forEach((inp) => {
        if (inp === document.activeElement || inp.getAttribute('aria-invalid') === 'true') return;
        const v = fmtNum(model.maps[i][inp.dataset.k]);
        if (inp.value !== v) inp.value = v;
      });
    });
    refreshInfo();
  }

  function refreshInfo() {
    const info = state.lastInfo;
    if (!info) return;
    ui.editor.querySelectorAll('tbody tr').forEach((tr, i) => {
      const p = info.probabilities[i], r = info.contraction[i];
      // the core sends null for a number that is not finite (a factor that overflows)
      tr.querySelector('.ifs-used-p').textContent = p === undefined || p === null ? '–' : p.toFixed(3);
      const c = tr.querySelector('.ifs-contraction');
      c.textContent = r === undefined ? '–' : r === null ? '∞' : r.toFixed(3);
      c.classList.toggle('ifs-bad', r === null || (r !== undefined && r >= 1));
    });
  }

  ui.editor.addEventListener('input', (ev) => {
    const inp = ev.target.closest('input[data-k]');
    if (!inp) return;
    const i = Number(inp.closest('tr').dataset.i);
    const r = parseNumber(inp.value);
    if (!r.ok) {
      inp.setAttribute('aria-invalid', 'true');
      ctx.showMessage(`Map ${i + 1}, ${inp.dataset.k}: “${inp.value}” is not a number (${r.error}). Still showing the last valid IFS.`);
      return;
    }
    inp.removeAttribute('aria-invalid');
    model.beginEdit();
    model.maps[i] = { ...model.maps[i], [inp.dataset.k]: r.value };
    ctx.render.scheduleFrame();
  });
  ui.editor.addEventListener('change', () => ctx.endEdit());
  ui.editor.addEventListener('click', (ev) => {
    const b = ev.target.closest('.ifs-remove');
    if (!b || model.maps.length <= 1) return;
    const i = Number(b.closest('tr').dataset.i);
    model.beginEdit();
    model.maps.splice(i, 1);
    ctx.endEdit();
    ctx.afterModelChange({ rebuildEditor: true });
    const next = ui.editor.querySelector(`tbody tr[data-i="${Math.min(i, model.maps.length - 1)}"] input`);
    if (next) next.focus();
  });

  return { build, refreshValues, refreshInfo };
}

// The drag overlay: a drag is one undoable edit, previewed at half resolution frame by frame.
export function createMapOverlay(ctx) {
  const { model } = ctx;
  const overlay = createOverlay(ctx.ui.overlay, {
    onBegin() { model.beginEdit(); ctx.render.beginDrag(); },
    onChange(i, m) { model.maps[i] = { ...model.maps[i], ...m }; ctx.render.scheduleFrame(); },
    onEnd(_i, changed) {
      ctx.render.endDrag();
      if (!changed) ctx.render.restart();
      if (changed) { ctx.applyModel(); ctx.render.restart(); ctx.editor.refreshValues(); }
      ctx.endEdit();
    },
  });
  window.ifsOverlay = overlay;
  return overlay;
}
