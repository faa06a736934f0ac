// classify3d.hpp — the class of a 3D transform (a 4x4 homogeneous matrix) and the properties it preserves:
// the 3D counterpart of classify.hpp, with the same Classification and Kind.
#pragma once
#include <string>

#include "classify.hpp"
#include "transform3d.hpp"

namespace tl {

// The chain identity ⊂ rigid ⊂ similarity ⊂ affine ⊂ projective, linear beside it, degenerate when not
// invertible, decided by the scale-free measures of transform3d.hpp section 5 and the one tolerance `tol`
// (M and any non-zero multiple of it get the same class). With A the linear 3x3 and t the translation of
// M / w (w = m33):
//   degenerate  not conditioning(M, tol).invertible() (the same test as inverse()); the summary says whether
//               space collapses onto a plane, a line or a point
//   projective  not affine (|m30|, |m31| or |m32| > tol * |w|)
//   similarity  sigma_min(A) >= (1 - 2 tol) sigma_max(A) (relative singular values, one-sided Jacobi)
//   rigid       a similarity whose scale |det A|^(1/3) is within tol of 1: a rotation (det A > 0) or,
//               with `reflection` = true, a reflection (det A < 0)
//   identity    |A - I| <= tol entrywise and linear;  linear: |t| <= tol entrywise (the origin stays fixed)
// Property names (strongest first): "every point", "lengths", "angles", "ratios of lengths", "volumes"
// (|det A| = 1), "parallel lines", "ratios along a line", "ratios of volumes", "straight lines",
// "cross-ratios", "orientation" (det A > 0, handedness kept), "the origin".
Classification classify(const Mat4& m, double tol = kTol);

}  // namespace tl
