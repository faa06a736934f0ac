// constants.js — the 2D IFS lab's fixed numbers (shared by the modules of web/js/ifs/).
export const POINT_STEPS = [100, 200, 500, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4, 1e5, 2e5, 5e5, 1e6, 2e6, 5e6, 1e7, 2e7, 5e7, 1e8];
export const DEFAULT_POINTS = 5e6;
export const MAX_POINTS = 1e9;              // typed counts above this are capped (with a message)
export const PREVIEW_POINTS = 300000;       // points per frame while dragging (live preview)
export const MAX_LEVEL_PIECES = 300000;     // deterministic 2D cap (same as the binding)
// The overlay's handles (frames.js, overlay.js): the visible handle and its larger invisible hit area,
// both at least the 24 px of WCAG 2.5.8; hit areas of different handles are kept HANDLE_GAP_PX apart.
export const HANDLE_PX = 24;                // visible diameter of a handle
export const HANDLE_HIT_PX = 34;            // diameter of its hit area
export const HANDLE_GAP_PX = 2;             // at least this between two hit areas
export const HANDLE_INSET_PX = 10;          // a corner handle starts this far inside its own frame
export const KNOB_OUT_PX = 30;              // the rotate knob this far beyond its edge
export const LABEL_CLEAR_PX = 12;           // a handle's hit area stays this far from a map's number
export const LAYOUT_ROUNDS = 60;            // rounds of pushing overlapping handles apart (at most)
export const HANDLES_ALL_MAPS = 16;         // above this many maps only the focused map has handles
export const AUTO_BOX_MIN_SHARE = 0.25;     // 'auto' frames: unit square while it and the attractor's box share this
export const BOX_POINTS = 20000;            // chaos-game points that estimate the attractor's box

export const BOX_MIN_P = 0.01;             // …each map chosen with at least this share of the probabilities
export const BOX_MAX_COORD = 1e6;          // …points beyond this ran away; under 9 in 10 usable: no box (unit square)
