// lang3d.hpp — the entry points of the 3D expression language the 3D worksheet engine uses, as the
// shared contract states them for expr.hpp (`enum class Dim`, dimension, evaluate3d). Declared here so
// the engine builds before they land in expr.hpp; once they have, these are plain re-declarations (this
// header then only includes expr.hpp and may go).
#pragma once
#include "expr.hpp"
#include "transform3d.hpp"

namespace tl {
enum class Dim;                                             // 2D only, 3D only, or either (S(2), I, inv of those)
Result<Dim> dimension(const Expr& e);
Result<Mat4> evaluate3d(const Expr& e, const Params& values);
}  // namespace tl
