// worksheet-transform.js — the worksheet figures "transform" and "manipulate" (steps name them in
// "figure": {"figure": "transform", …}). Both draw with web2d's plot.js (C++ Plot2D, WebGL2) and edit with
// matrix-editor.js; the player mounts them like any figure: mount(container, { core, params, value }).
//
//   transform   one map M shown on the plane: the grid deformed by M, the unit square with the letter F
//               before (dashed) and after, the images of (0,0), (1,0), (0,1), (1,1) labelled, optional
//               marked point and direction arrows. M is editable (cells or expression), so "try this"
//               prompts can be followed.
//       params: m=EXPR (default I), mark=[x,y] (JSON), show_directions=true
//   manipulate  the student moves the square until it covers a dashed ghost (the target): drag the
//               three handles (the images of (0,0), (1,0), (0,1) — an affine map is fixed by them; the
//               image of (0,0) slides the whole square), turn it with the rotation knob (a slider and a
//               degrees field: the square turns about the image of (0,0)), or type the matrix / an
//               expression. Dragged handles snap to quarter units while "Snap to ¼" is ticked (the
//               default; Shift while dragging places freely too). handle.getMatrix() gives the current M
//               (9 numbers, rows first) for the Check button; the core compares it with the target.
//       params: start=EXPR (default I), target=EXPR, mark=[x,y]; option value: 9 numbers to resume from
//   Keyboard: every cell and the expression field are reachable by Tab (arrow keys move between cells);
//   the drag handles are a pointer shortcut for what the cells do.
import { createMatrixEditor } from './matrix-editor.js';
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, addLetterSquare, mapPoints, fmt } from './plot.js';
import { evalTransform, applyPoint } from './core.js';

const BLUE = '#2457c5', GREY = '#5c6675', GHOST = '#d0612a', GREEN = '#1b8f6a';

function parseMark(text) {
  if (!text) return null;
  try {
    const v = JSON.parse(text);
    if (Array.isArray(v) && v.length === 2 && v.every((x) => Number.isFinite(Number(x)))) return v.map(Number);
  } catch (e) { /* fall through */ }
  const m = /^\s*(-?[0-9.]+)\s*,\s*(-?[0-9.]+)\s*$/.exec(text);
  return m ? [Number(m[1]), Number(m[2])] : null;
}

function evalOr(core, text, fallback) {
  if (!text) return { matrix: fallback.slice(), error: '' };
  const r = evalTransform(core, text);
  return r.ok ? { matrix: r.matrix, error: '' } : { matrix: fallback.slice(), error: `“${text}”: ${r.error}` };
}

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}


// Images of the unit square's corners under M: [[x, y] or null (at infinity)] for (0,0), (1,0), (0,1), (1,1).
function corners(core, M) {
  return [[0, 0], [1, 0], [0, 1], [1, 1]].map(([x, y]) => {
    const r = applyPoint(core, M, x, y);
    return r.ok && !r.atInfinity ? [r.x, r.y] : null;
  });
}

export function mount(container, { core, params = new URLSearchParams(), value = null } = {}) {
  const kind = params.get('fig') === 'manipulate' ? 'manipulate' : 'transform';
  const mark = parseMark(params.get('mark'));
  const showDirections = params.get('show_directions') === 'true';
  const problems = [];
  let M;
  let target = null;
  if (kind === 'manipulate') {
    const s = evalOr(core, params.get('start') || 'I', IDENTITY);
    M = s.matrix;
    if (s.error) problems.push(s.error);
    if (Array.isArray(value) && value.length === 9 && value.every(Number.isFinite)) M = value.slice();
    const t = params.get('target');
    if (t) { const r = evalOr(core, t, IDENTITY); if (r.error) problems.push(r.error); else target = r.matrix; }
  } else {
    const s = evalOr(core, params.get('m') || 'I', IDENTITY);
    M = s.matrix;
    if (s.error) problems.push(s.error);
  }

  const root = el('section', `figure ws-figure-${kind}`);
  root.setAttribute('aria-label', kind === 'manipulate' ? 'Figure: move the square onto the ghost' : 'Figure: the map on the plane');
  const layout = el('div', 'wsf-layout');
  const side = el('div', 'wsf-side');
  const plotBox = el('div', 'wsf-plot');
  layout.append(side, plotBox);
  root.append(layout);
  container.append(root);
  if (problems.length) side.append(el('p', 'wsf-problem', `This figure's setup has a problem: ${problems.join('; ')}.`));

  let knob = null, knobField = null, snapBox = null;   // the manipulate controls (below)
  const readout = el('p', 'wsf-readout');
  readout.setAttribute('aria-live', 'polite');
  const editor = createMatrixEditor(side, {
    core, name: 'M', size: 3, value: M, showExpression: true,
    title: kind === 'manipulate' ? 'Your transform M (cells, expression, or drag in the picture)' : 'The map M (edit it to explore)',
    onChange: (m) => { M = m; syncKnob(); draw(); },
  });
  side.append(readout);
  // the rotation knob (manipulate): the angle of the image of the x axis, in degrees; setting it turns
  // the square's linear part about the image of (0,0), which stays where it is
  const angleOf = (m) => Math.atan2(m[3], m[0]) * 180 / Math.PI;
  function syncKnob() {
    if (!knob) return;
    const a = Math.round(angleOf(M) * 100) / 100;
    knob.value = String(Math.round(a));
    knob.setAttribute('aria-valuetext', `${fmt(a)} degrees`);
    if (document.activeElement !== knobField) { knobField.value = fmt(a); knobField.removeAttribute('aria-invalid'); }
  }
  function turnTo(deg) {
    const d = (deg - angleOf(M)) * Math.PI / 180;
    const c = Math.cos(d), s = Math.sin(d);
    const [a, b, tx, e, f, ty] = M;
    M = [c * a - s * e, c * b - s * f, tx, s * a + c * e, s * b + c * f, ty, M[6], M[7], M[8]];
    editor.setMatrix(M.slice(), { silent: true });
    draw();
  }
  if (kind === 'manipulate') {
    const knobBox = el('div', 'wsf-knob');
    const knobLabel = el('label', '', 'Rotation knob (degrees; turns the square about the image of (0,0))');
    knob = document.createElement('input');
    knob.type = 'range'; knob.min = '-180'; knob.max = '180'; knob.step = '1';
    knobLabel.append(knob);
    const fieldLabel = el('label', '', 'Angle (°) ');
    knobField = document.createElement('input');
    knobField.type = 'text'; knobField.inputMode = 'decimal'; knobField.size = 7;
    fieldLabel.append(knobField);
    const knobError = el('span', 'wsf-knob-error');
    knobError.setAttribute('aria-live', 'polite');
    knobBox.append(knobLabel, fieldLabel, knobError);
    side.append(knobBox);
    knob.addEventListener('input', () => { knobError.textContent = ''; turnTo(Number(knob.value)); syncKnob(); });
    knobField.addEventListener('change', () => {
      const v = Number(knobField.value.trim());
      if (knobField.value.trim() === '' || !Number.isFinite(v)) {
        knobField.setAttribute('aria-invalid', 'true');
        knobError.textContent = `Angle: “${knobField.value.slice(0, 20)}” is not a number of degrees; the square keeps its turn.`;
        return;
      }
      knobError.textContent = '';
      turnTo(v);
      syncKnob();
    });
    const snapLabel = el('label', 'wsf-snap');
    snapBox = document.createElement('input');
    snapBox.type = 'checkbox'; snapBox.checked = true;
    snapLabel.append(snapBox, document.createTextNode(' Snap to ¼: dragged handles land on quarter units (untick, or hold Shift, to place them freely)'));
    side.append(snapLabel);
    syncKnob();
    side.append(el('p', 'wsf-help', 'Drag the blue handles in the picture: the image of (0,0) moves the whole square; the images of (1,0) and (0,1) turn, stretch and shear it. The dashed orange outline is the target.'));
    const reset = el('button', 'wsf-reset', 'Start again from the identity');
    reset.type = 'button';
    reset.addEventListener('click', () => { editor.setMatrix(IDENTITY.slice()); syncKnob(); });
    side.append(reset);
  }

  const plot = createPlot(plotBox, core, {
    label: kind === 'manipulate' ? 'the unit square under your transform and the target outline' : 'the unit square and the grid mapped by M',
    className: 'plot-ws',
  });

  let view = null;
  function computeView() {
    const pts = [...mapPoints(core, M, UNIT_SQUARE), [0, 0], [1, 1]];
    if (target) pts.push(...mapPoints(core, target, UNIT_SQUARE));
    if (mark) pts.push(mark);
    if (showDirections) pts.push(...directionImages().map(([, , ix, iy]) => [ix, iy]));
    return fitBounds(pts, { pad: 0.25, minSize: 4 });   // the plot's height follows it (fit: true)
  }

  // The directions d = (1, 0, 0) and e = (0, 1, 0) and their images under M: [dx, dy, ix, iy, name].
  // Only M's linear part acts on a direction, so it is drawn from the origin before and after: a
  // direction has no position, and a translation leaves it exactly where it was.
  function directionImages() {
    return [[1, 0, 'd'], [0, 1, 'e']].map(([dx, dy, name]) => [dx, dy, M[0] * dx + M[1] * dy, M[3] * dx + M[4] * dy, name]);
  }

  // The shapes the labels must not cover: the square before and after M (and the target outline).
  function shapes() {
    const out = [[0, 0, 1, 0, 1, 1, 0, 1]];
    const c = corners(core, M);
    if (c.every(Boolean)) out.push([c[0], c[1], c[3], c[2]].flat());
    if (target) {
      const t = corners(core, target);
      if (t.every(Boolean)) out.push([t[0], t[1], t[3], t[2]].flat());
    }
    return out;
  }

  function draw() {
    if (dragging < 0 || !view) view = computeView();
    const c = corners(core, M);
    plot.draw((p) => {
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addGrid(M, 12, 1, `${BLUE}30`, 1);
      p.addAxes('#3b4350', 1.25);
      addLetterSquare(p, IDENTITY, { fill: '#00000000', stroke: GREY, width: 1.5, dashed: true, letter: '#5c667533' });
      if (target) addLetterSquare(p, target, { fill: `${GHOST}22`, stroke: GHOST, width: 2.5, dashed: true, letter: '' });
      addLetterSquare(p, M, { fill: `${BLUE}33`, stroke: BLUE, width: 2, dashed: false, letter: `${BLUE}99` });
      const labels = [];
      if (showDirections) {
        // a direction (w = 0) keeps its arrow: only the linear part acts on it, and it is drawn from the
        // origin both before (grey) and after (green, on top): under a translation the two coincide
        for (const [dx, dy, ix, iy, name] of directionImages()) {
          p.addArrow(0, 0, dx, dy, GREY, 4);
          p.addArrow(0, 0, ix, iy, GREEN, 2);
          const same = Math.abs(ix - dx) < 1e-9 && Math.abs(iy - dy) < 1e-9;
          const d = `(${fmt(dx)}, ${fmt(dy)}, 0)`, img = `(${fmt(ix)}, ${fmt(iy)}, 0)`;
          labels.push({ x: ix, y: iy, text: same ? `${name} = ${d} ↦ itself` : `${name} = ${d} ↦ ${img}`, anchor: dx ? 'se' : 'nw', color: GREEN });
        }
      }
      const names = ['(0,0)', '(1,0)', '(0,1)', '(1,1)'];
      // each corner's label prefers the side away from the square's centre (so it sits off the square)
      const seen = c.filter(Boolean);
      const mid = seen.reduce((a, q) => [a[0] + q[0] / seen.length, a[1] + q[1] / seen.length], [0, 0]);
      const away = (q) => `${q[1] >= mid[1] ? 'n' : 's'}${q[0] >= mid[0] ? 'e' : 'w'}`;
      c.forEach((q, k) => {
        if (!q) return;
        const handle = kind === 'manipulate' && k < 3;
        p.addPoint(q[0], q[1], handle ? BLUE : '#3b4350', handle ? 7 : 4);
        if (handle) p.addRing(q[0], q[1], '#ffffff', 7, 2);
        labels.push({ x: q[0], y: q[1], text: `${names[k]} ↦ (${fmt(q[0])}, ${fmt(q[1])})`, anchor: away(q), color: BLUE });
      });
      if (mark) {
        p.addRing(mark[0], mark[1], GREEN, 8, 2.5);
        labels.push({ x: mark[0], y: mark[1], text: `c = (${fmt(mark[0])}, ${fmt(mark[1])})`, anchor: 'sw', color: GREEN });
      }
      return labels;
    }, { view, fit: true, avoid: shapes(), listUnplaced: true });
    const words = c.slice(0, 3).map((q, k) => (q ? `${names3[k]} ↦ (${fmt(q[0])}, ${fmt(q[1])})` : `${names3[k]} ↦ ∞`));
    readout.textContent = words.join('; ') + '.';
  }
  const names3 = ['(0, 0)', '(1, 0)', '(0, 1)'];

  // ---- dragging the three handles (manipulate) ------------------------------------------------
  let dragging = -1;
  function toWorld(e) {
    const r = plot.canvas.getBoundingClientRect();
    return plot.gl ? plot.gl.screenToWorld(e.clientX - r.left, e.clientY - r.top) : null;
  }
  function onDown(e) {
    if (!plot.gl) return;
    const r = plot.canvas.getBoundingClientRect();
    const c = corners(core, M);
    let best = -1, bestD = 16;
    for (let k = 0; k < 3; k++) {
      if (!c[k]) continue;
      const s = plot.gl.worldToScreen(c[k][0], c[k][1]);
      const d = Math.hypot(s.x - (e.clientX - r.left), s.y - (e.clientY - r.top));
      if (d < bestD) { bestD = d; best = k; }
    }
    if (best < 0) return;
    dragging = best;
    plot.canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  }
  function onMove(e) {
    if (dragging < 0) return;
    const w = toWorld(e);
    if (!w) return;
    const free = e.shiftKey || !snapBox.checked;
    const snap = (v) => (free ? v : Math.round(v * 4) / 4);  // quarter units while "Snap to ¼" is ticked
    const c = corners(core, M).map((q) => q || [0, 0]);
    const p = [snap(w.x), snap(w.y)];
    if (dragging === 0) {   // the image of (0,0) slides the whole square: the linear part stays
      const dx = p[0] - c[0][0], dy = p[1] - c[0][1];
      for (const q of c) { q[0] += dx; q[1] += dy; }
    } else c[dragging] = p;
    const [o, ex, ey] = c;
    M = [ex[0] - o[0], ey[0] - o[0], o[0], ex[1] - o[1], ey[1] - o[1], o[1], 0, 0, 1];
    editor.setMatrix(M.slice(), { silent: true });
    syncKnob();
    draw();
  }
  function onUp() { if (dragging >= 0) { dragging = -1; view = null; draw(); } }
  if (kind === 'manipulate') {
    plot.canvas.addEventListener('pointerdown', onDown);
    plot.canvas.addEventListener('pointermove', onMove);
    plot.canvas.addEventListener('pointerup', onUp);
    plot.canvas.addEventListener('pointercancel', onUp);
    plot.canvas.style.touchAction = 'none';
    plot.canvas.style.cursor = 'grab';
  }

  const ro = new ResizeObserver(() => { if (dragging < 0) { view = null; draw(); } });
  ro.observe(plotBox);
  draw();

  return {
    editor,
    getMatrix: () => M.slice(),
    unmount() { ro.disconnect(); plot.destroy(); editor.destroy(); root.remove(); },
  };
}
