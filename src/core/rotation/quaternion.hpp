// quaternion.hpp — unit quaternions as rotations (scalar first: q = (w, x, y, z) = w + x i + y j + z k).
//
// The order is (w, x, y, z) everywhere in this project: in the expression Q(w, x, y, z), in JSON
// ("quaternion": [w, x, y, z]) and on the page. from_xyzw() reads the other order (GLM's storage, Unity,
// three.js, SciPy's as_quat) when a user says so.
// q and -q are the same rotation (the double cover): same_rotation() says so, and slerp() takes the
// shorter arc (it flips b when dot(a, b) < 0).
#pragma once
#include <array>

#include "../result.hpp"
#include "../transform2d.hpp"

namespace tl {

struct Quat {
    double w = 1, x = 0, y = 0, z = 0;
    Vec3 vec() const { return Vec3(x, y, z); }
};
Quat from_xyzw(const std::array<double, 4>& xyzw);     // (x, y, z, w) -> (w, x, y, z)
double norm(const Quat& q);
// q / |q|; Errc::Invalid for the zero quaternion ("the quaternion (0, 0, 0, 0) is not a rotation") or a
// non-finite one. `was_unit` (optional) says whether |q| was 1 within 1e-9 (the language's note).
Result<Quat> normalize(const Quat& q, bool* was_unit = nullptr);
Quat quat_axis_angle(Vec3 unit_k, Angle a);            // (cos a/2, sin a/2 k)
// From a rotation matrix by Shepperd's method (the largest of w, x, y, z first: no cancellation near
// 180 degrees); the result has w >= 0 (the representative of the pair q, -q printed everywhere).
// Precondition: m is a rotation (orthonormal, det +1) within a small tolerance.
Quat quat_from_matrix(const Mat3& m);
Mat3 to_matrix(const Quat& q);                         // unit q: the rotation q v q*
Quat operator*(const Quat& a, const Quat& b);          // Hamilton product: a*b rotates by b, then a
Quat conjugate(const Quat& q);                         // (w, -x, -y, -z) = the inverse of a unit q
Result<Quat> inverse(const Quat& q);                   // q* / |q|^2; Errc::Invalid for zero
double dot(const Quat& a, const Quat& b);
Vec3 rotate(const Quat& q, Vec3 v);                    // the vector part of q (0, v) q*, unit q
bool same_rotation(const Quat& a, const Quat& b, double tol = 1e-9);   // a = b or a = -b
// The angle in degrees between the rotations a and b (0..180): 2 acos |dot(a, b)|.
double angle_between(const Quat& a, const Quat& b);
// Spherical interpolation of unit a, b at t in [0, 1]: constant angular speed along the shorter arc
// (b is replaced by -b when dot < 0); falls back to normalized lerp when the arc is below 1e-6 rad.
// slerp_long() keeps the sign: the long way round, for the figure.
Quat slerp(const Quat& a, const Quat& b, double t);
Quat slerp_long(const Quat& a, const Quat& b, double t);
// Normalized linear interpolation (the cheap alternative; not constant speed).
Quat nlerp(const Quat& a, const Quat& b, double t);

}  // namespace tl
