// verdict.hpp — the core's one verdict on an answer, and its JSON (made here and nowhere else).
// The player shows what it says: the message (headline + detail), the marked cells, the mistake, the
// offers of a hint and of the worked solution; it keeps no rules of its own.
//
// ---- ws_check output sample (the ST answer to the "scale, then translate" step) --------------
// {
//   "ok": true, "status": "wrong", "correct": false, "form": "matrix",
//   "headline": "Not yet", "detail": "2 cells are wrong (marked).",
//   "message": "Not yet — 2 cells are wrong (marked).",    // headline — detail, as one string
//   "cell_errors": [],                           // [{"row":0,"col":1,"message":"…"}] cells that cannot be read
//   "wrong_cells": [[0,2],[1,2]],                // 0-based (row, col) of wrong cells
//   "diagnosis": {"id": "reversed_order", "headline": "The order is reversed", "detail": "your matrix …",
//                 "message": "The order is reversed: your matrix translates by (3, 1) first and then scales by (2, 2). …"},
//   "also": [],                                  // other mistake ids that match the same answer
//   "counts_as_attempt": true,                   // false: correct, refused, or unreadable
//   "hint_available": true, "solution_available": true,
//   "offer_hint": false, "offer_solution": false, "hints_unlocked": 0,
//   "value": {"matrix": [[2,0,6],[0,2,2],[0,0,1]]},   // the student's answer as read (for figures)
//   "other_way": null,   // when correct: {"form":"expression","text":"T(3, 1) S(2, 2)","explanation":"…"}
//   "refusal": null      // status "refused": {"rule":"numbers"|"forbid"|"allow"|"form","item":"inv","message":"…"}
// }
// status: "correct" | "wrong" | "refused" (the step does not take that kind of answer; not a wrong
// attempt) | "input_error" (cannot be read: "input_error": true, "column" when about a column) | "done"
// (explore). Point steps add "wrong_coords", choice steps "wrong_options" (+ "missing"), IFS steps
// "map_errors" and "overlap". 3D steps (space3d.hpp): forms "quaternion" | "euler" | "axis_angle" |
// "rotation_vector" | "number", "value": {"quaternion": [w,x,y,z]} | {"euler": [a,b,c], "order": "XYZ"} |
// {"axis": [x,y,z], "angle": deg} | {"rotation_vector": […]} | {"number": deg}, "wrong_values": [k…] (the
// list's wrong cells; empty for Euler angles, where any equivalent triple is right), "cell_errors" with
// "col" = the cell's index and a message naming the cell ("w: column 2: division by zero"). Errors (bad step index, unreadable answer JSON): {"ok": false, "error": "…"}.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "worksheet/compare.hpp"
#include "worksheet/diagnose.hpp"
#include "worksheet/policy.hpp"

namespace tl::ws {

struct Verdict {
    enum Status { Correct, Wrong, Refused, InputError, Done } status = Wrong;
    bool ok = true;                  // false: no verdict could be made (see error)
    std::string error;               // why, when !ok
    std::string form;                // "matrix", "expression", "point", "choice", "maps", "explore"
    std::string headline, detail;    // the message: "Not yet" + "2 cells are wrong (marked)."
    std::vector<CellError> cell_errors;          // cells that cannot be read
    std::vector<std::array<int, 2>> wrong_cells; // (row, col) of wrong cells
    std::optional<std::vector<int>> wrong_coords;            // point steps: wrong coordinates (0 x, 1 y, 2 w; 3D: x y z w)
    std::optional<std::vector<int>> wrong_values;            // 3D quaternion / axis_angle / number steps: the wrong cells
                                                             // (0-based; a quaternion's against the nearer of q, −q)
    std::optional<std::vector<std::string>> wrong_options;   // choice steps
    std::optional<int> missing;                               // multiple choice: right options not chosen
    std::optional<Diagnosis> diagnosis;          // the mistake shown
    std::vector<std::string> also;               // other mistakes that give the same answer
    std::optional<Refusal> refusal;              // status Refused
    int column = -1;                             // input errors: 1-based column in the expression
    bool hint_available = false, solution_available = false;
    bool offer_hint = false, offer_solution = false;
    int hints_unlocked = 0;                      // hints the verdict offers now
    nlohmann::json value;                        // the answer as read ({"matrix": …}, {"point": …}, {"choice": …})
    nlohmann::json other_way;                    // when correct: the other technique, or null
    std::optional<double> overlap;               // ifs: coverage overlap with the target
    std::optional<nlohmann::json> map_errors;    // ifs: maps that cannot be read [{"map": k, "message"}]
    std::optional<int> diagnosis_map;            // ifs: the map a diagnosis is about

    bool correct() const { return status == Correct || status == Done; }
    bool counts_as_attempt() const { return status == Wrong; }
    std::string message() const;                 // headline — detail (or one of them)
};

// A verdict that could not be made.
Verdict failed_verdict(const std::string& error);

nlohmann::json to_json(const Verdict& v);

}  // namespace tl::ws
