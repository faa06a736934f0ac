// ifs/overlay.js — the SVG layer above the 2D IFS canvas: every map fᵢ drawn as the image of the unit
// square (a numbered, coloured parallelogram) with handles, plus the unit square itself (dashed).
//   drag inside          translate (e, f)
//   drag corner f(1,0)   sets the first column (a, c) of the linear part: scale / shear along that edge
//   drag corner f(0,1)   sets the second column (b, d)
//   drag corner f(1,1)   uniform scale about f(0,0)
//   drag the round knob  rotate about the parallelogram's centre
// Keyboard (a map's parallelogram has focus): arrows move, + / − scale, [ / ] rotate, Shift = finer.
//
//   const ov = createOverlay(svg, { onBegin(i), onChange(i, map), onEnd(i, changed) });
//   ov.update(maps, view, colours)     maps = [{a,b,c,d,e,f,p}], view = {xmin,xmax,ymin,ymax}
const NS = 'http://www.w3.org/2000/svg';
const el = (tag, attrs = {}) => {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
};
const apply = (m, x, y) => [m.a * x + m.b * y + m.e, m.c * x + m.d * y + m.f];

// The map after a drag of `kind` from world point p0 to p1, starting from map m0 (pure function).
export function dragMap(kind, m0, p0, p1) {
  const m = { ...m0 };
  const dx = p1[0] - p0[0], dy = p1[1] - p0[1];
  if (kind === 'move') { m.e = m0.e + dx; m.f = m0.f + dy; return m; }
  if (kind === 'c10') { const q = apply(m0, 1, 0); m.a = q[0] + dx - m0.e; m.c = q[1] + dy - m0.f; return m; }
  if (kind === 'c01') { const q = apply(m0, 0, 1); m.b = q[0] + dx - m0.e; m.d = q[1] + dy - m0.f; return m; }
  if (kind === 'c11') {
    const q = apply(m0, 1, 1);
    const ux = q[0] - m0.e, uy = q[1] - m0.f;
    const len2 = ux * ux + uy * uy;
    if (len2 < 1e-18) return m;
    let s = ((q[0] + dx - m0.e) * ux + (q[1] + dy - m0.f) * uy) / len2;
    s = Math.max(0.02, Math.min(50, s));
    m.a = m0.a * s; m.b = m0.b * s; m.c = m0.c * s; m.d = m0.d * s;
    return m;
  }
  if (kind === 'rotate') {
    const c = apply(m0, 0.5, 0.5);
    const t = Math.atan2(p1[1] - c[1], p1[0] - c[0]) - Math.atan2(p0[1] - c[1], p0[0] - c[0]);
    return rotateMap(m0, t);
  }
  return m;
}

// Rotate a map's parallelogram by t radians about its centre f(½, ½).
export function rotateMap(m0, t) {
  const c = apply(m0, 0.5, 0.5);
  const cs = Math.cos(t), sn = Math.sin(t);
  const m = { ...m0 };
  m.a = cs * m0.a - sn * m0.c; m.c = sn * m0.a + cs * m0.c;
  m.b = cs * m0.b - sn * m0.d; m.d = sn * m0.b + cs * m0.d;
  const h = [m.a * 0.5 + m.b * 0.5, m.c * 0.5 + m.d * 0.5];
  m.e = c[0] - h[0]; m.f = c[1] - h[1];
  return m;
}

// Scale a map's parallelogram by s about its centre.
export function scaleMap(m0, s) {
  const c = apply(m0, 0.5, 0.5);
  const m = { ...m0, a: m0.a * s, b: m0.b * s, c: m0.c * s, d: m0.d * s };
  m.e = c[0] - (m.a + m.b) * 0.5; m.f = c[1] - (m.c + m.d) * 0.5;
  return m;
}

export function createOverlay(svg, { onBegin, onChange, onEnd }) {
  const unit = el('polygon', { class: 'ifs-unit-square' });
  const unitLabel = el('text', { class: 'ifs-unit-label' });
  unitLabel.textContent = 'unit square';
  // two layers: every body below every handle, so a handle is never hidden under another map's body
  const bodies = el('g', { class: 'ifs-bodies' });
  const handles = el('g', { class: 'ifs-handles' });
  svg.append(unit, unitLabel, bodies, handles);
  const groups = [];
  let maps = [], view = { xmin: 0, xmax: 1, ymin: 0, ymax: 1 }, W = 1, H = 1;
  let drag = null;

  const sx = (x) => ((x - view.xmin) / (view.xmax - view.xmin)) * W;
  const sy = (y) => ((view.ymax - y) / (view.ymax - view.ymin)) * H;
  const toWorld = (clientX, clientY) => {
    const r = svg.getBoundingClientRect();
    const px = clientX - r.left, py = clientY - r.top;
    return [view.xmin + (px / W) * (view.xmax - view.xmin), view.ymax - (py / H) * (view.ymax - view.ymin)];
  };
  const pt = (m, x, y) => { const q = apply(m, x, y); return [sx(q[0]), sy(q[1])]; };

  function makeGroup(i) {
    const g = el('g', { class: 'ifs-map' });
    const hg = el('g', { class: 'ifs-map-handles' });
    const poly = el('polygon', { class: 'ifs-map-body', tabindex: '0', role: 'button', 'data-kind': 'move' });
    const label = el('text', { class: 'ifs-map-label', 'aria-hidden': 'true' });
    const stem = el('line', { class: 'ifs-rotate-stem', 'aria-hidden': 'true' });
    const c10 = el('circle', { class: 'ifs-handle', r: 6, 'data-kind': 'c10' });
    const c01 = el('circle', { class: 'ifs-handle', r: 6, 'data-kind': 'c01' });
    const c11 = el('rect', { class: 'ifs-handle ifs-handle-scale', width: 11, height: 11, 'data-kind': 'c11' });
    const rot = el('circle', { class: 'ifs-handle ifs-handle-rotate', r: 7, 'data-kind': 'rotate' });
    for (const h of [c10, c01, c11, rot]) {
      const t = el('title');
      t.textContent = { c10: 'drag: first column (a, c) — scale/shear', c01: 'drag: second column (b, d) — scale/shear',
        c11: 'drag: scale', rotate: 'drag: rotate' }[h.dataset.kind];
      h.append(t);
    }
    g.append(poly, label);
    hg.append(stem, c10, c01, c11, rot);
    g.dataset.i = String(i);
    hg.dataset.i = String(i);
    poly.addEventListener('keydown', (ev) => keyEdit(Number(g.dataset.i), ev));
    return { g, hg, poly, label, stem, c10, c01, c11, rot };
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
      case '+': case '=': m = scaleMap(m0, 1 + 0.05 * fine); break;
      case '-': case '_': m = scaleMap(m0, 1 / (1 + 0.05 * fine)); break;
      case '[': m = rotateMap(m0, (5 * fine * Math.PI) / 180); break;
      case ']': m = rotateMap(m0, (-5 * fine * Math.PI) / 180); break;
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
    svg.setPointerCapture(ev.pointerId);
    svg.classList.add('dragging');
    if (groups[i]) groups[i].poly.focus({ preventScroll: true });   // keys (arrows, Ctrl+Z) act on this map next
    ev.preventDefault();
    onBegin(i);
  });
  svg.addEventListener('pointermove', (ev) => {
    if (!drag || ev.pointerId !== drag.id) return;
    const m = dragMap(drag.kind, drag.m0, drag.p0, toWorld(ev.clientX, ev.clientY));
    drag.changed = true;
    onChange(drag.i, m);
  });
  const finish = (ev) => {
    if (!drag || ev.pointerId !== drag.id) return;
    const d = drag;
    drag = null;
    svg.classList.remove('dragging');
    onEnd(d.i, d.changed);
  };
  svg.addEventListener('pointerup', finish);
  svg.addEventListener('pointercancel', finish);

  function update(newMaps, newView, colours) {
    maps = newMaps;
    view = newView;
    const r = svg.getBoundingClientRect();
    W = Math.max(1, r.width); H = Math.max(1, r.height);
    svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    const sq = [[0, 0], [1, 0], [1, 1], [0, 1]].map(([x, y]) => `${sx(x)},${sy(y)}`).join(' ');
    unit.setAttribute('points', sq);
    unitLabel.setAttribute('x', sx(0) + 4);
    unitLabel.setAttribute('y', sy(0) - 4);
    while (groups.length < maps.length) { const gr = makeGroup(groups.length); groups.push(gr); bodies.append(gr.g); handles.append(gr.hg); }
    while (groups.length > maps.length) { const gr = groups.pop(); gr.g.remove(); gr.hg.remove(); }
    maps.forEach((m, i) => {
      const gr = groups[i];
      const colour = colours[i % colours.length];
      const P = [pt(m, 0, 0), pt(m, 1, 0), pt(m, 1, 1), pt(m, 0, 1)];
      gr.poly.setAttribute('points', P.map((p) => p.join(',')).join(' '));
      gr.g.style.setProperty('--map-colour', colour);
      gr.hg.style.setProperty('--map-colour', colour);
      gr.poly.setAttribute('aria-label', `Map ${i + 1}, the image of the unit square: drag to move, or arrow keys move, + and − scale, [ and ] rotate`);
      const c = pt(m, 0.5, 0.5);
      gr.label.setAttribute('x', c[0]); gr.label.setAttribute('y', c[1]);
      gr.label.textContent = String(i + 1);
      gr.c10.setAttribute('cx', P[1][0]); gr.c10.setAttribute('cy', P[1][1]);
      gr.c01.setAttribute('cx', P[3][0]); gr.c01.setAttribute('cy', P[3][1]);
      gr.c11.setAttribute('x', P[2][0] - 5.5); gr.c11.setAttribute('y', P[2][1] - 5.5);
      // the rotate knob: beyond the middle of the top edge f(0,1)–f(1,1), 22 px out from the centre
      const top = [(P[2][0] + P[3][0]) / 2, (P[2][1] + P[3][1]) / 2];
      let dx = top[0] - c[0], dy = top[1] - c[1];
      let len = Math.hypot(dx, dy);
      if (len < 1e-6) { dx = 0; dy = -1; len = 1; }
      const k = [top[0] + (dx / len) * 22, top[1] + (dy / len) * 22];
      gr.rot.setAttribute('cx', k[0]); gr.rot.setAttribute('cy', k[1]);
      gr.stem.setAttribute('x1', top[0]); gr.stem.setAttribute('y1', top[1]);
      gr.stem.setAttribute('x2', k[0]); gr.stem.setAttribute('y2', k[1]);
    });
  }

  // Screen position (client coordinates) of a map's handle, for tests and keyboard hints.
  function handlePosition(i, kind) {
    const m = maps[i];
    const r = svg.getBoundingClientRect();
    const at = { move: [0.5, 0.5], c10: [1, 0], c01: [0, 1], c11: [1, 1] }[kind] || [0.5, 0.5];
    const p = pt(m, at[0], at[1]);
    return { x: r.left + p[0], y: r.top + p[1] };
  }

  return { update, handlePosition, get dragging() { return drag !== null; } };
}
