// harness.mjs — shared setup for the browser tests: a static server for the staged site on a free
// port, headless Debian Chromium through playwright-core, console-error capture, and a screenshot
// saved to $TL_ARTIFACTS whenever a test fails.
//
//   import { labTest } from './harness.mjs';
//   labTest('typing a cell updates the product', '#fig=compose', async ({ page, lab }) => { … });
// labTest opens a fresh browser on the hash, runs the body, saves a screenshot if it throws.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { chromium } from 'playwright-core';

export const SITE = process.env.TL_SITE_DIR;
export const ARTIFACTS = process.env.TL_ARTIFACTS || path.resolve('e2e-artifacts');
if (!SITE || !fs.existsSync(path.join(SITE, 'index.html'))) {
  throw new Error(`TL_SITE_DIR must name the staged site (with index.html); got "${SITE}". Build the wasm target first.`);
}

const MIME = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.css': 'text/css', '.wasm': 'application/wasm', '.json': 'application/json', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.ifs': 'text/plain; charset=utf-8', '.glsl': 'text/plain', '.txt': 'text/plain',
};

// Serve `root` on 127.0.0.1 at a free port. Returns { url, close }.
export async function serveStatic(root = SITE) {
  const server = http.createServer((req, res) => {
    const u = new URL(req.url, 'http://x');
    let p = path.normalize(decodeURIComponent(u.pathname)).replace(/^(\.\.[/\\])+/, '');
    let file = path.join(root, p);
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    if (!file.startsWith(path.resolve(root)) || !fs.existsSync(file)) { res.writeHead(404); res.end('not found'); return; }
    res.writeHead(200, { 'Content-Type': MIME[path.extname(file)] || 'application/octet-stream', 'Cache-Control': 'no-store' });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}/`, port, close: () => new Promise((r) => server.close(r)) };
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}

// Open the lab at `hash` (e.g. '#fig=compose') in a fresh browser and page. Registers cleanup on the
// test context `t`: a screenshot when the test failed, then the browser and server are closed.
// lab.errors collects console errors and page errors; expectNoErrors() asserts there were none.
export async function openLab(t, hash = '', { viewport = { width: 1280, height: 900 }, deviceScaleFactor = 1, pagePath = 'index.html', waitReady = true } = {}) {
  const server = await serveStatic();
  const browser = await launchBrowser();
  const context = await browser.newContext({ viewport, deviceScaleFactor });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  const lab = {
    server, browser, context, page, errors,
    url: (h = hash, p = pagePath) => server.url + p + h,
    // Navigate to another hash of the page and wait until the router has mounted the view for it
    // (a hash-only navigation keeps the document, so transformlabReady alone is not enough).
    async gotoHash(h) {
      await page.goto(lab.url(h));
      await page.waitForFunction((want) => window.transformlabReady === true
        && decodeURIComponent(window.transformlabRoutedHash || '') === decodeURIComponent(want), h, { timeout: 30000 });
    },
    expectNoErrors() { if (errors.length) throw new Error('errors on the page:\n' + errors.join('\n')); },
  };
  lab.screenshot = async (label = t.name) => {
    try {
      fs.mkdirSync(ARTIFACTS, { recursive: true });
      const file = path.join(ARTIFACTS, `${label.replace(/[^a-z0-9]+/gi, '_').slice(0, 80)}.png`);
      await page.screenshot({ path: file, fullPage: true });
      console.error(`screenshot saved: ${file}`);
    } catch (e) { console.error('screenshot failed:', e.message); }
  };
  t.after(async () => {
    if (process.env.TL_SCREENSHOT_ALWAYS) await lab.screenshot();
    await browser.close();
    await server.close();
  });
  await page.goto(lab.url(hash));
  if (waitReady) await page.waitForFunction(() => window.transformlabReady === true, null, { timeout: 20000 });
  return lab;
}

// Read back a canvas' pixels as { width, height, data } (RGBA, top row first, data a plain array of
// bytes) through a 2D copy. The bytes cross from the page as one base64 string: returning the
// array itself makes the protocol serialise millions of numbers one by one, which took seconds to
// minutes per call on a busy machine (892x610: 126 s against 5 s this way, the same bytes).
export async function canvasPixels(page, selector) {
  const { width, height, base64 } = await page.$eval(selector, (c) => {
    const cv = document.createElement('canvas');
    cv.width = c.width; cv.height = c.height;
    const g = cv.getContext('2d');
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height);
    let bin = '';
    for (let i = 0; i < d.data.length; i += 0x8000) bin += String.fromCharCode.apply(null, d.data.subarray(i, i + 0x8000));
    return { width: d.width, height: d.height, base64: btoa(bin) };
  });
  const data = Array.from(Buffer.from(base64, 'base64'));
  if (data.length !== width * height * 4) throw new Error(`canvasPixels(${selector}): ${data.length} bytes for ${width}x${height}`);
  return { width, height, data };
}

// Number of distinct colours and the fraction of pixels that differ from the corner pixel.
export function pixelStats(img) {
  const { data } = img;
  const bg = data.slice(0, 4).join(',');
  const colours = new Set();
  let differ = 0;
  for (let i = 0; i < data.length; i += 4) {
    const k = `${data[i]},${data[i + 1]},${data[i + 2]},${data[i + 3]}`;
    colours.add(k);
    if (k !== bg) differ++;
  }
  return { colours: colours.size, nonBackground: differ / (data.length / 4) };
}

// Fraction of pixels that differ between two same-sized images.
export function pixelDiff(a, b) {
  if (a.width !== b.width || a.height !== b.height) return 1;
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) n++;
  }
  return n / (a.data.length / 4);
}

// One browser test: opens the lab at `hash`, runs `body({ page, lab, t })`, and on failure saves a
// screenshot (named after the test) before rethrowing. `options` are passed to openLab.
export function labTest(name, hash, body, options = {}) {
  return test(name, async (t) => {
    const lab = await openLab(t, hash, options);
    try {
      await body({ page: lab.page, lab, t });
    } catch (e) {
      await lab.screenshot(name);
      throw e;
    }
  });
}
