// detail.hpp — small helpers shared by the rotation sources (not part of the core's interface).
// The 3x3 rotations about the coordinate axes and Rodrigues' formula, with sin_deg/cos_deg (exact at
// multiples of 30 and 45 degrees). They are the 3x3 linear parts of transform3d.hpp's rotate_x/y/z and
// rodrigues(); kept here so that the rotation sources depend on transform2d.hpp only.
#pragma once
#include <cmath>

#include "../transform2d.hpp"
#include "../numbers.hpp"

namespace tl::rotation_detail {

inline double rad_to_deg(double r) { return r * (180.0 / kPi); }

// sin and cos of an angle in degrees: sin_deg/cos_deg (exact at multiples of 30 and 45, where they also
// read an angle within 1e-9 degrees of such a multiple as the multiple), except below kTinyDeg, where the
// angle is taken as it is (sin_deg would read a rotation of 5e-10 degrees as none at all).
constexpr double kTinyDeg = 1e-6;
inline void sincos_deg(double deg, double& s, double& c) {
    if (std::fabs(deg) < kTinyDeg) {
        s = std::sin(deg * (kPi / 180.0));
        c = std::cos(deg * (kPi / 180.0));
        return;
    }
    s = sin_deg(deg);
    c = cos_deg(deg);
}

// The rotation by `deg` about coordinate axis 0 (x), 1 (y) or 2 (z):
//   Rx = [1 0 0; 0 c -s; 0 s c], Ry = [c 0 s; 0 1 0; -s 0 c], Rz = [c -s 0; s c 0; 0 0 1].
inline Mat3 axis_rotation(int axis, double deg) {
    double s, c;
    sincos_deg(deg, s, c);
    switch (axis) {
        case 0: return from_rows({1, 0, 0, 0, c, -s, 0, s, c});
        case 1: return from_rows({c, 0, s, 0, 1, 0, -s, 0, c});
        default: return from_rows({c, -s, 0, s, c, 0, 0, 0, 1});
    }
}

// R = cos a I + (1 - cos a) k k^T + sin a [k]x, k a unit vector, a in degrees.
inline Mat3 rodrigues_deg(double deg, Vec3 k) {
    double s, c;
    sincos_deg(deg, s, c);
    const double t = 1 - c;
    return from_rows({c + t * k.x * k.x, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y,
                      t * k.y * k.x + s * k.z, c + t * k.y * k.y, t * k.y * k.z - s * k.x,
                      t * k.z * k.x - s * k.y, t * k.z * k.y + s * k.x, c + t * k.z * k.z});
}

// |v| without overflow or underflow of the squares.
inline double safe_norm(Vec3 v) {
    const double m = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
    if (!(m > 0) || !std::isfinite(m)) return m;
    const Vec3 u = v / m;
    return m * std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
}

}  // namespace tl::rotation_detail
