// rotation_report.hpp — one rotation in every representation (the `transformlab rotation` JSON and the
// rotate3d figure's panel).
#pragma once
#include <string>

#include "../result.hpp"
#include "../transform3d.hpp"

namespace tl {

// The rotation part of a 4x4 transform, checked: Errc::Invalid naming why it is not a rotation about the
// origin: "not a rotation about the origin: it has a translation (1, 0, 0)", "not a rotation: it is not
// orthonormal: it scales by 2" (or: its columns' lengths / not perpendicular / det = 0), "not a rotation:
// det = -1: a reflection", "not a rotation: it is projective (bottom row 0 0 1 1)", "not a rotation: an
// entry is not a finite number". The matrix is taken up to its factor w (w = 2 with R scaled by 2 is the
// rotation R). `tol`: how far from orthonormal (singular values within about tol of 1) and from no
// translation (relative to the entries) it may be.
Result<Mat3> rotation_part(const Mat4& m, double tol = 1e-9);
// {"matrix": 3 rows, "quaternion": [w, x, y, z], "quaternion_order": "wxyz", "axis": [x, y, z],
//  "angle": deg, "rotation_vector": [deg, deg, deg], "euler": {"XYZ": [a, b, c], ... all 24},
//  "gimbal_lock": {"XYZ": {"locked": bool, "sign": ±1, "sum": deg}, ...}, "second": {"XYZ": [...]...}}
// "sign" and "sum" mean something only when "locked" (first + sign * third = sum); otherwise 1 and 0.
// "second" holds the orders that are not locked (at the lock the family replaces the second triple).
// Numbers through format_number (display.hpp's JSON rule).
std::string rotation_json(const Mat3& r);

}  // namespace tl
