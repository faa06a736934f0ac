// constants.js — the 2D IFS lab's fixed numbers (shared by the modules of web/js/ifs/).
export const POINT_STEPS = [100, 200, 500, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4, 1e5, 2e5, 5e5, 1e6, 2e6, 5e6, 1e7, 2e7, 5e7, 1e8];
export const DEFAULT_POINTS = 5e6;
export const MAX_POINTS = 1e9;              // typed counts above this are capped (with a message)
export const PREVIEW_POINTS = 300000;       // points per frame while dragging (live preview)
export const MAX_LEVEL_PIECES = 300000;     // deterministic 2D cap (same as the binding)
