// markup.js — the 2D IFS lab's page: the stage (canvas + SVG overlay of the maps), the controls, the
// numeric editor's table. Ids are prefixed ifs-; the browser tests find the controls by their labels.
//   const ui = renderMarkup(container)    fills the container, returns the elements by role
import { POINT_STEPS } from './constants.js';

export function renderMarkup(container) {
  container.innerHTML = `
  <section class="ifs-lab" aria-labelledby="ifs-title">
    <h1 id="ifs-title">IFS lab — iterated function systems in 2D</h1>
    <p class="ifs-caption">Each coloured parallelogram is one map f<sub>i</sub> applied to the dashed reference box: the
      unit square, or the attractor's bounding box when the unit square is small in the picture (as for the fern);
      the attractor A = f<sub>1</sub>(A) ∪ … ∪ f<sub>n</sub>(A) is the picture behind them. Drag a parallelogram to move
      its map, a round corner to scale or shear it, the square corner to scale, the knob to rotate.</p>
    <div id="ifs-message" class="ifs-message" role="alert" hidden></div>
    <div class="ifs-grid">
      <div class="ifs-stage-col">
        <div class="ifs-stage" id="ifs-stage">
          <canvas id="ifs-canvas" role="img" aria-label="The attractor of the current IFS"></canvas>
          <svg class="ifs-overlay" id="ifs-overlay" aria-label="Maps of the IFS as parallelograms"></svg>
          <div class="ifs-drop-hint" hidden>Drop a .ifs file to import it</div>
        </div>
        <p class="ifs-status" id="ifs-status" aria-live="polite"></p>
        <p class="ifs-info" id="ifs-info"></p>
      </div>
      <div class="ifs-controls">
        <fieldset>
          <legend>IFS</legend>
          <label>Library entry <select id="ifs-entry"></select></label>
          <label>Probabilities
            <select id="ifs-mode">
              <option value="given">as given (p column)</option>
              <option value="equal">equal (1/n each)</option>
              <option value="det">proportional to |det| (area)</option>
            </select></label>
          <div class="ifs-buttons">
            <button type="button" id="ifs-undo" aria-keyshortcuts="Control+Z">Undo</button>
            <button type="button" id="ifs-redo" aria-keyshortcuts="Control+Shift+Z">Redo</button>
            <button type="button" id="ifs-add">Add map</button>
            <button type="button" id="ifs-frame">Re-frame view</button>
          </div>
          <label class="ifs-check"><input type="checkbox" id="ifs-handles" checked> Show maps and handles</label>
          <label>Each map drawn as the image of
            <select id="ifs-frames">
              <option value="auto">automatic</option>
              <option value="unit">the unit square</option>
              <option value="attractor">the attractor's bounding box</option>
            </select></label>
          <p class="ifs-hint" id="ifs-frames-note" aria-live="polite"></p>
        </fieldset>
        <fieldset>
          <legend>Iterations</legend>
          <div class="ifs-radio" role="radiogroup" aria-label="Algorithm">
            <label><input type="radio" name="ifs-algo" value="chaos" checked> Chaos game (random iteration)</label>
            <label><input type="radio" name="ifs-algo" value="det"> Deterministic (apply every map k times)</label>
            <label><input type="radio" name="ifs-algo" value="adaptive"> Deterministic until every piece is pixel-sized (adaptive)</label>
          </div>
          <div id="ifs-chaos-controls">
            <div class="ifs-slider"><label for="ifs-points-slider">Number of points</label>
              <output id="ifs-points-out" for="ifs-points-slider"></output>
              <input type="range" id="ifs-points-slider" min="0" max="${POINT_STEPS.length - 1}" step="1"></div>
            <label>Points (type any number) <input type="text" inputmode="numeric" id="ifs-points" size="12"></label>
          </div>
          <div id="ifs-det-controls" hidden>
            <div id="ifs-level-controls">
              <label>Level k <input type="range" id="ifs-level" min="0" max="8" step="1" value="4"></label>
              <output id="ifs-level-out" for="ifs-level"></output>
            </div>
            <label id="ifs-piece-label" hidden>Largest piece
              <select id="ifs-piece"><option value="1">1 pixel</option><option value="2">2 pixels</option><option value="4">4 pixels</option><option value="8">8 pixels</option></select></label>
            <label id="ifs-start-label">Start shape
              <select id="ifs-start"><option value="square">unit square</option><option value="triangle">triangle</option></select></label>
          </div>
        </fieldset>
        <fieldset>
          <legend>Tone mapping</legend>
          <label>Colouring
            <select id="ifs-tone">
              <option value="color">colour by map (log density)</option>
              <option value="density">log density, white on dark</option>
              <option value="ink">ink on paper</option>
            </select></label>
          <div class="ifs-slider"><label for="ifs-gamma">Gamma</label><output id="ifs-gamma-out" for="ifs-gamma"></output>
            <input type="range" id="ifs-gamma" min="0.5" max="5" step="0.1" value="2.2"></div>
          <div class="ifs-slider"><label for="ifs-brightness">Brightness</label><output id="ifs-brightness-out" for="ifs-brightness"></output>
            <input type="range" id="ifs-brightness" min="0.2" max="4" step="0.1" value="1"></div>
        </fieldset>
        <fieldset>
          <legend>Import and export</legend>
          <label>Import .ifs file <input type="file" id="ifs-file" accept=".ifs,.txt,text/plain"></label>
          <label>Or paste .ifs text <textarea id="ifs-paste" rows="3" placeholder="name { a b c d e f p … }"></textarea></label>
          <div class="ifs-buttons">
            <button type="button" id="ifs-paste-load">Load pasted text</button>
            <button type="button" id="ifs-export-ifs">Export .ifs</button>
          </div>
          <label>PNG width
            <select id="ifs-png-size"><option>512</option><option selected>1024</option><option>2048</option><option>4096</option></select></label>
          <button type="button" id="ifs-export-png">Export PNG</button>
        </fieldset>
      </div>
    </div>
    <h2 class="ifs-editor-title" id="ifs-editor-title">Maps: x′ = a·x + b·y + e, y′ = c·x + d·y + f, chosen with probability p</h2>
    <div class="ifs-editor-wrap"><table class="ifs-editor" id="ifs-editor" aria-labelledby="ifs-editor-title"></table></div>
  </section>`;
  const $ = (id) => container.querySelector('#' + id);
  const ui = {
    message: $('ifs-message'), stage: $('ifs-stage'), canvas: $('ifs-canvas'), overlay: $('ifs-overlay'),
    status: $('ifs-status'), info: $('ifs-info'), entry: $('ifs-entry'), mode: $('ifs-mode'), undo: $('ifs-undo'),
    redo: $('ifs-redo'), add: $('ifs-add'), frame: $('ifs-frame'), handles: $('ifs-handles'), frames: $('ifs-frames'), framesNote: $('ifs-frames-note'),
    pointsSlider: $('ifs-points-slider'), pointsOut: $('ifs-points-out'), points: $('ifs-points'), level: $('ifs-level'), levelOut: $('ifs-level-out'),
    start: $('ifs-start'), chaosControls: $('ifs-chaos-controls'), detControls: $('ifs-det-controls'),
    levelControls: $('ifs-level-controls'), pieceLabel: $('ifs-piece-label'), piece: $('ifs-piece'),
    startLabel: $('ifs-start-label'),
    tone: $('ifs-tone'), gamma: $('ifs-gamma'), gammaOut: $('ifs-gamma-out'), brightness: $('ifs-brightness'),
    brightnessOut: $('ifs-brightness-out'), file: $('ifs-file'),
    paste: $('ifs-paste'), pasteLoad: $('ifs-paste-load'), exportIfs: $('ifs-export-ifs'), pngSize: $('ifs-png-size'),
    exportPng: $('ifs-export-png'), editor: $('ifs-editor'), dropHint: container.querySelector('.ifs-drop-hint'),
  };
  return ui;
}
