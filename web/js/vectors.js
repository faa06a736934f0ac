// vectors.js — the "Points and vectors" figure: in homogeneous coordinates a point has w = 1 and a
// vector w = 0, and the w of a sum or difference says what it is (lecture: "valid operation if the
// w-coordinate of the result is 1 or 0"):
//   vector + vector = vector (w 0)   point − point = vector (w 0)   point + vector = point (w 1)
//   point + point: w = 2, neither a point nor a vector — not a valid operation.
// Two draggable items a and b, each a point or a vector, and a + b or a − b drawn when it is valid; and
// the same point written with any non-zero w: k·(x, y, 1) — the lecture's (7, 1, 1) ≡ (14, 2, 2).
//
// Deep link / mount params (URLSearchParams):
//   #fig=vectors&a=7,1&at=point&b=-2,1.5&bt=vector&op=plus&k=2
//     a, b      their x, y           at, bt   point | vector          op   plus | minus       k   the factor
// Every number shown comes from the core (applyHomogeneous: the sum as [a b 0]·(1, ±1, 0), k·a as
// S(k, k, k)·a and its division by w) and is formatted by display.js.
// mount(container, { core, params }) -> { unmount(), state() }
import { createPlot, fitBounds, IDENTITY } from './plot.js';
import { evalNumber, applyHomogeneous } from './core.js';
import { decodePoint } from './hash-params.js';
import { formatCoordinate as fmt, formatNumber } from './display.js';
import { createDragPoints, DRAG_LIMITS } from './drag-points.js';

export const VECTORS_LIMITS = Object.freeze({ K_MAX_ABS: 100 });   // the factor k within ±this, not 0
const W_OF = { point: 1, vector: 0 };
const C = { a: '#2457c5', b: '#d0612a', r: '#1b8f6a', bad: '#b3261e', ink: '#3b4350' };

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}
const h3 = (v) => `(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`;
// what a homogeneous result with this w is
export function kindOfW(w) {
  if (Math.abs(w) < 1e-12) return 'vector';
  if (Math.abs(w - 1) < 1e-12) return 'point';
  return 'undefined';
}

export function mount(container, { core, params = new URLSearchParams() } = {}) {
  const problems = [];
  const readPoint = (k, dflt) => {
    if (!params.has(k)) return dflt;
    const d = decodePoint(params.get(k));
    if (d.ok && d.value.every((c) => Math.abs(c) <= DRAG_LIMITS.MAX_ABS)) return d.value;
    problems.push(`${k}=${params.get(k)} is not a point within ±${DRAG_LIMITS.MAX_ABS}; (${dflt.join(', ')}) is used`);
    return dflt;
  };
  const readKind = (k, dflt) => {
    const v = params.get(k);
    if (v === null) return dflt;
    if (W_OF[v] !== undefined) return v;
    problems.push(`${k}=${v} is not point or vector; ${dflt} is used`);
    return dflt;
  };
  const types = { a: readKind('at', 'point'), b: readKind('bt', 'vector') };
  let op = params.get('op') || 'plus';
  if (op !== 'plus' && op !== 'minus') { problems.push(`op=${op} is not plus or minus; plus is used`); op = 'plus'; }
  let k = 2;
  if (params.has('k')) {
    const r = evalNumber(core, params.get('k'));
    if (r.ok && r.value !== 0 && Math.abs(r.value) <= VECTORS_LIMITS.K_MAX_ABS) k = r.value;
    else problems.push(`k=${params.get('k')} is not a non-zero number within ±${VECTORS_LIMITS.K_MAX_ABS}; 2 is used`);
  }

  const root = el('section', 'figure figure-vectors');
  root.setAttribute('aria-labelledby', 'vectors-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="vectors-title">Points and vectors: w = 1 and w = 0</h1>
      <p class="lead">A 2D point is (x, y, 1), a vector (x, y, 0). Add or subtract them coordinate by coordinate,
        w included: the result is valid when its w is 1 (a point) or 0 (a vector). Make a and b points or vectors,
        drag them (or use the arrow keys on them), and read the w of the result.</p>
    </header>
    <div class="lin-layout">
      <div class="side">
        <fieldset class="vec-kind vec-kind-a"><legend>a is a</legend>
          <label><input type="radio" name="vec-at" value="point"> point (w = 1)</label>
          <label><input type="radio" name="vec-at" value="vector"> vector (w = 0)</label></fieldset>
        <fieldset class="vec-kind vec-kind-b"><legend>b is a</legend>
          <label><input type="radio" name="vec-bt" value="point"> point (w = 1)</label>
          <label><input type="radio" name="vec-bt" value="vector"> vector (w = 0)</label></fieldset>
        <fieldset class="vec-op"><legend>Operation</legend>
          <label><input type="radio" name="vec-op" value="plus"> a + b</label>
          <label><input type="radio" name="vec-op" value="minus"> a − b</label></fieldset>
        <div class="vec-fields"></div>
        <div class="readout vec-readout" aria-live="polite">
          <p class="vec-a"></p><p class="vec-b"></p><p class="vec-result"></p><p class="vec-rule"></p>
        </div>
        <div class="dp-field"><label for="vec-k">k (the same point with w = k)</label>
          <input id="vec-k" class="dp-input" type="text" autocomplete="off" spellcheck="false" aria-describedby="vec-k-msg">
          <p id="vec-k-msg" class="dp-message" role="alert" hidden></p></div>
        <p class="readout vec-same" aria-live="polite"></p>
        <p class="vec-problem dp-message" role="status" hidden></p>
        <p class="deeplink-row"><a class="deeplink" href="#fig=vectors">Link to this figure</a></p>
      </div>
      <figure class="panel vec-panel"><figcaption><h2 class="vec-title"></h2></figcaption><div class="plot-slot"></div>
        <p class="caption vec-legend"></p></figure>
    </div>`;
  container.append(root);
  const $ = (s) => root.querySelector(s);
  if (problems.length) { $('.vec-problem').textContent = `The link has a problem: ${problems.join('; ')}.`; $('.vec-problem').hidden = false; }
  $('.vec-legend').innerHTML = `<span class="swatch lin-swatch" style="--hue:${C.a}"></span> a  
    <span class="swatch lin-swatch" style="--hue:${C.b}"></span> b  
    <span class="swatch lin-swatch" style="--hue:${C.r}"></span> the result (a vector as an arrow from the origin, a point as a ring); a point is a dot, a vector an arrow`;

  const plot = createPlot($('.plot-slot'), core, { label: '', className: 'plot-linearity' });
  const pts = createDragPoints(plot, core, $('.vec-fields'), [
    { id: 'a', name: 'a', value: readPoint('a', [7, 1]), color: C.a },
    { id: 'b', name: 'b', value: readPoint('b', [-2, 1.5]), color: C.b },
  ], () => update());
  const radios = (name, value, set) => {
    for (const r of root.querySelectorAll(`input[name=${name}]`)) {
      r.checked = r.value === value;
      r.addEventListener('change', () => { if (r.checked) { set(r.value); update(); } });
    }
  };
  radios('vec-at', types.a, (v) => { types.a = v; });
  radios('vec-bt', types.b, (v) => { types.b = v; });
  radios('vec-op', op, (v) => { op = v; });
  const kInput = $('#vec-k'), kMsg = $('#vec-k-msg');
  kInput.value = formatNumber(k);
  kInput.addEventListener('change', () => {
    const r = evalNumber(core, kInput.value);
    let problem = '';
    if (!r.ok) problem = `k: ${r.error}`;
    else if (r.value === 0) problem = 'k: 0 is not allowed — (0, 0, 0) is no point at all';
    else if (Math.abs(r.value) > VECTORS_LIMITS.K_MAX_ABS) problem = `k: ${formatNumber(r.value)} is outside −${VECTORS_LIMITS.K_MAX_ABS}…${VECTORS_LIMITS.K_MAX_ABS}`;
    kMsg.textContent = problem ? `${problem}; the figure keeps k = ${formatNumber(k)}.` : '';
    kMsg.hidden = !problem;
    kInput.setAttribute('aria-invalid', problem ? 'true' : 'false');
    if (!problem) { k = r.value; update(); }
  });

  let last = null;
  let view = null;   // kept while a point is dragged
  function update() {
    const [ax, ay] = pts.get('a'), [bx, by] = pts.get('b');
    const aw = W_OF[types.a], bw = W_OF[types.b];
    const A = [ax, ay, aw], B = [bx, by, bw];
    const s = op === 'plus' ? 1 : -1;
    const r = applyHomogeneous(core, [ax, bx, 0, ay, by, 0, aw, bw, 0], 1, s, 0).h;
    const kind = kindOfW(r[2]);
    const sign = op === 'plus' ? '+' : '−';
    const words = `${types.a} ${sign} ${types.b}`;
    $('.vec-a').textContent = `a = ${h3(A)}: a ${types.a}`;
    $('.vec-b').textContent = `b = ${h3(B)}: a ${types.b}`;
    $('.vec-result').textContent = `a ${sign} b = ${h3(r)}: ${kind === 'undefined' ? `w = ${fmt(r[2])}, neither a point nor a vector` : `a ${kind}`}`;
    const rule = $('.vec-rule');
    rule.textContent = kind === 'undefined'
      ? `${words} is not a valid operation: its w is ${fmt(r[2])}, not 1 (a point) or 0 (a vector).`
      : `${words} = ${kind}: w = ${fmt(r[2])}.`;
    rule.className = `vec-rule ${kind === 'undefined' ? 'lin-no' : 'lin-yes'}`;
    root.dataset.resultKind = kind;
    $('.vec-title').textContent = `a ${sign} b: ${words}`;

    // the same point with any w: k·a (a point only)
    const same = $('.vec-same');
    if (types.a === 'point') {
      const ka = applyHomogeneous(core, [k, 0, 0, 0, k, 0, 0, 0, k], ax, ay, 1);
      const back = applyHomogeneous(core, IDENTITY, ka.h[0], ka.h[1], ka.h[2]);
      same.textContent = `${formatNumber(k)}·a = ${h3(ka.h)} ≡ ${h3(A)}: divide by w = ${fmt(ka.h[2])} to get the point (${fmt(back.x)}, ${fmt(back.y)}).`;
    } else {
      const ka = applyHomogeneous(core, [k, 0, 0, 0, k, 0, 0, 0, k], ax, ay, 0).h;
      same.textContent = `a is a vector (w = 0): ${formatNumber(k)}·a = ${h3(ka)} is ${Math.abs(k) === 1 ? 'the same length' : 'a different length'}${k < 0 ? ' and the other way' : ''}; only for points is k·(x, y, w) the same thing.`;
    }
    last = { a: A, b: B, op, result: r, kind };
    $('.deeplink').href = `#fig=vectors&a=${ax},${ay}&at=${types.a}&b=${bx},${by}&bt=${types.b}&op=${op}&k=${encodeURIComponent(formatNumber(k))}`;

    if (!pts.dragging() || !view) view = fitBounds([[ax, ay], [bx, by], [ax + bx, ay + by], [ax - bx, ay - by]].filter(([x, y]) => Math.abs(x) < 1e9 && Math.abs(y) < 1e9), { pad: 0.18, minSize: 4 });
    plot.canvas.setAttribute('aria-label', `a = ${h3(A)} and b = ${h3(B)}; a ${sign} b = ${h3(r)}, ${kind === 'undefined' ? 'not a valid operation' : `a ${kind}`}`);
    plot.draw((g) => {
      g.setBackground('#ffffff');
      g.addGrid(IDENTITY, 60, 1, '#eef0f4', 1);
      g.addAxes(C.ink, 1.25);
      const labels = [];
      const item = (v, t, color, name) => {
        if (t === 'vector') g.addArrow(0, 0, v[0], v[1], color, 2.5);
        else g.addPoint(v[0], v[1], color, 4);
        labels.push({ x: v[0], y: v[1], text: `${name} (${t})`, color, anchor: name === 'a' ? 'se' : 'nw' });
      };
      item([ax, ay], types.a, C.a, 'a');
      item([bx, by], types.b, C.b, 'b');
      if (kind === 'vector') {
        g.addArrow(0, 0, r[0], r[1], C.r, 3);
        // how it is made: tip to tail (vector ± vector), or from b to a (point − point)
        if (types.a === 'point' && types.b === 'point') g.addArrow(bx, by, ax, ay, `${C.r}99`, 1.5);
        else if (types.a === 'vector' && types.b === 'vector') g.addArrow(ax, ay, r[0], r[1], `${C.b}99`, 1.5);
        labels.push({ x: r[0], y: r[1], text: `a ${sign} b (vector)`, color: C.r, anchor: 'ne' });
      } else if (kind === 'point') {
        // point ± vector: the vector laid off from the point
        const from = types.a === 'point' ? [ax, ay] : [bx, by];
        g.addArrow(from[0], from[1], r[0], r[1], `${C.r}cc`, 2);
        g.addRing(r[0], r[1], C.r, 7, 2.5);
        labels.push({ x: r[0], y: r[1], text: `a ${sign} b (point)`, color: C.r, anchor: 'ne' });
      }
      return labels;
    }, { view, fit: true });
    pts.place();
  }
  update();
  return {
    state: () => ({ ...last }),
    unmount() { pts.destroy(); plot.destroy(); root.remove(); },
  };
}
