// solve.js — the "Solve" figure (#fig=solve): the lecture's worksheet "write down the 3x3 matrix that
// transforms this set of 4 points" as something to move. Four source points and four target points
// (drag them, move them with the arrow keys, or type them), an affine (3 pairs) / projective (4 pairs)
// switch, the matrix the core solves (solve.cpp) live, the source quadrilateral and the grid mapped by it.
// Degenerate points (two at one place, three on a line, three of four on a line) are named and marked on
// the figure — which points, found with the core's solver on groups of them (its code "degenerate", never
// its message text) — and the last good matrix stays. Then the slide's "solve the problem using a different technique" as a
// checked second step: build the same matrix from T, R, S (or type the matrix found by the other
// technique); the core's worksheet checker says whether it is the same map and names a mistake.
//
// Deep link / mount params (URLSearchParams):
//   #fig=solve&mode=projective|affine        3 pairs (affine) or 4 (projective, the default)
//   from=x,y;x,y;x,y;x,y  to=…               the points (default: the unit square's corners and their
//                                             images under T(1,2) S(2,3); in a worksheet the targets start
//                                             on the sources: the identity)
//   mark=[x,y]                               a goal marked on the plane (worksheet steps)
// mount(container, { core, params, value, worksheet }) -> { getMatrix(), getPoints(), setPoint(set, k, x, y),
//   unmount() }. As a step figure (worksheet/figures.js: "solve") it speaks worksheet-transform.js's
//   interface: getMatrix() gives the current solved M (9 numbers, rows first) for the Check button, and
//   `value` (9 numbers) resumes: the targets are placed at M's images of the sources.
import { createPlot, fitBounds, IDENTITY, fmt } from './plot.js';
import { matrixToMathML } from './mathml.js';
import { solve, applyPoint, classify, evalNumber } from './core.js';

// Limits (named here, documented in the README's "hostile inputs"): a typed or linked coordinate must lie
// within ±COORD_MAX_ABS (the figure is a plane to look at, not a number test); the arrow keys move a
// point by KEY_STEP (Shift: KEY_STEP_FINE); a drag snaps to DRAG_SNAP (Shift: free); a handle is picked
// within PICK_PX CSS pixels; the "another way" field takes at most OTHER_MAX_CHARS characters.
export const SOLVE_LIMITS = Object.freeze({ COORD_MAX_ABS: 1000, KEY_STEP: 0.25, KEY_STEP_FINE: 0.05, DRAG_SNAP: 0.25, PICK_PX: 18, OTHER_MAX_CHARS: 400 });

const SRC = '#5c6675', TGT = '#2457c5', BAD = '#c2362b', GOAL = '#1b8f6a';
const DEFAULT_FROM = [[0, 0], [1, 0], [1, 1], [0, 1]];
const DEFAULT_TO = [[1, 2], [3, 2], [3, 5], [1, 5]];
const SETS = { source: 'Source', target: 'Target' };
const prime = (k) => `p${k + 1}′`;
const plain = (k) => `p${k + 1}`;

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

// "x,y;x,y;…" (4 points) -> { points } or { error }; each coordinate a decimal within ±COORD_MAX_ABS.
export function parsePoints(text) {
  const parts = String(text).split(';');
  if (parts.length !== 4) return { error: `needs 4 points written x,y;x,y;x,y;x,y (got ${parts.length})` };
  const out = [];
  for (let k = 0; k < 4; k++) {
    const xy = parts[k].split(',').map((s) => s.trim());
    const v = xy.map(Number);
    if (xy.length !== 2 || xy.some((s) => s === '') || !v.every(Number.isFinite)) return { error: `point ${k + 1} “${parts[k]}” is not two numbers x,y` };
    if (v.some((x) => Math.abs(x) > SOLVE_LIMITS.COORD_MAX_ABS)) return { error: `point ${k + 1} is outside ±${SOLVE_LIMITS.COORD_MAX_ABS}` };
    out.push(v);
  }
  return { points: out };
}

function parseMark(text) {
  if (!text) return null;
  try {
    const v = JSON.parse(text);
    if (Array.isArray(v) && v.length === 2 && v.every((x) => Number.isFinite(Number(x)))) return v.map(Number);
  } catch (e) { /* not JSON: no mark */ }
  return null;
}

let cssLinked = false;
function linkCss() {
  if (cssLinked || document.querySelector('link[data-solve-css]')) return;
  const l = document.createElement('link');
  l.rel = 'stylesheet';
  l.href = new URL('../css/solve.css', import.meta.url).href;
  l.dataset.solveCss = '1';
  document.head.append(l);
  cssLinked = true;
}

export function mount(container, { core, params = new URLSearchParams(), value = null, worksheet = false } = {}) {
  linkCss();
  const problems = [];
  let mode = params.get('mode') === 'affine' ? 'affine' : 'projective';
  if (params.has('mode') && !['affine', 'projective'].includes(params.get('mode'))) problems.push(`mode “${params.get('mode')}” is not affine or projective: projective is used`);
  const pts = { source: DEFAULT_FROM.map((p) => p.slice()), target: (worksheet ? DEFAULT_FROM : DEFAULT_TO).map((p) => p.slice()) };
  for (const [key, set] of [['from', 'source'], ['to', 'target']]) {
    if (!params.has(key)) continue;
    const r = parsePoints(params.get(key));
    if (r.points) pts[set] = r.points;
    else problems.push(`${key}: ${r.error}; the default points are used`);
  }
  const mark = parseMark(params.get('mark'));

  const root = el('section', 'figure figure-solve');
  root.setAttribute('aria-labelledby', 'solve-title');
  const head = el('header', 'figure-head');
  const h1 = el('h1', '', 'Solve: the matrix that maps these points');
  h1.id = 'solve-title';
  const lead = el('p', 'lead');
  lead.textContent = 'The worksheet from the slides: “Write down the 3×3 matrix that transforms this set of 4 points.” '
    + 'Move the grey source points p1 … p4 and the blue targets p1′ … p4′ (drag them, select one and use the arrow keys, or type them): '
    + 'the matrix M with p′ = M p is solved from the pairs as you move.';
  head.append(h1);
  if (!worksheet) head.append(lead);   // in a worksheet the step's prompt says what to do
  root.append(head);
  if (problems.length) root.append(el('p', 'solve-problem', `This link has a problem: ${problems.join('; ')}.`));

  const layout = el('div', 'solve-layout');
  const side = el('div', 'solve-side');
  const plotBox = el('div', 'solve-plot');
  layout.append(side, plotBox);
  root.append(layout);
  container.append(root);

  // ---- the affine / projective switch ----------------------------------------------------------------
  const modeBox = el('fieldset', 'solve-mode');
  modeBox.append(el('legend', '', 'Which map'));
  const radios = {};
  const group = `solve-mode-${Math.random().toString(36).slice(2)}`;   // one group per mounted figure
  for (const [m, text] of [['affine', 'Affine: 3 pairs, 6 unknowns a … f'], ['projective', 'Projective: 4 pairs, 8 unknowns a … h']]) {
    const lab = el('label', 'solve-mode-option');
    const r = document.createElement('input');
    r.type = 'radio';
    r.name = group;
    r.value = m;
    r.checked = m === mode;
    r.addEventListener('change', () => { if (r.checked) { mode = m; update(); } });
    radios[m] = r;
    lab.append(r, document.createTextNode(` ${text}`));
    modeBox.append(lab);
  }
  side.append(modeBox);

  // ---- typed fields ----------------------------------------------------------------------------------
  const table = el('table', 'solve-points');
  table.append(el('caption', '', 'The point pairs (type a number or arithmetic: 1/2, sqrt(2))'));
  const thead = el('thead');
  const hr = el('tr');
  for (const t of ['Pair', 'source x', 'source y', '↦', 'target x', 'target y']) hr.append(el('th', '', t));
  thead.append(hr);
  table.append(thead);
  const tbody = el('tbody');
  table.append(tbody);
  const fields = { source: [], target: [] };
  const fieldErrors = new Map();   // input -> message
  for (let k = 0; k < 4; k++) {
    const tr = el('tr');
    tr.append(el('th', '', `${k + 1}`));
    for (const set of ['source', 'target']) {
      const pair = [];
      for (let c = 0; c < 2; c++) {
        const td = el('td');
        const inp = document.createElement('input');
        inp.type = 'text';
        inp.inputMode = 'decimal';
        inp.className = `solve-field solve-${set}`;
        inp.setAttribute('aria-label', `${SETS[set]} point ${k + 1}, ${c ? 'y' : 'x'}`);
        inp.addEventListener('input', () => typed(set, k, c, inp));
        inp.addEventListener('blur', () => { if (!fieldErrors.has(inp)) showFields(); });
        td.append(inp);
        tr.append(td);
        pair.push(inp);
      }
      fields[set].push(pair);
      if (set === 'source') tr.append(el('td', 'solve-arrow', '↦'));
    }
    tbody.append(tr);
  }
  side.append(table);
  const fieldMsg = el('p', 'solve-field-error');
  fieldMsg.setAttribute('role', 'alert');
  side.append(fieldMsg);

  function typed(set, k, c, inp) {
    const text = inp.value.trim();
    const r = text === '' ? { ok: false, error: 'is empty' } : evalNumber(core, text);
    let msg = '';
    if (!r.ok) msg = `${SETS[set]} point ${k + 1}, ${c ? 'y' : 'x'} “${text}”: ${r.error}`;
    else if (Math.abs(r.value) > SOLVE_LIMITS.COORD_MAX_ABS) msg = `${SETS[set]} point ${k + 1}, ${c ? 'y' : 'x'}: ${fmt(r.value)} is outside the plane the figure shows (between −${SOLVE_LIMITS.COORD_MAX_ABS} and ${SOLVE_LIMITS.COORD_MAX_ABS})`;
    if (msg) { fieldErrors.set(inp, msg); inp.setAttribute('aria-invalid', 'true'); }
    else {
      fieldErrors.delete(inp);
      inp.removeAttribute('aria-invalid');
      pts[set][k][c] = r.value;
    }
    fieldMsg.textContent = [...fieldErrors.values()].join(' ');
    if (!msg) update();
  }

  function showFields() {
    for (const set of ['source', 'target'])
      for (let k = 0; k < 4; k++)
        for (let c = 0; c < 2; c++) {
          const inp = fields[set][k][c];
          const computed = set === 'target' && mode === 'affine' && k === 3;
          inp.disabled = computed;
          if (document.activeElement === inp && !computed) continue;
          const v = computed ? (image4 ? image4[c] : NaN) : pts[set][k][c];
          inp.value = Number.isFinite(v) ? fmt(v) : '∞';
          if (!fieldErrors.has(inp)) inp.removeAttribute('aria-invalid');
        }
  }

  // ---- the solved matrix and what it says ------------------------------------------------------------
  const result = el('div', 'solve-result');
  const mathBox = el('div', 'solve-math');
  mathBox.setAttribute('aria-live', 'polite');
  const status = el('p', 'solve-status');
  status.setAttribute('aria-live', 'polite');
  const why = el('p', 'solve-why');
  result.append(el('h2', '', 'The solved matrix M'), mathBox, status, why);
  side.append(result);

  // ---- the second step: solve it another way ---------------------------------------------------------
  const other = el('div', 'solve-other');
  const otherInput = document.createElement('input');
  const otherButton = el('button', 'solve-other-check', 'Check the other way');
  const otherVerdict = el('p', 'solve-other-verdict');
  if (!worksheet) {
    other.append(el('h2', '', 'Step 2: solve it another way'));
    const otherHelp = el('p', 'solve-help');
    otherHelp.id = `solve-other-help-${Math.random().toString(36).slice(2)}`;
    other.append(otherHelp);
    otherInput.type = 'text';
    otherInput.className = 'solve-other-input';
    otherInput.maxLength = SOLVE_LIMITS.OTHER_MAX_CHARS;
    otherInput.setAttribute('aria-label', 'The same map, built the other way');
    otherInput.setAttribute('aria-describedby', otherHelp.id);
    otherButton.type = 'button';
    otherVerdict.setAttribute('aria-live', 'polite');
    otherInput.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); checkOther(); } });
    otherInput.addEventListener('input', () => { otherVerdict.textContent = ''; delete otherVerdict.dataset.status; });
    otherButton.addEventListener('click', checkOther);
    const row = el('div', 'solve-other-row');
    row.append(otherInput, otherButton);
    other.append(row, otherVerdict);
    side.append(other);
  }
  function otherHelpText() {
    return mode === 'affine'
      ? 'You solved M from the pairs. Now build the same map from the lecture’s factors — a product such as T(1,2) R(90) S(2,3), rightmost first — or, if you composed it, type the matrix you get by solving the six equations: [a b c; d e f; 0 0 1].'
      : 'A projective map with a bottom row other than 0 0 1 is no product of T, R and S: solve the eight equations by hand (i = 1) and type your matrix, [a b c; d e f; g h 1] (any non-zero multiple is the same map). When the targets happen to be an affine image, a product of T, R, S works too.';
  }

  // ---- the plot and its handles ----------------------------------------------------------------------
  const plot = createPlot(plotBox, core, { label: 'the source points, the target points and the grid mapped by the solved matrix', className: 'plot-solve' });
  const layer = el('div', 'solve-handles');
  plot.element.append(layer);
  const handles = { source: [], target: [] };
  for (const set of ['source', 'target']) {
    for (let k = 0; k < 4; k++) {
      const b = el('button', `solve-handle solve-handle-${set}`);
      b.type = 'button';
      b.dataset.set = set;
      b.dataset.index = String(k);
      b.addEventListener('keydown', (e) => onKey(e, set, k));
      b.addEventListener('pointerdown', (e) => onDown(e, set, k));
      layer.append(b);
      handles[set].push(b);
    }
  }

  let M = IDENTITY.slice();        // the last good solved matrix
  let good = false;                // whether the current points solve
  let degenerate = null;           // the core's { set, kind, points } when they do not
  let image4 = null;               // affine mode: M p4 (the fourth target is computed)
  let view = null;
  let dragging = null;             // { set, k, id }

  const activeCount = () => (mode === 'affine' ? 3 : 4);
  const flat = (list) => list.flat();

  function solveNow() {
    const n = activeCount();
    const pairs = [];
    for (let k = 0; k < n; k++) pairs.push([...pts.source[k], ...pts.target[k]]);
    const r = solve(core, pairs);
    if (r.ok) { M = r.matrix; good = true; degenerate = null; return r; }
    good = false;
    degenerate = r.code === 'degenerate' ? locateDegeneracy(n) : null;
    return r;
  }

  // Which points make the solve degenerate: { set: 'source' | 'image', kind: 'coincident' | 'collinear',
  // points: [1-based] }, in the order the core checks (sources, then for 4 pairs the images; coincident
  // pairs, then collinear triples), or null. Every judgement is the core's: a group of points is degenerate
  // when the core's solver refuses to map it onto itself (code "degenerate"), so the figure uses the
  // solver's own tolerance and never reads its message. Two points coincide when both a third point off
  // to the right and one off above are refused with them (two different points cannot be on a line with both).
  function refuses(list) {
    const r = solve(core, list.map(([x, y]) => [x, y, x, y]));
    return !r.ok && r.code === 'degenerate';
  }
  function degenerateIn(set, list) {
    let L = 0;
    for (const a of list) for (const b of list) L = Math.max(L, Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]));
    L = L || 1;
    for (let i = 0; i < list.length; i++)
      for (let j = i + 1; j < list.length; j++) {
        const [a, b] = [list[i], list[j]];
        if (refuses([a, b, [a[0] + L, a[1]]]) && refuses([a, b, [a[0], a[1] + L]])) return { set, kind: 'coincident', points: [i + 1, j + 1] };
      }
    for (let i = 0; i < list.length; i++)
      for (let j = i + 1; j < list.length; j++)
        for (let k = j + 1; k < list.length; k++)
          if (refuses([list[i], list[j], list[k]])) return { set, kind: 'collinear', points: [i + 1, j + 1, k + 1] };
    return null;
  }
  function locateDegeneracy(n) {
    return degenerateIn('source', pts.source.slice(0, n)) || (n === 4 ? degenerateIn('image', pts.target.slice(0, n)) : null);
  }

  // Words a student reads for each degeneracy (from the core's set/kind/points).
  function explain(d, n) {
    const who = d.set === 'image' ? 'Target' : 'Source';
    const names = d.points.map((i) => (d.set === 'image' ? prime(i - 1) : plain(i - 1)));
    const list = names.length === 2 ? `${names[0]} and ${names[1]}` : `${names[0]}, ${names[1]} and ${names[2]}`;
    if (d.kind === 'coincident') {
      return `${who} points ${list} are at the same place. Two pairs that start from one point give the same equations twice, so there are fewer equations than unknowns: the matrix is not determined. Move one of them away.`;
    }
    if (n === 3) {
      return `The three source points ${list} lie on one line. They fix where that line goes, but nothing says where the directions across it go: an affine map needs three points that span a triangle.`;
    }
    if (d.set === 'image') {
      return `Target points ${list} lie on one line, but their sources do not. A projective map takes lines to lines and is invertible, so it cannot put three corners of a quadrilateral on one line: no such matrix exists.`;
    }
    return `Three of the four source points, ${list}, lie on one line. A projective map is fixed by four points in general position — a quadrilateral, no three on a line; with three on a line the eight equations are dependent and the map is not determined.`;
  }

  function describeMap() {
    const c = classify(core, M);
    if (!c.ok) return '';
    if (!c.invertible) return 'The targets lie on one line (or one point): M squashes the plane onto it, det M = 0. It is still a map, but it has no inverse.';
    if (mode === 'projective' && !c.isAffine) return 'The bottom row is not 0 0 1: M is projective. Straight lines stay straight, parallel lines may meet.';
    if (mode === 'projective') return 'The four targets are an affine image of the sources: the solved bottom row is 0 0 1, so three of the pairs would have been enough.';
    return 'Affine: the bottom row is 0 0 1; parallel lines stay parallel, so the fourth corner goes where M puts it.';
  }

  function update() {
    const n = activeCount();
    const r = solveNow();
    if (mode === 'affine') {
      const q = applyPoint(core, M, pts.source[3][0], pts.source[3][1]);
      image4 = q.ok && !q.atInfinity ? [q.x, q.y] : null;
    } else image4 = null;
    radios[mode].checked = true;
    mathBox.innerHTML = matrixToMathML(M, { label: 'M' });
    root.dataset.solved = good ? 'yes' : 'no';
    root.dataset.matrix = M.map((v) => fmt(v)).join(',');
    root.dataset.mode = mode;
    if (good) {
      status.className = 'solve-status ok';
      status.textContent = `M maps the ${n} source points onto the ${n} targets (${n === 3 ? 'affine: 6 equations in a … f' : 'projective: 8 equations in a … h, i = 1'}).`;
      why.textContent = describeMap();
      root.dataset.degenerate = '';
    } else {
      status.className = 'solve-status bad';
      status.textContent = degenerate ? explain(degenerate, n) : `These points do not give a matrix: ${r.error}`;
      why.textContent = 'The figure keeps the last matrix that solved (it maps the grid and the square on the plane); move a point to solve again.';
      root.dataset.degenerate = degenerate ? `${degenerate.set}:${degenerate.kind}:${degenerate.points.join(',')}` : 'other';
    }
    if (!worksheet) other.querySelector('.solve-help').textContent = otherHelpText();
    showFields();   // a focused field keeps what is being typed
    draw();
  }

  function computeView() {
    const all = [...pts.source, ...pts.target.slice(0, activeCount())];
    if (image4) all.push(image4);
    if (mark) all.push(mark);
    return fitBounds(all, { pad: 0.22, minSize: 4 });
  }

  // the flat polygon through the four points in order (p1 p2 p3 p4: the square's corners go round)
  function draw() {
    if (!dragging || !view) view = computeView();
    const n = activeCount();
    const bad = new Set(degenerate ? degenerate.points.map((i) => `${degenerate.set === 'image' ? 'target' : 'source'}:${i - 1}`) : []);
    plot.draw((p) => {
      p.setBackground('#ffffff');
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addGrid(M, 12, 1, `${TGT}2a`, 1);
      p.addAxes('#3b4350', 1.25);
      p.addPolygon(IDENTITY, flat(pts.source), `${SRC}14`, SRC, 1.5, true);
      p.addPolygon(M, flat(pts.source), `${TGT}22`, TGT, 2, false);
      if (degenerate && degenerate.kind === 'collinear') {
        // the line the three points share, drawn across the view
        const list = degenerate.set === 'image' ? pts.target : pts.source;
        const [a, b] = degenerate.points.map((i) => list[i - 1]).sort((u, v) => (u[0] - v[0]) || (u[1] - v[1])).filter((_, j, arr) => j === 0 || j === arr.length - 1);
        const dx = b[0] - a[0], dy = b[1] - a[1], len = Math.hypot(dx, dy) || 1;
        const L = 2 * Math.max(view[1] - view[0], view[3] - view[2]);
        p.addPolyline(IDENTITY, [a[0] - dx / len * L, a[1] - dy / len * L, b[0] + dx / len * L, b[1] + dy / len * L], `${BAD}aa`, 2, false, true);
      }
      const labels = [];
      if (mark) {
        p.addRing(mark[0], mark[1], GOAL, 10, 2.5);
        labels.push({ x: mark[0], y: mark[1], text: `goal (${fmt(mark[0])}, ${fmt(mark[1])})`, anchor: 'se', color: GOAL });
      }
      for (let k = 0; k < 4; k++) {
        const [x, y] = pts.source[k];
        const isBad = bad.has(`source:${k}`);
        p.addPoint(x, y, isBad ? BAD : SRC, 6);
        if (isBad) p.addRing(x, y, BAD, 10, 2);
        labels.push({ x, y, text: `${plain(k)} (${fmt(x)}, ${fmt(y)})`, anchor: 'sw', color: isBad ? BAD : SRC });
      }
      for (let k = 0; k < 4; k++) {
        if (k >= n) {
          if (image4) {
            p.addRing(image4[0], image4[1], TGT, 6, 2);
            labels.push({ x: image4[0], y: image4[1], text: `M p4 = (${fmt(image4[0])}, ${fmt(image4[1])})`, anchor: 'ne', color: TGT });
          }
          continue;
        }
        const [x, y] = pts.target[k];
        const isBad = bad.has(`target:${k}`);
        p.addPoint(x, y, isBad ? BAD : TGT, 7);
        p.addRing(x, y, isBad ? BAD : '#ffffff', isBad ? 11 : 7, 2);
        labels.push({ x, y, text: `${prime(k)} (${fmt(x)}, ${fmt(y)})`, anchor: 'ne', color: isBad ? BAD : TGT });
      }
      return labels;
    }, { view, fit: true, listUnplaced: true });
    placeHandles();
  }

  function placeHandles() {
    const n = activeCount();
    for (const set of ['source', 'target']) {
      for (let k = 0; k < 4; k++) {
        const b = handles[set][k];
        const hidden = set === 'target' && k >= n;
        b.hidden = hidden;
        const [x, y] = pts[set][k];
        const s = plot.gl ? plot.gl.worldToScreen(x, y) : null;
        if (s) { b.style.left = `${s.x}px`; b.style.top = `${s.y}px`; }
        const name = set === 'source' ? plain(k) : prime(k);
        b.setAttribute('aria-label', `${SETS[set]} point ${name} at (${fmt(x)}, ${fmt(y)}): drag, or use the arrow keys (Shift: steps of ${SOLVE_LIMITS.KEY_STEP_FINE})`);
        b.dataset.x = String(x);
        b.dataset.y = String(y);
      }
    }
  }

  function setPoint(set, k, x, y) {
    const lim = SOLVE_LIMITS.COORD_MAX_ABS;
    pts[set][k] = [Math.max(-lim, Math.min(lim, x)), Math.max(-lim, Math.min(lim, y))];
    for (const inp of fields[set][k]) { fieldErrors.delete(inp); inp.removeAttribute('aria-invalid'); }
    fieldMsg.textContent = [...fieldErrors.values()].join(' ');
    update();
  }

  function onKey(e, set, k) {
    const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
    if (!d) return;
    e.preventDefault();
    const step = e.shiftKey ? SOLVE_LIMITS.KEY_STEP_FINE : SOLVE_LIMITS.KEY_STEP;
    const [x, y] = pts[set][k];
    const round = (v) => Math.round(v / step) * step;   // keeps typed values on the key's grid once moved
    setPoint(set, k, round(x + d[0] * step), round(y + d[1] * step));
  }

  function toWorld(e) {
    const r = plot.canvas.getBoundingClientRect();
    return plot.gl ? plot.gl.screenToWorld(e.clientX - r.left, e.clientY - r.top) : null;
  }
  function onDown(e, set, k) {
    if (!plot.gl) return;
    dragging = { set, k, id: e.pointerId };
    handles[set][k].focus();
    try { handles[set][k].setPointerCapture(e.pointerId); } catch (err) { /* synthetic pointer */ }
    e.preventDefault();
  }
  function onMove(e) {
    if (!dragging) return;
    const w = toWorld(e);
    if (!w) return;
    const g = SOLVE_LIMITS.DRAG_SNAP;
    const snap = (v) => (e.shiftKey ? v : Math.round(v / g) * g);
    const lim = SOLVE_LIMITS.COORD_MAX_ABS;
    pts[dragging.set][dragging.k] = [Math.max(-lim, Math.min(lim, snap(w.x))), Math.max(-lim, Math.min(lim, snap(w.y)))];
    update();
  }
  function onUp() { if (dragging) { dragging = null; view = null; draw(); } }
  // a press on the canvas near a handle picks it too (the buttons are small targets)
  function onCanvasDown(e) {
    if (!plot.gl) return;
    const r = plot.canvas.getBoundingClientRect();
    let best = null, bestD = SOLVE_LIMITS.PICK_PX;
    for (const set of ['target', 'source']) {
      const count = set === 'target' ? activeCount() : 4;
      for (let k = 0; k < count; k++) {
        const s = plot.gl.worldToScreen(pts[set][k][0], pts[set][k][1]);
        const d = Math.hypot(s.x - (e.clientX - r.left), s.y - (e.clientY - r.top));
        if (d < bestD) { bestD = d; best = [set, k]; }
      }
    }
    if (best) onDown(e, best[0], best[1]);
  }
  for (const b of [...handles.source, ...handles.target]) {
    b.addEventListener('pointermove', onMove);
    b.addEventListener('pointerup', onUp);
    b.addEventListener('pointercancel', onUp);
  }
  plot.canvas.addEventListener('pointerdown', onCanvasDown);
  plot.canvas.addEventListener('pointermove', onMove);
  plot.canvas.addEventListener('pointerup', onUp);
  plot.canvas.style.touchAction = 'none';
  layer.style.touchAction = 'none';

  // ---- checking the other way (the core's worksheet checker, on a one-step sheet of these points) ----
  function checkOther() {
    const text = otherInput.value.trim();
    otherVerdict.dataset.status = '';
    if (!text) { otherVerdict.textContent = 'Type a product such as T(1,2) S(2,3), or a matrix [a b c; d e f; g h i], then Check.'; otherVerdict.dataset.status = 'note'; return; }
    if (!good) { otherVerdict.textContent = 'The points do not give a matrix yet (see above): move them first.'; otherVerdict.dataset.status = 'note'; return; }
    const n = activeCount();
    const sheet = {
      schema: 1, id: 'solve-figure', title: 'Solve it another way', section: 'Lecture 1 worksheet', params: [],
      steps: [{
        id: 'other', kind: 'matrix', title: 'The other technique', prompt: 'The same matrix, built the other way.',
        projective: mode === 'projective',
        answer: { solve: { from: pts.source.slice(0, n), to: pts.target.slice(0, n) } },
        mistakes: mode === 'projective' ? ['transpose'] : ['reversed_order', 'transpose', 'row_vector', 'wrong_direction', 'sign_error'],
      }],
    };
    let v;
    try {
      v = JSON.parse(core.wsCheck(JSON.stringify(sheet), 1, 0, JSON.stringify({ expression: text }), 0));
    } catch (err) {
      v = { ok: false, error: String(err && err.message ? err.message : err) };
    }
    if (!v.ok) { otherVerdict.textContent = `This cannot be checked: ${v.error}`; otherVerdict.dataset.status = 'bad'; return; }
    const words = [v.correct ? `Same map: both techniques give M. ${v.message}` : v.message];
    if (v.diagnosis && v.diagnosis.message) words.push(v.diagnosis.message);
    otherVerdict.textContent = words.join(' ');
    otherVerdict.dataset.status = v.correct ? 'ok' : (v.input_error ? 'input' : 'bad');
  }

  // resume from a saved matrix (a worksheet step): the targets are the saved matrix's images
  if (Array.isArray(value) && value.length === 9 && value.every(Number.isFinite)) {
    const imgs = pts.source.map(([x, y]) => applyPoint(core, value, x, y));
    if (imgs.every((q) => q.ok && !q.atInfinity)) pts.target = imgs.map((q) => [q.x, q.y]);
  }

  const ro = new ResizeObserver(() => { if (!dragging) { view = null; draw(); } });
  ro.observe(plotBox);
  update();

  return {
    getMatrix: () => M.slice(),
    getPoints: () => ({ mode, source: pts.source.map((p) => p.slice()), target: pts.target.map((p) => p.slice()), solved: good }),
    setPoint,
    checkOther,
    unmount() { ro.disconnect(); plot.destroy(); root.remove(); },
  };
}
