// parity.spec.mjs — native ↔ wasm parity of the 2D core: a fixed list of transform expressions is
// evaluated by the native tool (`$TL_BINARY eval --json EXPR`, run with child_process) and by the wasm
// module inside the page (web/js/core.js evalTransform), and the 3x3 results compared:
//   * expressions using only + − × ÷ (and matrix products/inverses): bit-exact (Object.is on every entry);
//   * expressions with sin, cos or sqrt (glibc natively, musl-derived libm in emscripten): within 1e-12
//     relative, i.e. |a − b| ≤ 1e-12 · max(|a|, |b|, largest |entry| of the matrix).
// The class reported by the tool must equal the wasm classify() of the wasm matrix, and det agree likewise.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { figTest as labTest } from './figures_util.mjs';

const BINARY = process.env.TL_BINARY;
if (!BINARY || !fs.existsSync(BINARY)) throw new Error(`TL_BINARY must name the native transformlab tool; got "${BINARY}"`);

const EXACT = [
  'T(3,1) S(2,2)', 'S(2,2) T(3,1)', 'M(1/3, 2/7, -5/11, 0.1, 0.2, 0.3)', '[1 2 3; 4 5 6; 7 8 10]',
  'inv([1 2 3; 0 1 4; 5 6 0])', 'T(0.1,0.2) S(3,7) H(0.3,0.7)', 'inv(S(3,7))',
  'T(1/3, -2/3) inv(M(2, 1, 0.5, 1, 3, 0.25))', 'S(1e-3, 1e3) T(-7.25, 1/9)', 'Hx(1/3) Hy(-2/7) Rex Rey',
  '[0.1 0.2 0.3; 0.4 0.5 0.6; 0.7 0.8 1.9] * inv([3 1 0; 1 3 1; 0 1 3])', 'S(-1/3) * T(1e10, -1e-10)',
];
const TRIG = [
  'R(30)', 'R(1)', 'R(37.5, 2, 3)', 'T(3,1) R(45) S(2,2)', 'S(sqrt(2), sqrt(3))', 'R(pi/7 rad)',
  'M(cos(10), sin(10), 0, -sin(10), cos(10), 0)', 'Rl(20)', 'inv(R(33) S(2,3))', 'R(45) S(1,2) R(-45)',
  'S(sqrt(2)/2) R(-123.456) T(sqrt(5), -1/3)', 'inv(R(71, -1, 2) H(sin(20), cos(20)))',
];

function native(expr) {
  const out = execFileSync(BINARY, ['eval', '--json', expr], { encoding: 'utf8' });
  const j = JSON.parse(out);
  assert.ok(Array.isArray(j.matrix) && j.matrix.length === 3, `native JSON for ${expr}: ${out}`);
  return { rows: j.matrix.flat(), det: j.det, kind: j.class };
}

async function wasm(page, list) {
  return page.evaluate(async (exprs) => {
    const { loadCore } = await import(new URL('js/wasm.js', location.href).href);
    const core = await loadCore();
    const api = await import(new URL('js/core.js', location.href).href);
    return exprs.map((e) => {
      const r = api.evalTransform(core, e);
      if (!r.ok) return { error: r.error };
      return { rows: r.matrix, det: api.det(core, r.matrix), kind: api.classify(core, r.matrix).kind };
    });
  }, list);
}

const bits = (x) => { const b = Buffer.alloc(8); b.writeDoubleBE(x); return b.toString('hex'); };

labTest('+ − × ÷ only: native and wasm results are bit-identical', '', async ({ page, lab }) => {
  const w = await wasm(page, EXACT);
  EXACT.forEach((expr, k) => {
    assert.equal(w[k].error, undefined, `wasm failed on ${expr}: ${w[k].error}`);
    const n = native(expr);
    n.rows.forEach((v, i) => {
      assert.ok(Object.is(v, w[k].rows[i]), `${expr} entry ${i}: native ${v} (${bits(v)}) vs wasm ${w[k].rows[i]} (${bits(w[k].rows[i])})`);
    });
    assert.ok(Object.is(n.det, w[k].det), `${expr} det: native ${n.det} vs wasm ${w[k].det}`);
    assert.equal(n.kind, w[k].kind, `${expr} class`);
  });
  lab.expectNoErrors();
});

labTest('sin, cos, sqrt: native and wasm agree within 1e-12 relative', '', async ({ page, lab }) => {
  const w = await wasm(page, TRIG);
  let worst = 0;
  TRIG.forEach((expr, k) => {
    assert.equal(w[k].error, undefined, `wasm failed on ${expr}: ${w[k].error}`);
    const n = native(expr);
    const scale = Math.max(...n.rows.map(Math.abs));
    n.rows.forEach((v, i) => {
      const u = w[k].rows[i];
      const tol = 1e-12 * Math.max(Math.abs(v), Math.abs(u), scale);
      worst = Math.max(worst, Math.abs(v - u) / Math.max(Math.abs(v), Math.abs(u), scale));
      assert.ok(Math.abs(v - u) <= tol, `${expr} entry ${i}: native ${v} vs wasm ${u}`);
    });
    const dscale = Math.max(Math.abs(n.det), scale * scale);
    assert.ok(Math.abs(n.det - w[k].det) <= 1e-12 * dscale, `${expr} det: native ${n.det} vs wasm ${w[k].det}`);
    assert.equal(n.kind, w[k].kind, `${expr} class`);
  });
  console.log(`# largest relative difference over ${TRIG.length} expressions: ${worst.toExponential(2)}`);
  lab.expectNoErrors();
});

labTest('both reject the same bad expressions with the same message', '', async ({ page }) => {
  const bad = ['T(3,', 'R()', 'S(2,2) Q(1)', '[1 2 3; 4 5]', 'S(2,,2)', 'inv(S(0))', 'T(1,2) *'];
  const w = await wasm(page, bad);
  bad.forEach((expr, k) => {
    assert.ok(w[k].error, `wasm rejects ${expr}`);
    let status = 0, stderr = '';
    try { execFileSync(BINARY, ['eval', '--json', expr], { encoding: 'utf8', stdio: 'pipe' }); } catch (e) { status = e.status; stderr = String(e.stderr); }
    assert.equal(status, 2, `native exit code for ${expr}`);
    assert.ok(stderr.includes(w[k].error), `native message for ${expr} contains the wasm one:\n  native: ${stderr}\n  wasm:   ${w[k].error}`);
  });
});
