// euler.hpp — Euler angles: all 12 axis orders, intrinsic and extrinsic, matrix <-> angles, gimbal lock.
//
// An order is three axis letters, two neighbours never equal: the six Tait–Bryan orders (XYZ, XZY, YXZ,
// YZX, ZXY, ZYX) and the six proper Euler orders (XYX, XZX, YXY, YZY, ZXZ, ZYZ). As in SciPy's
// Rotation.from_euler, upper case letters are intrinsic (body) rotations and lower case extrinsic
// (fixed-axis) ones:
//   intrinsic "XYZ", angles (a, b, c):  R = Rx(a) Ry(b) Rz(c)   (CS184's Rxyz(α, β, γ) = Rx(α)Ry(β)Rz(γ))
//   extrinsic "xyz", angles (a, b, c):  R = Rz(c) Ry(b) Rx(a)   (rotate about fixed x by a first, ...)
// so the extrinsic order "xyz" with (a, b, c) equals the intrinsic "ZYX" with (c, b, a).
// Angles are in degrees. The middle angle is in [-90, 90] for Tait–Bryan orders and [0, 180] for proper
// Euler; the first and third in (-180, 180].
// Gimbal lock: the middle angle at ±90 (Tait–Bryan) or 0 / 180 (proper Euler), within `tol` (degrees of
// the middle angle's distance from the lock, measured robustly from the matrix entries); then only a
// combination of the first and third angle is determined: first + sign * third = the locked sum.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "../result.hpp"
#include "../transform2d.hpp"

namespace tl {

struct EulerOrder {
    std::array<int, 3> axes{0, 1, 2};                  // 0 = x, 1 = y, 2 = z, in the order written
    bool intrinsic = true;                             // upper case letters
    bool proper() const { return axes[0] == axes[2]; } // XYX-type (proper Euler) vs XYZ-type (Tait–Bryan)
    std::string name() const;                          // "XYZ" or "xyz"
};
// "XYZ", "zyx", "ZXZ", ...; Errc::Invalid naming what is wrong: a letter other than x/y/z, a length other
// than 3, mixed case ("write XYZ (intrinsic) or xyz (extrinsic), not XyZ"), or two equal neighbours.
Result<EulerOrder> parse_euler_order(const std::string& text);
const std::vector<EulerOrder>& all_euler_orders();     // the 24: 12 intrinsic (XYZ first) then 12 extrinsic

using EulerAngles = std::array<double, 3>;             // degrees, in the order of the letters
Mat3 euler_to_matrix(const EulerOrder& order, const EulerAngles& deg);

struct EulerSolution {
    EulerAngles angles{0, 0, 0};                       // the principal solution
    bool has_second = false;                           // away from lock: the other triple giving the same matrix
    EulerAngles second{0, 0, 0};
    bool gimbal_lock = false;                          // the middle angle at its lock value
    // At lock: first + lock_sign * third = lock_sum (degrees, wrapped to (-180, 180]); `angles` then has
    // third = 0. Every (a, b, lock_sum - lock_sign * a) ... is the one-parameter family of triples.
    double lock_sign = 1;
    double lock_sum = 0;
};
// Precondition: m a rotation matrix (within a small tolerance). `tol_deg`: how close to the lock value the
// middle angle must be to count as locked.
EulerSolution matrix_to_euler(const Mat3& m, const EulerOrder& order, double tol_deg = 1e-6);

}  // namespace tl
