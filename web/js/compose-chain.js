// compose-chain.js — Compose with more than two factors (fetched when the student adds a third factor or
// the link has chain=). M = Fn·…·F2·F1 is read right to left: F1 acts first. The editor lists the factors
// in the order they act (add, remove, move earlier / later, each typed in the lecture's notation), the
// running products P_k = F_k·…·F1 as MathML, and the unit square and the marked point after each factor.
// The marked point moves by dragging it in the picture, or with its two typed fields (arrow keys step
// them by 0.25). Every number comes from the core (evalTransform, compose, applyPoint).
// mountChain(compose root, { core, text (a chain= value), factors (written order, leftmost first), point,
//   link (the figure's deep link), onClose }) -> { factors(), add(expr), remove(i), move(i, d), destroy() }
import { matrixToMathML } from './mathml.js';
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, mapPoint, mapPoints, fmt, fmtPoint } from './plot.js';
import { evalTransform, compose } from './core.js';
import { decodeChain, HASH_LIMITS } from './hash-params.js';

const MAX = HASH_LIMITS.CHAIN_MAX_FACTORS;
const SNAP = 0.25;   // a dragged point snaps to quarter units (Shift: free); the typed fields step by it
// The factors' colours, in the order they act (cycled).
const HUES = ['#d0612a', '#1b8f6a', '#7a4fc0', '#2457c5', '#b8337a', '#8a6d00', '#00799e', '#5a5a5a'];
const ordinal = (k) => `${k}${k === 1 ? 'st' : k === 2 ? 'nd' : k === 3 ? 'rd' : 'th'}`;

export function mountChain(composeRoot, { core, text, factors = [], point = [1, 1], link, onClose = () => {} }) {
  const fromLink = text !== undefined ? decodeChain(text) : null;
  // in the order they act: the written chain reversed
  const exprs = (fromLink && fromLink.ok ? fromLink.value : factors).slice(0, MAX).reverse();
  const layout = composeRoot.querySelector('.compose-layout');
  layout.hidden = true;
  const root = document.createElement('section');
  root.className = 'compose-chain';
  root.setAttribute('aria-labelledby', 'chain-title');
  root.innerHTML = `
    <h2 id="chain-title">A chain of factors</h2>
    <p class="chain-product" aria-live="polite"></p>
    <div class="chain-layout">
      <div class="chain-side">
        <ol class="chain-list" aria-label="Factors, in the order they act"></ol>
        <p class="chain-tools"><button type="button" class="chain-add">Add a factor</button>
          <button type="button" class="chain-close">Back to two factors</button></p>
        <p class="chain-point">Marked point p:
          <label>x <input type="number" class="chain-px" step="${SNAP}" aria-label="Marked point p, x"></label>
          <label>y <input type="number" class="chain-py" step="${SNAP}" aria-label="Marked point p, y"></label></p>
      </div>
      <figure class="panel chain-panel">
        <div class="chain-plot"></div>
        <figcaption class="caption">The unit square, and its image after each factor (the colours of the list);
          drag the dark point p to move it.</figcaption>
      </figure>
    </div>
    <h3>Running product, right to left</h3>
    <ol class="chain-running" aria-label="Running product after each factor"></ol>`;
  layout.after(root);
  const $ = (s) => root.querySelector(s);
  const list = $('.chain-list'), running = $('.chain-running');
  const px = $('.chain-px'), py = $('.chain-py');
  const plot = createPlot($('.chain-plot'), core, { label: '', className: 'plot-chain' });
  let p = [point[0], point[1]];
  // each factor: its text and its last good matrix (a bad text keeps the last good matrix and says why)
  let items = exprs.map((e) => {
    const r = evalTransform(core, e);
    return { text: e, matrix: r.ok ? r.matrix : IDENTITY, error: r.ok ? '' : r.error };
  });

  function rebuildList(focus) {
    list.replaceChildren();
    items.forEach((it, i) => {
      const li = document.createElement('li');
      li.className = 'chain-factor';
      li.style.setProperty('--hue', HUES[i % HUES.length]);
      const name = `Factor ${i + 1} (acts ${ordinal(i + 1)})`;
      li.innerHTML = `<label><span class="swatch sw-final"></span> <span class="chain-name"></span>
        <input type="text" class="chain-expr" spellcheck="false" autocomplete="off"></label>
        <button type="button" class="chain-up">↑</button><button type="button" class="chain-down">↓</button>
        <button type="button" class="chain-remove">✕</button><p class="chain-error" role="status"></p>`;
      li.querySelector('.chain-name').textContent = `acts ${ordinal(i + 1)}`;
      const input = li.querySelector('.chain-expr');
      input.value = it.text;
      input.setAttribute('aria-label', name);
      input.addEventListener('input', () => {
        it.text = input.value;
        const r = evalTransform(core, input.value);
        if (r.ok) { it.matrix = r.matrix; it.error = ''; } else it.error = r.error;
        update();
      });
      const btn = (cls, label, disabled, fn) => {
        const b = li.querySelector(cls);
        b.setAttribute('aria-label', `${label}: ${name}`);
        b.disabled = disabled;
        b.addEventListener('click', fn);
      };
      btn('.chain-up', 'Act earlier', i === 0, () => move(i, -1));
      btn('.chain-down', 'Act later', i === items.length - 1, () => move(i, 1));
      btn('.chain-remove', 'Remove', items.length <= 1, () => remove(i));
      list.append(li);
    });
    $('.chain-add').disabled = items.length >= MAX;
    $('.chain-add').title = items.length >= MAX ? `A chain has at most ${MAX} factors` : '';
    if (focus) focus();
    update();
  }

  function add(expr = 'I') {
    if (items.length >= MAX) return;
    const r = evalTransform(core, expr);
    items.push({ text: expr, matrix: r.ok ? r.matrix : IDENTITY, error: r.ok ? '' : r.error });
    rebuildList(() => list.lastElementChild.querySelector('.chain-expr').focus());
  }
  function remove(i) {
    if (items.length <= 1) return;
    items.splice(i, 1);
    rebuildList(() => list.children[Math.min(i, items.length - 1)].querySelector('.chain-expr').focus());
  }
  function move(i, dir) {
    const j = i + dir;
    if (j < 0 || j >= items.length) return;
    [items[i], items[j]] = [items[j], items[i]];
    rebuildList(() => {
      const b = list.children[j].querySelector(dir < 0 ? '.chain-up' : '.chain-down');
      (b.disabled ? list.children[j].querySelector('.chain-expr') : b).focus();
    });
  }

  function update() {
    // running products P_k = F_k·…·F_1
    const prods = [];
    let P = IDENTITY;
    for (const it of items) {
      const r = compose(core, P, it.matrix);
      if (!r.ok) {   // only when entries are huge: keep the last drawn state and say why
        $('.chain-product').textContent = `The product cannot be computed (${r.error}); the figure keeps its last state.`;
        return;
      }
      P = r.matrix;
      prods.push(P);
    }
    items.forEach((it, i) => {
      const e = list.children[i] && list.children[i].querySelector('.chain-error');
      if (!e) return;
      e.textContent = it.error ? `${it.error} (the last good matrix is used)` : '';
      list.children[i].querySelector('.chain-expr').setAttribute('aria-invalid', it.error ? 'true' : 'false');
    });
    const names = items.map((_, i) => `F${i + 1}`);
    const written = [...names].reverse().join('·');
    $('.chain-product').textContent = `M = ${written} = ${[...items].reverse().map((it) => it.text.trim() || '?').join(' · ')}: read right to left, F1 acts first.`;
    running.replaceChildren();
    const images = [];
    prods.forEach((Pk, k) => {
      const q = mapPoint(core, Pk, p[0], p[1]);
      images.push(q);
      const li = document.createElement('li');
      li.style.setProperty('--hue', HUES[k % HUES.length]);
      const label = names.slice(0, k + 1).reverse().join('·');
      li.innerHTML = matrixToMathML(Pk, { label: `P${k + 1} = ${label}` });
      li.tabIndex = 0;   // a wide product scrolls sideways on a phone: the keyboard can scroll it too
      const t = document.createElement('p');
      t.className = 'chain-image';
      t.textContent = `after ${names[k]}: p ↦ ${fmtPoint(q)}`;
      li.append(t);
      running.append(li);
    });
    px.value = fmt(p[0]); py.value = fmt(p[1]);
    root.dataset.image = images.length ? fmtPoint(images[images.length - 1]) : '';
    if (link) link.href = `#fig=compose&chain=${encodeURIComponent([...items].reverse().map((it) => it.text.trim()).join(';'))}&point=${fmt(p[0])},${fmt(p[1])}`;
    draw(prods, images);
  }

  function draw(prods, images) {
    const pts = [...mapPoints(core, IDENTITY, UNIT_SQUARE), p, ...prods.flatMap((Pk) => mapPoints(core, Pk, UNIT_SQUARE)),
      ...images.filter((q) => !q.atInfinity).map((q) => [q.x, q.y])];
    const view = fitBounds(pts, { pad: 0.16, minSize: 4 });
    plot.canvas.setAttribute('aria-label', `The unit square after each of the ${items.length} factors; p = ${fmtPoint({ x: p[0], y: p[1] })} lands at ${root.dataset.image}.`);
    plot.draw((g) => {
      g.setBackground('#ffffff');
      g.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      g.addAxes('#3b4350', 1.25);
      g.addPolygon(IDENTITY, UNIT_SQUARE, '#5c667522', '#5c6675', 1.5, true);
      prods.forEach((Pk, k) => {
        const hue = HUES[k % HUES.length], last = k === prods.length - 1;
        g.addPolygon(Pk, UNIT_SQUARE, `${hue}${last ? '40' : '18'}`, hue, last ? 2.5 : 1.5, false);
      });
      const labels = [{ x: p[0], y: p[1], text: 'p', className: 'lab-orig', anchor: 'nw' }];
      let from = p;
      images.forEach((q, k) => {
        if (q.atInfinity) return;
        const hue = HUES[k % HUES.length];
        g.addArrow(from[0], from[1], q.x, q.y, hue, 1.75);
        g.addPoint(q.x, q.y, hue, 4);
        labels.push({ x: q.x, y: q.y, text: `F${k + 1}`, className: 'lab-mid', anchor: 'ne', color: hue });
        from = [q.x, q.y];
      });
      g.addPoint(p[0], p[1], '#3b4350', 6);
      return labels.reverse();
    }, { view, fit: true });
  }

  // the marked point: typed (arrow keys step it), or dragged in the picture
  const lim = HASH_LIMITS.POINT_MAX_ABS;
  for (const [input, i] of [[px, 0], [py, 1]]) {
    input.addEventListener('input', () => {
      const v = Number(input.value);
      if (input.value.trim() === '' || !Number.isFinite(v) || Math.abs(v) > lim) { input.setAttribute('aria-invalid', 'true'); return; }
      input.removeAttribute('aria-invalid');
      p[i] = v;
      update();
    });
  }
  let dragging = false;
  function toWorld(e) {
    const r = plot.canvas.getBoundingClientRect();
    return plot.gl.screenToWorld(e.clientX - r.left, e.clientY - r.top);
  }
  plot.canvas.addEventListener('pointerdown', (e) => {
    if (!plot.gl) return;
    const s = plot.gl.worldToScreen(p[0], p[1]), r = plot.canvas.getBoundingClientRect();
    if (Math.hypot(s.x - (e.clientX - r.left), s.y - (e.clientY - r.top)) > 16) return;
    dragging = true;
    plot.canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  plot.canvas.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    const w = toWorld(e);
    const snap = (v) => Math.max(-lim, Math.min(lim, e.shiftKey ? v : Math.round(v / SNAP) * SNAP));
    p = [snap(w.x), snap(w.y)];
    px.removeAttribute('aria-invalid'); py.removeAttribute('aria-invalid');
    update();
  });
  const stop = () => { dragging = false; };
  plot.canvas.addEventListener('pointerup', stop);
  plot.canvas.addEventListener('pointercancel', stop);
  plot.canvas.style.touchAction = 'none';

  $('.chain-add').addEventListener('click', () => add());
  function destroy() { plot.destroy(); root.remove(); layout.hidden = false; }
  $('.chain-close').addEventListener('click', () => { destroy(); onClose(); composeRoot.querySelector('.chain-open').focus(); });

  rebuildList();
  return {
    factors: () => [...items].reverse().map((it) => it.text),   // written order, leftmost first
    add, remove, move, destroy,
  };
}
