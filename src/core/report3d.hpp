// report3d.hpp — the JSON of the 3D engine's answers for a 4x4 (what `transformlab classify` / `decompose`
// print for a 4x4, and what the 3D module's bindings return), the same shapes as report2d.hpp one size up:
//
//   transform_report(M) = {"matrix": [[m00,m01,m02,m03],...4 rows],                  rows as printed:
//                          "det": d, "class": "rigid", "preserves": [...],          matrix[0][3] = x translation
//                          "reflection": bool, "invertible": bool, "summary": "...",
//                          "rcond": r, "rank": n}          the scale-free measures of transform3d.hpp §5 (rank 0..4)
//       "det" is null when |det| is beyond double precision; "det_overflows" is then true (the only null).
//   classify_report(M) = transform_report + "is_rigid", "is_similarity", "is_affine", "is_linear", "tol"
//   image_report(M, input) = {"input": [x,y,z,w], "homogeneous": [x',y',z',w'], "at_infinity": bool,
//                             "point": [x,y,z] | null, "direction": [dx,dy,dz] | null}   as in 2D: one of them null
//       Errors: the image (0, 0, 0, 0) (Errc::Singular), an image beyond double precision (Errc::Range).
//   decomposition_report(M) = {"polar": {"R": 3 rows, "S": 3 rows, "reflection": bool, "rotation_deg": a,
//                                        "axis": [x, y, z]},     R's rotation (of -R when R is a reflection)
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
Result<nlohmann::json> image_report(const Mat4& m, Vec4 input);

// ---- the page's API (the 3D module's bindings pass these strings through): JSON text in, JSON text out ----
// A matrix argument is a JSON array of 16 numbers, rows first. Every function returns one JSON object: the
// report above, or error_json() (a key "error") naming the entry that is not a finite number.
namespace api3d {
Result<Mat4> read_matrix4(const std::string& text);           // the 16 numbers -> Mat4 (Errc::Invalid)
std::string classify(const std::string& matrix);             // classify_report
std::string decompose(const std::string& matrix);            // decomposition_report
std::string invert(const std::string& matrix);               // transform_report of the inverse
}  // namespace api3d

}  // namespace tl
