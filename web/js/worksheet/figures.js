// figures.js — the figures a step may name (`"figure": {"figure": "compose", …}`), as module URLs
// (resolved against this file, so any worksheet module can import() them).
const at = (path) => new URL(path, import.meta.url).href;

export const STEP_FIGURES = {
  compose: at('../compose.js'),
  invert: at('../invert.js'),
  classify: at('../classify.js'),
  transform: at('../worksheet-transform.js'),
  manipulate: at('../worksheet-transform.js'),
  ifs: at('../ifs.js'),
  'ifs-target': at('../ifs.js'),
  ifs3d: at('../ifs3d.js'),
  frame: at('../frame.js'),
  interpret: at('../interpret.js'),
  linearity: at('../linearity.js'),
  reflect: at('../reflect.js'),
  vectors: at('../vectors.js'),
  solve: at('../solve.js'),
  // 3D sheets (step-figure3d.js, drawn by the 3D module)
  rotation3d: at('../step-figure3d.js'),
  point3d: at('../step-figure3d.js'),
  rodrigues3d: at('../step-figure3d.js'),
  slerp3d: at('../step-figure3d.js'),
  skeleton3d: at('../step-figure3d.js'),
  projection3d: at('../step-figure3d.js'),
  camera3d: at('../step-figure3d.js'),
};
