// hierarchy_figure.hpp — what the #fig=hierarchy figure shows, from the matrix-stack programs of
// hierarchy.hpp, as one JSON object per answer (bindings_fig3d.cpp passes it on; checked natively in
// tests/core/hierarchy_figure_test.cpp).
//
//   hierarchy_figure(program, pose, base)
//     program  the program text (hierarchy.hpp's language); pose, base: JSON objects {joint: degrees}
//     base ""  the hierarchy: hierarchy_json(run(program, pose)) plus "flat": null
//     base set "one transform per part": the scene flattened at `base` (flatten(run(program, base))), then
//              a joint changed from base to pose rewrites only the parts whose OWN statements (those since
//              the previous draw) name that joint, as a flat scene's one edit would; their children stay.
//              "flat": {"draws": [{"part", "matrix", "line", "moved"}], "program": the flattened text,
//                       "moved": parts the flat edit moved, "moved_hierarchy": parts the same edit moves in
//                       the hierarchy}
//     errors: error_json of the parse or the run (the message names line and column) with "line".
//   hierarchy_presets()
//     {"skeleton": {"program", "pose": {joint: 0, …}}, "rpi": {"program", "pose": {}},
//      "rpi_check": {"product": T(1, 0.5, 0)·S(2) as 4 rows, "draw": the sphere's matrix from the stack,
//                    "equal": bool}, "parts": [names]}
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace tl {

constexpr double kHierarchyJointMaxAbs = 3600;   // a joint angle in a pose, degrees: beyond it the pose is refused

nlohmann::json hierarchy_figure(const std::string& program, const std::string& pose, const std::string& base);
nlohmann::json hierarchy_presets();

}  // namespace tl
