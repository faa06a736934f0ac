// compose.js — the "Compose" figure: why T·S ≠ S·T. Two matrix editors (applied first, applied second),
// the unit square drawn as the original, after the first and after both, in the two orders side by side,
// with both products as MathML, live while typing, and a "Swap order" button.
//
// Deep link / mount params (URLSearchParams):
//   #fig=compose&first=S(2,2)&then=T(3,1)     expressions for the two editors (defaults: the lecture's S and T)
//   point=x,y                                  the marked point (default 1,1: the square's corner; each
//                                              coordinate within ±HASH_LIMITS.POINT_MAX_ABS, hash-params.js)
//   chain=R(45);T(1,0);S(2)                    open the chain editor (compose-chain.js) with these factors
// mount(container, { core, params }) -> { unmount(), editors: { first, then }, swap() }
import { createMatrixEditor } from './matrix-editor.js';
import { matrixToMathML } from './mathml.js';
import { createPlot, fitBounds, IDENTITY, UNIT_SQUARE, mapPoint, mapPoints, fmt, fmtPoint, rotationOf, addStepArrow, arcSamples } from './plot.js';
import { evalTransform, compose, classify } from './core.js';
import { decodePoint, COMPOSE_DEFAULT_POINT } from './hash-params.js';

const DEFAULT_FIRST = 'S(2,2)';
const DEFAULT_THEN = 'T(3,1)';
const HUE = { a: '#2457c5', b: '#d0612a' };

// The letter naming a matrix: the constructor of a single-call expression (S(2,2) -> S), else the fallback.
function letterOf(expression, fallback) {
  const m = /^\s*(Hx|Hy|Rex|Rey|Rl|[TRSHMI])\s*\([^()]*\)\s*$/.exec(expression || '');
  return m ? m[1][0] : fallback;
}

// The markup of one result panel ('a' or 'b'); update() fills it in.
function panelHtml(k) {
  return `
        <figure class="panel panel-${k}">
          <figcaption>
            <h2 class="panel-title"></h2>
            <div class="product-math" aria-live="polite"></div>
            <p class="mapping"></p>
          </figcaption>
          <div class="plot-slot"></div>
          <p class="caption"></p>
        </figure>`;
}

export async function mount(container, { core, params = new URLSearchParams() } = {}) {
  // a bad point= is said by the router (hash-params.js decodes the link) and left out: the default is used
  const decoded = params.has('point') ? decodePoint(params.get('point')) : null;
  const point = decoded && decoded.ok ? decoded.value : [...COMPOSE_DEFAULT_POINT];
  const root = document.createElement('section');
  root.className = 'figure figure-compose';
  root.setAttribute('aria-labelledby', 'compose-title');
  root.innerHTML = `
    <header class="figure-head">
      <h1 id="compose-title">Compose: the order of transforms matters</h1>
      <p class="lead">With column vectors, <strong>p′ = T·S·p</strong> is read right to left: the matrix next to
        <em>p</em> acts first. Edit either matrix, or swap the order, and compare the two products.</p>
    </header>
    <div class="compose-layout">
      <div class="compose-editors">
        <div class="slot slot-first"></div>
        <div class="swap-row">
          <button type="button" class="swap-button">⇅ Swap order</button>
          <p class="order-words" aria-live="polite"></p>
          <button type="button" class="preset order-preset">R(45)·T(1,0) vs T(1,0)·R(45)</button>
          <button type="button" class="preset chain-open">Add a third factor…</button>
        </div>
        <div class="slot slot-then"></div>
        <p class="hint">Cells take numbers or arithmetic: <code>1/2</code>, <code>sqrt(2)/2</code>, <code>cos(45)</code>
          (degrees). Arrow keys move between cells. The expression field takes the lecture's notation:
          <code>T(3,1)</code>, <code>S(2,2)</code>, <code>R(30)</code>, <code>H(0.5,0)</code>, <code>T(3,1) S(2,2)</code>.</p>
        <p class="deeplink-row"><a class="deeplink" href="#fig=compose">Link to this figure</a></p>
      </div>
      <div class="compose-panels">${panelHtml('a')}${panelHtml('b')}
      </div>
    </div>`;
  container.appendChild(root);

  // The two editors differ only in their slot, name, title and default expression.
  const editor = (slot, name, title, expression) => createMatrixEditor(root.querySelector(`.slot-${slot}`), {
    core, name, title, value: evalTransform(core, expression).matrix, onChange: update,
  });
  const first = editor('first', 'First', 'Applied first', DEFAULT_FIRST);
  const then = editor('then', 'Then', 'Applied second', DEFAULT_THEN);
  first.setExpression(params.get('first') || DEFAULT_FIRST, { silent: true });
  then.setExpression(params.get('then') || DEFAULT_THEN, { silent: true });

  const panels = ['a', 'b'].map((k) => {
    const el = root.querySelector(`.panel-${k}`);
    return {
      el, hue: HUE[k],
      title: el.querySelector('.panel-title'),
      math: el.querySelector('.product-math'),
      mapping: el.querySelector('.mapping'),
      caption: el.querySelector('.caption'),
      plot: createPlot(el.querySelector('.plot-slot'), core, { label: '', className: 'plot-compose' }),
    };
  });
  const words = root.querySelector('.order-words');
  const link = root.querySelector('.deeplink');

  function names() {
    let a = letterOf(first.getExpression(), 'A');
    let b = letterOf(then.getExpression(), 'B');
    if (a === b) { a += '₁'; b += '₂'; }
    return { a, b };
  }

  // One panel: `m1` applied first, then `m2`; product m2·m1.
  function drawPanel(panel, m1, n1, m2, n2, view) {
    const prod = compose(core, m1, m2).matrix;
    const [px, py] = point;
    const p1 = mapPoint(core, m1, px, py);
    const p2 = mapPoint(core, prod, px, py);
    panel.el.dataset.image = p2.atInfinity ? 'infinity' : `${fmt(p2.x)},${fmt(p2.y)}`;
    panel.title.textContent = `First ${n1}, then ${n2}`;
    panel.math.innerHTML = matrixToMathML(prod, { label: `${n2}·${n1}` });
    panel.mapping.innerHTML = '';
    const strong = document.createElement('strong');
    strong.textContent = `(${fmt(px)}, ${fmt(py)}) ↦ ${fmtPoint(p2)}`;
    panel.mapping.append(strong, document.createTextNode(`  via ${fmtPoint(p1)} after ${n1}`));
    panel.caption.innerHTML = '';
    const legend = [
      ['sw-orig', 'unit square'], ['sw-mid', `after ${n1}`], ['sw-final', `after ${n1}, then ${n2} (= ${n2}·${n1})`],
    ];
    for (const [cls, text] of legend) {
      const s = document.createElement('span');
      s.className = `swatch ${cls}`;
      s.style.setProperty('--hue', panel.hue);
      panel.caption.append(s, document.createTextNode(` ${text}   `));
    }
    panel.plot.canvas.setAttribute('aria-label',
      `The unit square mapped first by ${n1}, then by ${n2}; its corner (${fmt(px)}, ${fmt(py)}) lands at ${fmtPoint(p2)}.`);
    panel.plot.draw((p) => {
      p.setBackground('#ffffff');
      p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
      p.addGrid(prod, 12, 1, `${panel.hue}30`, 1);
      p.addAxes('#3b4350', 1.25);
      p.addPolygon(IDENTITY, UNIT_SQUARE, '#5c667522', '#5c6675', 1.5, true);
      p.addPolygon(m1, UNIT_SQUARE, `${panel.hue}26`, `${panel.hue}88`, 1.5, false);
      p.addPolygon(prod, UNIT_SQUARE, `${panel.hue}4d`, panel.hue, 2.5, false);
      const labels = [{ x: px, y: py, text: `(${fmt(px)}, ${fmt(py)})`, className: 'lab-orig', anchor: 'nw' }];
      p.addPoint(px, py, '#3b4350', 4);
      // each step as what its matrix does: a rotation as an arc about its centre, others straight
      const rot1 = rotationOf(m1, classify(core, m1)), rot2 = rotationOf(m2, classify(core, m2));
      if (!p1.atInfinity) {
        addStepArrow(panel.plot, p, rot1, [px, py], [p1.x, p1.y], `${panel.hue}99`, 1.5);
        p.addPoint(p1.x, p1.y, `${panel.hue}aa`, 4);
        labels.push({ x: p1.x, y: p1.y, text: `${n1}: (${fmt(p1.x)}, ${fmt(p1.y)})`, className: 'lab-mid', anchor: 'se' });
      }
      if (!p2.atInfinity) {
        if (!p1.atInfinity) addStepArrow(panel.plot, p, rot2, [p1.x, p1.y], [p2.x, p2.y], panel.hue, 2);
        p.addPoint(p2.x, p2.y, panel.hue, 5);
        labels.push({ x: p2.x, y: p2.y, text: `(${fmt(p2.x)}, ${fmt(p2.y)})`, className: 'lab-final', anchor: 'ne', color: panel.hue });
      }
      return labels.reverse();   // the final image is placed first (it wins the label position)
    }, { view, fit: true, avoid: [m1, prod].map((m) => mapPoints(core, m, UNIT_SQUARE).flat()) });
    return prod;
  }

  function update() {
    const A = first.getMatrix(), B = then.getMatrix();
    const { a, b } = names();
    const ab = compose(core, A, B), ba = compose(core, B, A);
    if (!ab.ok || !ba.ok) {   // only when entries are huge: keep the last drawn state and say why
      words.textContent = `The product cannot be computed (${(ab.ok ? ba : ab).error}); the figure keeps its last state.`;
      return;
    }
    first.setTitle(`Applied first: ${a}`);
    then.setTitle(`Applied second: ${b}`);
    words.textContent = `First ${a}, then ${b}: the product is ${b}·${a} (the first one stands on the right).`;
    const pts = [
      ...mapPoints(core, IDENTITY, UNIT_SQUARE),
      ...mapPoints(core, A, UNIT_SQUARE), ...mapPoints(core, B, UNIT_SQUARE),
      ...mapPoints(core, ab.matrix, UNIT_SQUARE), ...mapPoints(core, ba.matrix, UNIT_SQUARE),
    ];
    // the arcs of rotations too (they bulge beyond the squares), for both orders
    const rotA = rotationOf(A, classify(core, A)), rotB = rotationOf(B, classify(core, B));
    for (const [m1, r1, r2] of [[A, rotA, rotB], [B, rotB, rotA]]) {
      const q = mapPoint(core, m1, point[0], point[1]);
      pts.push(...arcSamples(r1, point));
      if (!q.atInfinity) pts.push(...arcSamples(r2, [q.x, q.y]));
    }
    const view = fitBounds(pts, { pad: 0.16, minSize: 4 });   // room for a label above the top corner
    drawPanel(panels[0], A, a, B, b, view);
    drawPanel(panels[1], B, b, A, a, view);
    link.href = `#fig=compose&first=${encodeURIComponent(exprOrLiteral(first))}&then=${encodeURIComponent(exprOrLiteral(then))}`;
  }

  function exprOrLiteral(ed) {
    const e = ed.getExpression();
    if (e) return e;
    const m = ed.getMatrix().map((v) => core.formatNumber(v));
    return `[${m.slice(0, 3).join(' ')}; ${m.slice(3, 6).join(' ')}; ${m.slice(6).join(' ')}]`;
  }

  function swap() {
    const A = first.getMatrix(), B = then.getMatrix();
    const ea = first.getExpression(), eb = then.getExpression();
    first.setMatrix(B, { expression: eb, silent: true });
    then.setMatrix(A, { expression: ea, silent: true });
    update();
  }
  root.querySelector('.swap-button').addEventListener('click', swap);

  // CS184's order example, R(45)·T(1,0) beside T(1,0)·R(45); the chain editor, fetched when asked for
  root.querySelector('.order-preset').onclick = () => { first.setExpression('T(1,0)', { silent: true }); then.setExpression('R(45)'); };
  let chain = null;
  const openChain = (text) => chain || (chain = import('./compose-chain.js').then((m) => (chain = m.mountChain(root, { core, text, point,
    link, factors: ['R(90)', exprOrLiteral(then), exprOrLiteral(first)], onClose: () => { chain = null; update(); } }))));
  root.querySelector('.chain-open').onclick = () => openChain();

  update();
  if (params.has('chain')) await openChain(params.get('chain'));
  return {
    editors: { first, then },
    swap,
    unmount() { if (chain && chain.destroy) chain.destroy(); panels.forEach((p) => p.plot.destroy()); root.remove(); },
  };
}
