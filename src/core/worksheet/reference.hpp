// reference.hpp — the reference answer of a step in one variant: a visit over the step's typed
// answer (answer.hpp) with the variant's parameter values substituted on the tree.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "expr.hpp"
#include "result.hpp"
#include "transform2d.hpp"
#include "worksheet/model.hpp"

namespace tl::ws {

struct Reference {
    enum How { Transform, Inverse, Solve, Image, Classify, Preserves, Invertible, Correct, Maps } how = Transform;
    Mat3 matrix{1.0};                // matrix-like and point steps: the answer (point steps: the map)
    std::optional<Expr> expr;        // the answer as an expression, parameters substituted (none for a bare solve)
    std::vector<Expr> factors;       // its top-level factors, leftmost first (ifs: the target maps)
    std::vector<Mat3> factor_matrices;
    Vec3 point{0.0};                 // point steps: the image (x, y, w)
    Vec3 from{0.0, 0.0, 1.0};        // point steps: the point (or direction, w = 0) that is mapped
    std::vector<Vec2> solve_from, solve_to;  // solve steps: the point pairs
    std::vector<std::string> choice; // choice steps: the right option ids (sorted)
    std::vector<Mat3> ifs_maps;      // ifs steps: the target maps
    bool direction() const { return how == Image && from.z == 0; }   // the step maps a direction
};

// The reference answer under the given params (the error names what failed).
Result<Reference> reference_answer(const Step& step, const Params& params);

// A number of a step under the params (coordinates, "to" points).
Result<double> eval_param_number(const NumExpr& n, const Params& params);
// A transform of a step under the params: substituted, then evaluated; `substituted` receives the tree.
Result<Mat3> eval_param_transform(const Expr& e, const Params& params, Expr* substituted = nullptr);

}  // namespace tl::ws
