// check.hpp — checking a student's answer to one step: read the answer (a typed value), apply the
// step's policy, compare with the reference, name the mistake, decide the offers. One Verdict out.
//
// ---- Answer JSON (what the player sends) -------------------------------------------------------
//   matrix / expression / manipulate:  {"cells": [["2","0","3"],["0","2","1"],["0","0","1"]]}
//                                      (cells are strings like "1/2", "sqrt(2)/2", "cos(45)", or numbers)
//                                  or  {"expression": "T(3,1) S(2,2)"}
//                                  or  {"matrix": [[2,0,3],[0,2,1],[0,0,1]]}   (numbers, e.g. from a figure)
//   point:   {"point": ["5", "3"]}   (3 entries x, y, w when the step is homogeneous)
//   choice:  {"choice": ["rigid"]}   (option ids; one for single choice)
//   ifs:     {"maps": ["S(0.5)", "T(0.5,0) S(0.5)", "T(0.25,0.5) S(0.5)"]}  (expressions or 3x3 cell arrays)
//   explore: {}                      (always completes)
#pragma once
#include <cstdint>

#include <nlohmann/json.hpp>

#include "worksheet/model.hpp"
#include "worksheet/verdict.hpp"

namespace tl::ws {

// attempts: the wrong attempts so far (the verdict's offers count this one too when it is wrong).
Verdict check(const Worksheet& ws, std::uint32_t variant, int step, const nlohmann::json& answer, int attempts = 0);

// check() as JSON (verdict.hpp).
nlohmann::json check_step(const Worksheet& ws, std::uint32_t variant, int step, const nlohmann::json& answer,
                          int attempts = 0);

}  // namespace tl::ws
