// app.js — the router of the static shell. The hash picks what is shown:
//   #fig=<name>[&k=v…]  a figure module from FIGURES   #ws=<id>[&step=n&seed=s]  a worksheet
//   (empty)             the home page                   ?embed=1                  no site chrome (iframes)
//                                                       ?embed=1&student=1        and no instructor buttons
// Every view module exports `mount(container, { core, params })` and may return `{ unmount() }`.
// When the view is mounted, window.transformlabReady becomes true and window.transformlabRoutedHash
// names the hash it was mounted for (the browser tests wait for both after a hash-only navigation).
import { loadCore } from './wasm.js';
import { decodeHash, FIGURE_PARAMS } from './hash-params.js';

const FIGURES = {
  compose: './compose.js',
  invert: './invert.js',
  classify: './classify.js',
  ifs: './ifs/index.js',
  ifs3d: './ifs3d.js',
  frame: './frame.js',
  interpret: './interpret.js',
  linearity: './linearity.js',
  reflect: './reflect.js',
  vectors: './vectors.js',
  solve: './solve.js',
  rotate3d: './rotate3d.js',
  rodrigues: './rodrigues.js',
  slerp: './slerp.js',
  hierarchy: './hierarchy.js',
  projection: './projection.js',
  vanishing: './vanishing.js',
  pipeline: './pipeline.js',
  ffd: './ffd.js',
  camera: './camera.js',
};
// run on wasm3d.js alone: no 2D module (core = null); the home page needs no core either
const CORE3D_ONLY = new Set(['rotate3d', 'rodrigues', 'slerp', 'hierarchy', 'projection', 'vanishing', 'pipeline', 'ffd', 'camera']);
const WORKSHEETS = './worksheet/player.js';
const HOME = './home.js';

const view = document.getElementById('view');
const message = document.getElementById('route-message');
let current = null;

const query = new URLSearchParams(location.search);
export const embed = query.get('embed') === '1';
// student=1 (only with embed=1): the worksheet leaves out Import progress, Reset progress, Copy embed code
export const student = embed && query.get('student') === '1';
if (embed) document.documentElement.classList.add('embed');
// In an iframe: post {type: "transformlab:resize", height} to the parent (see worksheet/embed.js).
if (embed) import('./worksheet/embed.js').then((m) => m.startResizeMessages());

// The skip links are in-page links whose href would change the hash (and so the route): move the focus
// to their target instead. A view may name a better target (the worksheet names its step) with data-skip-target.
document.addEventListener('click', (e) => {
  const a = e.target instanceof Element ? e.target.closest('a.skip-link') : null;
  if (!a) return;
  e.preventDefault();
  const target = view.querySelector('[data-skip-target]') || view;
  if (!target.hasAttribute('tabindex')) target.setAttribute('tabindex', '-1');
  target.focus();
});

export function parseHash(hash = location.hash) {
  return new URLSearchParams(hash.replace(/^#/, ''));
}

// Every figure of FIGURES has its parameters listed in hash-params.js (checked once at start).
for (const f of Object.keys(FIGURES)) if (!FIGURE_PARAMS[f]) console.error(`hash-params.js does not list the parameters of “${f}”`);

function showMessage(text) {
  message.textContent = text;
  message.hidden = !text;
}

// One view is mounted at a time: a link followed while a view is still mounting (its files, its
// worksheet still loading) waits for that mount to end, then the newest hash is mounted — two mounts
// never write into the view at once, and what is shown is what the address says.
let routing = false, routeAgain = false;
async function route() {
  window.transformlabReady = false;
  if (routing) { routeAgain = true; return; }
  routing = true;
  try {
    do {
      routeAgain = false;
      await mountHash();
    } while (routeAgain);
  } finally {
    routing = false;
  }
  window.transformlabReady = true;
}

async function mountHash() {
  const routedHash = location.hash;  // views may rewrite the hash (replaceState) once mounted
  // hash-params.js decodes the link: bad values are left out (the view uses its default) and each
  // problem is said here, naming the parameter and what is used instead
  const decoded = decodeHash(routedHash);
  const { view: kind, name } = decoded.value;
  const params = new URLSearchParams(decoded.value.params);
  let modulePath = HOME;
  if (kind === 'figure' && Object.prototype.hasOwnProperty.call(FIGURES, name)) modulePath = FIGURES[name];
  else if (kind === 'worksheet') modulePath = WORKSHEETS;
  showMessage(decoded.problems.map((p) => p.message).join(' '));
  try {
    const [core, mod] = await Promise.all([(kind === 'figure' && CORE3D_ONLY.has(name)) || modulePath === HOME ? null : loadCore(), import(modulePath)]);
    if (current && current.unmount) current.unmount();
    current = null;
    view.replaceChildren();
    current = (await mod.mount(view, { core, params, embed, student })) || null;
    if (kind === 'figure' && modulePath !== HOME) await figureExtras(name);
    document.querySelectorAll('.site-chrome nav a').forEach((a) => {
      if (a.getAttribute('href') === location.hash) a.setAttribute('aria-current', 'page');
      else a.removeAttribute('aria-current');
    });
  } catch (err) {
    console.error(err);
    view.replaceChildren();
    showMessage(`This view could not be shown: ${err && err.message ? err.message : err}`);
  }
  window.transformlabRoutedHash = routedHash;  // which hash the mounted view was mounted for
}

// A figure page: in embed mode its "Link to this figure" opens the full lab in a new tab; otherwise it
// gets a "Copy embed code" button (the snippet shows the figure as its link is now). embed.js is fetched
// when it is needed — in an embed, or at the first click — not with every figure.
const embedModule = () => import('./worksheet/embed.js');
async function figureExtras(name) {
  if (embed) { (await embedModule()).newTabLinks(view); return; }
  const heading = view.querySelector('h1');
  const title = `transformlab figure: ${heading ? heading.textContent.trim() : name}`;
  const box = document.createElement('div');
  box.className = 'ws-embed-box';
  box.hidden = true;
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'embed-button';
  button.textContent = 'Copy embed code';
  const href = () => {
    const link = view.querySelector('a.deeplink');
    return link ? link.href : location.href;
  };
  button.addEventListener('click', async () => (await embedModule()).embedCodeBox(box, { title, href, idPrefix: 'fig-embed' }));
  const tools = document.createElement('div');
  tools.className = 'fig-embed-tools ws-noprint';
  tools.append(button, box);
  view.append(tools);
}

// WebGL context loss (GPU reset, or WEBGL_lose_context): the C++ renderers (gl_util.hpp ContextWatch)
// prevent the default, make their GL objects again on `webglcontextrestored` and redraw from the state
// they keep; the page says so on the figure meanwhile. The events do not bubble: listen in the capture
// phase, which reaches every canvas of every view.
export const CONTEXT_LOST_TEXT = 'The graphics of this figure were lost (the browser reset the graphics card). '
  + 'It is drawn again as soon as the browser gives them back; your inputs are kept.';
document.addEventListener('webglcontextlost', (e) => {
  const canvas = e.target;
  if (!(canvas instanceof HTMLCanvasElement)) return;
  e.preventDefault();
  if (canvas.nextElementSibling && canvas.nextElementSibling.classList.contains('gl-lost-notice')) return;
  const note = document.createElement('p');
  note.className = 'gl-lost-notice';
  note.setAttribute('role', 'status');
  note.textContent = CONTEXT_LOST_TEXT;
  canvas.after(note);
}, true);
document.addEventListener('webglcontextrestored', (e) => {
  const canvas = e.target;
  if (!(canvas instanceof HTMLCanvasElement)) return;
  const note = canvas.nextElementSibling;
  if (note && note.classList.contains('gl-lost-notice')) note.remove();
}, true);

window.addEventListener('hashchange', route);
route();
