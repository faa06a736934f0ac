// rotation_report.hpp — one rotation in every representation (the `transformlab rotation` JSON and the
// rotate3d figure's panel).
#pragma once
#include <string>

#include "../result.hpp"
#include "../transform3d.hpp"

namespace tl {

// The rotation part of a 4x4 transform, checked: Errc::Invalid naming why it is not a rotation about the
// origin: "it has a translation (1, 0, 0)", "it is not orthonormal: it scales by 2", "det = -1: a
// reflection, not a rotation", "it is projective (bottom row 0 0 1 1)". The matrix is taken up to a
// positive factor (w = 2 with R scaled by 2 is the rotation R).
Result<Mat3> rotation_part(const Mat4& m, double tol = 1e-9);
// {"matrix": 3 rows, "quaternion": [w, x, y, z], "quaternion_order": "wxyz", "axis": [x, y, z],
//  "angle": deg, "rotation_vector": [deg, deg, deg], "euler": {"XYZ": [a, b, c], ... all 24},
//  "gimbal_lock": {"XYZ": {"locked": bool, "sign": ±1, "sum": deg}, ...}, "second": {"XYZ": [...]...}}
// Numbers through format_number (display.hpp's JSON rule).
std::string rotation_json(const Mat3& r);

}  // namespace tl
