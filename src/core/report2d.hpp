// report2d.hpp — the JSON of the 2D engine's answers: ONE shape per answer, printed by the native tool
// (`transformlab eval/invert/apply/classify/decompose/solve --json`) and returned, as a JSON string, by
// the wasm bindings (src/web/bindings_core.cpp, read on the page by web/js/core.js), so both say the same.
//
//   transform_report(M) = {"matrix": [[m00,m01,m02],[m10,m11,m12],[m20,m21,m22]],   rows as printed:
//                          "det": d, "class": "rigid", "preserves": [...],          matrix[0][2] = x translation
//                          "reflection": bool, "invertible": bool, "summary": "...",
//                          "rcond": r, "rank": n}         the scale-free measures of transform2d.hpp §5 (rank 0..3)
//       "det" is null when |det| is beyond double precision (above about 1.8e308); "det_overflows" is then true.
//       This is the only null in a transform report.
//   classify_report(M) = transform_report + "is_rigid", "is_similarity", "is_affine", "is_linear", "tol"
//   image_report(M, input) = {"input": [x,y,w], "homogeneous": [x',y',w'], "at_infinity": bool,
//                             "point": [u,v] | null, "direction": [dx,dy] | null}
//       exactly one of "point" / "direction" is null (documented nulls: the other one is absent in meaning).
//       Errors: the image (0, 0, 0) (Errc::Singular), an image beyond double precision (Errc::Range).
//   decomposition_report(M) = {"polar": {...}, "svd": {...}, "eigen": {...}, "rotation_shear": {...},
//                              "translation": [x, y]}  or the error of decompose()
//   solve_report(pairs) = transform_report + "kind": "affine" | "projective", "pairs": [{"from", "to"}...]
//   error_json(e) = {"error": message, "code": "singular" | ..., "column": n (-1 when none)}
// Numbers are doubles (nlohmann prints them so they read back bit-exactly); -0 is written as 0; no NaN or
// infinity is ever written (nlohmann would print null).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "display.hpp"
#include "transform2d.hpp"

namespace tl {

double no_negative_zero(double v);                            // -0 -> 0, everything else unchanged
nlohmann::json matrix_rows_json(const Mat3& m);               // [[row 0], [row 1], [row 2]]
nlohmann::json transform_report(const Mat3& m, double tol = kTol);
nlohmann::json classify_report(const Mat3& m, double tol = kTol);
Result<nlohmann::json> image_report(const Mat3& m, Vec3 input);
Result<nlohmann::json> decomposition_report(const Mat3& m);
// solve_affine (3 pairs) or solve_projective (4 pairs); Errc::Invalid for any other count
Result<Mat3> solve_pairs(const std::vector<PointPair>& pairs, double tol = kTol);
nlohmann::json solve_report(const std::vector<PointPair>& pairs, const Mat3& solved);
nlohmann::json error_json(const Error& e);
// error_json plus the input field at fault ("field") and, when index >= 0, which of its entries ("index")
nlohmann::json field_error_json(Errc code, const std::string& field, const std::string& message, int index = -1);

// det for people: the number, or words when it is beyond double precision ("too large for double precision
// (above 1.8e308)"), or when it underflows to 0 for an invertible matrix.
std::string det_text(const Mat3& m);

// ---- the page's API: JSON text in, JSON text out (src/web/bindings_core.cpp passes these strings through) ----
// A matrix argument is a JSON array of 9 numbers, rows first; a pairs argument [[x, y, u, v], ...].
// Every function returns one JSON object: the report above, or error_json() (a key "error").
namespace api2d {
std::string eval_transform(const std::string& text);         // {"matrix", "expression"}
std::string eval_number(const std::string& text);            // {"value"}
std::string det(const std::string& matrix);                  // {"det"} (null when it overflows, see above)
std::string compose(const std::string& first, const std::string& then);   // {"matrix"}: first `first`, then `then`
std::string invert(const std::string& matrix);               // transform_report of the inverse
std::string apply(const std::string& matrix, double x, double y, double w);  // image_report
std::string classify(const std::string& matrix);             // classify_report
std::string decompose(const std::string& matrix);            // decomposition_report
std::string solve(const std::string& pairs);                 // solve_report (3 or 4 pairs)
}  // namespace api2d

}  // namespace tl
