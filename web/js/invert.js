// invert.js — the "Invert" figure: M and M⁻¹. The shape (unit square with the letter F, corner (1, 1)
// marked) mapped by M, then mapped back by M⁻¹. A singular M (det = 0) says why it cannot be undone and
// shows what collapses (the square onto a segment or a single point).
//
// Deep link / mount params (URLSearchParams):
//   #fig=invert&m=R(30)          the expression for M (default T(2,1) R(30) S(1.5,1))
// A singular M is shown by invert-singular.js, fetched the first time it is needed.
// mount(container, { core, params }) -> { unmount(), editor }
import { createMatrixEditor, addPresetButtons } from './matrix-editor.js';
import { matrixToMathML } from './mathml.js';
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, addLetterSquare, mapPoint, mapPoints, fmt, fmtPoint } from './plot.js';
import { evalTransform, invert, classify, det, compose } from './core.js';
import { formatNumber } from './display.js';

const DEFAULT_M = 'T(2,1) R(30) S(1.5,1)';
const PRESETS = [
  ['T(2,1) R(30) S(1.5,1)', 'scale, rotate, translate'],
  ['R(30)', 'rotation: M⁻¹ = Mᵀ'],
  ['H(1,0)', 'shear'],
  ['Rey', 'reflection'],
  ['S(0,1)', 'scale x by 0 (singular)'],
  ['S(0)', 'scale by 0 (singular)'],
  ['[1 0 0; 0 1 0; 0.3 0.2 1]', 'projective'],
];
const BLUE = '#2457c5', GREEN = '#1b7f3b';


export async function mount(container, { core, params = new URLSearchParams() } = {}) {
  const root = document.createElement('section');
  root.className = 'figure figure-invert';
  root.setAttribute('aria-labelledby', 'invert-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="invert-title">Invert: M and M⁻¹</h1>
      <p class="lead">M⁻¹ undoes M: mapping a shape by M and then by M⁻¹ brings every point back, because
        M⁻¹·M = I. For a product the steps are undone in reverse order, (A·B)⁻¹ = B⁻¹·A⁻¹. When det M = 0,
        M squashes the plane and nothing can undo it.</p>
    </header>
    <div class="invert-layout">
      <div class="side">
        <div class="slot-m"></div>
        <div class="presets" role="group" aria-label="Example matrices"></div>
        <div class="readout">
          <div class="math-m"></div>
          <div class="math-inv" aria-live="polite"></div>
          <p class="det-line"></p>
          <p class="check-line"></p>
        </div>
        <div class="singular" role="alert" hidden></div>
        <p class="deeplink-row"><a class="deeplink" href="#fig=invert">Link to this figure</a></p>
      </div>
      <div class="invert-panels">
        <figure class="panel panel-forward">
          <figcaption><h2>M maps the shape</h2><p class="mapping map-forward"></p></figcaption>
          <div class="plot-slot"></div>
          <p class="caption"><span class="swatch sw-orig"></span> original <span class="swatch sw-final" style="--hue:${BLUE}"></span> mapped by M · grid: the plane deformed by M</p>
        </figure>
        <figure class="panel panel-back">
          <figcaption><h2 class="back-title">M⁻¹ maps it back</h2><p class="mapping map-back"></p></figcaption>
          <div class="plot-slot"></div>
          <p class="caption back-caption"></p>
        </figure>
      </div>
    </div>`;
  container.appendChild(root);

  const editor = createMatrixEditor(root.querySelector('.slot-m'), {
    core, name: 'M', title: 'M', value: evalTransform(core, DEFAULT_M).matrix, onChange: update,
  });
  editor.setExpression(params.get('m') || DEFAULT_M, { silent: true });

  addPresetButtons(root.querySelector('.presets'), PRESETS, editor);

  const fwd = createPlot(root.querySelector('.panel-forward .plot-slot'), core, { label: '', className: 'plot-invert' });
  const back = createPlot(root.querySelector('.panel-back .plot-slot'), core, { label: '', className: 'plot-invert' });
  const el = (s) => root.querySelector(s);
  let singularView = null;
  const loadSingular = () => import('./invert-singular.js').then((m) => { singularView = m; });
  const backMsg = document.createElement('div');
  backMsg.className = 'plot-message';
  backMsg.hidden = true;
  back.element.appendChild(backMsg);

  function update() {
    const M = editor.getMatrix();
    const inv = invert(core, M);
    const cls = classify(core, M);
    const detM = det(core, M);
    el('.math-m').innerHTML = matrixToMathML(M, { label: 'M' });
    el('.det-line').textContent = `det M = ${detM === null ? 'too large for double precision' : fmt(detM, 4)}`;
    const corner = mapPoint(core, M, 1, 1);
    el('.map-forward').textContent = `(1, 1) ↦ ${fmtPoint(corner)}`;
    const fwdPts = [...mapPoints(core, IDENTITY, UNIT_SQUARE), ...mapPoints(core, M, UNIT_SQUARE)];
    const singular = el('.singular');
    root.dataset.invertible = String(inv.ok);

    if (inv.ok) {
      const Minv = inv.matrix;
      el('.math-inv').innerHTML = matrixToMathML(Minv, { label: 'M⁻¹' });
      const I = compose(core, M, Minv).matrix;  // first M, then M⁻¹
      // said in words: the product is I, or I up to rounding in the last digits of the entries
      const err = Math.max(...I.map((v, i) => Math.abs(v - IDENTITY[i])));
      let note = err < 1e-12
        ? 'M⁻¹·M = I: mapping by M and then by M⁻¹ brings every point back'
        : `M⁻¹·M = I up to rounding (its entries differ from I's by at most ${formatNumber(err, { significant: 2 })})`;
      if (cls.isRigid && cls.isLinear && !cls.reflection) note += ' · a rotation: M⁻¹ is its transpose Mᵀ';
      el('.check-line').textContent = note;
      singular.hidden = true;
      singular.textContent = '';
      el('.back-title').textContent = 'M⁻¹ maps it back';
      const backCorner = mapPoint(core, Minv, corner.x, corner.y);
      el('.map-back').textContent = corner.atInfinity ? '(1, 1) went to infinity' : `${fmtPoint(corner)} ↦ ${fmtPoint(backCorner)}`;
      el('.back-caption').innerHTML = `<span class="swatch sw-final" style="--hue:${BLUE}"></span> the image under M (dashed)
        <span class="swatch sw-back"></span> mapped back by M⁻¹: the original again · grid: the plane deformed by M⁻¹`;
      backMsg.hidden = true;
      const view = fitBounds(fwdPts, { minSize: 3 });
      drawForward(M, corner, view);
      back.canvas.setAttribute('aria-label', 'The image under M mapped back by the inverse onto the original unit square.');
      back.draw((p) => {
        p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
        p.addGrid(Minv, 12, 1, `${GREEN}30`, 1);
        p.addAxes('#3b4350', 1.25);
        addLetterSquare(p, M, { fill: '', stroke: `${BLUE}aa`, width: 1.5, dashed: true, letter: `${BLUE}55` });
        addLetterSquare(p, compose(core, M, Minv).matrix, { fill: `${GREEN}40`, stroke: GREEN, width: 2.5, dashed: false, letter: GREEN });
        const labels = [];
        if (!corner.atInfinity) {
          p.addPoint(corner.x, corner.y, `${BLUE}aa`, 4);
          if (!backCorner.atInfinity) p.addArrow(corner.x, corner.y, backCorner.x, backCorner.y, GREEN, 1.75);
          labels.push({ x: corner.x, y: corner.y, text: fmtPoint(corner), anchor: 'ne', color: BLUE });
        }
        p.addPoint(1, 1, GREEN, 5);
        labels.push({ x: 1, y: 1, text: '(1, 1)', anchor: 'nw', color: GREEN });
        return labels;
      }, { view, fit: true });
    } else if (singularView) {
      singularView.show({ core, el, M, inv, cls, corner, view: fitBounds(fwdPts, { minSize: 3 }), back, backMsg, drawForward });
    } else {   // the singular case's words and picture are fetched the first time they are needed
      loadSingular().then(update);
    }
    el('.deeplink').href = `#fig=invert&m=${encodeURIComponent(editor.getExpression() || literal(M))}`;
  }

  function literal(M) {
    const m = M.map((v) => core.formatNumber(v));
    return `[${m.slice(0, 3).join(' ')}; ${m.slice(3, 6).join(' ')}; ${m.slice(6).join(' ')}]`;
  }

  function drawForward(M, corner, view) {
    fwd.canvas.setAttribute('aria-label', `The unit square with the letter F, and its image under M; (1, 1) goes to ${fmtPoint(corner)}.`);
    fwd.draw((p) => {
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addGrid(M, 12, 1, `${BLUE}30`, 1);
      p.addAxes('#3b4350', 1.25);
      addLetterSquare(p, IDENTITY, { fill: '#5c667522', stroke: '#5c6675', width: 1.5, dashed: true, letter: '#5c667566' });
      addLetterSquare(p, M, { fill: `${BLUE}40`, stroke: BLUE, width: 2.5, dashed: false, letter: BLUE });
      p.addPoint(1, 1, '#3b4350', 4);
      const labels = [{ x: 1, y: 1, text: '(1, 1)', anchor: 'nw', className: 'lab-orig' }];
      if (!corner.atInfinity) {
        p.addArrow(1, 1, corner.x, corner.y, BLUE, 1.75);
        p.addPoint(corner.x, corner.y, BLUE, 5);
        labels.push({ x: corner.x, y: corner.y, text: fmtPoint(corner), anchor: 'ne', color: BLUE });
      }
      return labels;
    }, { view, fit: true });
  }

  if (!invert(core, editor.getMatrix()).ok) await loadSingular();
  update();
  return { editor, unmount() { fwd.destroy(); back.destroy(); root.remove(); } };
}
