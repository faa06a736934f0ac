// decompose.hpp — decompositions of the linear part A (upper-left 2x2) of a 2D transform (part of
// transform2d.hpp).
#pragma once
#include <array>

#include "transform2d.hpp"

namespace tl {

struct Decomposition {
    // polar: A = Q * P, Q orthogonal (rotation, or reflection when det < 0), P symmetric positive semi-definite
    Mat2 polar_q{1.0}, polar_p{1.0};
    double rotation_deg = 0;                           // angle of Q (its rotation part)
    // SVD: A = R(alpha) * diag(sigma1, sigma2) * R(beta), sigma1 >= |sigma2|; sigma2 < 0 iff det < 0
    double svd_alpha_deg = 0, sigma1 = 1, sigma2 = 1, svd_beta_deg = 0;
    // eigen: real eigenvalues and unit eigenvectors when they exist
    bool eigen_real = false;
    std::array<double, 2> eigenvalues{0, 0};
    std::array<Vec2, 2> eigenvectors{Vec2(1, 0), Vec2(0, 1)};
    // A = R(theta) * [sx k; 0 sy]: rotation angle, scale factors and shear
    double theta_deg = 0, scale_x = 1, scale_y = 1, shear = 0;
    // additions
    bool reflection = false;                           // sigma2 < 0: polar_q is a reflection, Q = R(rotation_deg) * diag(1, -1)
                                                       // (always the same as det(polar_q) < 0; a rank-1 A gets a rotation Q)
    bool eigen_diagonalizable = false;                 // two independent real eigenvectors (false for a shear)
    Vec2 translation{0.0};                             // (m02, m12) after scaling so that m22 = 1
};
// m is first divided by m22 (when m22 != 0), then A is scaled by its largest entry for the computation and
// the results scaled back, so no intermediate overflows or underflows. Errors: an entry that is not finite
// (Errc::Invalid); results beyond double precision ("entries too large to decompose: scale the matrix",
// Errc::Range). Every number in a successful result is finite.
Result<Decomposition> decompose(const Mat3& m);

}  // namespace tl
