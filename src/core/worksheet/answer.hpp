// answer.hpp — a step's answer as a typed value, parsed once when the worksheet is loaded, and the
// policy that says what a student may use to give it.
//
// A step states how the core computes its answer ("answer" in the file, see worksheets/README.md);
// load_worksheet (model.hpp) parses every expression in it into a syntax tree with parameter slots,
// so nothing downstream reads expression text again. reference_answer (reference.hpp) is a visit
// over this variant.
//
// The 3D kinds (quaternion, Euler angles, axis-angle / rotation vector, a rotation's angle) are the last
// alternatives of Answer; their reference and checker live in the 3D engine (space3d.hpp), which the 2D
// wasm module does not link.
#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "expr.hpp"

namespace tl::ws {

struct TransformAnswer { Expr expr; };                          // "expr": the transform itself
struct InverseAnswer { Expr of; };                              // "inverse": the inverse of a transform
struct SolveAnswer { std::vector<NumExpr> from, to; };          // "solve": 3 or 4 pairs, x y interleaved
struct ImageAnswer { Expr by; std::vector<NumExpr> to; };       // "apply"/"to": the image of a point or
                                                                 // direction (x, y[, w]); w = 0: a direction
struct ClassAnswer {                                            // "classify" / "preserves" / "invertible"
    enum What { Class, Preserves, Invertible } what = Class;
    Expr of;
};
struct ChoiceAnswer { std::vector<std::string> correct; };      // "correct": option ids (a concept question)
struct IfsAnswer { std::vector<Expr> maps; };                   // "maps": the target IFS
// The 3D kinds (a "space": "3d" sheet; checked by the 3D engine, space3d.hpp):
struct QuaternionAnswer {                                       // "quaternion": the unit quaternion of
    Expr of;                                                    // `of`'s rotation; or "slerp": [of, to]
    std::optional<Expr> slerp_to;                               // with "t": the slerp at t (shorter arc)
    NumExpr t;
};
struct EulerAnswer { Expr of; std::string order; };             // "euler" + "order" ("XYZ" intrinsic, "xyz" extrinsic)
struct AxisAngleAnswer { Expr of; bool rotation_vector = false; };  // "axis_angle" | "rotation_vector"
struct AngleOfAnswer { Expr of; };                              // "angle_of": the rotation angle (0..180 degrees)

using Answer = std::variant<std::monostate, TransformAnswer, InverseAnswer, SolveAnswer, ImageAnswer,
                            ClassAnswer, ChoiceAnswer, IfsAnswer, QuaternionAnswer, EulerAnswer, AxisAngleAnswer,
                            AngleOfAnswer>;

// What a student may use in an answer (checked by the core, policy.hpp).
//   numbers:    the answer is a matrix of numbers and arithmetic (1/2, sqrt(2)/2, cos(45)); an
//               expression such as T(3,1) S(2,2) is refused — the step asks for the computation
//   expression: any expression, except what `forbid` lists (or only what `allow` lists)
// Items of forbid/allow: a transform name (T, R, S, H, Hx, Hy, Rx, Ry, Rl, M, I), "inv", "power" (any
// E^n), "negative_power" (E^-n), "centre" (R or S about a point), "matrix" (a [..] literal).
struct AnswerPolicy {
    enum Mode { Numbers, Expression } mode = Expression;
    std::vector<std::string> forbid, allow;
    bool from_file = false;            // stated in the file ("answer_policy"), not the default of the step
};

// The items a policy may list, for the schema check.
const std::vector<std::string>& policy_items();

}  // namespace tl::ws
