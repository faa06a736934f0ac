// decompose.cpp — polar, SVD, eigen and rotation x upper-triangular decompositions of the linear part
// (decompose.hpp). The 2x2 is scaled to its largest entry for the computation, so that nothing overflows
// or underflows in between, and the results are scaled back.
#include "decompose.hpp"
#include "numbers.hpp"

#include <algorithm>
#include <cmath>

namespace tl {

namespace {



bool finite_result(const Decomposition& r) {
    auto f = [](double v) { return std::isfinite(v); };
    auto f2 = [&](const Mat2& m) { return f(m[0][0]) && f(m[0][1]) && f(m[1][0]) && f(m[1][1]); };
    return f2(r.polar_q) && f2(r.polar_p) && f(r.rotation_deg) && f(r.svd_alpha_deg) && f(r.sigma1) && f(r.sigma2) &&
           f(r.svd_beta_deg) && f(r.eigenvalues[0]) && f(r.eigenvalues[1]) && f(r.eigenvectors[0].x) &&
           f(r.eigenvectors[0].y) && f(r.eigenvectors[1].x) && f(r.eigenvectors[1].y) && f(r.theta_deg) &&
           f(r.scale_x) && f(r.scale_y) && f(r.shear) && f(r.translation.x) && f(r.translation.y);
}

}  // namespace

Result<Decomposition> decompose(const Mat3& m_in) {
    using R = Result<Decomposition>;
    if (!all_finite(m_in)) return R::fail(Errc::Invalid, "the matrix has an entry that is not a finite number");
    // m / m22 (divided, so a tiny m22 does not overflow 1/m22 on the way); m unchanged when m22 is (nearly) 0
    const double w = at(m_in, 2, 2);
    const bool divide = w != 0 && std::fabs(w) > 1e-12 * max_abs(m_in);
    auto entry = [&](int r, int c) { return divide ? at(m_in, r, c) / w : at(m_in, r, c); };
    const double a0 = entry(0, 0), b0 = entry(0, 1), c0 = entry(1, 0), d0 = entry(1, 1);
    Decomposition r;
    r.translation = Vec2(entry(0, 2), entry(1, 2));
    const double sa = std::max({std::fabs(a0), std::fabs(b0), std::fabs(c0), std::fabs(d0)});
    const char* too_large = "entries too large to decompose: scale the matrix (a multiple of it is the same transform)";
    if (!std::isfinite(sa) || !std::isfinite(r.translation.x) || !std::isfinite(r.translation.y))
        return R::fail(Errc::Range, too_large);
    const double k = sa > 0 ? std::ldexp(1.0, std::ilogb(sa)) : 1.0;  // A = k * (a, b; c, d), k a power of 2: exact
    const double a = a0 / k, b = b0 / k, c = c0 / k, d = d0 / k;
    const double detA = a * d - b * c;  // of the scaled 2x2

    // SVD, closed form: A = R(alpha) diag(s1, s2) R(beta), s1 = Q + R >= |s2|; s2 = det / s1 carries the sign
    // of det (and is exactly 0 for a rank-1 A, whose Q is then a rotation).
    const double E = (a + d) / 2, F = (a - d) / 2, G = (c + b) / 2, H = (c - b) / 2;
    const double Q = std::hypot(E, H), Rr = std::hypot(F, G);
    const double s1 = Q + Rr;
    const double s2 = s1 > 0 ? detA / s1 : 0.0;
    r.reflection = s2 < 0;
    const double a1 = std::atan2(G, F), a2 = std::atan2(H, E);
    const double beta = (a2 - a1) / 2, alpha = (a2 + a1) / 2;
    r.sigma1 = s1 * k;
    r.sigma2 = s2 * k;
    r.svd_alpha_deg = alpha * (180.0 / kPi);
    r.svd_beta_deg = beta * (180.0 / kPi);

    // Polar from the SVD: P = R(-beta) diag(s1, |s2|) R(beta); Q = R(alpha) diag(1, sign s2) R(beta).
    auto rot2 = [](double rad) { double s = std::sin(rad), co = std::cos(rad); Mat2 q(1.0); q[0][0] = co; q[0][1] = s; q[1][0] = -s; q[1][1] = co; return q; };
    Mat2 diag(1.0);
    diag[0][0] = s1;
    diag[1][1] = std::fabs(s2);
    Mat2 flip(1.0);
    flip[1][1] = r.reflection ? -1.0 : 1.0;
    r.polar_p = (rot2(-beta) * diag * rot2(beta)) * k;
    r.polar_q = rot2(alpha) * flip * rot2(beta);
    const double off = (r.polar_p[1][0] + r.polar_p[0][1]) / 2;  // make P exactly symmetric
    r.polar_p[1][0] = r.polar_p[0][1] = off;
    r.rotation_deg = wrap_deg((r.reflection ? alpha - beta : alpha + beta) * (180.0 / kPi));

    // Eigenvalues: roots of x^2 - tr x + det, when real (on the scaled 2x2: entries at most 1).
    const double tr = a + d;
    const double disc = tr * tr / 4 - detA;
    const double scale2 = std::max({a * a, b * b, c * c, d * d, 1e-300});
    if (disc >= -1e-12 * scale2) {
        r.eigen_real = true;
        const double sq = std::sqrt(std::max(disc, 0.0));
        const double q = tr / 2 + (tr >= 0 ? sq : -sq);  // the larger-magnitude root, no cancellation
        double l1 = q, l2 = q != 0 ? detA / q : tr / 2 - (tr >= 0 ? sq : -sq);
        if (l2 > l1) std::swap(l1, l2);
        auto vec_for = [&](double l) {
            // a row of (A - l I) is orthogonal to the eigenvector; take the longer row for accuracy
            const double r0x = a - l, r0y = b, r1x = c, r1y = d - l;
            Vec2 v;
            if (std::hypot(r0x, r0y) >= std::hypot(r1x, r1y)) v = Vec2(-r0y, r0x);
            else v = Vec2(-r1y, r1x);
            double n = std::hypot(v.x, v.y);
            if (n <= 1e-12 * std::sqrt(scale2)) return Vec2(0.0);  // A = l I: every vector
            v /= n;
            if (v.x < 0 || (v.x == 0 && v.y < 0)) v = -v;
            return v;
        };
        Vec2 v1 = vec_for(l1), v2 = vec_for(l2);
        if (v1 == Vec2(0.0) && v2 == Vec2(0.0)) {  // a multiple of the identity
            v1 = Vec2(1, 0);
            v2 = Vec2(0, 1);
        } else if (v1 == Vec2(0.0)) {
            v1 = v2;
        } else if (v2 == Vec2(0.0)) {
            v2 = v1;
        }
        r.eigenvalues = {l1 * k, l2 * k};
        r.eigenvectors = {v1, v2};
        r.eigen_diagonalizable = std::fabs(v1.x * v2.y - v1.y * v2.x) > 1e-9;
    }

    // A = R(theta) [sx k; 0 sy]  (Gram-Schmidt on the columns)
    const double sx = std::hypot(a, c);
    if (sx > 0) {
        const double co = a / sx, s = c / sx;
        r.theta_deg = wrap_deg(std::atan2(c, a) * (180.0 / kPi));
        r.shear = (co * b + s * d) * k;
        r.scale_y = (-s * b + co * d) * k;
    } else {
        r.theta_deg = 0;
        r.shear = b * k;
        r.scale_y = d * k;
    }
    r.scale_x = sx * k;
    if (sa == 0) { r.sigma1 = r.sigma2 = 0; r.scale_x = r.scale_y = r.shear = 0; r.polar_p = Mat2(0.0); r.eigenvalues = {0, 0}; }
    if (!finite_result(r)) return R::fail(Errc::Range, too_large);
    return r;
}

}  // namespace tl
