// transform3d.hpp — the 3D transform engine on 4x4 homogeneous matrices (GLM, double precision).
//
// Section index
//   1. Types and element access (row, column as printed in the lecture)
//   2. Constructors: T, S, Rx/Ry/Rz, Rodrigues (and its three terms), rotation about an axis through a
//      point, frames F(u, v, w, o) and R_uvw, affine and projective literals
//   3. Applying to points (w = 1) and directions (w = 0), homogenizing
//   4. Inverse and determinant
//   5. Numerics: the scale-free measures (the same rules as transform2d.hpp section 5, one size up)
//
// Conventions: column vectors, p' = M p; right-handed axes; a positive angle turns counter-clockwise
// when the axis points at the viewer (Rz(90) takes x to y, Rx(90) takes y to z, Ry(90) takes z to x).
// Angles are in degrees at every call site through Angle (transform2d.hpp). GLM stores matrices
// column-major (m[col][row]): always use at()/set()/from_rows4() so code reads like the lecture.
#pragma once
#include <array>
#include <string>

#include <glm/glm.hpp>

#include "result.hpp"
#include "transform2d.hpp"

namespace tl {

// ---- 1. Types and element access -------------------------------------------------------------
using Mat4 = glm::dmat4;
using Vec4 = glm::dvec4;
// (Mat3, Vec3 and Angle come from transform2d.hpp; in 3D a Mat3 is a linear map of space.)

inline double at(const Mat4& m, int row, int col) { return m[col][row]; }   // element (row, col), 0-based
inline void set(Mat4& m, int row, int col, double v) { m[col][row] = v; }
Mat4 from_rows4(const std::array<double, 16>& rows);                        // 4 rows of 4, as printed
std::array<double, 16> to_rows(const Mat4& m);                              // inverse of from_rows4
bool all_finite(const Mat4& m);
double max_abs(const Mat4& m);                                              // largest |entry|

// ---- 2. Constructors ---------------------------------------------------------------------------
Mat4 identity4();
Mat4 translate3(double tx, double ty, double tz);
Mat4 scale3(double s);                                                     // uniform
Mat4 scale3(double sx, double sy, double sz);
Mat4 rotate_x(Angle a);                                                    // [1 0 0; 0 c -s; 0 s c]
Mat4 rotate_y(Angle a);                                                    // [c 0 s; 0 1 0; -s 0 c]
Mat4 rotate_z(Angle a);                                                    // [c -s 0; s c 0; 0 0 1]
// The axis k made unit length; Errc::Invalid when k is zero (|k| = 0) or not finite: "the axis (0, 0, 0)
// has no direction".
Result<Vec3> unit_axis(Vec3 k);
// Rodrigues' formula R = cos a I + (1 - cos a) k k^T + sin a [k]x, k a unit vector ([k]x v = k x v), each
// term kept apart for the figure; their sum is rodrigues(a, k).
struct RodriguesTerms {
    Mat3 cos_term{1.0};                                // cos a I
    Mat3 axis_term{0.0};                               // (1 - cos a) k k^T: what stays along k
    Mat3 cross_term{0.0};                              // sin a [k]x: the perpendicular part turned
};
RodriguesTerms rodrigues_terms(Angle a, Vec3 unit_k);
Mat3 rodrigues(Angle a, Vec3 unit_k);                  // the 3x3 rotation (exact at multiples of 30/45 degrees)
Mat4 rotate_axis(Angle a, Vec3 unit_k);                // rodrigues as a 4x4
Mat4 rotate_axis_about(Angle a, Vec3 unit_k, Vec3 p);  // T(p) R(a, k) T(-p): about the axis through p
Mat4 from_linear(const Mat3& l, Vec3 t = Vec3(0.0));   // [L t; 0 0 0 1]
Mat3 linear_part(const Mat4& m);                       // the upper-left 3x3
Vec3 translation_part(const Mat4& m);                  // (m03, m13, m23)
// A frame F(u, v, w, o): its columns are the frame's axes and origin in world coordinates, so F maps
// frame coordinates to world ones (frame-to-world); inverse(F) maps world to frame.
Mat4 frame(Vec3 u, Vec3 v, Vec3 w, Vec3 o);
// R_uvw: the rows are u, v, w (an orthonormal triple): it maps u to x, v to y, w to z (world to frame).
Mat4 rows_uvw(Vec3 u, Vec3 v, Vec3 w);
Mat4 affine3(const std::array<double, 12>& rows);      // [3 rows of 4; 0 0 0 1]

// ---- 3. Applying ---------------------------------------------------------------------------------
struct Image3 {
    bool at_infinity = false;  // w is 0 (or below the rounding error of its computation): a direction
    bool vanishes = false;     // the image is (0, 0, 0, 0)
    Vec3 point{0.0};           // (x, y, z) / w when finite
    Vec3 direction{0.0};       // (x, y, z) when at infinity
    Vec4 homogeneous{0.0};     // the raw (x, y, z, w)
};
Image3 homogenize(Vec4 h, double w_noise = 0);
Image3 apply(const Mat4& m, Vec4 h);                   // any w
Image3 apply_point(const Mat4& m, Vec3 p);             // w = 1
Vec3 apply_direction(const Mat4& m, Vec3 d);           // w = 0: the linear part only (affine M)

// ---- 4. Inverse and determinant -----------------------------------------------------------------
// Refused by the one rule of section 5 (conditioning(m, tol).invertible()): Errc::Singular, the message
// saying why ("not invertible: it collapses space onto a plane"). A rigid map's inverse is taken exactly
// ([R^T, -R^T t]); T(t) -> T(-t); otherwise the affine inverse on the scaled 3x3, or Gaussian elimination
// with partial pivoting (linalg.hpp) on M / max|m_ij| plus one step of refinement. A multiple of the
// inverse when the exact one overflows; Errc::Range when none fits. Never NaN or Inf.
Result<Mat4> inverse(const Mat4& m, double tol = kTol);
double det(const Mat4& m);                             // never -0
double det3(const Mat3& m);                            // of a 3x3 linear map, never -0

// ---- 5. Numerics: scale-free measures -------------------------------------------------------------
// As in 2D, a 4x4 homogeneous matrix is defined up to a non-zero factor:
//   affine     the bottom row (g, h, i, w) has |g|, |h|, |i| <= tol * |w| and w != 0
//   rcond      affine: sigma_min / sigma_max of the linear 3x3; otherwise of the whole 4x4
//   invertible rcond > tol;  rank: singular values above tol * sigma_max (affine: 1 + rank of A)
Conditioning conditioning(const Mat4& m, double tol = kTol);   // rank 0..4; precondition: all_finite(m)
std::array<double, 4> relative_singular_values(const Mat4& m); // 1 >= s1 >= ... >= s4 >= 0 (one-sided Jacobi)
std::array<double, 3> relative_singular_values3(const Mat3& m);
// "it collapses space onto a plane" / "... onto a line" / "... onto a single point" / "it is the zero matrix"
std::string collapse_text(const Mat4& m, double tol = kTol);

}  // namespace tl
