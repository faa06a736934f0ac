// busy.js — the IFS labs' busy indicator (2D and 3D): while heavy work runs off the page thread (a
// large import being read, a deterministic level or the adaptive algorithm, a 3D cube mesh), a bar
// over the bottom of the picture says what is being computed, for how long so far, and offers Cancel.
// The picture behind it stays the last good one until the work is done.
//
//   const busy = createBusy(stageElement, { prefix: 'ifs' })
//   busy.show(text, onCancel)   after SHOW_AFTER_MS (short work never flickers): the text, an
//                               indeterminate progress bar, the elapsed seconds and a Cancel button
//   busy.hide()                 the work ended (done, failed, cancelled or superseded)
//   busy.active                 true between show() and hide()
// Accessibility: the text is a role=status live region, the bar a <progress> (role progressbar)
// labelled by that text, the button is "Cancel" described by the text. Escape inside it cancels.
// window.ifsBusy = { shown, text } for the browser tests (shown: the bar is on screen now).
import { fmtSeconds } from './format.js';

export const SHOW_AFTER_MS = 150;

export function createBusy(stage, { prefix = 'ifs' } = {}) {
  const root = document.createElement('div');
  root.className = 'ifs-busy';
  root.hidden = true;
  root.innerHTML = `<p class="ifs-busy-text" id="${prefix}-busy-text" role="status" aria-live="polite"></p>
    <progress class="ifs-busy-bar" aria-labelledby="${prefix}-busy-text"></progress>
    <span class="ifs-busy-time" aria-hidden="true"></span>
    <button type="button" class="ifs-busy-cancel" aria-describedby="${prefix}-busy-text">Cancel</button>`;
  stage.append(root);
  const text = root.querySelector('.ifs-busy-text');
  const time = root.querySelector('.ifs-busy-time');
  const button = root.querySelector('button');
  let onCancel = null, showTimer = 0, tickTimer = 0, t0 = 0, active = false;
  window.ifsBusy = { shown: false, text: '' };

  function tick() { time.textContent = fmtSeconds((performance.now() - t0) / 1000); }
  function show(what, cancel) {
    hide();
    active = true;
    onCancel = cancel;
    t0 = performance.now();
    text.textContent = what;
    showTimer = setTimeout(() => {
      root.hidden = false;
      tick();
      tickTimer = setInterval(tick, 250);
      window.ifsBusy = { shown: true, text: what };
    }, SHOW_AFTER_MS);
  }
  function hide() {
    active = false;
    onCancel = null;
    clearTimeout(showTimer);
    clearInterval(tickTimer);
    const hadFocus = root.contains(document.activeElement);
    root.hidden = true;
    window.ifsBusy = { shown: false, text: '' };
    if (hadFocus) stage.focus({ preventScroll: true });   // focus does not vanish with the bar
  }
  const cancel = () => { const f = onCancel; if (f) f(); };
  button.addEventListener('click', cancel);
  root.addEventListener('keydown', (ev) => { if (ev.key === 'Escape') { ev.preventDefault(); cancel(); } });

  return { show, hide, get active() { return active; }, dispose() { hide(); root.remove(); } };
}
