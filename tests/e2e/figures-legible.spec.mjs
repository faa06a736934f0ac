// figures-legible.spec.mjs — what the 2D figures show must not mislead: a rotation's step drawn as an arc
// about its centre, directions drawn where they stay, corner labels off the shape and beside their own
// corner, numbered ticks, plots framed on their content, Classify's picture legible and inside its card,
// the SVD of a rotation in words, Invert's cells and matrix spelled alike. Pixels, boxes and text are
// read in headless Chromium, at a phone (390 px) and a laptop (1300 px) width where the layout matters.
import assert from 'node:assert/strict';
import { figTest } from './figures_util.mjs';

const PHONE = { width: 390, height: 844 }, LAPTOP = { width: 1300, height: 1000 };

// World -> CSS px of the canvas in `plotSel` (the plot's data-view is the window actually shown).
async function projector(page, plotSel) {
  const { view, w, h } = await page.$eval(plotSel, (p) => ({
    view: p.dataset.view.split(',').map(Number), w: p.querySelector('canvas').clientWidth, h: p.querySelector('canvas').clientHeight,
  }));
  const [x0, x1, y0, y1] = view;
  return ([x, y]) => [((x - x0) / (x1 - x0)) * w, ((y1 - y) / (y1 - y0)) * h];
}

// For each CSS point [x, y] of the canvas: the largest "blueness" (b − max(r, g)) / the largest "greenness"
// (g − max(r, b)) within `radius` px.
function colourNear(page, canvasSel, points, radius = 2) {
  return page.$eval(canvasSel, (c, [pts, rad]) => {
    const cv = document.createElement('canvas'); cv.width = c.width; cv.height = c.height;
    const g = cv.getContext('2d'); g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const dpr = c.width / c.clientWidth;
    return pts.map(([x, y]) => {
      let blue = -255, green = -255;
      for (let dy = -rad; dy <= rad; dy++) for (let dx = -rad; dx <= rad; dx++) {
        const px = Math.round(x * dpr) + dx, py = Math.round(y * dpr) + dy;
        if (px < 0 || py < 0 || px >= c.width || py >= c.height) continue;
        const i = (py * c.width + px) * 4;
        blue = Math.max(blue, d[i + 2] - Math.max(d[i], d[i + 1]));
        green = Math.max(green, d[i + 1] - Math.max(d[i], d[i + 2]));
      }
      return { blue, green };
    });
  }, [points, radius]);
}

// ---- the rotation's step is an arc --------------------------------------------------------------------
figTest('Compose: R(90) applied first is drawn as an arc about the origin, not a straight arrow along the chord',
  '#fig=compose&first=R(90)&then=T(3,1)&point=2,1', async ({ page, lab }) => {
    // (2, 1) turns about the origin to (−1, 2): radius √5, from 26.6° to 116.6°
    const toScreen = await projector(page, '.panel-a .plot');
    const r = Math.sqrt(5), a0 = Math.atan2(1, 2);
    const arc = [20, 35, 50].map((deg) => toScreen([r * Math.cos(a0 + (deg * Math.PI) / 180), r * Math.sin(a0 + (deg * Math.PI) / 180)]));
    const chord = [0.3, 0.5, 0.7].map((t) => toScreen([2 + t * (-1 - 2), 1 + t * (2 - 1)]));
    const onArc = await colourNear(page, '.panel-a canvas', arc);
    const onChord = await colourNear(page, '.panel-a canvas', chord);
    for (const [i, c] of onArc.entries()) assert.ok(c.blue > 40, `arc point ${i} is drawn (blueness ${c.blue})`);
    for (const [i, c] of onChord.entries()) assert.ok(c.blue < 25, `nothing along the straight chord, point ${i} (blueness ${c.blue})`);
    // the translation that follows stays a straight arrow: its midpoint (−1, 2) → (2, 3) is drawn
    const [mid] = await colourNear(page, '.panel-a canvas', [toScreen([0.5, 2.5])]);
    assert.ok(mid.blue > 40, `the translation's arrow (blueness ${mid.blue})`);
    lab.expectNoErrors();
  });

figTest('Compose: a rotation about a point (T(1,1) R(90) T(−1,−1)) turns about (1, 1)', '#fig=compose&first=T(1,1) R(90) T(-1,-1)&then=T(3,1)&point=2,1',
  async ({ page }) => {
    // (2, 1) turns about (1, 1) to (1, 2): radius 1, from 0° to 90°; the chord's midpoint (1.5, 1.5) stays empty
    const toScreen = await projector(page, '.panel-a .plot');
    const arc = await colourNear(page, '.panel-a canvas', [toScreen([1 + Math.cos(Math.PI / 5), 1 + Math.sin(Math.PI / 5)])]);
    const chord = await colourNear(page, '.panel-a canvas', [toScreen([1.5, 1.5])]);
    assert.ok(arc[0].blue > 40, `the arc about (1, 1) (blueness ${arc[0].blue})`);
    assert.ok(chord[0].blue < 25, `the chord is not drawn (blueness ${chord[0].blue})`);
  });

// ---- directions stay where they are -------------------------------------------------------------------
figTest('homogeneous step 1: the directions and their images under T(3, 1) are drawn at the origin, not moved to (3, 1)', '#ws=homogeneous',
  async ({ page, lab }) => {
    await page.waitForSelector('.ws-step .plot[data-view]');
    const toScreen = await projector(page, '.ws-step .plot');
    const canvas = '.ws-step .plot canvas';
    const atOrigin = await colourNear(page, canvas, [toScreen([0.5, 0]), toScreen([0, 0.5])]);
    for (const c of atOrigin) assert.ok(c.green > 30, `the image direction is drawn from the origin (greenness ${c.green})`);
    const moved = await colourNear(page, canvas, [toScreen([3.5, 1]), toScreen([3, 1.5])], 3);
    for (const c of moved) assert.ok(c.green < 20, `no direction arrow at the image of the origin (greenness ${c.green})`);
    const words = (await page.locator('.ws-step .plot-label, .ws-step .plot-aside li').allTextContents()).join(' | ');
    assert.match(words, /d = \(1, 0, 0\) ↦ itself/);
    assert.match(words, /e = \(0, 1, 0\) ↦ itself/);
    lab.expectNoErrors();
  });

// ---- corner labels: off the shape, apart, beside their own corner ---------------------------------------
// Separating axes: does the rectangle {left, top, right, bottom} overlap the convex polygon [[x, y], …]?
function rectMeetsPolygon(r, poly, slack = 0.5) {
  const R = { left: r.left + slack, right: r.right - slack, top: r.top + slack, bottom: r.bottom - slack };
  const corners = [[R.left, R.top], [R.right, R.top], [R.right, R.bottom], [R.left, R.bottom]];
  const axes = [[1, 0], [0, 1], ...poly.map(([x0, y0], i) => { const [x1, y1] = poly[(i + 1) % poly.length]; return [y0 - y1, x1 - x0]; })];
  return axes.every(([ax, ay]) => {
    const pa = corners.map(([x, y]) => x * ax + y * ay), pb = poly.map(([x, y]) => x * ax + y * ay);
    return Math.max(...pa) > Math.min(...pb) && Math.max(...pb) > Math.min(...pa);
  });
}
const meet = (a, b) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;
const distToRect = ([x, y], r) => Math.hypot(Math.max(r.left - x, 0, x - r.right), Math.max(r.top - y, 0, y - r.bottom));
const nums = (s) => s.replace(/−/g, '-').match(/-?\d+(\.\d+)?/g).map(Number);

for (const ws of ['what-is-a-transformation', 'homogeneous', 'rotate-about-point']) {   // four-points step 1 uses the Solve figure (solve.spec.mjs)
  for (const viewport of [PHONE, LAPTOP]) {
    figTest(`${ws} step 1 at ${viewport.width} px: corner labels apart, off the square before and after, each beside its own corner`, `#ws=${ws}`,
      async ({ page, lab }) => {
        await page.waitForSelector('.ws-step .plot[data-view]');
        await page.waitForTimeout(200);   // a resize redraw settles
        const toScreen = await projector(page, '.ws-step .plot');
        // the corners' images from the readout "(0, 0) ↦ (3, 1); (1, 0) ↦ (4, 1); (0, 1) ↦ (3, 2)."
        const v = nums(await page.locator('.ws-step .wsf-readout').innerText());
        const [o, ex, ey] = [[v[2], v[3]], [v[6], v[7]], [v[10], v[11]]];
        const far = [ex[0] + ey[0] - o[0], ex[1] + ey[1] - o[1]];
        const shapes = [[[0, 0], [1, 0], [1, 1], [0, 1]], [o, ex, far, ey]].map((poly) => poly.map(toScreen));
        const corners = [o, ex, ey, far];
        const got = await page.$eval('.ws-step .plot', (p) => {
          const c = p.querySelector('canvas').getBoundingClientRect();
          const box = (e) => { const r = e.getBoundingClientRect(); return { left: r.left - c.left, right: r.right - c.left, top: r.top - c.top, bottom: r.bottom - c.top }; };
          return {
            labels: [...p.querySelectorAll('.plot-label')].map((e) => ({ text: e.textContent, ...box(e) })),
            ticks: [...p.querySelectorAll('.plot-tick')].map(box),
            listed: [...(p.nextElementSibling?.matches('.plot-aside') ? p.nextElementSibling.querySelectorAll('li') : [])].map((e) => e.textContent),
          };
        });
        const cornerText = /^\((\d),(\d)\) ↦ /;
        const cornerLabels = got.labels.filter((l) => cornerText.test(l.text));
        assert.equal(cornerLabels.length + got.listed.filter((t) => cornerText.test(t)).length, 4, `every corner is named: ${JSON.stringify(got)}`);
        const all = [...got.labels, ...got.ticks];
        for (let i = 0; i < all.length; i++) for (let j = i + 1; j < all.length; j++) {
          assert.ok(!meet(all[i], all[j]), `labels ${JSON.stringify(all[i])} and ${JSON.stringify(all[j])} overlap`);
        }
        for (const l of got.labels) {
          for (const s of shapes) assert.ok(!rectMeetsPolygon(l, s), `"${l.text}" covers a square (${JSON.stringify(s)})`);
        }
        for (const l of cornerLabels) {
          const [, i, j] = cornerText.exec(l.text).map(Number);
          const own = toScreen(corners[i + 2 * j]);
          const d = distToRect(own, l);
          assert.ok(d <= 10, `"${l.text}" is ${d.toFixed(1)} px from its corner`);
          for (const [k, q] of corners.entries()) {
            if (k === i + 2 * j || Math.hypot(q[0] - corners[i + 2 * j][0], q[1] - corners[i + 2 * j][1]) < 1e-9) continue;
            assert.ok(distToRect(toScreen(q), l) > d, `"${l.text}" is nearer another corner (${q})`);
          }
        }
        lab.expectNoErrors();
      }, { viewport });
  }
}

// ---- tick numbers and framing ---------------------------------------------------------------------------
for (const viewport of [PHONE, LAPTOP]) {
  figTest(`Compose at ${viewport.width} px: numbered ticks on both axes at nice steps, and the plot framed on its content`, '#fig=compose',
    async ({ page }) => {
      for (const k of ['a', 'b']) {
        const toScreen = await projector(page, `.panel-${k} .plot`);
        const ticks = await page.$eval(`.panel-${k} .plot`, (p) => {
          const c = p.querySelector('canvas').getBoundingClientRect();
          return [...p.querySelectorAll('.plot-tick')].map((e) => {
            const r = e.getBoundingClientRect();
            return { axis: e.classList.contains('tick-x') ? 'x' : 'y', text: e.textContent, value: Number(e.dataset.value),
              cx: (r.left + r.right) / 2 - c.left, cy: (r.top + r.bottom) / 2 - c.top, left: r.left, right: r.right, top: r.top, bottom: r.bottom };
          });
        });
        for (const axis of ['x', 'y']) {
          const on = ticks.filter((t) => t.axis === axis);
          assert.ok(on.length >= 2, `panel ${k}: at least two numbers on the ${axis} axis (${JSON.stringify(ticks)})`);
          const step = Math.min(...on.slice(1).map((t, i) => Math.abs(t.value - on[i].value)));
          const mant = step / 10 ** Math.floor(Math.log10(step) + 1e-9);
          assert.ok([1, 2, 5].some((m) => Math.abs(mant - m) < 1e-9), `panel ${k}: ${axis} step ${step} is 1, 2 or 5 × 10^k`);
          for (const t of on) {
            assert.equal(Number(t.text), t.value, 'the number says its value');
            const [sx, sy] = toScreen(axis === 'x' ? [t.value, 0] : [0, t.value]);
            assert.ok(Math.abs((axis === 'x' ? t.cx : t.cy) - (axis === 'x' ? sx : sy)) < 1.5, `panel ${k}: ${t.text} sits at its tick`);
          }
        }
        for (let i = 0; i < ticks.length; i++) for (let j = i + 1; j < ticks.length; j++) assert.ok(!meet(ticks[i], ticks[j]), 'tick numbers apart');
        // content: the unit square and its images in both orders span [0, 8] × [0, 4]
        const [x0, y1] = toScreen([0, 4]), [x1, y0] = toScreen([8, 0]);
        const { w, h } = await page.$eval(`.panel-${k} canvas`, (c) => ({ w: c.clientWidth, h: c.clientHeight }));
        assert.ok((x1 - x0) / w >= 0.6, `panel ${k}: the content spans ${((x1 - x0) / w).toFixed(2)} of the width`);
        assert.ok((y0 - y1) / h >= 0.6, `panel ${k}: the content spans ${((y0 - y1) / h).toFixed(2)} of the height (no empty half)`);
        assert.ok(x1 <= w - 10 && y1 >= 10, `panel ${k}: (8, 4) is not on the edge`);
      }
    }, { viewport });
}

// ---- Classify -------------------------------------------------------------------------------------------
const relLum = ([r, g, b]) => {
  const f = (c) => { c /= 255; return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
  return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
};
const contrast = (a, b) => { const [x, y] = [relLum(a), relLum(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };

async function classifyChecks(page, where) {
  const fonts = await page.$$eval('.figure-classify svg.nested text', (ts) => ts.map((t) => ({
    text: t.textContent, px: parseFloat(getComputedStyle(t).fontSize) * t.ownerSVGElement.getScreenCTM().a,
  })));
  assert.ok(fonts.length >= 7);
  for (const f of fonts) assert.ok(f.px >= 12 - 1e-6, `${where}: "${f.text}" renders at ${f.px.toFixed(1)} px`);
  // the band's label against the colour actually around it (the most common colour in its box)
  const label = page.locator('.figure-classify svg.nested .band-label');
  await label.scrollIntoViewIfNeeded();
  const box = await label.boundingBox();
  const png = await page.screenshot({ clip: box });
  const bg = await page.evaluate(async (b64) => {
    const img = new Image(); img.src = `data:image/png;base64,${b64}`; await img.decode();
    const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
    const g = c.getContext('2d'); g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data, count = new Map();
    for (let i = 0; i < d.length; i += 4) { const k = `${d[i]},${d[i + 1]},${d[i + 2]}`; count.set(k, (count.get(k) || 0) + 1); }
    return [...count.entries()].sort((a, b) => b[1] - a[1])[0][0].split(',').map(Number);
  }, png.toString('base64'));
  const fill = await label.evaluate((t) => getComputedStyle(t).fill.match(/\d+/g).slice(0, 3).map(Number));
  assert.ok(contrast(fill, bg) >= 4.5, `${where}: "linear" label rgb(${fill}) on rgb(${bg}): ${contrast(fill, bg).toFixed(2)}:1`);
}

for (const viewport of [PHONE, LAPTOP]) {
  figTest(`Classify worksheet step at ${viewport.width} px: the picture's words >= 12 px, the linear label readable, every panel inside the card`, '#ws=classes',
    async ({ page, lab }) => {
      await page.waitForSelector('.ws-step .figure-classify svg.nested');
      await page.waitForTimeout(200);
      await classifyChecks(page, `worksheet ${viewport.width}`);
      const inside = await page.$eval('.ws-step', (card) => {
        const c = card.getBoundingClientRect(), cs = getComputedStyle(card);
        const inner = { left: c.left + parseFloat(cs.paddingLeft) - 0.5, right: c.right - parseFloat(cs.paddingRight) + 0.5 };
        return [...card.querySelectorAll('.figure-classify .panel, .figure-classify .readout')].map((p) => {
          const r = p.getBoundingClientRect();
          return { cls: p.className, left: r.left, right: r.right, ok: r.left >= inner.left && r.right <= inner.right, inner };
        });
      });
      assert.ok(inside.length >= 4);
      for (const p of inside) assert.ok(p.ok, `${p.cls} [${p.left}, ${p.right}] sticks out of the card [${p.inner.left}, ${p.inner.right}]`);
      lab.expectNoErrors();
    }, { viewport });
  figTest(`Classify at ${viewport.width} px with a linear shear: the label sits readable on the highlighted class`, '#fig=classify&m=H(0.5,0)',
    async ({ page }) => { await classifyChecks(page, `figure ${viewport.width}`); }, { viewport });
}

const svd = (page) => page.locator('.decomp dt', { hasText: 'SVD' }).locator('xpath=following-sibling::dd[1]').innerText();
figTest('Classify: the SVD of a pure rotation says "a rotation: no stretch"; a uniform scale and a general map as before', '#fig=classify&m=R(30)&decomp=svd',
  async ({ page }) => {
    assert.equal(await svd(page), 'a rotation by 30°: no stretch (both singular values are 1)');
    const expr = page.getByLabel('M from an expression');
    await expr.fill('R(30) S(2)');
    assert.equal(await svd(page), 'a rotation by 30° and a uniform scale by 2: no direction is stretched more than another');
    await expr.fill('S(2,1)');
    assert.match(await svd(page), /^R\(.*\) · diag\(2, 1\) · R\(.*\)$/);
  });

// ---- Invert: one spelling -------------------------------------------------------------------------------
figTest('Invert: every cell reads as the same entry of the matrix M beside it; the check line in plain words', '#fig=invert&m=R(30)',
  async ({ page }) => {
    const cells = [];
    for (let r = 1; r <= 3; r++) for (let c = 1; c <= 3; c++) cells.push(await page.getByLabel(`M, row ${r}, column ${c}`, { exact: true }).inputValue());
    const entries = await page.$$eval('.math-m mtd', (tds) => tds.map((t) => t.textContent.replace('−', '-')));
    assert.deepEqual(cells, entries);
    assert.equal(cells[0], '0.866');
    const line = await page.locator('.check-line').innerText();
    assert.doesNotMatch(line, /largest error/);
    assert.match(line, /M⁻¹·M = I: mapping by M and then by M⁻¹ brings every point back/);
  });
