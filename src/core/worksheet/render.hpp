// render.hpp — what the player shows of a worksheet: texts with parameters and matrices rendered
// (segments of text and MathML), and one variant as JSON (the reference answers are not in it:
// solution.hpp gives them on request).
//
// ws_instantiate sample (composition worksheet, variant 1), abridged:
// {
//   "ok": true, "id": "composition", "title": "Composition: order matters", "section": "Lecture 1, §4",
//   "variant": 1, "params": {"sx": 2, "sy": 2, "tx": 3, "ty": 1},
//   "intro": [{"text": "…"}],
//   "hint_after": 2, "solution_after": 3,          // the core's verdicts say when to offer them (verdict.hpp)
//   "steps": [
//     {"index": 0, "id": "ts", "kind": "matrix", "title": "Scale, then translate",
//      "prompt": [{"text": "Let S = "},
//                 {"matrix": [[2,0,0],[0,2,0],[0,0,1]], "label": "S", "mathml": "<math>…</math>"},
//                 {"text": " … Write the single 3×3 matrix that first scales by (2, 2), then translates by (3, 1)."}],
//      "prompt_text": "Let S = [2 0 0; 0 2 0; 0 0 1] …",      // plain fallback (printing, screen readers)
//      "size": 3,                       // matrix steps: rows = cols = size (3; 4 later)
//      "accept": ["matrix"],            // answer forms the player may offer ("numbers" steps: the matrix only)
//      "policy": "numbers",             // what the student may use: "numbers" or "expression" (+ "forbid"/"allow")
//      "projective": false,             // true: answers equal up to a non-zero scale are accepted
//      "hints": 3,                      // number of hints available (texts via ws_hints)
//      "figure": {"figure": "compose", "first": "S(2, 2)", "then": "T(3, 1)"},   // expressions substituted
//      "tries": ["…"]},                 // explore steps: "try this" prompts
//     {"index": 3, "kind": "point", "dims": 2, "homogeneous": false, "from": [1,1], …},
//     {"index": 4, "kind": "choice", "multiple": false,
//      "options": [{"id": "rigid", "label": [{"text": "rigid"}], "label_text": "rigid"}, …]},
//     {"index": 5, "kind": "manipulate", "figure": {"figure": "manipulate", "start": "I"},
//      "target_matrix": [[…]]},         // manipulate: the target to draw as a ghost
//     {"index": 6, "kind": "ifs", "figure": {"figure": "ifs", "entry": "sierpinski"},
//      "target_maps": [[[…]]], "min_maps": 3, "max_maps": 3, "threshold": 0.85}
//   ]
// }
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "transform2d.hpp"
#include "worksheet/model.hpp"

namespace tl::ws {

// Whether a figure's member holds a transform expression (substituted) rather than a name or a flag.
bool is_figure_expression(const std::string& figure, const std::string& key);

// A rendered text: segments of plain text and matrices. space3d: {{matrix: EXPR}} is a 3D expression
// (its 4x4 matrix, through the 3D engine: space3d.hpp; an error when it is not installed).
nlohmann::json render_text(const std::string& text, const Params& params, std::string* error = nullptr,
                           bool space3d = false);
// The plain text of render_text (its segments' "text" joined; "" for an empty text).
std::string rendered_text(const std::string& text, const Params& params, bool space3d = false);
std::string mathml_matrix(const std::vector<std::vector<double>>& rows);  // <math><mrow><mo>[</mo><mtable>…
std::vector<std::vector<double>> matrix_rows(const Mat3& m);               // rows as printed

// Every param of variant `variant` (1 = lecture numbers); `failed_constraint` receives the index of the
// constraint that could not be met, when that is why it fails.
Result<Params> variant_params(const Worksheet& ws, std::uint32_t variant, int* failed_constraint = nullptr);

// The variant as JSON for the player (sample above). {"ok":false,"errors":[…]} on failure.
nlohmann::json instantiate(const Worksheet& ws, std::uint32_t variant);

// Hints of one step with params substituted: {"ok":true,"hints":[…],"hint_segments":[…]}.
nlohmann::json hints(const Worksheet& ws, std::uint32_t variant, int step);

}  // namespace tl::ws
