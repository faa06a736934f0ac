// ifs/overlay.js — the SVG layer above the 2D IFS canvas: every map fᵢ drawn as the image of the
// reference box B (dashed: the unit square, or the attractor's bounding box when the unit square is small
// in the picture — frames.js chooses and does the geometry), a numbered, coloured parallelogram with handles.
//   drag inside          translate (e, f)
//   drag corner f(x1,y0) the first edge of the frame: the first column (a, c), scale / shear along it
//   drag corner f(x0,y1) the second edge: the second column (b, d)
//   drag corner f(x1,y1) (square) uniform scale about f(x0,y0)
//   drag the round knob  rotate about the frame's centre
// Keyboard (a map's parallelogram has focus): arrows move, + / − scale, [ / ] rotate, Shift = finer.
// Handles are HANDLE_PX across with a HANDLE_HIT_PX hit area; layoutHandles keeps the hit areas of
// different handles apart (a handle pushed off its corner gets a thin line to it) and off the numbers;
// the focused map's handles are drawn on top and stay on their corners (while dragged, where they were grabbed).
//
//   const ov = createOverlay(svg, { onBegin(i), onChange(i, map), onEnd(i, changed) });
//   ov.update(maps, view, colours, ref)   maps = [{a,b,c,d,e,f,p}], view = {xmin,xmax,ymin,ymax},
//                                         ref = { box, kind: 'unit' | 'attractor' } (chooseBox)
//   ov.layout()                           the last layout (screen px, for tests): per map {c10, c01, c11, rot, label}
import { dragMap, rotateMap, scaleMap, corners, layoutHandles, UNIT_BOX } from './frames.js';
import { HANDLE_PX, HANDLE_HIT_PX, HANDLES_ALL_MAPS } from './constants.js';

export { dragMap, rotateMap, scaleMap };

const NS = 'http://www.w3.org/2000/svg';
const el = (tag, attrs = {}) => {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
};
const KINDS = ['c10', 'c01', 'c11', 'rot'];
const DRAG_KIND = { c10: 'c10', c01: 'c01', c11: 'c11', rot: 'rotate' };

export function createOverlay(svg, { onBegin, onChange, onEnd }) {
  const unit = el('polygon', { class: 'ifs-ref-box' });
  const unitLabel = el('text', { class: 'ifs-ref-label' });
  // two layers: every body below every handle, so a handle is never hidden under another map's body
  const bodies = el('g', { class: 'ifs-bodies' });
  const labels = el('g', { class: 'ifs-labels' });
  const handles = el('g', { class: 'ifs-handles' });
  svg.append(unit, unitLabel, bodies, labels, handles);
  const groups = [];
  let maps = [], view = { xmin: 0, xmax: 1, ymin: 0, ymax: 1 }, W = 1, H = 1, colours = ['#888'];
  let ref = { box: UNIT_BOX, kind: 'unit' };
  let drag = null;
  let focus = -1;                 // the map whose parallelogram has focus (or is dragged): its handles on top
  let lastLayout = [];
  let pinned = null;              // during a drag: the dragged map's handles stay where they were grabbed

  const sx = (x) => ((x - view.xmin) / (view.xmax - view.xmin)) * W;
  const sy = (y) => ((view.ymax - y) / (view.ymax - view.ymin)) * H;
  const toWorld = (clientX, clientY) => {
    const r = svg.getBoundingClientRect();
    const px = clientX - r.left, py = clientY - r.top;
    return [view.xmin + (px / W) * (view.xmax - view.xmin), view.ymax - (py / H) * (view.ymax - view.ymin)];
  };
  const screen = (q) => [sx(q[0]), sy(q[1])];

  function makeGroup(i) {
    const g = el('g', { class: 'ifs-map' });
    const hg = el('g', { class: 'ifs-map-handles' });
    const poly = el('polygon', { class: 'ifs-map-body', tabindex: '0', role: 'button', 'data-kind': 'move' });
    const label = el('text', { class: 'ifs-map-label', 'aria-hidden': 'true' });
    const r = HANDLE_PX / 2;
    const vis = {
      c10: el('circle', { class: 'ifs-handle', r }),
      c01: el('circle', { class: 'ifs-handle', r }),
      c11: el('rect', { class: 'ifs-handle ifs-handle-scale', width: HANDLE_PX, height: HANDLE_PX, rx: 3 }),
      rot: el('circle', { class: 'ifs-handle ifs-handle-rotate', r }),
    };
    const hit = {}, lead = {};
    const tips = { c10: 'drag: first edge of the frame (a, c) — scale/shear', c01: 'drag: second edge of the frame (b, d) — scale/shear',
      c11: 'drag: scale', rot: 'drag: rotate' };
    for (const k of KINDS) {
      vis[k].dataset.kind = DRAG_KIND[k];
      lead[k] = el('line', { class: 'ifs-handle-lead', 'aria-hidden': 'true' });
      hit[k] = el('circle', { class: 'ifs-hit', r: HANDLE_HIT_PX / 2, 'data-kind': DRAG_KIND[k], 'data-handle': k });
      const t = el('title');
      t.textContent = tips[k];
      hit[k].append(t);
    }
    g.append(poly);
    hg.append(...KINDS.map((k) => lead[k]), ...KINDS.map((k) => vis[k]), ...KINDS.map((k) => hit[k]));
    g.dataset.i = String(i);
    hg.dataset.i = String(i);
    poly.addEventListener('keydown', (ev) => keyEdit(Number(g.dataset.i), ev));
    poly.addEventListener('focus', () => setFocus(Number(g.dataset.i)));
    poly.addEventListener('blur', () => { if (!drag) setFocus(-1); });
    return { g, hg, poly, label, vis, hit, lead };
  }

  function setFocus(i) {
    if (i === focus) return;
    focus = i;
    draw();
  }

  function keyEdit(i, ev) {
    const m0 = maps[i];
    if (!m0) return;
    const fine = ev.shiftKey ? 0.2 : 1;
    const step = 0.01 * (view.xmax - view.xmin) * fine;
    let m = null;
    switch (ev.key) {
      case 'ArrowLeft': m = { ...m0, e: m0.e - step }; break;
      case 'ArrowRight': m = { ...m0, e: m0.e + step }; break;
      case 'ArrowUp': m = { ...m0, f: m0.f + step }; break;
      case 'ArrowDown': m = { ...m0, f: m0.f - step }; break;
      case '+': case '=': m = scaleMap(m0, 1 + 0.05 * fine, ref.box); break;
      case '-': case '_': m = scaleMap(m0, 1 / (1 + 0.05 * fine), ref.box); break;
      case '[': m = rotateMap(m0, (5 * fine * Math.PI) / 180, ref.box); break;
      case ']': m = rotateMap(m0, (-5 * fine * Math.PI) / 180, ref.box); break;
      default: return;
    }
    ev.preventDefault();
    onBegin(i);
    onChange(i, m);
    onEnd(i, true);
  }

  svg.addEventListener('pointerdown', (ev) => {
    const target = ev.target.closest('[data-kind]');
    if (!target || ev.button !== 0) return;
    const i = Number(target.closest('g[data-i]').dataset.i);
    drag = { i, kind: target.dataset.kind, m0: { ...maps[i] }, p0: toWorld(ev.clientX, ev.clientY), id: ev.pointerId, changed: false };
    const L = lastLayout[i];
    pinned = L && L.ideal ? { ...Object.fromEntries(KINDS.map((k) => [k, [L[k][0] - L.ideal[k][0], L[k][1] - L.ideal[k][1]]])), knobEdge: L.knobEdge } : null;
    svg.setPointerCapture(ev.pointerId);
    svg.classList.add('dragging');
    if (groups[i]) groups[i].poly.focus({ preventScroll: true });   // keys (arrows, Ctrl+Z) act on this map next
    setFocus(i);
    ev.preventDefault();
    onBegin(i);
  });
  svg.addEventListener('pointermove', (ev) => {
    if (!drag || ev.pointerId !== drag.id) return;
    const m = dragMap(drag.kind, drag.m0, drag.p0, toWorld(ev.clientX, ev.clientY), ref.box);
    drag.changed = true;
    onChange(drag.i, m);
  });
  const finish = (ev) => {
    if (!drag || ev.pointerId !== drag.id) return;
    const d = drag;
    drag = null;
    pinned = null;
    svg.classList.remove('dragging');
    onEnd(d.i, d.changed);
  };
  svg.addEventListener('pointerup', finish);
  svg.addEventListener('pointercancel', finish);

  function update(newMaps, newView, newColours, newRef = { box: UNIT_BOX, kind: 'unit' }) {
    maps = newMaps;
    view = newView;
    colours = newColours;
    ref = newRef;
    const r = svg.getBoundingClientRect();
    W = Math.max(1, r.width); H = Math.max(1, r.height);
    svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    draw();
  }

  const setXY = (e, p, ax = 'cx', ay = 'cy') => { e.setAttribute(ax, p[0]); e.setAttribute(ay, p[1]); };

  function draw() {
    const b = ref.box;
    const B = [[b.xmin, b.ymin], [b.xmax, b.ymin], [b.xmax, b.ymax], [b.xmin, b.ymax]].map(screen);
    unit.setAttribute('points', B.map((p) => p.join(',')).join(' '));
    unitLabel.textContent = ref.kind === 'unit' ? 'unit square' : "attractor's box";
    unitLabel.setAttribute('x', Math.max(4, B[0][0] + 4));
    unitLabel.setAttribute('y', Math.min(H - 4, B[0][1] - 4));
    while (groups.length < maps.length) { const gr = makeGroup(groups.length); groups.push(gr); bodies.append(gr.g); labels.append(gr.label); handles.append(gr.hg); }
    while (groups.length > maps.length) { const gr = groups.pop(); gr.g.remove(); gr.label.remove(); gr.hg.remove(); }
    if (focus >= maps.length) focus = -1;
    const P = maps.map((m) => corners(m, b).map(screen));
    const few = maps.length <= HANDLES_ALL_MAPS;
    // every map's handles while there are few maps; past HANDLES_ALL_MAPS only the focused map's
    if (few) lastLayout = layoutHandles(P.map((q) => ({ P: q })), { width: W, height: H, focus, pinned });
    else {
      const one = focus >= 0 ? layoutHandles([{ P: P[focus] }], { width: W, height: H, focus: 0, pinned })[0] : null;
      lastLayout = P.map((q, i) => (i === focus ? one : { ...layoutHandles([{ P: q }], { width: W, height: H })[0] }));
    }
    maps.forEach((m, i) => {
      const gr = groups[i];
      const colour = colours[i % colours.length];
      const L = lastLayout[i];
      gr.poly.setAttribute('points', P[i].map((p) => p.join(',')).join(' '));
      gr.g.style.setProperty('--map-colour', colour);
      gr.hg.style.setProperty('--map-colour', colour);
      gr.poly.setAttribute('aria-label', `Map ${i + 1}, the image of the ${ref.kind === 'unit' ? 'unit square' : "attractor's bounding box"}: drag to move, or arrow keys move, + and − scale, [ and ] rotate`);
      setXY(gr.label, L.label, 'x', 'y');
      gr.label.textContent = String(i + 1);
      const show = few || i === focus;
      gr.hg.classList.toggle('ifs-handles-hidden', !show);
      gr.hg.classList.toggle('ifs-focused', i === focus);
      const at = { c10: P[i][1], c01: P[i][3], c11: P[i][2], rot: L.knobFrom };
      for (const k of KINDS) {
        const p = L[k];
        if (k === 'c11') { gr.vis[k].setAttribute('x', p[0] - HANDLE_PX / 2); gr.vis[k].setAttribute('y', p[1] - HANDLE_PX / 2); } else setXY(gr.vis[k], p);
        setXY(gr.hit[k], p);
        // a thin line from the corner (or the edge, for the knob) to a handle that sits off it
        const off = Math.hypot(p[0] - at[k][0], p[1] - at[k][1]) > HANDLE_PX / 2;
        gr.lead[k].style.display = off || k === 'rot' ? '' : 'none';
        setXY(gr.lead[k], at[k], 'x1', 'y1'); setXY(gr.lead[k], p, 'x2', 'y2');
      }
    });
    // the focused map's handles last: on top of every other map's
    if (focus >= 0 && groups[focus] && handles.lastChild !== groups[focus].hg) handles.append(groups[focus].hg);
  }

  // Screen position (client coordinates) of a map's handle, for tests and keyboard hints: where its
  // handle is drawn ('move': the frame's centre).
  function handlePosition(i, kind) {
    const r = svg.getBoundingClientRect();
    const L = lastLayout[i];
    const k = { c10: 'c10', c01: 'c01', c11: 'c11', rotate: 'rot', rot: 'rot' }[kind];
    const p = k ? L[k] : L.centre;
    return { x: r.left + p[0], y: r.top + p[1] };
  }

  return { update, handlePosition, layout: () => lastLayout, get reference() { return ref; }, get dragging() { return drag !== null; } };
}
