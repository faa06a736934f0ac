// figure3d.hpp — the numbers of a 3D step's figure: the step figures of the 3D sheets (worksheets/README.md,
// "3D step figures"; drawn by web/js/step-figure3d.js with the 3D module's renderer). Only the 3D module
// (src/web/3d/bindings_step3d.cpp) and validate3d call it, so the 2D module links none of it.
//
//   figure_data3d(ws, step, params) -> {"figure": NAME,
//        "matrices": {"m": 4 rows, "first": …, "then": …, "start": …, "target": …},   // the keys present
//        "mark": [x, y, z],                    // when present (a point or vector of the figure)
//        "pose": {"shoulder_r": 30, …},        // skeleton3d: joint angles (degrees) of the CS184 skeleton
//        "t": 0.5,                             // slerp3d: the interpolation parameter
//        "eye": [x, y, z], "plane": z,         // projection3d: the centre of projection (none: orthographic), image plane
//        "space": "camera", "answer": "ndc",   // camera3d: where the step's point lives, where its answer lives
//        "viewport": [w, h],                   // camera3d: for window answers
//        "camera": {"eye", "u", "v", "w",      // camera3d: the camera in the world (V⁻¹'s columns),
//                   "to_world", "ndc_to_world", "near": 4 corners, "far": 4 corners}}   V⁻¹, (P V)⁻¹, the frustum
//   An error names the field: "figure.pose.elbow: not a joint of the skeleton (head, shoulder_l, …)".
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "result.hpp"
#include "worksheet/model.hpp"

namespace tl::ws {

// The step figures a 3D sheet may name, and the keys each takes besides "figure".
const std::vector<std::string>& figure3d_names();
bool is_figure3d(const std::string& name);

// |joint angle| of a skeleton3d pose, degrees (the Hierarchy figure's slider range, HIERARCHY_LIMITS).
inline constexpr double kFigurePoseMaxAbs = 180;
// camera3d: the frustum is drawn out to this many times the eye's distance to the mark (a far of 100 stays in view).
inline constexpr double kFigureFrustumReach = 1.6;

// The figure of step `st` of the 3D sheet `ws` in the variant `params`, evaluated (see above).
// A step without a figure gives {"figure": null}; a figure that is not a 3D step figure gives its matrices only.
// `field`, when given, receives the failing member as a JSON pointer below the figure ("pose/elbow_r"), for the
// validator's line numbers.
Result<nlohmann::json> figure_data3d(const Worksheet& ws, const Step& st, const Params& params, std::string* field = nullptr);

// The API for the player: the figure of step `step` (0-based) in variant `variant`, JSON text:
// {"ok": true, …figure_data3d} or {"ok": false, "error": message, "field": "figure.pose.elbow_r"}.
std::string ws_figure3d(const std::string& json_text, std::uint32_t variant, int step);

}  // namespace tl::ws
