// engine3d.hpp — the 3D worksheet engine's insides, shared by its files (check3d.cpp, solution3d.cpp,
// validate3d.cpp, space3d.cpp). Nothing on the 2D side includes this header: it reaches the engine
// through the hook (space3d.hpp) only.
//
// Conventions (as everywhere): column vectors, p' = M p, right-handed, angles in degrees, quaternions
// (w, x, y, z) scalar first, Euler orders as in SciPy (euler.hpp).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "result.hpp"
#include "rotation/euler.hpp"
#include "rotation/quaternion.hpp"
#include "transform3d.hpp"
#include "worksheet/model.hpp"
#include "worksheet/verdict.hpp"

namespace tl::ws::d3 {

// ---- Expressions of a 3D sheet ---------------------------------------------------------------------
// `e` substituted with the params and evaluated as a 3D transform (4x4); the error names the expression.
Result<Mat4> eval3(const Expr& e, const Params& params, Expr* substituted = nullptr);
// Why `e` is not a 3D tree (a 2D-only name such as R(30) with one argument, T(1,2), Rex), or nullopt.
std::optional<std::string> dimension_problem(const Expr& e);
// The rotation of a 4x4 transform (rotation_part), the error saying why it is not one.
Result<Mat3> rotation_of(const Mat4& m, const std::string& what);
// Rows as printed (4x4, or the 3x3 linear part when size is 3).
std::vector<std::vector<double>> rows_of(const Mat4& m, int size);
std::vector<std::vector<double>> rows3(const Mat3& m);

// ---- The reference answer of one step in one variant ---------------------------------------------
struct Ref3 {
    Mat4 matrix{1.0};                    // matrix-like steps: the answer; point steps: the map
    std::optional<Expr> expr;            // the answer's expression, parameters substituted
    std::vector<Expr> factors;           // its top-level factors (substituted), leftmost first
    std::vector<Mat4> factor_matrices;
    Vec4 from{0, 0, 0, 1};               // point steps: the point (w = 1) or direction (w = 0)
    Vec4 image{0, 0, 0, 1};              // point steps: matrix * from
    Mat3 rotation{1.0};                  // quaternion / euler / axis_angle / number: the rotation
    Quat q;                              // quaternion steps: the answer (w >= 0 unless slerp gives otherwise)
    bool slerp = false;                  // quaternion steps: a slerp of qa, qb at t
    Quat qa, qb;
    double t = 0;
    EulerOrder order;                    // euler steps
    EulerAngles angles{0, 0, 0};         // euler steps: the principal solution
    Vec3 axis{1, 0, 0};                  // axis_angle: the axis (unit) and angle; rotation_vector: axis * angle
    double angle = 0;                    // axis_angle / number: the angle in degrees (0..180)
    bool direction() const { return from.w == 0; }
};
Result<Ref3> reference3d(const Step& step, const Params& params);

// The number of cells a step's answer has (matrix: size*size; point: 3 or 4; quaternion 4; euler 3;
// axis_angle 4; rotation_vector 3; number 1) and their labels as the player shows them.
std::vector<std::string> cell_labels(const Step& step);

// ---- Checking ---------------------------------------------------------------------------------------
Verdict check3d(const Worksheet& ws, std::uint32_t variant, int step, const nlohmann::json& answer, int attempts);

// The wrong answer a built-in mistake makes from the reference, as the player would send it ({"cells": …}
// or {"point": …} or {"values": …}); an error when the mistake does not apply to this answer.
Result<nlohmann::json> mistaken_answer3d(const std::string& id, const Step& step, const Ref3& ref);
// The reference as the player would send it (every form the step accepts: cells, and the expression).
std::vector<nlohmann::json> reference_answers3d(const Step& step, const Ref3& ref);

// ---- Worked solutions and validation --------------------------------------------------------------------
nlohmann::json solution3d(const Worksheet& ws, std::uint32_t variant, int step);
std::vector<Problem> validate3d(const Worksheet& ws, const std::string& json_text, int variants);
// The 4x4 product left * right entry by entry (the "products" element of a solution).
nlohmann::json product_steps4(const Mat4& left, const Mat4& right, const std::string& left_label,
                              const std::string& right_label, int size);
// The Hamilton product a * b term by term.
nlohmann::json quaternion_product_steps(const Quat& a, const Quat& b, const std::string& a_label,
                                        const std::string& b_label);

}  // namespace tl::ws::d3
