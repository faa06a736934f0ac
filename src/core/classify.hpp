// classify.hpp — the class of a 2D transform and the properties it preserves (part of transform2d.hpp).
#pragma once
#include <string>
#include <vector>

#include "transform2d.hpp"

namespace tl {

// The chain identity ⊂ rigid ⊂ similarity ⊂ affine ⊂ projective, with linear beside it
// (affine with no translation). kind is the most specific of, in this order: identity, rigid,
// similarity, linear, affine, projective; degenerate when not invertible.
enum class Kind { Identity, Rigid, Similarity, Linear, Affine, Projective, Degenerate };
std::string kind_name(Kind k);                         // "identity", "rigid", ... lower case

// Property names (cumulative, strongest first): "every point" (identity), "lengths", "angles",
// "ratios of lengths", "areas" (|det A| = 1), "parallel lines", "ratios along a line", "ratios of areas",
// "straight lines", "cross-ratios" (every invertible class), "orientation" (affine, det > 0), "the origin" (fixed).
// Decided with the scale-free measures of transform2d.hpp section 5 and the one tolerance `tol`: M and any
// non-zero multiple of it get the same class (7*I is the identity). With A the linear part and t the
// translation of M / w (w = m22):
//   degenerate  not conditioning(M, tol).invertible() (the same test as inverse()); the summary says whether
//               the plane collapses onto a line or a point
//   projective  not affine (|g| or |h| > tol * |w|)
//   similarity  sigma_min(A) >= (1 - O(tol)) sigma_max(A), measured without cancellation (conformal part)
//   rigid       a similarity with |sigma(A) - 1| <= tol;  identity: |A - I| <= tol entrywise and linear
//   linear      |tx|, |ty| <= tol (the origin stays fixed);  "areas": ||det A| - 1| <= tol
// For a projective matrix `reflection` describes the orientation near the origin.
struct Classification {
    Kind kind = Kind::Projective;
    bool is_rigid = false, is_similarity = false, is_affine = false, is_linear = false;
    bool reflection = false;                           // det < 0 (orientation reversed)
    bool invertible = true;
    std::vector<std::string> preserves;                // e.g. "lengths", "angles", "parallel lines", "straight lines"
    std::string summary;                               // one sentence for the UI
};
Classification classify(const Mat3& m, double tol = kTol);

}  // namespace tl
