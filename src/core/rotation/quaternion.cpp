// quaternion.cpp — unit quaternions as rotations; see quaternion.hpp.
#include "quaternion.hpp"

#include <algorithm>
#include <cmath>

#include "detail.hpp"

namespace tl {

namespace {


// Below this arc (radians, on the unit sphere of quaternions) slerp's sin(omega) is too small to divide
// by and the normalized lerp is used: it differs from slerp by O(omega^3), under 1e-18 here.
constexpr double kSlerpMinArc = 1e-6;
// |q| within this of 1 counts as unit for normalize()'s `was_unit`.
constexpr double kUnitTol = 1e-9;

double quat_max_abs(const Quat& q) {
    return std::max(std::max(std::fabs(q.w), std::fabs(q.x)), std::max(std::fabs(q.y), std::fabs(q.z)));
}
bool finite(const Quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
Quat scaled(const Quat& q, double s) { return Quat{q.w * s, q.x * s, q.y * s, q.z * s}; }
Quat plus(const Quat& a, const Quat& b) { return Quat{a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
Quat minus(const Quat& a, const Quat& b) { return Quat{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
Quat neg(const Quat& q) { return Quat{-q.w, -q.x, -q.y, -q.z}; }
// -0 -> 0 in every component (printed quaternions never read "-0").
Quat no_neg_zero(Quat q) {
    q.w += 0.0; q.x += 0.0; q.y += 0.0; q.z += 0.0;
    return q;
}
// q / |q| for a finite non-zero q (callers check); the identity otherwise.
Quat unit(const Quat& q) {
    const double n = norm(q);
    if (!(n > 0) || !std::isfinite(n)) return Quat{};
    return scaled(q, 1.0 / n);
}
// The angle between unit a and b on the sphere of quaternions (radians, 0..pi), without acos' loss of
// accuracy near 0 and pi: |a - b| = 2 sin(phi/2), |a + b| = 2 cos(phi/2).
double arc(const Quat& a, const Quat& b) { return 2.0 * std::atan2(norm(minus(a, b)), norm(plus(a, b))); }

// sin((1 - t) w) / sin w a + sin(t w) / sin w b: the great circle through unit a and b, arc w in (0, pi).
Quat slerp_arc(const Quat& a, const Quat& b, double t) {
    if (!std::isfinite(t)) t = 0;
    const double omega = arc(a, b);
    if (omega < kSlerpMinArc) return unit(plus(scaled(a, 1 - t), scaled(b, t)));
    if (kPi - omega < kSlerpMinArc) {
        // b = -a: every great circle through a reaches it; take the one through a quaternion p
        // perpendicular to a (a half turn about an axis perpendicular to a's).
        const Quat p{-a.x, a.w, -a.z, a.y};   // dot(a, p) = 0, |p| = |a|
        const double th = t * kPi;
        return unit(plus(scaled(a, std::cos(th)), scaled(p, std::sin(th))));
    }
    const double s = std::sin(omega);
    return unit(plus(scaled(a, std::sin((1 - t) * omega) / s), scaled(b, std::sin(t * omega) / s)));
}

}  // namespace

Quat from_xyzw(const std::array<double, 4>& xyzw) { return Quat{xyzw[3], xyzw[0], xyzw[1], xyzw[2]}; }

double norm(const Quat& q) {
    const double m = quat_max_abs(q);
    if (!(m > 0) || !std::isfinite(m)) return m;   // 0, inf or NaN as they are
    const Quat u = scaled(q, 1.0 / m);
    return m * std::sqrt(u.w * u.w + u.x * u.x + u.y * u.y + u.z * u.z);
}

Result<Quat> normalize(const Quat& q, bool* was_unit) {
    if (was_unit) *was_unit = false;
    if (!finite(q)) return Result<Quat>::fail("the quaternion has a component that is not a finite number");
    const double n = norm(q);
    if (!(n > 0)) return Result<Quat>::fail("the quaternion (0, 0, 0, 0) is not a rotation");
    if (!std::isfinite(n)) return Result<Quat>::fail(Errc::Range, "the quaternion is too large to normalize");
    if (was_unit) *was_unit = std::fabs(n - 1.0) <= kUnitTol;
    return no_neg_zero(scaled(q, 1.0 / n));
}

Quat quat_axis_angle(Vec3 unit_k, Angle a) {
    double s, c;
    rotation_detail::sincos_deg(a.degrees() / 2.0, s, c);
    return no_neg_zero(Quat{c, s * unit_k.x, s * unit_k.y, s * unit_k.z});
}

Quat quat_from_matrix(const Mat3& m) {
    if (!all_finite(m)) return Quat{};
    const double m00 = at(m, 0, 0), m11 = at(m, 1, 1), m22 = at(m, 2, 2);
    // 4w^2 - 1 = tr, 4x^2 - 1 = m00 - m11 - m22, ...: the four sum to 0, so the largest of the four
    // radicands below is at least 1 and its square root is never small.
    const double rw = 1 + m00 + m11 + m22, rx = 1 + m00 - m11 - m22, ry = 1 - m00 + m11 - m22,
                 rz = 1 - m00 - m11 + m22;
    const double d21 = at(m, 2, 1) - at(m, 1, 2), d02 = at(m, 0, 2) - at(m, 2, 0), d10 = at(m, 1, 0) - at(m, 0, 1);
    const double s01 = at(m, 0, 1) + at(m, 1, 0), s02 = at(m, 0, 2) + at(m, 2, 0), s12 = at(m, 1, 2) + at(m, 2, 1);
    Quat q;
    if (rw >= rx && rw >= ry && rw >= rz) {
        const double w = 0.5 * std::sqrt(rw), f = 0.25 / w;
        q = Quat{w, d21 * f, d02 * f, d10 * f};
    } else if (rx >= ry && rx >= rz) {
        const double x = 0.5 * std::sqrt(rx), f = 0.25 / x;
        q = Quat{d21 * f, x, s01 * f, s02 * f};
    } else if (ry >= rz) {
        const double y = 0.5 * std::sqrt(ry), f = 0.25 / y;
        q = Quat{d02 * f, s01 * f, y, s12 * f};
    } else {
        const double z = 0.5 * std::sqrt(rz), f = 0.25 / z;
        q = Quat{d10 * f, s02 * f, s12 * f, z};
    }
    q = unit(q);   // a matrix a little off orthonormal gives a quaternion a little off unit length
    if (q.w < 0) q = neg(q);
    if (q.w == 0) {
        // a half turn: w = 0 for both q and -q; the one printed has its largest component positive
        const Vec3 v = q.vec();
        const double big = std::fabs(v.x) >= std::fabs(v.y) && std::fabs(v.x) >= std::fabs(v.z) ? v.x
                           : std::fabs(v.y) >= std::fabs(v.z)                                 ? v.y
                                                                                              : v.z;
        if (big < 0) q = neg(q);
    }
    return no_neg_zero(q);
}

Mat3 to_matrix(const Quat& q) {
    const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (!(n2 > 0) || !std::isfinite(n2)) return Mat3(1.0);
    const double s = 2.0 / n2;   // exact 2 for a unit q; a slightly non-unit q still gives a rotation
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    return from_rows({1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),
                      s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x),
                      s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)});
}

Quat operator*(const Quat& a, const Quat& b) {
    return Quat{a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quat conjugate(const Quat& q) { return no_neg_zero(Quat{q.w, -q.x, -q.y, -q.z}); }

Result<Quat> inverse(const Quat& q) {
    if (!finite(q)) return Result<Quat>::fail("the quaternion has a component that is not a finite number");
    const double m = quat_max_abs(q);
    if (!(m > 0)) return Result<Quat>::fail("the quaternion (0, 0, 0, 0) has no inverse");
    // q* / |q|^2 = (p* / |p|^2) / m with p = q / m: no overflow or underflow of the squares
    const Quat p = scaled(q, 1.0 / m);
    const double n2 = p.w * p.w + p.x * p.x + p.y * p.y + p.z * p.z;
    const Quat r = scaled(conjugate(p), 1.0 / (n2 * m));
    if (!finite(r)) return Result<Quat>::fail(Errc::Range, "the quaternion is too small to invert in double precision");
    return no_neg_zero(r);
}

double dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

Vec3 rotate(const Quat& q, Vec3 v) {
    // q (0, v) q* = v + w t + u x t with u = (x, y, z), t = 2 u x v
    const Vec3 u = q.vec();
    const Vec3 t = 2.0 * glm::cross(u, v);
    return v + q.w * t + glm::cross(u, t);
}

bool same_rotation(const Quat& a, const Quat& b, double tol) {
    const double d1 = quat_max_abs(minus(a, b)), d2 = quat_max_abs(plus(a, b));
    return d1 <= tol || d2 <= tol;
}

double angle_between(const Quat& a, const Quat& b) {
    if (!finite(a) || !finite(b)) return 0;
    const Quat ua = unit(a);
    Quat ub = unit(b);
    if (dot(ua, ub) < 0) ub = neg(ub);
    // the rotation a^-1 b turns by twice the arc between a and the nearer of b, -b
    const double deg = rotation_detail::rad_to_deg(2.0 * arc(ua, ub));
    return std::min(180.0, std::max(0.0, deg));
}

Quat slerp(const Quat& a, const Quat& b, double t) {
    const Quat ua = unit(a);
    Quat ub = unit(b);
    if (dot(ua, ub) < 0) ub = neg(ub);   // the shorter arc
    return no_neg_zero(slerp_arc(ua, ub, t));
}

Quat slerp_long(const Quat& a, const Quat& b, double t) { return no_neg_zero(slerp_arc(unit(a), unit(b), t)); }

Quat nlerp(const Quat& a, const Quat& b, double t) {
    if (!std::isfinite(t)) t = 0;
    const Quat ua = unit(a);
    Quat ub = unit(b);
    if (dot(ua, ub) < 0) ub = neg(ub);   // |(1 - t) a + t b| >= 1/sqrt(2) on the shorter arc
    return no_neg_zero(unit(plus(scaled(ua, 1 - t), scaled(ub, t))));
}

}  // namespace tl
