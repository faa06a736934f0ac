// linearity.js — the "Linearity" figure: L(p + q) = L(p) + L(q) and L(a·p) = a·L(p), seen with two
// draggable points p and q, their sum, a multiple a·p, and their images under a map L. For a linear L
// the image of the sum lands exactly on the sum of the images; for a translation (x′ = x + 5) it does
// not, and the figure shows by how much.
//
// Deep link / mount params (URLSearchParams):
//   #fig=linearity&m=H(0.5,0)&p=1,0.5&q=0.5,1.5&a=2   the map L (an expression), p, q, and the factor a
//   mode=picture&m=EXPR   only the picture of a transform: the grid, the unit square and the letter F
//                         before (dashed) and after, without its name or matrix (the worksheet's "name
//                         the transform from its picture" steps)
// Every number shown comes from the core (applyPoint: images, sums and multiples as matrix products;
// evalNumber: the typed a) and is formatted by display.js.
// mount(container, { core, params }) -> { unmount(), state() }
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, addLetterSquare, mapPoints } from './plot.js';
import { evalTransform, evalNumber, applyPoint } from './core.js';
import { decodePoint } from './hash-params.js';
import { formatCoordinate as fmt, formatNumber } from './display.js';
import { createDragPoints, DRAG_LIMITS } from './drag-points.js';

// The CS184 lecture's named examples (lecture 4, "Basic transforms" and "Linear transforms = matrices").
export const NAMED_EXAMPLES = [
  { expr: 'R(45)', name: 'R45: rotate by 45°' },
  { expr: 'T(1,1)', name: 'T(1,1): translate' },
  { expr: 'S(0.5)', name: 'S(0.5): scale' },
  { expr: 'S(0.5,1)', name: 'S(0.5,1): non-uniform scale' },
  { expr: 'Rey', name: 'x′ = −x: reflect' },
  { expr: 'T(5,0)', name: 'x′ = x + 5: translate' },
  { expr: 'H(0.5,0)', name: 'x′ = x + 0.5y: shear' },
];
const DEFAULTS = { m: 'H(0.5,0)', p: [1, 0.5], q: [0.5, 1.5], a: 2 };
// a is a factor within ±A_MAX_ABS (a larger one is refused with a message; the last good a stays)
export const LINEARITY_LIMITS = Object.freeze({ A_MAX_ABS: 10 });
const C = { p: '#2457c5', q: '#d0612a', sum: '#1b8f6a', ap: '#8a5cc7', gap: '#b3261e', ink: '#3b4350', grey: '#5c6675' };
const EPS = 1e-9;

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}
// s·u + t·v for 2D u, v, as the core's product [u v 0; 0 0 1]·(s, t, 1)
function comb(core, u, v, s, t) {
  const r = applyPoint(core, [u[0], v[0], 0, u[1], v[1], 0, 0, 0, 1], s, t);
  return r.ok ? [r.x, r.y] : null;
}
const img = (core, M, [x, y]) => { const r = applyPoint(core, M, x, y); return r.ok && !r.atInfinity ? [r.x, r.y] : null; };
// (a projective L can send a point to infinity: img() is then null)
const pt = (v) => (v ? `(${fmt(v[0])}, ${fmt(v[1])})` : 'a point at infinity');
const same = (a, b) => a && b && Math.abs(a[0] - b[0]) < 1e-6 * (1 + Math.abs(a[0])) && Math.abs(a[1] - b[1]) < 1e-6 * (1 + Math.abs(a[1]));

export function mount(container, { core, params = new URLSearchParams() } = {}) {
  if (params.get('mode') === 'picture') return mountPicture(container, core, params);
  const problems = [];
  const readPoint = (k) => {
    if (!params.has(k)) return DEFAULTS[k].slice();
    const d = decodePoint(params.get(k));
    if (d.ok && d.value.every((c) => Math.abs(c) <= DRAG_LIMITS.MAX_ABS)) return d.value;
    problems.push(`${k}=${params.get(k)} is not a point within ±${DRAG_LIMITS.MAX_ABS}; (${DEFAULTS[k].join(', ')}) is used`);
    return DEFAULTS[k].slice();
  };
  let a = DEFAULTS.a;
  if (params.has('a')) {
    const r = evalNumber(core, params.get('a'));
    if (r.ok && Math.abs(r.value) <= LINEARITY_LIMITS.A_MAX_ABS) a = r.value;
    else problems.push(`a=${params.get('a')} is not a number within ±${LINEARITY_LIMITS.A_MAX_ABS}; ${DEFAULTS.a} is used`);
  }
  let expr = params.get('m') || DEFAULTS.m;
  let M = evalTransform(core, expr);
  if (!M.ok) { problems.push(`m=${expr}: ${M.error}; ${DEFAULTS.m} is used`); expr = DEFAULTS.m; M = evalTransform(core, expr); }
  M = M.matrix;

  const root = el('section', 'figure figure-linearity');
  root.setAttribute('aria-labelledby', 'linearity-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="linearity-title">Linearity: L(p + q) = L(p) + L(q) and L(a·p) = a·L(p)</h1>
      <p class="lead">A map L is <strong>linear</strong> when the image of a sum is the sum of the images and
        the image of a multiple is the multiple of the image. Drag p and q (or use the arrow keys on them),
        pick a map, and see whether the two sides meet. Try a translation: it moves the origin, so it fails.</p>
    </header>
    <div class="lin-layout">
      <div class="side lin-side">
        <fieldset class="lin-maps"><legend>The map L (the lecture's examples)</legend><div class="presets"></div></fieldset>
        <div class="lin-expr"><label for="lin-m">L from an expression</label>
          <input id="lin-m" class="me-expr-input" type="text" autocomplete="off" spellcheck="false" aria-describedby="lin-m-msg">
          <p id="lin-m-msg" class="dp-message" role="alert" hidden></p></div>
        <div class="lin-fields"></div>
        <div class="dp-field"><label for="lin-a">a (a number)</label>
          <input id="lin-a" class="dp-input" type="text" autocomplete="off" spellcheck="false" aria-describedby="lin-a-msg">
          <p id="lin-a-msg" class="dp-message" role="alert" hidden></p></div>
        <p class="lin-problem dp-message" role="status" hidden></p>
        <p class="deeplink-row"><a class="deeplink" href="#fig=linearity">Link to this figure</a></p>
      </div>
      <div class="lin-panels">
        <figure class="panel lin-before"><figcaption><h2>p, q, p + q and a·p</h2></figcaption><div class="plot-slot"></div>
          <p class="caption lin-legend-before"></p></figure>
        <figure class="panel lin-after"><figcaption><h2 class="lin-after-title">Their images under L</h2></figcaption><div class="plot-slot"></div>
          <p class="caption lin-legend-after"></p></figure>
      </div>
    </div>
    <div class="readout lin-readout" aria-live="polite">
      <p class="lin-sum"></p><p class="lin-scale"></p><p class="lin-verdict"></p>
    </div>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.lin-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.lin-problem').hidden = false; }

  const before = createPlot($('.lin-before .plot-slot'), core, { label: '', className: 'plot-linearity' });
  const after = createPlot($('.lin-after .plot-slot'), core, { label: '', className: 'plot-linearity' });
  const pts = createDragPoints(before, core, $('.lin-fields'), [
    { id: 'p', name: 'p', value: readPoint('p'), color: C.p },
    { id: 'q', name: 'q', value: readPoint('q'), color: C.q },
  ], () => update());

  const mInput = $('#lin-m'), mMsg = $('#lin-m-msg');
  mInput.value = expr;
  const setMap = (text) => {
    const r = evalTransform(core, text);
    if (!r.ok) {   // the last good map stays
      mMsg.textContent = `L: ${r.error}${r.column >= 0 ? ` (at column ${r.column + 1})` : ''}; the figure keeps ${expr}.`;
      mMsg.hidden = false;
      mInput.setAttribute('aria-invalid', 'true');
      return;
    }
    mMsg.hidden = true;
    mInput.setAttribute('aria-invalid', 'false');
    expr = text.trim();
    M = r.matrix;
    update();
  };
  mInput.addEventListener('change', () => setMap(mInput.value));
  for (const ex of NAMED_EXAMPLES) {
    const b = el('button', 'preset', ex.name);
    b.type = 'button';
    b.addEventListener('click', () => { mInput.value = ex.expr; setMap(ex.expr); });
    $('.presets').append(b);
  }
  const aInput = $('#lin-a'), aMsg = $('#lin-a-msg');
  aInput.value = formatNumber(a);
  aInput.addEventListener('change', () => {
    const r = evalNumber(core, aInput.value);
    let problem = '';
    if (!r.ok) problem = `a: ${r.error}`;
    else if (Math.abs(r.value) > LINEARITY_LIMITS.A_MAX_ABS) problem = `a: ${formatNumber(r.value)} is too large for the figure: a must be between −${LINEARITY_LIMITS.A_MAX_ABS} and ${LINEARITY_LIMITS.A_MAX_ABS}`;
    aMsg.textContent = problem ? `${problem}; the figure keeps a = ${formatNumber(a)}.` : '';
    aMsg.hidden = !problem;
    aInput.setAttribute('aria-invalid', problem ? 'true' : 'false');
    if (!problem) { a = r.value; update(); }
  });

  let last = null;
  let view1 = null, view2 = null;   // view1 is kept while a point is dragged
  function legend(box, items) {
    box.replaceChildren();
    for (const [color, text, ring] of items) {
      const s = el('span', `swatch lin-swatch${ring ? ' lin-ring' : ''}`);
      s.style.setProperty('--hue', color);
      box.append(s, document.createTextNode(` ${text}   `));
    }
  }

  function update() {
    const p = pts.get('p'), q = pts.get('q');
    const sum = comb(core, p, q, 1, 1), ap = comb(core, p, p, a, 0);
    const Lp = img(core, M, p), Lq = img(core, M, q), Lsum = img(core, M, sum), Lap = img(core, M, ap);
    const sumL = Lp && Lq ? comb(core, Lp, Lq, 1, 1) : null;
    const aLp = Lp ? comb(core, Lp, Lp, a, 0) : null;
    const okSum = same(Lsum, sumL), okScale = same(Lap, aLp);
    const gap = Lsum && sumL ? comb(core, Lsum, sumL, -1, 1) : null;
    last = { p, q, a, expr, sum, ap, Lp, Lq, Lsum, sumL, Lap, aLp, okSum, okScale };

    $('.lin-sum').textContent = `L(p + q) = L${pt(sum)} = ${pt(Lsum)};  L(p) + L(q) = ${pt(Lp)} + ${pt(Lq)} = ${pt(sumL)}`
      + (okSum ? '  — equal.' : `  — not equal: they differ by ${pt(gap)}.`);
    $('.lin-scale').textContent = `L(a·p) = L${pt(ap)} = ${pt(Lap)};  a·L(p) = ${formatNumber(a)}·${pt(Lp)} = ${pt(aLp)}`
      + (okScale ? '  — equal.' : '  — not equal.');
    const verdict = $('.lin-verdict');
    verdict.textContent = okSum && okScale
      ? `For these p, q and a, L = ${expr} keeps both rules.`
      : `L = ${expr} breaks ${okSum ? 'L(a·p) = a·L(p)' : okScale ? 'L(p + q) = L(p) + L(q)' : 'both rules'}: it is not linear.`;
    verdict.className = `lin-verdict ${okSum && okScale ? 'lin-yes' : 'lin-no'}`;
    root.dataset.linear = okSum && okScale ? 'yes' : 'no';
    $('.lin-after-title').textContent = `Their images under L = ${expr}`;
    $('.deeplink').href = `#fig=linearity&m=${encodeURIComponent(expr)}&p=${p.join(',')}&q=${q.join(',')}&a=${encodeURIComponent(formatNumber(a))}`;

    if (!pts.dragging() || !view1) view1 = fitBounds([p, q, sum, ap], { pad: 0.18, minSize: 3 });
    before.canvas.setAttribute('aria-label', `p = ${pt(p)}, q = ${pt(q)}, p + q = ${pt(sum)}, a·p = ${pt(ap)} as arrows from the origin`);
    before.draw((g) => {
      g.setBackground('#ffffff');
      g.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      g.addAxes(C.ink, 1.25);
      g.addPolyline(IDENTITY, [p[0], p[1], sum[0], sum[1], q[0], q[1]], '#8a93a3', 1.25, true, false);
      g.addArrow(0, 0, ap[0], ap[1], `${C.ap}99`, 5);
      g.addArrow(0, 0, p[0], p[1], C.p, 2.5);
      g.addArrow(0, 0, q[0], q[1], C.q, 2.5);
      g.addArrow(0, 0, sum[0], sum[1], C.sum, 2.5);
      return [
        { x: p[0], y: p[1], text: 'p', color: C.p, anchor: 'se' },
        { x: q[0], y: q[1], text: 'q', color: C.q, anchor: 'nw' },
        { x: sum[0], y: sum[1], text: 'p + q', color: C.sum, anchor: 'ne' },
        { x: ap[0], y: ap[1], text: 'a·p', color: C.ap, anchor: 'e' },
      ];
    }, { view: view1, fit: true });
    pts.place();
    legend($('.lin-legend-before'), [[C.p, 'p'], [C.q, 'q'], [C.sum, 'p + q'], [C.ap, `a·p (a = ${formatNumber(a)})`]]);

    const shown = [Lp, Lq, Lsum, sumL, Lap, aLp, [0, 0]].filter(Boolean);
    const o = img(core, M, [0, 0]);
    if (o) shown.push(o);
    view2 = fitBounds(shown, { pad: 0.18, minSize: 3 });   // (the images refit while p, q are dragged)
    after.canvas.setAttribute('aria-label', `Under L: L(p + q) = ${pt(Lsum)} and L(p) + L(q) = ${pt(sumL)} (${okSum ? 'the same point' : 'two different points'}); L(a·p) = ${pt(Lap)}, a·L(p) = ${pt(aLp)}`);
    after.draw((g) => {
      g.setBackground('#ffffff');
      g.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      g.addGrid(M, 12, 1, `${C.p}22`, 1);
      g.addAxes(C.ink, 1.25);
      const labels = [];
      if (Lp && Lq && sumL) {
        g.addPolyline(IDENTITY, [Lp[0], Lp[1], sumL[0], sumL[1], Lq[0], Lq[1]], '#8a93a3', 1.25, true, false);
        g.addArrow(0, 0, Lp[0], Lp[1], C.p, 2.5);
        g.addArrow(0, 0, Lq[0], Lq[1], C.q, 2.5);
        g.addRing(sumL[0], sumL[1], C.gap, 9, 2.5);
        labels.push({ x: Lp[0], y: Lp[1], text: 'L(p)', color: C.p, anchor: 'se' }, { x: Lq[0], y: Lq[1], text: 'L(q)', color: C.q, anchor: 'nw' });
        labels.push({ x: sumL[0], y: sumL[1], text: okSum ? 'L(p + q) = L(p) + L(q)' : 'L(p) + L(q)', color: okSum ? C.sum : C.gap, anchor: 'ne' });
      }
      if (aLp) g.addRing(aLp[0], aLp[1], C.ap, 8, 2);
      if (Lap) g.addPoint(Lap[0], Lap[1], C.ap, 4.5);
      if (Lsum) {
        g.addPoint(Lsum[0], Lsum[1], C.sum, 5);
        if (!okSum) { g.addArrow(Lsum[0], Lsum[1], sumL[0], sumL[1], `${C.gap}aa`, 1.5); labels.push({ x: Lsum[0], y: Lsum[1], text: 'L(p + q)', color: C.sum, anchor: 'sw' }); }
      }
      if (Lap) labels.push({ x: Lap[0], y: Lap[1], text: okScale ? 'L(a·p) = a·L(p)' : 'L(a·p)', color: C.ap, anchor: 'e' });
      if (aLp && !okScale) labels.push({ x: aLp[0], y: aLp[1], text: 'a·L(p)', color: C.ap, anchor: 'w' });
      if (o && (Math.abs(o[0]) > EPS || Math.abs(o[1]) > EPS)) {
        g.addRing(o[0], o[1], C.grey, 5, 1.5);
        labels.push({ x: o[0], y: o[1], text: `L(0) = ${pt(o)}`, color: C.grey, anchor: 's' });
      }
      return labels;
    }, { view: view2, fit: true, listUnplaced: true });
    legend($('.lin-legend-after'), [[C.p, 'L(p)'], [C.q, 'L(q)'], [C.sum, 'L(p + q) (dot)'], [C.gap, 'L(p) + L(q) (ring)', true], [C.ap, 'L(a·p) (dot), a·L(p) (ring)']]);
  }

  update();
  return {
    state: () => ({ ...last }),
    unmount() { pts.destroy(); before.destroy(); after.destroy(); root.remove(); },
  };
}

// ---- mode=picture: a transform shown only by what it does ------------------------------------------
function mountPicture(container, core, params) {
  const r = evalTransform(core, params.get('m') || 'I');
  const root = el('section', 'figure figure-linearity lin-picture');
  root.setAttribute('aria-label', 'Figure: a transform shown by its picture');
  root.append(el('h1', 'lin-picture-title', 'What does this transform do?'));
  container.append(root);
  if (!r.ok) { root.append(el('p', 'wsf-problem', `This figure's setup has a problem: m: ${r.error}.`)); return { unmount() { root.remove(); } }; }
  const M = r.matrix;
  const corner = (x, y) => img(core, M, [x, y]);
  const c = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
  const plot = createPlot(root, core, {
    label: `The unit square with the letter F (dashed, grey) and its image (blue): the corners (0, 0), (1, 0), (1, 1), (0, 1) go to ${c.map(pt).join(', ')}.`,
    className: 'plot-ws',
  });
  const legendP = el('p', 'caption');
  legendP.innerHTML = '<span class="swatch sw-orig"></span> before   <span class="swatch lin-swatch" style="--hue:#2457c5"></span> after the transform';
  root.append(legendP);
  const draw = () => plot.draw((g) => {
    g.setBackground('#ffffff');
    g.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
    g.addGrid(M, 12, 1, '#2457c530', 1);
    g.addAxes(C.ink, 1.25);
    addLetterSquare(g, IDENTITY, { fill: '#00000000', stroke: C.grey, width: 1.5, dashed: true, letter: '#5c667533' });
    addLetterSquare(g, M, { fill: '#2457c533', stroke: '#2457c5', width: 2, dashed: false, letter: '#2457c599' });
    return [];
  }, { view: fitBounds([...mapPoints(core, M, UNIT_SQUARE), [1, 1]], { pad: 0.25, minSize: 4 }), fit: true });
  draw();
  return { unmount() { plot.destroy(); root.remove(); } };
}
