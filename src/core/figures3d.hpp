// figures3d.hpp — what the 3D figures #fig=rodrigues and #fig=slerp show, computed here from the core's
// rotation functions and returned as one JSON object each (the page's bindings only pass it on; the same
// JSON is checked natively in tests/core/figures3d_test.cpp).
//
//   rodrigues_figure(k, alpha, v)
//     {"k": [unit k], "k_given": [k as typed], "alpha": a,
//      "terms": {"cos": 3x3 rows, "axis": rows, "cross": rows},  cos a I, (1 - cos a) k k^T, sin a [k]x
//      "sum": rows (the three terms added), "R": rows (rodrigues(a, k)), "sum_minus_R": max |entry| of the difference,
//      "v": [v], "k_dot_v": k.v, "cos_v": cos a v, "axis_v": (1 - cos a)(k.v) k, "cross_v": sin a (k x v),
//      "vec_sum": the three vectors added, "Rv": R v, "det": det R}
//     or error_json with "field": "k" (zero or too long axis), "alpha" or "v".
//   slerp_figure(request JSON text)
//     request {"order": "XYZ", "from": {"euler": [a, b, c]} | {"quat": [w, x, y, z]}, "to": likewise,
//              "t": 0..1, "flip": false (use -q_to: the other quaternion of the same end orientation),
//              "axis": 0 | 1 | 2 (the body axis whose tip is traced)}
//     answer  {"from": {"quat", "euler", "matrix"}, "to": {...}, "dot", "angle" (the rotation between them,
//              0..180), "arc": the angle slerp turns through (angle, or 360 - angle the long way),
//              "short_way": whether slerp_long(q_from, ±q_to) is the short way, "t",
//              "euler": {"angles", "matrix"}, "mlerp": {"matrix", "det", "columns": [|c0|, |c1|, |c2|], "rotation": bool},
//              "slerp": {"quat", "matrix"}, "slerp_long": {"quat", "matrix", "arc"},
//              "paths": {"euler": [[x,y,z] …], "mlerp": …, "slerp": …} (kPathSamples + 1 points each)}
//     or error_json with "field" naming the request key at fault.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "transform3d.hpp"

namespace tl {

// Limits of the figures' inputs (README "Hostile inputs"): beyond them the answer is an error naming the field.
constexpr double kFigureVectorMaxAbs = 1000;   // each coordinate of k and v
constexpr double kFigureAngleMaxAbs = 3600;    // alpha and each Euler angle, degrees (ten turns)
constexpr int kPathSamples = 48;               // points on each traced path (plus the end point)

nlohmann::json rodrigues_figure(Vec3 k, double alpha_deg, Vec3 v);
nlohmann::json slerp_figure(const std::string& request);

}  // namespace tl
