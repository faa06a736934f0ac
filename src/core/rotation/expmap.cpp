// expmap.cpp — the exponential map (rotation vector <-> matrix); see expmap.hpp.
//
// log: with the skew part s = (R - R^T)/2 read as a vector (s = sin θ k) and c = (tr R - 1)/2 = cos θ,
//   θ = atan2(|s|, c)                          accurate everywhere (acos loses half the digits near 0 and 180)
//   θ <= 90: k = s / |s|                       no cancellation: R[2][1] and R[1][2] have opposite signs
//   θ > 90:  k from the symmetric part (R + R^T)/2 = c I + (1 - c) k k^T: the column of the largest
//            diagonal of k k^T = (sym - c I) / (1 - c), divided by the square root of that diagonal (1 - c
//            is between 1 and 2 here: no cancellation), its sign taken from s (k . s = sin θ > 0)
//   the shells: |s| <= kLogShell with c > 0 is the identity (at_zero); with c < 0 a half turn (at_pi),
//            θ = 180 exactly and k's largest component positive (k and -k are the same half turn).
#include "expmap.hpp"

#include <cmath>

#include "detail.hpp"

namespace tl {

namespace {
// The distance from the shells θ = 0 and θ = 180 (|sin θ|, about the radians) below which the rotation
// reads as exactly the identity / exactly a half turn: a few rounding errors of a product of rotations.
constexpr double kLogShell = 1e-14;
}  // namespace

Mat3 exp_map(Vec3 r_deg) {
    const double theta = rotation_detail::safe_norm(r_deg);
    if (!(theta > 0) || !std::isfinite(theta)) return Mat3(1.0);
    return rotation_detail::rodrigues_deg(theta, r_deg / theta);
}

AxisAngle log_map(const Mat3& m) {
    AxisAngle out;
    if (!all_finite(m)) {
        out.at_zero = true;
        return out;
    }
    auto r = [&m](int row, int col) { return at(m, row, col); };
    const Vec3 s(0.5 * (r(2, 1) - r(1, 2)), 0.5 * (r(0, 2) - r(2, 0)), 0.5 * (r(1, 0) - r(0, 1)));
    const double c = 0.5 * (r(0, 0) + r(1, 1) + r(2, 2) - 1.0);
    const double sn = rotation_detail::safe_norm(s);
    if (sn <= kLogShell && c > 0) {
        out.at_zero = true;
        return out;   // angle 0, axis (1, 0, 0), rotation vector 0
    }
    double theta = rotation_detail::rad_to_deg(std::atan2(sn, c));
    Vec3 k;
    if (c >= 0) {
        k = s / sn;
    } else {
        const double d = 1.0 - c;
        const double kk[3] = {(r(0, 0) - c) / d, (r(1, 1) - c) / d, (r(2, 2) - c) / d};   // k_i^2
        const int j = kk[0] >= kk[1] && kk[0] >= kk[2] ? 0 : (kk[1] >= kk[2] ? 1 : 2);
        // column j of k k^T = k_j k, from the symmetric part
        Vec3 col;
        for (int i = 0; i < 3; ++i) col[i] = i == j ? kk[j] : 0.5 * (r(i, j) + r(j, i)) / d;
        const double n = rotation_detail::safe_norm(col);
        k = n > 0 ? col / n : Vec3(1, 0, 0);   // k_j > 0: the largest component of k positive
        if (sn <= kLogShell) {
            out.at_pi = true;
            theta = 180;
        } else if (glm::dot(k, s) < 0) {
            k = -k;
        }
    }
    out.axis = k + Vec3(0.0);   // -0 -> 0
    out.angle_deg = theta;
    out.rotation_vector_deg = k * theta + Vec3(0.0);
    return out;
}

}  // namespace tl
