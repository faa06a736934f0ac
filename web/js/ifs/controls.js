// controls.js — the 2D lab's controls beside the picture: probabilities mode, undo/redo (buttons and
// Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y outside text fields), add a map, re-frame, show handles, the algorithm
// (chaos game, level k, adaptive), the number of points (slider of round steps or any typed number,
// capped at MAX_POINTS), level k (capped so that m^k stays under MAX_LEVEL_PIECES), tone mapping; every
// slider shows its value beside its label; the frames' reference box (unit square, attractor's box, automatic).
//
//   const c = createControls(ctx)   ctx: { container, lab, ui, model, state, render, showMessage,
//                                    clearMessage, afterModelChange, undo, redo, endEdit }
//   c.updateLevelRange()            the level slider's range and text for the current number of maps
//   c.dispose()                     remove the page-wide keyboard listener
import { POINT_STEPS, MAX_POINTS, MAX_LEVEL_PIECES } from './constants.js';
import { fmtInt, fmtTenths } from './format.js';
import { FRAME_BUDGET_MS } from './io.js';

export function createControls(ctx) {
  const { container, lab, ui, model, state } = ctx;

  function setPoints(n, { fromSlider = false } = {}) {
    if (!Number.isFinite(n) || n < 1) {
      ctx.showMessage(`The number of points must be a positive number, not “${ui.points.value}”. Keeping ${fmtInt(state.targetPoints)}.`, 'error', 'points');
      ui.points.setAttribute('aria-invalid', 'true');
      return;
    }
    ui.points.removeAttribute('aria-invalid');
    let capped = Math.round(n);
    if (capped > MAX_POINTS) {
      ctx.showMessage(`${fmtInt(n)} points is more than this lab computes: capped at ${fmtInt(MAX_POINTS)} (refined in chunks on every core, the page stays responsive).`, 'warning', 'points');
      capped = MAX_POINTS;
    } else ctx.clearMessage('points');
    state.targetPoints = Math.max(100, capped);
    if (!fromSlider) {
      let k = 0;
      POINT_STEPS.forEach((s, i) => { if (Math.abs(Math.log(s / state.targetPoints)) < Math.abs(Math.log(POINT_STEPS[k] / state.targetPoints))) k = i; });
      ui.pointsSlider.value = String(k);
    }
    ui.points.value = fmtInt(state.targetPoints);
    ui.pointsOut.textContent = fmtInt(state.targetPoints);
    ui.pointsSlider.setAttribute('aria-valuetext', `${fmtInt(state.targetPoints)} points`);
    ctx.render.restart();
  }

  function updateLevelRange() {
    const m = Math.max(1, model.maps.length);
    const kmax = m === 1 ? 12 : Math.min(12, Math.floor(Math.log(MAX_LEVEL_PIECES) / Math.log(m) + 1e-9));
    ui.level.max = String(kmax);
    if (Number(ui.level.value) > kmax) ui.level.value = String(kmax);
    const k = Number(ui.level.value);
    ui.levelOut.textContent = `level ${k}: ${m}^${k} = ${fmtInt(m ** k)} pieces (at most ${kmax} levels here)`;
    ui.level.setAttribute('aria-valuetext', `level ${k}, ${fmtInt(m ** k)} pieces`);
  }

  // the tone sliders' values beside them (the points slider's is written by setPoints)
  function showSliderValues() {
    ui.gammaOut.textContent = fmtTenths(Number(ui.gamma.value));
    ui.brightnessOut.textContent = fmtTenths(Number(ui.brightness.value));
  }

  const restart = () => ctx.render.restart();
  ui.mode.addEventListener('change', () => { model.beginEdit(); model.mode = ui.mode.value; ctx.endEdit(); ctx.afterModelChange(); });
  ui.undo.addEventListener('click', ctx.undo);
  ui.redo.addEventListener('click', ctx.redo);
  ui.add.addEventListener('click', () => {
    model.beginEdit();
    const k = model.maps.length;
    model.maps.push({ a: 0.4, b: 0, c: 0, d: 0.4, e: 0.3 * (k % 3), f: 0.3 * ((k + 1) % 3), p: 1 / (k + 1) });
    ctx.endEdit();
    ctx.afterModelChange({ rebuildEditor: true });
  });
  // Re-frame: the attractor's bounds estimated on the worker (with Cancel; an IFS whose points run away
  // can make the estimate endless), then drawn in the new view.
  // It also estimates the attractor's bounding box afresh (the frames' reference box, when it is used).
  ui.frame.addEventListener('click', async () => {
    const good = model.good();
    if (!good) return;
    model.bbox = ctx.estimateBox(good.maps);
    if (!ctx.task.available) { lab.frame(true); ctx.fitFrames(); restart(); return; }
    ctx.busy.show('Re-framing the view: estimating the attractor\'s bounds…', () => ctx.task.cancel());
    const watchdog = setTimeout(() => ctx.task.cancel(), FRAME_BUDGET_MS);
    const r = await ctx.task.run({ type: 'frame', rows: model.rows(good.maps), mode: good.mode, width: lab.width(), height: lab.height() });
    clearTimeout(watchdog);
    if (state.dead || r.stale) return;
    ctx.busy.hide();
    if (r.cancelled || !r.ok) {
      ctx.showMessage(`Re-framing ${r.cancelled ? `was cancelled (or took longer than ${FRAME_BUDGET_MS / 1000} s)` : `failed: ${r.error}`}. The view and the picture are unchanged.`, 'warning');
      return;
    }
    lab.setView(r.view.xmin, r.view.xmax, r.view.ymin, r.view.ymax);
    ctx.fitFrames();
    restart();
  });
  ui.handles.addEventListener('change', () => ctx.render.updateOverlay());
  ui.frames.addEventListener('change', () => { if (ctx.fitFrames()) restart(); else ctx.render.updateOverlay(); });
  container.querySelectorAll('input[name="ifs-algo"]').forEach((r) => r.addEventListener('change', () => {
    state.algo = container.querySelector('input[name="ifs-algo"]:checked').value;
    ui.chaosControls.hidden = state.algo !== 'chaos';
    ui.detControls.hidden = state.algo === 'chaos';
    ui.levelControls.hidden = state.algo !== 'det';
    ui.pieceLabel.hidden = state.algo !== 'adaptive';
    ui.startLabel.hidden = state.algo !== 'det';           // adaptive starts from the attractor's bounding box
    restart();
  }));
  ui.pointsSlider.addEventListener('input', () => setPoints(POINT_STEPS[Number(ui.pointsSlider.value)], { fromSlider: true }));
  ui.points.addEventListener('change', () => setPoints(Number(ui.points.value.replace(/[, _]/g, ''))));
  ui.level.addEventListener('input', () => { updateLevelRange(); restart(); });
  ui.start.addEventListener('change', restart);
  ui.piece.addEventListener('change', restart);
  const toneChanged = () => {
    lab.setTone(ui.tone.value, Number(ui.gamma.value), Number(ui.brightness.value));
    showSliderValues();
    ctx.render.requestRender();
  };
  ui.tone.addEventListener('change', toneChanged);
  ui.gamma.addEventListener('input', toneChanged);
  ui.brightness.addEventListener('input', toneChanged);
  const onKey = (ev) => {
    if (!(ev.ctrlKey || ev.metaKey)) return;
    if (ev.target.closest && ev.target.closest('input[type="text"], textarea')) return;  // native text undo
    const k = ev.key.toLowerCase();
    if (k === 'z' && !ev.shiftKey) { ev.preventDefault(); ctx.undo(); } else if ((k === 'z' && ev.shiftKey) || k === 'y') { ev.preventDefault(); ctx.redo(); }
  };
  document.addEventListener('keydown', onKey);

  return { updateLevelRange, showSliderValues, dispose() { document.removeEventListener('keydown', onKey); } };
}
