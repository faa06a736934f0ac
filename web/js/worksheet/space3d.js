// space3d.js — what a 3D worksheet ("space": "3d") needs beyond a 2D one, fetched by player.js only for
// such a sheet so the 2D sheets' download does not change:
//   loadWorksheetCore3d()   the 3D module (transformlab3d, web/js/wasm3d.js loadCore3d): the same
//                           wsLoad / wsInstantiate / wsCheck / wsHints / wsSolution as the 2D module, over
//                           the 3D engine (it calls tl::ws::install_3d())
//   answers3d()             the answer kinds only 3D sheets have (answers/rotation.js): quaternion, euler,
//                           axis_angle (or a rotation vector), number
// matrix and point steps of a 3D sheet use the 2D modules (answers/matrix.js, answers/point.js), which read
// the step's size (4 or 3) and coordinates (x, y, z [, w]).
export async function loadWorksheetCore3d() {
  const { loadCore3d } = await import('../wasm3d.js');
  const core = await loadCore3d();
  for (const f of ['wsLoad', 'wsInstantiate', 'wsCheck', 'wsHints', 'wsSolution']) {
    if (typeof core[f] !== 'function') throw new Error(`the 3D module has no ${f}`);
  }
  return core;
}

export async function answers3d() {
  const m = await import('./answers/rotation.js');
  return { quaternion: m.quaternion, euler: m.euler, axis_angle: m.axis_angle, number: m.number };
}
