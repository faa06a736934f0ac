// solve.hpp — the affine map or homography taking given points to given images (part of transform2d.hpp).
#pragma once
#include <array>
#include <string>

#include "transform2d.hpp"

namespace tl {

struct PointPair { Vec2 from, to; };
// The homography is solved in Hartley-normalized coordinates (each point set translated to its centroid and
// scaled to mean distance sqrt(2) from it), refined by one step of iterative refinement on its 8x9 linear
// system, then the normalization is undone; the affine map is solved relative to point 1 with the
// differences scaled by powers of 2 (exact for the lecture's integer examples). Degeneracy is judged relative to the points' own spread,
// with the one tolerance `tol` (kTol): two points coincide when |p_i - p_j| <= tol * spread, three are
// collinear when |sin| of their angle <= tol. Errors (message names the points, e.g. "source points 1, 2
// and 3 are collinear ..."): Errc::Degenerate for such points, Errc::Invalid for a coordinate that is not
// finite, Errc::Range when double precision cannot hold the answer (the normalized homography is checked by
// mapping the normalized points: a matrix is returned only when it maps each within 1e-6 of its image).
// The affine map taking 3 points to 3 images; images may coincide (a degenerate but unique map).
Result<Mat3> solve_affine(const std::array<PointPair, 3>& pairs, double tol = kTol);
// The homography taking 4 points to 4 images, scaled so m22 = 1 whenever m22 is above the rounding noise
// of the solve (8 eps times the largest entry), else to unit norm with its first clearly non-zero entry positive.
// No 3 of the 4 sources (or of the images) may be collinear.
Result<Mat3> solve_projective(const std::array<PointPair, 4>& pairs, double tol = kTol);

// One pair as the tool's `solve` reads it: "x,y->u,v", each side split at its top-level comma, every number an
// expression ("1/2,sqrt(2)->0,cos(45)"). Errors start with "pair <index> \"<text>\": " (the text quoted by
// display_quoted) and say what is missing or which coordinate does not read.
Result<PointPair> parse_point_pair(const std::string& text, int index);

}  // namespace tl
