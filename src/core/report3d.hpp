// report3d.hpp — the JSON of the 3D engine's answers for a 4x4 (what `transformlab classify` / `decompose`
// print for a 4x4, and what the 3D module's bindings return), the same shapes as report2d.hpp one size up:
//
//   transform_report(M) = {"matrix": [[m00,m01,m02,m03],...4 rows],                  rows as printed:
//                          "det": d, "class": "rigid", "preserves": [...],          matrix[0][3] = x translation
//                          "reflection": bool, "invertible": bool, "summary": "...",
//                          "rcond": r, "rank": n}          the scale-free measures of transform3d.hpp §5 (rank 0..4)
//       "det" is null when |det| is beyond double precision; "det_overflows" is then true (the only null).
//   classify_report(M) = transform_report + "is_rigid", "is_similarity", "is_affine", "is_linear", "tol"
//   decomposition_report(M) = {"polar": {"R": 3 rows, "S": 3 rows, "reflection": bool},
//                              "scale_factors": [s1, s2, s3], "svd": {"U": 3 rows, "V": 3 rows},
//                              "translation": [x, y, z]}  or the error of decompose()
// Numbers are doubles; -0 is written as 0; no NaN or infinity is ever written.
#pragma once
#include <nlohmann/json.hpp>

#include "classify3d.hpp"
#include "decompose3d.hpp"
#include "report2d.hpp"
#include "transform3d.hpp"

namespace tl {

nlohmann::json matrix_rows_json(const Mat4& m);               // [[row 0], ..., [row 3]]
nlohmann::json matrix3_rows_json(const Mat3& m);              // a 3x3 linear map of space: 3 rows of 3
nlohmann::json transform_report(const Mat4& m, double tol = kTol);
nlohmann::json classify_report(const Mat4& m, double tol = kTol);
Result<nlohmann::json> decomposition_report(const Mat4& m);

}  // namespace tl
