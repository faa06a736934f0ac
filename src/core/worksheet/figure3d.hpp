// figure3d.hpp — the numbers of a 3D step's figure: the step figures of the 3D sheets (worksheets/README.md,
// "3D step figures"; drawn by web/js/step-figure3d.js with the 3D module's renderer). Only the 3D module
// (src/web/3d/bindings_step3d.cpp) and validate3d call it, so the 2D module links none of it.
//
//   figure_data3d(ws, step, params) -> {"figure": NAME,
//        "matrices": {"m": 4 rows, "first": …, "then": …, "start": …, "target": …},   // the keys present
//        "mark": [x, y, z],                    // when present (a point or vector of the figure)
//        "pose": {"shoulder_r": 30, …},        // skeleton3d: joint angles (degrees) of the CS184 skeleton
//        "t": 0.5}                             // slerp3d: the interpolation parameter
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

// The figure of step `st` of the 3D sheet `ws` in the variant `params`, evaluated (see above).
// A step without a figure gives {"figure": null}; a figure that is not a 3D step figure gives its matrices only.
// `field`, when given, receives the failing member as a JSON pointer below the figure ("pose/elbow_r"), for the
// validator's line numbers.
Result<nlohmann::json> figure_data3d(const Worksheet& ws, const Step& st, const Params& params, std::string* field = nullptr);

// The API for the player: the figure of step `step` (0-based) in variant `variant`, JSON text:
// {"ok": true, …figure_data3d} or {"ok": false, "error": message, "field": "figure.pose.elbow_r"}.
std::string ws_figure3d(const std::string& json_text, std::uint32_t variant, int step);

}  // namespace tl::ws
