// decompose3d.hpp — the polar decomposition and scale factors of the linear part A (upper-left 3x3) of a
// 3D transform: the 3D counterpart of decompose.hpp.
#pragma once
#include <array>

#include "transform3d.hpp"

namespace tl {

struct Decomposition3 {
    // polar: A = R * S, R orthogonal (a rotation, det R = +1, or when det A < 0 a reflection, det R = -1),
    // S symmetric positive semi-definite (the stretch, in the frame of its eigenvectors)
    Mat3 polar_r{1.0}, polar_s{1.0};
    bool reflection = false;                           // det A < 0: R is a reflection (a singular A gets a rotation R)
    // the scale factors: the singular values of A, sigma1 >= sigma2 >= sigma3 >= 0 (the eigenvalues of S)
    std::array<double, 3> scale_factors{1, 1, 1};
    // A = U diag(scale_factors) V^T with U, V orthogonal (V's columns are the directions stretched by
    // sigma_i, U's the directions they land on); R = U V^T, S = V diag V^T
    Mat3 svd_u{1.0}, svd_v{1.0};
    Vec3 translation{0.0};                             // (m03, m13, m23) after scaling so that m33 = 1
};
// m is first divided by m33 (when m33 is not tiny next to the largest entry), then A is scaled by a power
// of 2 near its largest entry for the computation (one-sided Jacobi with the rotations accumulated) and
// the results scaled back, so nothing overflows or underflows in between. Errors as in 2D: an entry that
// is not finite (Errc::Invalid); results beyond double precision (Errc::Range, "entries too large to
// decompose: scale the matrix ..."). Every number in a successful result is finite, none is -0.
Result<Decomposition3> decompose(const Mat4& m);

}  // namespace tl
