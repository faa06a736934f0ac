// invert-singular.js — the Invert figure when det M = 0 (fetched by invert.js the first time M is
// singular): why M⁻¹ does not exist, and what the square collapses to (a segment or a point), drawn thick.
import { IDENTITY, UNIT_SQUARE, addLetterSquare, mapPoints, fmtPoint } from './plot.js';

const RED = '#b3261e';

export function show({ core, el, M, inv, cls, corner, view, back, backMsg, drawForward }) {
  const singular = el('.singular');
  const r = cls.rank;  // the core's numerical rank (the same rule that refused the inverse)
  const what = r <= 1
    ? 'M sends the whole plane to a single point: the square collapses to a point.'
    : 'M squashes the whole plane onto a line: the square collapses to a segment.';
  el('.math-inv').innerHTML = '<p><strong>M⁻¹ does not exist.</strong></p>';
  el('.check-line').textContent = '';
  singular.hidden = false;
  singular.innerHTML = '';
  const s1 = document.createElement('p');
  s1.className = 'sentence';   // the core's message as it is; CSS capitalizes its first letter
  const strong = document.createElement('strong');
  strong.textContent = inv.error;
  s1.append(strong);
  const s2 = document.createElement('p');
  s2.textContent = `${what} Different points land on the same image, so no matrix can send each one back.`;
  singular.append(s1, s2);
  el('.back-title').textContent = 'M⁻¹ does not exist';
  el('.map-back').textContent = 'What collapses:';
  el('.back-caption').innerHTML = `<span class="swatch sw-orig"></span> the original <span class="swatch" style="border-color:${RED};background:${RED}33"></span> everything it collapses to (drawn thick)`;
  backMsg.hidden = false;
  backMsg.textContent = `det M = 0: ${what}`;
  drawForward(M, corner, view);
  back.canvas.setAttribute('aria-label', `M is singular. ${what}`);
  back.draw((p) => {
    p.addGrid(IDENTITY, 40, 1, '#eef0f4', 1);
    p.addAxes('#3b4350', 1.25);
    addLetterSquare(p, IDENTITY, { fill: '#5c667522', stroke: '#5c6675', width: 1.5, dashed: true, letter: '#5c667566' });
    // the collapsed image: the four corners' images joined (a segment), or one point
    const pts = mapPoints(core, M, UNIT_SQUARE);
    if (pts.length >= 2) p.addPolyline(IDENTITY, pts.flat(), RED, 4, false, true);
    for (const [x, y] of pts) p.addPoint(x, y, RED, 5);
    const labels = [];
    if (!corner.atInfinity) labels.push({ x: corner.x, y: corner.y, text: `(1, 1) ↦ ${fmtPoint(corner)}`, anchor: 'ne', color: RED });
    return labels;
  }, { view, fit: true });
}
