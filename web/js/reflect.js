// reflect.js — the "Reflect" figure: reflections across the x axis (Rex), the y axis (Rey: the lecture's
// x′ = −x) and the line through the origin at an angle (Rl(θ)). The letter F and a draggable point p with
// their mirror images, the mirror line, the matrix, det = −1 and the orientation: a turn arrow that goes
// counter-clockwise before comes out clockwise after.
//
// Deep link / mount params (URLSearchParams):
//   #fig=reflect&across=line&angle=30&p=1.5,0.5     across = x | y | line (default y); angle in degrees
//                                                   (used with line, default 30); p the marked point
// Every number shown comes from the core (evalTransform, applyPoint, classify: det and reflection) and
// is formatted by display.js.
// mount(container, { core, params }) -> { unmount(), state() }
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, addLetterSquare, mapPoints } from './plot.js';
import { evalTransform, evalNumber, applyPoint, classify } from './core.js';
import { decodePoint } from './hash-params.js';
import { matrixToMathML } from './mathml.js';
import { formatCoordinate as fmt, formatNumber } from './display.js';
import { createDragPoints, DRAG_LIMITS } from './drag-points.js';

export const REFLECT_LIMITS = Object.freeze({ ANGLE_MAX_ABS: 360 });   // the line's angle within ±this (degrees)
const ACROSS = {
  x: { expr: () => 'Rex', words: 'the x axis' },
  y: { expr: () => 'Rey', words: 'the y axis (x′ = −x)' },
  line: { expr: (deg) => `Rl(${formatNumber(deg)})`, words: 'the line at an angle' },
};
const C = { before: '#5c6675', after: '#d0612a', line: '#8a5cc7', p: '#2457c5', ink: '#3b4350' };
const ARC = { cx: 0.5, cy: 0.5, r: 0.32, from: -100, to: 160, n: 40 };   // the orientation arrow on F (degrees)

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}
const pt = (v) => `(${fmt(v[0])}, ${fmt(v[1])})`;

export function mount(container, { core, params = new URLSearchParams() } = {}) {
  const problems = [];
  let across = params.get('across') || 'y';
  if (!ACROSS[across]) { problems.push(`across=${across} is not one of x, y, line; y is used`); across = 'y'; }
  let angle = 30;
  if (params.has('angle')) {
    const r = evalNumber(core, params.get('angle'));
    if (r.ok && Math.abs(r.value) <= REFLECT_LIMITS.ANGLE_MAX_ABS) angle = r.value;
    else problems.push(`angle=${params.get('angle')} is not an angle within ±${REFLECT_LIMITS.ANGLE_MAX_ABS}°; 30 is used`);
  }
  let p0 = [1.5, 0.5];
  if (params.has('p')) {
    const d = decodePoint(params.get('p'));
    if (d.ok && d.value.every((c) => Math.abs(c) <= DRAG_LIMITS.MAX_ABS)) p0 = d.value;
    else problems.push(`p=${params.get('p')} is not a point within ±${DRAG_LIMITS.MAX_ABS}; (1.5, 0.5) is used`);
  }

  const root = el('section', 'figure figure-reflect');
  root.setAttribute('aria-labelledby', 'reflect-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="reflect-title">Reflections: a mirror flips orientation (det &lt; 0)</h1>
      <p class="lead">A reflection keeps lengths and angles but turns the plane over: the letter F reads backwards
        and a counter-clockwise turn becomes clockwise. Its determinant is −1. Choose the mirror, turn the line,
        drag p (or use the arrow keys on it).</p>
    </header>
    <div class="lin-layout">
      <div class="side">
        <fieldset class="ref-across"><legend>Reflect across</legend>
          <label><input type="radio" name="ref-across" value="x"> the x axis (Rex)</label>
          <label><input type="radio" name="ref-across" value="y"> the y axis (Rey: x′ = −x)</label>
          <label><input type="radio" name="ref-across" value="line"> the line at angle θ (Rl(θ))</label>
        </fieldset>
        <div class="ref-angle">
          <label for="ref-angle-range">θ (degrees)</label>
          <input id="ref-angle-range" type="range" min="-180" max="180" step="5">
          <label for="ref-angle-text" class="ref-angle-text-label">θ typed</label>
          <input id="ref-angle-text" class="dp-input" type="text" autocomplete="off" spellcheck="false" aria-describedby="ref-angle-msg">
          <p id="ref-angle-msg" class="dp-message" role="alert" hidden></p>
        </div>
        <div class="ref-fields"></div>
        <div class="readout ref-readout" aria-live="polite">
          <div class="ref-math"></div>
          <p class="ref-det"></p><p class="ref-orient"></p><p class="ref-point"></p>
        </div>
        <p class="ref-problem dp-message" role="status" hidden></p>
        <p class="deeplink-row"><a class="deeplink" href="#fig=reflect">Link to this figure</a></p>
      </div>
      <figure class="panel ref-panel"><figcaption><h2 class="ref-title"></h2></figcaption><div class="plot-slot"></div>
        <p class="caption ref-legend"></p></figure>
    </div>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.ref-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.ref-problem').hidden = false; }
  $('.ref-legend').innerHTML = `<span class="swatch sw-orig"></span> F before (turn arrow counter-clockwise)  
    <span class="swatch lin-swatch" style="--hue:${C.after}"></span> F after the reflection  
    <span class="swatch lin-swatch" style="--hue:${C.line}"></span> the mirror`;

  const plot = createPlot($('.plot-slot'), core, { label: '', className: 'plot-linearity' });
  const pts = createDragPoints(plot, core, $('.ref-fields'), [{ id: 'p', name: 'p', value: p0, color: C.p }], () => update());
  const range = $('#ref-angle-range'), text = $('#ref-angle-text'), amsg = $('#ref-angle-msg');
  for (const r of root.querySelectorAll('input[name=ref-across]')) {
    r.checked = r.value === across;
    r.addEventListener('change', () => { if (r.checked) { across = r.value; update(); } });
  }
  const setAngle = (v) => { angle = v; range.value = String(Math.max(-180, Math.min(180, v))); text.value = formatNumber(v); };
  setAngle(angle);
  range.addEventListener('input', () => { setAngle(Number(range.value)); if (across !== 'line') { across = 'line'; root.querySelector('input[value=line]').checked = true; } update(); });
  text.addEventListener('change', () => {
    const r = evalNumber(core, text.value);
    let problem = '';
    if (!r.ok) problem = `θ: ${r.error}`;
    else if (Math.abs(r.value) > REFLECT_LIMITS.ANGLE_MAX_ABS) problem = `θ: ${formatNumber(r.value)}° is outside −${REFLECT_LIMITS.ANGLE_MAX_ABS}…${REFLECT_LIMITS.ANGLE_MAX_ABS}`;
    amsg.textContent = problem ? `${problem}; the figure keeps θ = ${formatNumber(angle)}°.` : '';
    amsg.hidden = !problem;
    text.setAttribute('aria-invalid', problem ? 'true' : 'false');
    if (!problem) { setAngle(r.value); update(); }
  });

  let last = null;
  let view = null;   // kept while p is dragged
  function update() {
    const expr = ACROSS[across].expr(angle);
    const M = evalTransform(core, expr).matrix;
    const cls = classify(core, M);
    const p = pts.get('p');
    const q = applyPoint(core, M, p[0], p[1]);
    const pq = [q.x, q.y];
    // the mirror line: the fixed points of M through the origin, drawn along the direction (cos φ, sin φ)
    const deg = across === 'x' ? 0 : across === 'y' ? 90 : angle;
    const dir = applyPoint(core, evalTransform(core, `R(${formatNumber(deg, { decimals: 12 })})`).matrix, 1, 0);
    last = { expr, det: cls.det, reflection: cls.reflection, p, image: pq, matrix: M };
    root.dataset.det = formatNumber(cls.det);
    $('.ref-title').textContent = `Across ${across === 'line' ? `the line at θ = ${formatNumber(angle)}°` : ACROSS[across].words}: ${expr}`;
    $('.ref-math').innerHTML = matrixToMathML(M, { label: 'M' });   // (a label 'Rey' would read as R·y)
    $('.ref-det').textContent = `det = ${formatNumber(cls.det)}${cls.det < 0 ? ' < 0' : ''}`;
    $('.ref-orient').textContent = cls.reflection
      ? 'Orientation is reversed: the counter-clockwise turn arrow comes out clockwise, F reads backwards.'
      : 'Orientation is kept.';
    $('.ref-point').textContent = `p = ${pt(p)} ↦ p′ = ${pt(pq)}`;
    $('.deeplink').href = `#fig=reflect&across=${across}${across === 'line' ? `&angle=${encodeURIComponent(formatNumber(angle))}` : ''}&p=${p.join(',')}`;

    const arc = [];
    for (let i = 0; i <= ARC.n; i++) {
      const t = ((ARC.from + ((ARC.to - ARC.from) * i) / ARC.n) * Math.PI) / 180;
      arc.push(ARC.cx + ARC.r * Math.cos(t), ARC.cy + ARC.r * Math.sin(t));
    }
    const mappedArc = mapPoints(core, M, arc);
    if (!pts.dragging() || !view) view = fitBounds([...mapPoints(core, M, UNIT_SQUARE), [1, 1], [-1, -1], p, pq], { pad: 0.2, minSize: 4 });
    plot.canvas.setAttribute('aria-label', `The letter F and its mirror image across ${ACROSS[across].words}; p = ${pt(p)} and p′ = ${pt(pq)}; det = ${formatNumber(cls.det)}`);
    plot.draw((g) => {
      g.setBackground('#ffffff');
      g.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      g.addAxes(C.ink, 1.25);
      const L = 60;
      g.addPolyline(IDENTITY, [-L * dir.x, -L * dir.y, L * dir.x, L * dir.y], C.line, 2, true, false);
      addLetterSquare(g, IDENTITY, { fill: '#00000000', stroke: C.before, width: 1.5, dashed: true, letter: '#5c667544' });
      addLetterSquare(g, M, { fill: `${C.after}22`, stroke: C.after, width: 2, dashed: false, letter: `${C.after}aa` });
      // the turn arrow, before and after: its head at the end of the arc
      const n = arc.length;
      g.addPolyline(IDENTITY, arc.slice(0, n - 4), C.before, 1.5, false, false);
      g.addArrow(arc[n - 6], arc[n - 5], arc[n - 2], arc[n - 1], C.before, 1.5);
      const ma = mappedArc.flat();
      g.addPolyline(IDENTITY, ma.slice(0, ma.length - 4), C.after, 2, false, false);
      g.addArrow(ma[ma.length - 6], ma[ma.length - 5], ma[ma.length - 2], ma[ma.length - 1], C.after, 2);
      g.addPolyline(IDENTITY, [p[0], p[1], pq[0], pq[1]], `${C.p}66`, 1.25, true, false);
      g.addRing(pq[0], pq[1], C.p, 6, 2.5);
      return [
        { x: p[0], y: p[1], text: 'p', color: C.p, anchor: 'ne' },
        { x: pq[0], y: pq[1], text: 'p′', color: C.p, anchor: 'ne' },
      ];
    }, { view, fit: true });
    pts.place();
  }
  update();
  return {
    state: () => ({ ...last }),
    unmount() { pts.destroy(); plot.destroy(); root.remove(); },
  };
}
