// space3d.hpp — the hook that brings the 3D worksheet engine in ("space": "3d" sheets).
//
// The 2D engine (model, check, render, solution, validate) reaches the 3D code only through the
// function pointers below, so a program that never calls install_3d() — the 2D wasm module — does not
// link it (the 3D files are check3d.cpp, solution3d.cpp, validate3d.cpp, space3d.cpp; they pull in
// evaluate3d and the rotation code). The CLI's main, the tests and the 3D wasm module call install_3d().
// A 3D sheet checked without it gives Errc::Invalid kNot3dMessage.
//
// What the 3D engine does (the schema: worksheets/README.md, "3D worksheets"):
//   load      every expression of a 3D sheet is a 3D (or "either") tree: a 2D-only one is a problem with
//             its line (dimension_problem)
//   check     matrix / expression / manipulate (4x4 or the 3x3 linear part), point (x, y, z[, w]),
//             quaternion, euler, axis_angle / rotation_vector, number (angle_of): one Verdict
//   render    {{matrix: EXPR}} and the step's extra fields (instantiate)
//   solution  the worked solution (4x4 products entry by entry, a quaternion product term by term, the
//             Euler formula)
//   validate  every reference passes, every listed mistake is diagnosed as itself, over the variants
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "result.hpp"
#include "worksheet/model.hpp"
#include "worksheet/verdict.hpp"

namespace tl::ws {

// Installs the 3D engine (idempotent). Defined in space3d.cpp, the only 2D-side reference to the 3D code.
void install_3d();

inline constexpr const char* kNot3dMessage = "this worksheet is 3D: it is checked by the 3D module";

struct Engine3d {
    // Load: why `e` cannot appear in a 3D sheet (a 2D-only tree), or nullopt.
    std::optional<std::string> (*dimension_problem)(const Expr& e) = nullptr;
    Verdict (*check)(const Worksheet& ws, std::uint32_t variant, int step, const nlohmann::json& answer,
                     int attempts) = nullptr;
    // {{matrix: EXPR}} of a 3D sheet: the rows of EXPR's 4x4 matrix (parameters already substituted).
    Result<std::vector<std::vector<double>>> (*matrix_rows)(const Expr& e) = nullptr;
    // The step's kind-specific fields of the player's JSON (size, dims, cells, labels, order, …).
    void (*step_fields)(const Step& step, const Params& params, nlohmann::json& out, std::string& err) = nullptr;
    nlohmann::json (*solution)(const Worksheet& ws, std::uint32_t variant, int step) = nullptr;
    std::vector<Problem> (*validate)(const Worksheet& ws, const std::string& json_text, int variants) = nullptr;
};

// The installed engine, or nullptr (install_3d() not called in this program).
const Engine3d* engine3d();
void set_engine3d(const Engine3d* e);

// The built-in mistake ids a 3D sheet may list beyond mistake_ids() (mistakes.hpp).
const std::vector<std::string>& mistake_ids_3d();

}  // namespace tl::ws
