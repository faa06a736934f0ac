// core-recovery.js — after a trap in the wasm core (see wasm.js, which fetches this module and calls
// recoverFromTrap once per dead instance: it is not part of the first download): note location.hash and the view's field values, load a fresh module, mount the view
// again, put the values back (an input event each), show NOTICE. Errors are told apart by type only.
// A second trap within REPEAT_MS re-shows the view plain (no loop). Tests read transformlabCoreRestarts.
export const NOTICE = 'The lab’s core stopped on an internal error and was restarted; your inputs are kept.';
export const NOTICE_REPEAT = 'The lab’s core stopped again on an internal error and was restarted; this view was ' +
  'shown afresh, without your last inputs.';
const REPEAT_MS = 5000;

let running = null;     // the recovery in progress (one at a time)
let pending = null;     // the restart of an instance that trapped while `running`: run right after it
let lastDone = -Infinity;

const delay = (ms) => new Promise((r) => setTimeout(r, ms));

// A field's kind and labels (not its id: views number ids afresh on each mount).
function fieldKey(el) {
  const label = el.labels && el.labels.length ? el.labels[0].textContent : '';
  return `${el.tagName}|${el.type || ''}|${el.getAttribute('aria-label') || ''}|${el.name || ''}|${label}`;
}

function fields() {
  const view = document.getElementById('view');
  return view ? [...view.querySelectorAll('input, textarea, select')] : [];
}

function snapshot() {
  return fields().filter((el) => el.type !== 'file')
    .map((el) => ({ key: fieldKey(el), value: el.type === 'checkbox' || el.type === 'radio' ? el.checked : el.value }));
}

// The noted values back, in document order, as if typed.
function restore(saved) {
  const now = fields();
  const used = new Set();
  for (const { key, value } of saved) {
    if (pending) return;   // putting a value back trapped the fresh instance: stop here
    const i = now.findIndex((f, j) => !used.has(j) && fieldKey(f) === key);
    if (i < 0) continue;
    used.add(i);
    const el = now[i];
    const check = el.type === 'checkbox' || el.type === 'radio';
    if ((check ? el.checked : el.value) === value) continue;
    if (check) el.checked = value; else el.value = value;
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
  }
}

function showNotice(text) {
  let el = document.getElementById('core-notice');
  if (!el) {
    el = document.createElement('div');
    el.id = 'core-notice';
    el.className = 'route-message core-notice';
    el.setAttribute('role', 'status');
    const p = document.createElement('p');
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = 'Dismiss';
    b.addEventListener('click', () => { el.hidden = true; });
    el.append(p, b);
    const view = document.getElementById('view');
    if (view && view.parentNode) view.parentNode.insertBefore(el, view); else document.body.prepend(el);
  }
  el.querySelector('p').textContent = text;
  el.hidden = false;
}

// Resolves once the router has mounted a view for the current hash.
async function routed(hash) {
  for (let i = 0; i < 600; ++i) {   // at most ~30 s
    if (window.transformlabReady === true && window.transformlabRoutedHash === hash) return true;
    await delay(50);
  }
  return false;
}

// `restart` discards the instance and resolves with a fresh one.
export function recoverFromTrap(err, restart) {
  if (err) console.error('transformlab: the core trapped; restarting it', err);
  if (running) { pending = restart; return running; }
  const repeat = performance.now() - lastDone < REPEAT_MS;
  const hash = location.hash;
  const saved = repeat ? [] : snapshot();
  running = (async () => {
    try {
      await restart();
      await delay(0);   // let the handler that trapped finish unwinding before the view is mounted again
      window.transformlabReady = false;
      window.dispatchEvent(new HashChangeEvent('hashchange'));   // the router mounts the view again
      if (await routed(hash)) restore(saved);
      showNotice(repeat ? NOTICE_REPEAT : NOTICE);
    } finally {
      lastDone = performance.now();
      running = null;
      window.transformlabCoreRestarts = (window.transformlabCoreRestarts || 0) + 1;
      if (pending) {   // the fresh instance trapped too (while its view was shown again): once more, plain
        const again = pending;
        pending = null;
        recoverFromTrap(null, again);
      }
    }
  })();
  return running;
}
