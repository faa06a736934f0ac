// solution.hpp — the worked solution of a step: the answer, the explanation, and for products the
// multiplication entry by entry (right to left: the rightmost factor is applied first).
//
// ---- ws_solution output sample ------------------------------------------------------------------
// {"ok": true, "kind": "matrix",
//  "answer": {"matrix": [[2,0,3],[0,2,1],[0,0,1]], "mathml": "<math>…", "expression": "T(3, 1) S(2, 2)"},
//  "text": [ segments… ],                        // the explanation (step's "explanation" or generated)
//  "products": [
//    {"left_label": "T(3, 1)", "right_label": "S(2, 2)",
//     "left": [[1,0,3],[0,1,1],[0,0,1]], "right": [[2,0,0],[0,2,0],[0,0,1]], "result": [[2,0,3],…],
//     "entries": [{"row":0,"col":0,"text":"1·2 + 0·0 + 3·0 = 2","terms":[[1,2],[0,0],[3,0]],"value":2}, …]}],
//  "equations": [],                              // solve steps: the linear system from the point pairs
//  "point": null}                                // point steps: {"matrix":…, "from":[1,1,1], "entries":[…], "result":[5,3,1]}
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "transform2d.hpp"
#include "worksheet/model.hpp"

namespace tl::ws {

nlohmann::json solution(const Worksheet& ws, std::uint32_t variant, int step);
// The entry-by-entry product left * right (the "products" element of the solution JSON).
nlohmann::json product_steps(const Mat3& left, const Mat3& right, const std::string& left_label,
                             const std::string& right_label);

}  // namespace tl::ws
