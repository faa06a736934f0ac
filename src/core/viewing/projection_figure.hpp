// projection_figure.hpp — the numbers of the #fig=projection figure: RPI's two perspective forms side by side
// for one d, on a small scene (a box at depths 2..4), with d -> infinity as the last stop.
//   simple:    P(d)  (viewing.hpp rpi_perspective): the eye at the origin, the image plane z = d;
//              (x, y, z) -> (d x / z, d y / z, d). At d = infinity its last row becomes 0 0 0 0: every w = 0,
//              the plane z = d has gone to infinity and there is no picture (said in "note").
//   alternate: Pa(d) (rpi_alternate): the eye at (0, 0, -d), the image plane z = 0;
//              (x, y, z) -> (x, y, 0) / (z / d + 1). At d = infinity it is Po (rpi_ortho): (x, y, z) -> (x, y, 0).
// Each image point is the perspective divide of the matrix times the point (viewing.hpp perspective_divide).
//
// JSON (numbers are doubles, no -0, no NaN or infinity ever written):
//   {"d": d | null (infinity), "infinite": bool,
//    "scene": {"points": [[x, y, z] x 8], "edges": [[i, j] x 12]},
//    "simple":    {"name": "P(d)", "matrix": 4 rows of 4, "eye": [0, 0, 0], "plane_z": d | null,
//                  "image": [[x, y, z] x 8] | null, "w": [w x 8], "note": "..."},
//    "alternate": {"name": "Pa(d)" | "Po", "matrix": 4 rows, "eye": [0, 0, -d] | null (at infinity: the
//                  projectors are parallel to z), "plane_z": 0, "image": [[x, y, z] x 8], "w": [...], "note": "..."},
//    "pa_minus_po": 1/d (the only non-zero entry of Pa(d) - Po, row 4 column 3; 0 at infinity),
//    "point": {"index": i, "object": [x, y, z],
//              "simple": {"clip": [x, y, z, w], "image": [x, y, z] | null},
//              "alternate": {"clip": [...], "image": [x, y, z]}}}
// or an error {"error", "code", "column": -1, "field": "d" | "point"}.
#pragma once
#include <nlohmann/json.hpp>

namespace tl::viewing {

// ---- Limits (hostile inputs) ------------------------------------------------------------------------
constexpr double kProjectionFigureMaxD = 1000;   // d in (0, 1000] or infinity; 0, negative, above: Errc::Range, field "d"
constexpr int kProjectionFigurePoints = 8;       // the box's corners; point index in 0..7, else Errc::Range, field "point"

nlohmann::json projection_figure(double d, bool infinite, int point_index);

// The depth panel: z_ndc against the eye distance -z_eye for near n and far f (perspective, viewing.hpp
// ndc_depth), sampled at kDepthFigureSamples distances from n to f, with the orthographic line beside it,
// and two points at eye distances a and b (depth_json each) and whether their order is kept.
//   {"near": n, "far": f, "curve": [[distance, z_ndc_perspective, z_ndc_orthographic] x samples],
//    "a": depth_json(-a), "b": depth_json(-b), "order_kept": bool}
// or an error with "field": "near" | "far" | "a" | "b".
constexpr int kDepthFigureSamples = 65;
constexpr double kDepthFigureMaxFar = 1000;      // 0 < near < far <= 1000, else Errc::Range
nlohmann::json depth_figure(double n, double f, double a, double b);

}  // namespace tl::viewing
