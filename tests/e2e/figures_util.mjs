// figures_util.mjs — helpers for the 2D-figure browser tests (compose, invert, classify, keyboard, parity).
//
//   figTest(name, hash, body, options)  like harness.labTest, but one Chromium and one static server are
//                                       shared by all tests of a spec file (each test gets a fresh context
//                                       and page), so a spec of ten tests does not launch ten browsers.
//   stats(page, sel)                    { width, height, colours, nonBackground } computed IN the page
//   snap(page, sel, key)                remember the canvas' pixels in the page under `key`
//   diff(page, sel, key)                fraction of pixels that differ from snapshot `key`
//   pixelAt(page, sel, x, y)            [r, g, b, a] at CSS pixel (x, y) of the canvas
//   countPixels(page, sel, kind)        number of pixels that are clearly 'red', 'blue' or 'green'
// Reading pixels in the page keeps the tests fast: shipping a whole RGBA array to node takes tens of
// seconds on a loaded machine.
import fs from 'node:fs';
import path from 'node:path';
import { test, after } from 'node:test';
import { serveStatic, launchBrowser, ARTIFACTS } from './harness.mjs';

let shared = null;
async function env() {
  if (!shared) shared = (async () => ({ server: await serveStatic(), browser: await launchBrowser() }))();
  return shared;
}
// registered at import time, so it belongs to the file (root) and runs once after all of its tests
after(async () => {
  if (!shared) return;
  const s = await shared;
  await s.browser.close();
  await s.server.close();
});

export function figTest(name, hash, body, { viewport = { width: 1280, height: 900 }, deviceScaleFactor = 1 } = {}) {
  return test(name, async (t) => {
    const { server, browser } = await env();
    const context = await browser.newContext({ viewport, deviceScaleFactor });
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    const lab = {
      page, errors, url: (h) => `${server.url}index.html${h}`,
      expectNoErrors() { if (errors.length) throw new Error('errors on the page:\n' + errors.join('\n')); },
    };
    const screenshot = async () => {
      try {
        fs.mkdirSync(ARTIFACTS, { recursive: true });
        const file = path.join(ARTIFACTS, `${name.replace(/[^a-z0-9]+/gi, '_').slice(0, 80)}.png`);
        await page.screenshot({ path: file, fullPage: true });
        console.error(`screenshot saved: ${file}`);
      } catch (e) { console.error('screenshot failed:', e.message); }
    };
    try {
      await page.goto(lab.url(hash));
      await page.waitForFunction(() => window.transformlabReady === true, null, { timeout: 30000 });
      await body({ page, lab, t });
      if (process.env.TL_SCREENSHOT_ALWAYS) await screenshot();
    } catch (e) {
      await screenshot();
      throw e;
    } finally {
      await context.close();
    }
  });
}

// Each helper reads the WebGL canvas (preserveDrawingBuffer is on) through a 2D copy inside the page
// (functions are passed by playwright as source text; no eval, so the page's CSP is not involved).
export function stats(page, sel) {
  return page.$eval(sel, (c) => {
    const cv = document.createElement('canvas'); cv.width = c.width; cv.height = c.height;
    const g = cv.getContext('2d'); g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    let differ = 0;
    const bg = (d[0] << 16) | (d[1] << 8) | d[2];
    for (let i = 0; i < d.length; i += 4) {
      const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      colours.add(k);
      if (k !== bg) differ++;
    }
    return { width: c.width, height: c.height, colours: colours.size, nonBackground: differ / (d.length / 4) };
  });
}

export function snap(page, sel, key) {
  return page.$eval(sel, (c, k) => {
    const cv = document.createElement('canvas'); cv.width = c.width; cv.height = c.height;
    const g = cv.getContext('2d'); g.drawImage(c, 0, 0);
    window.__tlSnaps = window.__tlSnaps || {};
    window.__tlSnaps[k] = g.getImageData(0, 0, c.width, c.height);
    return true;
  }, key);
}

export function diff(page, sel, key) {
  return page.$eval(sel, (c, k) => {
    const cv = document.createElement('canvas'); cv.width = c.width; cv.height = c.height;
    const g = cv.getContext('2d'); g.drawImage(c, 0, 0);
    const a = window.__tlSnaps[k], b = g.getImageData(0, 0, c.width, c.height);
    if (!a || a.width !== b.width || a.height !== b.height) return 1;
    let n = 0;
    for (let i = 0; i < a.data.length; i += 4) {
      if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) n++;
    }
    return n / (a.data.length / 4);
  }, key);
}

// World coordinates -> page CSS px over a plot.js plot, from its element's data-view and its canvas's box.
// `sel` names the plot element or its canvas; the returned function maps [x, y] to [px, py].
export async function plotProjector(page, sel) {
  const { view, box } = await page.$eval(sel, (e) => {
    const c = e.tagName === 'CANVAS' ? e : e.querySelector('canvas');
    const r = c.getBoundingClientRect();
    return { view: c.parentElement.dataset.view.split(',').map(Number), box: { x: r.left, y: r.top, w: r.width, h: r.height } };
  });
  const [x0, x1, y0, y1] = view;
  return ([x, y]) => [box.x + ((x - x0) / (x1 - x0)) * box.w, box.y + ((y1 - y) / (y1 - y0)) * box.h];
}
// The page position {x, y} of the world point (x, y) over the plot `sel` (for page.mouse).
export async function worldToPage(page, sel, x, y) {
  const [px, py] = (await plotProjector(page, sel))([x, y]);
  return { x: px, y: py };
}

export function pixelAt(page, sel, x, y) {
  return page.$eval(sel, (c, [px, py]) => {
    const cv = document.createElement('canvas'); cv.width = c.width; cv.height = c.height;
    const g = cv.getContext('2d'); g.drawImage(c, 0, 0);
    const dpr = c.width / c.clientWidth;
    return Array.from(g.getImageData(Math.round(px * dpr), Math.round(py * dpr), 1, 1).data);
  }, [x, y]);
}

// Pixels whose colour is "reddish" / "bluish" etc.: kind = 'red' | 'blue' | 'green'.
export function countPixels(page, sel, kind) {
  return page.$eval(sel, (c, k) => {
    const cv = document.createElement('canvas'); cv.width = c.width; cv.height = c.height;
    const g = cv.getContext('2d'); g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      const r = d[i], gg = d[i + 1], b = d[i + 2];
      if (k === 'red' && r > 150 && gg < 80 && b < 80) n++;
      else if (k === 'blue' && b > r + 40 && b > gg + 20) n++;
      else if (k === 'green' && gg > r + 30 && gg > b + 10) n++;
    }
    return n;
  }, kind);
}
