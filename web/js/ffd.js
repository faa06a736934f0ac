// ffd.js — the "Free-form deformation" figure (RPI lecture 1's "general transformation"): a house with a grid of
// straight lines over it, deformed three ways side by side (stacked on a phone):
//   FFD        a bivariate Bezier lattice of n x n control points (Sederberg–Parry in 2D): each control point is
//              dragged with the pointer, moved with the arrow keys when its handle has the focus (Shift: 5x), or
//              typed; straight lines bend
//   affine     the 2x3 map fixed by three corner control points: lines stay lines, parallels stay parallel
//   projective the 3x3 homography fixed by the four corner control points: lines stay lines, parallels meet
// Under each panel the largest bend of a straight line of the shape (the distance of its image from the chord
// through the image's ends), computed by the core: 0 for the affine and projective cases.
//
// Deep link / mount params:  #fig=ffd&n=4&p=1,2,1.5,3   n control points per side (2..5); p=i,j,x,y puts
// control point (i, j) at (x, y). Every number comes from the core (src/core/deform/ffd.hpp through
// src/web/3d/bindings_ffd.cpp); typed numbers are read by the core's evalNumber.
// mount(container, { params }) -> { unmount(), state() }
import { formatEntry } from './display.js';
import { el, vecText, num, linkCss, load3d, call3d, createView3d, createHandle, createVectorField, rayPlane, colour } from './fig3d-util.js';

export const FFD_LIMITS = Object.freeze({ MIN_N: 2, MAX_N: 5, KEY_STEP: 0.1, MAX_ABS: 100 });
const C = { grid: '#9aa3b2', house: '#2457c5', net: '#d0612a', rest: '#d0612a', bend: '#c02a5a', box: '#5c6675' };
const SIZES = [[2, '2 × 2 (degree 1, bilinear)'], [3, '3 × 3 (degree 2)'], [4, '4 × 4 (degree 3)'], [5, '5 × 5 (degree 4)']];

function matrixTable(rows, cls, label) {
  const body = rows.map((r) => `<tr>${r.map((x) => `<td>${formatEntry(x, 4)}</td>`).join('')}</tr>`).join('');
  return `<div class="ff-wrap"><table class="ff-matrix ${cls}" aria-label="${label}"><tbody>${body}</tbody></table></div>`;
}
const bendText = (b) => (b === 0 ? '0 (every straight line stays straight)' : num(b, 4));

export async function mount(container, { params = new URLSearchParams() } = {}) {
  linkCss('ffd');
  const m3 = await load3d();
  const ask = (n, control) => call3d(m3, 'figFfd', JSON.stringify(control ? { nu: n, nv: n, control } : { nu: n, nv: n }));

  const problems = [];
  let n = 3;
  if (params.has('n')) {
    const v = Number(params.get('n'));
    if (Number.isInteger(v) && ask(v).ok) n = v; else problems.push(`n=${params.get('n')} is not a lattice size 2 to 5; 3 is used`);
  }
  let last = ask(n).j;
  let control = last.control.map((p) => p.slice());
  if (params.has('p')) {
    const a = params.get('p').split(',').map((s) => (s.trim() === '' ? NaN : Number(s)));
    const ok = a.length === 4 && a.every(Number.isFinite) && Number.isInteger(a[0]) && Number.isInteger(a[1]) && a[0] >= 0 && a[1] >= 0 && a[0] < n && a[1] < n;
    const next = control.map((p) => p.slice());
    if (ok) next[a[1] * n + a[0]] = [a[2], a[3]];
    const r = ok ? ask(n, next) : null;
    if (r && r.ok) { control = next; last = r.j; } else problems.push(`p=${params.get('p')} is not i,j,x,y for a control point (i, j < n, |x|, |y| ≤ 100); the lattice is left undisturbed`);
  }
  let sel = 0;

  const root = el('section', 'figure figure-ffd');
  root.setAttribute('aria-labelledby', 'ff-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="ff-title">A general transformation: free-form deformation beside affine and projective maps</h1>
      <p class="lead">Drag a control point of the lattice (or select it and use the arrow keys, or type it). The free-form
        deformation (Sederberg–Parry, in the plane: FFD(p) = Σ Bᵢ(s) Bⱼ(t) Pᵢⱼ with Bernstein weights) bends the house's straight
        lines. The affine map fixed by three corners and the homography fixed by the four corners keep every line straight.</p>
    </header>
    <div class="ff-controls f3-controls">
      <div class="f3-field"><label for="ff-size">The lattice</label> <select id="ff-size"></select></div>
      <div class="f3-field"><label for="ff-sel">The selected control point</label> <select id="ff-sel"></select></div>
      <div class="ff-typed"></div>
      <button type="button" class="ff-reset">Reset the lattice</button>
      <p class="deeplink-row"><a class="deeplink" href="#fig=ffd">Link to this figure</a></p>
    </div>
    <p class="ff-problem dp-message" role="status" hidden></p>
    <p id="ff-msg" class="dp-message" role="alert" hidden></p>
    <div class="ff-panels">
      <section class="ff-panel ff-ffd" style="--hue:${C.net}" aria-labelledby="ff-f-title">
        <h2 id="ff-f-title">Free-form deformation</h2><div class="ff-slot-f"></div>
        <p class="ff-bend ff-f-bend" aria-live="polite"></p><p class="f3-note ff-f-note"></p>
      </section>
      <section class="ff-panel ff-aff" style="--hue:#1e8a4c" aria-labelledby="ff-a-title">
        <h2 id="ff-a-title">Affine (2 × 3): three corners</h2><div class="ff-slot-a"></div>
        <p class="ff-bend ff-a-bend" aria-live="polite"></p><div class="ff-a-matrix"></div>
      </section>
      <section class="ff-panel ff-proj" style="--hue:#8a5cc7" aria-labelledby="ff-p-title">
        <h2 id="ff-p-title">Projective (3 × 3): four corners</h2><div class="ff-slot-p"></div>
        <p class="ff-bend ff-p-bend" aria-live="polite"></p><div class="ff-p-matrix"></div>
      </section>
    </div>
    <p class="caption ff-legend"></p>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.ff-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.ff-problem').hidden = false; }
  $('.ff-legend').innerHTML = [[C.house, 'the house'], [C.grid, 'the grid lines'], [C.net, 'the lattice (control points)'], [C.bend, 'the most bent line']]
    .map(([c, t]) => `<span class="swatch lin-swatch" style="--hue:${c}"></span> ${t}`).join('  ');
  const msg = $('#ff-msg');

  let handles = [];   // the FFD panel's control point buttons (made below)
  // ---- three flat views (the plane z = 0 seen head-on; they do not turn) ----
  const flat = (slot, label, which) => {
    const v = createView3d(slot, m3, { label, yaw: 0, pitch: 0, dist: 9, fovy: 40, target: [2, 2, 0], fitHalfWidth: 3, draw: (p) => draw(p, which), onView: which === 'ffd' ? () => placeHandles() : undefined });
    const wrap = v.canvas.closest('.f3-canvas-wrap');
    for (const type of ['pointerdown', 'keydown']) wrap.addEventListener(type, (e) => { if (e.target === v.canvas) e.stopPropagation(); }, true);
    v.canvas.tabIndex = -1;
    v.canvas.removeAttribute('aria-roledescription');
    return v;
  };
  const vf = flat($('.ff-slot-f'), 'The free-form deformation of the house and its grid, with the lattice', 'ffd');
  const va = flat($('.ff-slot-a'), 'The affine image of the house and its grid', 'affine');
  const vp = flat($('.ff-slot-p'), 'The projective image of the house and its grid', 'projective');
  const views = [vf, va, vp];

  function draw(p, which) {
    if (!last) return [];
    const side = last[which], rgba = colour;
    const poly = (lines, c, a, w) => { for (const l of lines) p.addLines(l.flatMap((q) => [q[0], q[1], 0]), ...rgba(c, a), w); };
    const lo = last.box.lo, hi = last.box.hi;
    p.addLines([lo[0], lo[1], 0, hi[0], lo[1], 0, hi[0], hi[1], 0, lo[0], hi[1], 0, lo[0], lo[1], 0], ...rgba(C.box, 0.25), 1);
    if (!side.ok && which !== 'ffd') return [{ at: [2, 2, 0], text: 'no picture (see below)' }];
    poly(side.grid, C.grid, 0.9, 1.2);
    poly(side.outline, C.house, 1, 2.6);
    if (which === 'ffd') {
      const bl = last.ffd.bend_line, line = last.ffd[bl.kind][bl.index];
      if (last.ffd.bend > 0) p.addLines(line.flatMap((q) => [q[0], q[1], 0]), ...rgba(C.bend), 3);
      const segs = [], rest = [];
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
        const a = control[j * n + i];
        if (i + 1 < n) segs.push(a[0], a[1], 0, ...control[j * n + i + 1], 0);
        if (j + 1 < n) segs.push(a[0], a[1], 0, ...control[(j + 1) * n + i], 0);
        const r = last.rest[j * n + i];
        rest.push(r[0], r[1], 0);
      }
      p.addSegments(segs, ...rgba(C.net, 0.8), 1.5);
      for (let k = 0; k < rest.length; k += 3) p.addPoint(rest[k], rest[k + 1], 0, 5, ...rgba(C.rest, 0.35));
      control.forEach((q, k) => p.addPoint(q[0], q[1], 0, k === sel ? 12 : 9, ...rgba(C.net)));
    } else {
      const cs = which === 'affine' ? [[0, 0], [n - 1, 0], [0, n - 1]] : [[0, 0], [n - 1, 0], [n - 1, n - 1], [0, n - 1]];
      for (const [i, j] of cs) p.addPoint(...control[j * n + i], 0, 9, ...rgba(C.net));
    }
    return [];
  }

  // ---- the handles of the FFD panel ----
  function makeHandles() {
    handles.forEach((h) => h.element.remove());
    handles = control.map((_, k) => {
      const i = k % n, j = Math.floor(k / n);
      const h = createHandle(vf, {
        name: `control point P(${i}, ${j})`, color: C.net,
        onDrag: (ray) => { const q = rayPlane(ray, [0, 0, 0], [0, 0, 1]); if (q) { select(k); setPoint(k, [q[0], q[1]]); } },
        onKey: (dx, dy, dz, shift) => { select(k); const s = FFD_LIMITS.KEY_STEP * (shift ? 5 : 1); setPoint(k, [control[k][0] + dx * s, control[k][1] + dy * s]); },
      });
      h.element.addEventListener('focus', () => select(k));
      return h;
    });
  }
  function placeHandles() { handles.forEach((h, k) => h.place([control[k][0], control[k][1], 0])); }

  // ---- controls ----
  const size = $('#ff-size'), selBox = $('#ff-sel');
  SIZES.forEach(([v, t]) => size.append(new Option(t, String(v))));
  size.value = String(n);
  const fillSel = () => {
    selBox.innerHTML = '';
    control.forEach((_, k) => selBox.append(new Option(`P(${k % n}, ${Math.floor(k / n)})`, String(k))));
    selBox.value = String(sel);
  };
  const typed = createVectorField(m3, $('.ff-typed'), { id: 'ff-p', label: 'The selected point', names: ['x', 'y'], value: control[sel], max: FFD_LIMITS.MAX_ABS, onChange: (v) => setPoint(sel, v) });
  function select(k) {
    if (k === sel) return;
    sel = k;
    selBox.value = String(k);
    typed.set(control[k]);
    views.forEach((v) => v.redraw());
  }
  selBox.addEventListener('change', () => select(Number(selBox.value)));
  size.addEventListener('change', () => {
    const v = Number(size.value), r = ask(v);
    if (!r.ok) return;
    n = v; sel = 0; last = r.j; control = last.control.map((p) => p.slice());
    fillSel(); makeHandles(); show();
  });
  $('.ff-reset').addEventListener('click', () => { const r = ask(n); last = r.j; control = last.control.map((p) => p.slice()); typed.set(control[sel]); show(); });

  // Moves control point k to q through the core; a refusal is named and the last good lattice kept.
  function setPoint(k, q) {
    const next = control.map((p) => p.slice());
    next[k] = q;
    const r = ask(n, next);
    if (!r.ok) {
      msg.textContent = `P(${k % n}, ${Math.floor(k / n)}): ${r.error}; the figure keeps ${vecText(control[k], 4)}.`;
      msg.hidden = false;
      root.dataset.error = r.field;
      typed.refuse(msg.textContent);
      return false;
    }
    msg.hidden = true;
    delete root.dataset.error;
    control = next;
    last = r.j;
    if (k === sel) typed.set(q);
    show();
    return true;
  }
  function show() {
    const j = last;
    root.dataset.ffdBend = String(j.ffd.bend);
    $('.ff-f-bend').textContent = `The largest bend of a straight line: ${bendText(j.ffd.bend)}`;
    $('.ff-f-note').textContent = j.ffd.bend > 0 ? `The most bent line (red) is ${j.ffd.bend_line.kind === 'grid' ? 'a grid line' : 'an edge of the house'}: its image is ${num(j.ffd.bend, 4)} away from the straight chord through its ends.` : 'The lattice is an affine image of the regular one: the FFD is that affine map (linear precision).';
    for (const [k, cls, name] of [['affine', 'a', 'The affine map (2 × 3)'], ['projective', 'p', 'The homography (3 × 3)']]) {
      const s = j[k];
      $(`.ff-${cls}-bend`).textContent = s.ok ? `The largest bend of a straight line: ${bendText(s.bend)}` : s.note;
      $(`.ff-${cls}-matrix`).innerHTML = s.matrix ? matrixTable(s.matrix, `ff-m-${cls}`, name) : '';
    }
    const moved = control.map((q, k) => [q, j.rest[k]]).findIndex(([q, r]) => Math.abs(q[0] - r[0]) > 1e-12 || Math.abs(q[1] - r[1]) > 1e-12);
    const pk = moved >= 0 ? moved : sel;
    $('.deeplink').href = `#fig=ffd&n=${n}${moved >= 0 ? `&p=${pk % n},${Math.floor(pk / n)},${num(control[pk][0], 4)},${num(control[pk][1], 4)}` : ''}`;
    vf.canvas.setAttribute('aria-label', `The free-form deformation with a ${n} × ${n} lattice; the largest bend of a straight line is ${num(j.ffd.bend, 4)}`);
    views.forEach((v) => v.now());
  }
  fillSel();
  makeHandles();
  show();
  return {
    state: () => ({ n, sel, control: control.map((p) => p.slice()), figure: last }),
    unmount() { views.forEach((v) => v.destroy()); root.remove(); },
  };
}
