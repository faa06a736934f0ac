// decompose-figure.js — Classify's decompositions as a figure (loaded when the panel is opened or the
// link asks for it with decomp=, so the Classify view itself stays small). For the linear part A of M:
//   SVD    A = R(α)·diag(σ1, σ2)·R(β): the unit circle step by step, right to left — after R(β) (still
//          the circle, turned), after diag(σ1, σ2) (an axis-aligned ellipse), after R(α) (the image under A);
//          and A⁻¹ = R(−β)·diag(1/σ1, 1/σ2)·R(−α), the inverse read off the same factors.
//   polar  A = Q·P: after the symmetric stretch P, after the rotation (or reflection) Q.
//   eigen  the real eigenvectors v drawn with their images A·v = λ·v (none when they are complex).
// A marked point x on the unit circle (angle in a typed field, arrow keys step it by 5°; or drag in the
// picture) is followed through the steps. Every number comes from the core (decompose, compose,
// evalTransform) and is spelled by display.js.
// mountDecomposition(container, { core, mode }) -> { update(M, cls), setMode(m), setStep(k), destroy() }
import { createPlot, fitBounds, IDENTITY, circlePoints, mapPoint, mapPoints, fmt, fmtPoint } from './plot.js';
import { evalTransform, compose, decompose } from './core.js';
import { DECOMP_MODES } from './hash-params.js';

const HUE = ['#5c6675', '#7a4fc0', '#d0612a', '#2457c5'];
const TITLES = { svd: 'SVD', polar: 'Polar', eigen: 'Eigenvectors' };
const SAME = 1e-9;   // relative: equal singular values, a zero angle (the readings in words)
// The marked point's typed angle, in degrees: within ±this (a larger or non-finite one is refused, the
// field is marked invalid and the last good angle stays).
export const ANGLE_MAX_ABS = 3600;

// A 2x2 [a, b, c, d] as the 3x3 linear map; the linear part of a 3x3 (m22 divided out, as the core does).
const lift = ([a, b, c, d]) => [a, b, 0, c, d, 0, 0, 0, 1];
// An angle as the direction of a line, in [0°, 180°).
const lineDeg = (deg) => ((deg % 180) + 180) % 180;
// A primitive at full precision (String(x) spells a double exactly): the core builds its matrix.
const prim = (core, name, ...args) => evalTransform(core, `${name}(${args.map(String).join(',')})`).matrix;

// The steps of a mode for the decomposition d: [{ label, matrix (the factor), product (so far) }].
function stepsOf(core, mode, d) {
  const chain = (factors) => {
    let P = IDENTITY;
    return factors.map(([label, F]) => { P = compose(core, P, F).matrix; return { label, matrix: F, product: P }; });
  };
  if (mode === 'svd') {
    return chain([[`R(${fmt(d.svdBetaDeg)}°)`, prim(core, 'R', d.svdBetaDeg)],
      [`diag(${fmt(d.sigma1)}, ${fmt(d.sigma2)})`, prim(core, 'S', d.sigma1, d.sigma2)],
      [`R(${fmt(d.svdAlphaDeg)}°)`, prim(core, 'R', d.svdAlphaDeg)]]);
  }
  if (mode === 'polar') {
    return chain([['P (symmetric stretch)', lift(d.polarP)],
      [`Q (${d.reflection ? 'reflection' : 'rotation'} by ${fmt(d.rotationDeg)}°)`, lift(d.polarQ)]]);
  }
  return [];
}

// What a symmetric stretch does, in words (A = Q·P with Q = I): "scale σ1 along the θ° direction …".
export function stretchWords(d) {
  if (d.reflection || Math.abs(d.rotationDeg) > SAME) return '';
  if (Math.abs(d.sigma1 - d.sigma2) <= SAME * Math.max(1, d.sigma1)) return `a uniform scale by ${fmt(d.sigma1)}`;
  const along = lineDeg(d.svdAlphaDeg);
  return `a scale by ${fmt(d.sigma1)} along the ${fmt(along)}° direction and by ${fmt(d.sigma2)} along the ${fmt(lineDeg(along + 90))}° direction`;
}

export function mountDecomposition(container, { core, mode = 'svd' } = {}) {
  const root = document.createElement('div');
  root.className = 'decomp-figure';
  root.innerHTML = `
    <div class="dc-modes" role="radiogroup" aria-label="Decomposition">${DECOMP_MODES.map((m) => `
      <label><input type="radio" name="dc-mode" value="${m}"> ${TITLES[m]}</label>`).join('')}</div>
    <p class="dc-formula" aria-live="polite"></p>
    <p class="dc-words"></p>
    <label class="dc-step-row">Step <input type="range" class="dc-step" min="0" max="3" step="1" value="3"
      aria-label="Step of the decomposition"> <output class="dc-step-out"></output></label>
    <div class="dc-plot"></div>
    <label class="dc-angle-row">Point x on the unit circle at
      <input type="number" class="dc-angle" step="5" value="30" aria-label="Angle of the marked point x on the unit circle, in degrees">°</label>
    <ol class="dc-images" aria-label="The marked point after each step"></ol>
    <p class="dc-inverse"></p>
    <dl class="decomp"></dl>`;
  container.appendChild(root);
  const $ = (s) => root.querySelector(s);
  const plot = createPlot($('.dc-plot'), core, { label: '', className: 'plot-decomp' });
  const stepInput = $('.dc-step'), angleInput = $('.dc-angle');
  let M = IDENTITY, cls = null, angle = 30, d = null, steps = [];

  root.querySelectorAll('input[name="dc-mode"]').forEach((r) => {
    r.checked = r.value === mode;
    r.addEventListener('change', () => { if (r.checked) setMode(r.value); });
  });
  stepInput.addEventListener('input', draw);
  angleInput.addEventListener('input', () => {
    const v = Number(angleInput.value);
    if (angleInput.value.trim() !== '' && Math.abs(v) <= ANGLE_MAX_ABS) { angle = v; angleInput.removeAttribute('aria-invalid'); draw(); }
    else angleInput.setAttribute('aria-invalid', 'true');   // the last good angle stays
  });

  // drag: the marked point follows the pointer's direction from the origin
  let dragging = false;
  function dragTo(e) {
    if (!plot.gl) return;
    const r = plot.canvas.getBoundingClientRect();
    const w = plot.gl.screenToWorld(e.clientX - r.left, e.clientY - r.top);
    if (!(Math.hypot(w.x, w.y) > 1e-6)) return;
    angle = Math.round((Math.atan2(w.y, w.x) * 180) / Math.PI);
    angleInput.value = String(angle);
    angleInput.removeAttribute('aria-invalid');
    draw();
  }
  plot.canvas.addEventListener('pointerdown', (e) => { dragging = true; plot.canvas.setPointerCapture(e.pointerId); dragTo(e); e.preventDefault(); });
  plot.canvas.addEventListener('pointermove', (e) => { if (dragging) dragTo(e); });
  const stop = () => { dragging = false; };
  plot.canvas.addEventListener('pointerup', stop);
  plot.canvas.addEventListener('pointercancel', stop);
  plot.canvas.style.touchAction = 'none';
  plot.canvas.style.cursor = 'grab';

  function setMode(m) {
    mode = DECOMP_MODES.includes(m) ? m : 'svd';
    root.querySelectorAll('input[name="dc-mode"]').forEach((r) => { r.checked = r.value === mode; });
    root.dataset.mode = mode;
    update(M, cls);
  }

  function update(matrix, c) {
    M = matrix; cls = c;
    const r = decompose(core, M);
    const dl = $('.decomp');
    dl.replaceChildren();
    if (!r.ok) {   // e.g. entries too large: the core's message; the picture keeps its last state
      $('.dc-formula').textContent = `No decomposition: ${r.error}`;
      return;
    }
    d = r;
    const rows = c && c.kind === 'projective'
      ? [['Note', 'the bottom row is not (0 0 1): these are the decompositions of the upper-left 2×2 only.']] : [];
    rows.push(
      ['Rotation · scale · shear', `R(${fmt(d.thetaDeg)}°) · [${fmt(d.scaleX)} ${fmt(d.shear)}; 0 ${fmt(d.scaleY)}]`],
      ['SVD', svdWords(d, c)],
      ['Polar', `rotation ${fmt(d.rotationDeg)}°${d.reflection ? ' with a reflection' : ''} × symmetric stretch`],
      ['Eigenvalues', d.eigenReal ? `${fmt(d.eigenvalues[0])}, ${fmt(d.eigenvalues[1])}` : 'complex (a turn: no real eigenvector)'],
    );
    for (const [k, v] of rows) {
      const dt = document.createElement('dt'); dt.textContent = k;
      const dd = document.createElement('dd'); dd.textContent = v;
      dl.append(dt, dd);
    }
    steps = stepsOf(core, mode, d);
    stepInput.max = String(steps.length);
    stepInput.value = String(steps.length);
    $('.dc-step-row').hidden = steps.length === 0;
    const formula = {
      svd: `A = R(${fmt(d.svdAlphaDeg)}°) · diag(${fmt(d.sigma1)}, ${fmt(d.sigma2)}) · R(${fmt(d.svdBetaDeg)}°), read right to left`,
      polar: `A = Q · P: first the symmetric stretch P, then the ${d.reflection ? 'reflection' : 'rotation'} Q by ${fmt(d.rotationDeg)}°`,
      eigen: d.eigenReal
        ? `A·v = λ·v: λ₁ = ${fmt(d.eigenvalues[0])} along (${fmt(d.eigenvectors[0][0])}, ${fmt(d.eigenvectors[0][1])}), λ₂ = ${fmt(d.eigenvalues[1])} along (${fmt(d.eigenvectors[1][0])}, ${fmt(d.eigenvectors[1][1])})`
        : 'The eigenvalues are complex: A turns every direction, so no real eigenvector is drawn.',
    }[mode];
    $('.dc-formula').textContent = formula;
    const words = stretchWords(d);
    $('.dc-words').textContent = words ? `A is symmetric: ${words}.` : '';
    $('.dc-inverse').textContent = inverseWords(d);
    draw();
  }

  // A⁻¹ through the SVD: the factors reversed, each inverted (R(θ)⁻¹ = R(−θ), diag⁻¹ = 1/σ).
  function inverseWords(dd) {
    if (!(Math.abs(dd.sigma2) > 0)) return `A has σ2 = 0: it flattens the plane onto a line, so it has no inverse (no 1/σ2).`;
    return `Inverse through the SVD: A⁻¹ = R(${fmt(-dd.svdBetaDeg)}°) · diag(${fmt(1 / dd.sigma1)}, ${fmt(1 / dd.sigma2)}) · R(${fmt(-dd.svdAlphaDeg)}°): the factors in reverse order, each undone.`;
  }

  function draw() {
    if (!d) return;
    const k = Math.max(0, Math.min(steps.length, Number(stepInput.value) || 0));
    root.dataset.step = String(k);
    const P = k === 0 ? IDENTITY : steps[k - 1].product;
    const prev = k <= 1 ? IDENTITY : steps[k - 2].product;
    $('.dc-step-out').textContent = steps.length
      ? (k === 0 ? 'the unit circle' : `after ${steps[k - 1].label}${k === steps.length ? ' = A' : ''}`) : '';
    const rad = (angle * Math.PI) / 180;
    const x = [Math.cos(rad), Math.sin(rad)];
    const list = $('.dc-images');
    list.replaceChildren();
    const addItem = (text) => { const li = document.createElement('li'); li.textContent = text; list.append(li); };
    addItem(`x = ${fmtPoint({ x: x[0], y: x[1] })}`);
    steps.forEach((s, i) => addItem(`after ${s.label}: ${fmtPoint(mapPoint(core, s.product, x[0], x[1]))}${i === steps.length - 1 ? ' = A·x' : ''}`));
    const A = linear(M);
    if (mode === 'eigen') addItem(`A·x = ${fmtPoint(mapPoint(core, A, x[0], x[1]))}`);
    const circle = circlePoints(0, 0, 1, 96);
    const eig = mode === 'eigen' && d.eigenReal ? d.eigenvectors.map((v, i) => [v, d.eigenvalues[i]]) : [];
    const pts = [[-1, -1], [1, 1], ...mapPoints(core, A, circle), ...eig.flatMap(([v, l]) => [[v[0] * l, v[1] * l]])];
    const view = fitBounds(pts, { pad: 0.2, minSize: 3 });
    const img = mapPoint(core, mode === 'eigen' ? A : P, x[0], x[1]);
    plot.canvas.setAttribute('aria-label', `The unit circle ${mode === 'eigen' ? 'and its image under A' : $('.dc-step-out').textContent}; the point x at ${fmt(angle)}° lands at ${fmtPoint(img)}.`);
    plot.draw((p) => {
      p.setBackground('#ffffff');
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addAxes('#3b4350', 1.25);
      p.addPolyline(IDENTITY, circle, HUE[0], 1.25, true, true);
      const labels = [];
      if (mode === 'eigen') {
        p.addPolyline(A, circle, HUE[3], 2, false, true);
        eig.forEach(([v, l], i) => {
          p.addPolyline(IDENTITY, [-v[0] * 40, -v[1] * 40, v[0] * 40, v[1] * 40], '#1b8f6a66', 1, true, false);
          p.addArrow(0, 0, v[0], v[1], '#1b8f6a', 2);
          p.addArrow(0, 0, v[0] * l, v[1] * l, HUE[3], 2.5);
          labels.push({ x: v[0] * l, y: v[1] * l, text: `λ${i ? '₂' : '₁'}v = ${fmt(l)}·v`, className: 'lab-final', anchor: 'ne', color: HUE[3] });
        });
      } else {
        if (k > 1) p.addPolyline(prev, circle, `${HUE[k - 1]}66`, 1.5, false, true);
        if (k > 0) p.addPolyline(P, circle, HUE[k], 2.5, false, true);
        // the axes of the current ellipse: the images of x's two reference directions e1, e2
        p.addArrow(0, 0, ...xy(mapPoint(core, P, 1, 0)), `${HUE[k]}aa`, 1.5);
        p.addArrow(0, 0, ...xy(mapPoint(core, P, 0, 1)), `${HUE[k]}aa`, 1.5);
      }
      p.addPoint(x[0], x[1], HUE[0], 4);
      labels.push({ x: x[0], y: x[1], text: 'x', className: 'lab-orig', anchor: 'nw' });
      if (k > 0 || mode === 'eigen') {
        p.addArrow(x[0], x[1], img.x, img.y, `${HUE[3]}99`, 1.5);
        p.addPoint(img.x, img.y, HUE[3], 5);
        labels.push({ x: img.x, y: img.y, text: fmtPoint(img), className: 'lab-final', anchor: 'ne', color: HUE[3] });
      }
      return labels;
    }, { view, fit: true });
  }
  const xy = (q) => [q.x, q.y];
  // the linear part of M as a 3x3 (no translation; m22 divided out, the bottom row left out as the core does)
  function linear(m) {
    const w = m[8] !== 0 ? m[8] : 1;
    return [m[0] / w, m[1] / w, 0, m[3] / w, m[4] / w, 0, 0, 0, 1];
  }

  setMode(mode);
  return {
    update, setMode,
    setStep(k) { stepInput.value = String(k); draw(); },
    destroy() { plot.destroy(); root.remove(); },
  };
}

// The SVD in words. Equal singular values leave its two rotations arbitrary (R(15°)·diag(1, 1)·R(15°) is
// just R(30°)), so then it says what the map is: a turn (or a reflection) and a uniform scale, or none.
export function svdWords(d, c) {
  const s = d.sigma1;
  if (!(Math.abs(d.sigma1 - d.sigma2) <= 1e-9 * Math.max(1, Math.abs(s))) || !(s > 0)) {
    return `R(${fmt(d.svdAlphaDeg)}°) · diag(${fmt(d.sigma1)}, ${fmt(d.sigma2)}) · R(${fmt(d.svdBetaDeg)}°)`;
  }
  const reflection = c ? c.reflection : d.reflection;
  const still = Math.abs(d.rotationDeg) < 1e-9;
  const turn = reflection ? 'a reflection' : still ? 'no turn' : `a rotation by ${fmt(d.rotationDeg)}°`;
  if (Math.abs(s - 1) < 1e-9) return still && !reflection ? 'the identity: no turn, no stretch' : `${turn}: no stretch (both singular values are 1)`;
  return `${turn} and a uniform scale by ${fmt(s)}: no direction is stretched more than another`;
}
