// transform2d.hpp — the 2D transform engine on 3x3 homogeneous matrices (GLM, double precision).
//
// Section index
//   1. Types and element access (row, column as printed in the lecture)
//   2. Constructors (identity, T, R, S, reflections, shears, affine, projective)
//   3. Applying to points and directions, homogenizing
//   4. Composition and inverse
//   5. Numerics: the one tolerance and the scale-free measures behind invertibility and classes
// and, included at the end so that callers keep one include: classify.hpp (classes and preserved
// properties), decompose.hpp (decompositions of the linear part), solve.hpp (maps from point pairs).
//
// Conventions: column vectors, p' = M p. Positive angles turn counter-clockwise (y up).
// GLM stores matrices column-major (m[col][row]); always use at()/set()/from_rows() so that
// code reads like the lecture: at(M, 0, 2) is the x translation.
#pragma once
#include <cmath>
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "result.hpp"

namespace tl {

// An angle in degrees normalized to (-180, 180] (|d| < 1e-12 reads 0).
double wrap_deg(double d);

// ---- 1. Types and element access -------------------------------------------------------------
using Mat3 = glm::dmat3;
using Mat2 = glm::dmat2;
using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;

inline double at(const Mat3& m, int row, int col) { return m[col][row]; }   // element (row, col), 0-based
inline void set(Mat3& m, int row, int col, double v) { m[col][row] = v; }
Mat3 from_rows(const std::array<double, 9>& rows);                          // a b c / d e f / g h i
std::array<double, 9> to_rows(const Mat3& m);                               // inverse of from_rows
bool all_finite(const Mat3& m);
inline bool finite3(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// An angle with its unit said out loud at the call site: Angle::deg(45), Angle::rad(pi / 4).
struct Angle {
    double radians = 0;
    static Angle deg(double d);
    static Angle rad(double r) { return Angle{r}; }
    double degrees() const;
};
// sin/cos of an angle in degrees; exact at multiples of 30 and 45 degrees (cos 90 = 0, sin 30 = 0.5),
// so R(90) has no 6e-17 entries and native and wasm builds give the same bits there.
double sin_deg(double deg);
double cos_deg(double deg);

// ---- 2. Constructors ---------------------------------------------------------------------------
Mat3 identity();
Mat3 translate(double tx, double ty);
Mat3 rotate(Angle a);                                  // about the origin, counter-clockwise
Mat3 rotate_about(Angle a, Vec2 c);                    // T(c) R(a) T(-c)
Mat3 scale(double s);                                  // uniform
Mat3 scale(double sx, double sy);
Mat3 scale_about(double sx, double sy, Vec2 c);        // T(c) S(sx,sy) T(-c)
Mat3 reflect_x();                                      // across the x axis: (x, y) -> (x, -y)
Mat3 reflect_y();                                      // across the y axis: (x, y) -> (-x, y)
Mat3 reflect_line(Angle a);                            // across the line through the origin at angle a
Mat3 shear_x(double k);                                // x' = x + k y
Mat3 shear_y(double k);                                // y' = y + k x
Mat3 shear(double shx, double shy);                    // [1 shx 0; shy 1 0; 0 0 1]
Mat3 affine(double a, double b, double c, double d, double e, double f);  // [a b c; d e f; 0 0 1]
Mat3 projective(const std::array<double, 9>& rows);   // any 3x3, rows as printed

// ---- 3. Applying ---------------------------------------------------------------------------------
// The result of mapping a homogeneous vector back to the plane.
struct Image {
    bool at_infinity = false;  // w is 0 (or below the rounding error of its own computation): a direction
    bool vanishes = false;     // the image is (0, 0, 0): a singular matrix sends the input nowhere
    Vec2 point{0.0};           // x/w, y/w when finite
    Vec2 direction{0.0};       // (x, y) when at infinity
    Vec3 homogeneous{0.0};     // the raw (x, y, w)
};
// w counts as 0 when |w| <= w_noise (apply() passes the rounding-error bound of the w it computed), or when
// x/w or y/w overflows.
Image homogenize(Vec3 h, double w_noise = 0);
Image apply_point(const Mat3& m, Vec2 p);              // w = 1
Vec2 apply_direction(const Mat3& m, Vec2 d);           // w = 0: linear part only (affine M)
Image apply(const Mat3& m, Vec3 h);                    // any w

// ---- 4. Composition and inverse --------------------------------------------------------------------
// then_(first) : "first `first`, then `then`" = then * first.
Mat3 compose(const Mat3& first, const Mat3& then);
// Inverse, refused by the one rule of section 5 (conditioning(m, tol).invertible()): error code
// Errc::Singular with a message saying why ("not invertible: det = 0; it collapses the whole plane onto a
// single point, ..."). Special cases named in the lecture are taken exactly (a rotation's inverse is its
// transpose; T(t) -> T(-t); S(s) -> S(1/s)); otherwise the affine inverse is [A^-1, -A^-1 t / w; 0, 1/w] on the
// scaled 2x2, and a projective one Gaussian elimination with partial pivoting on M / max|m_ij| plus one
// step of iterative refinement (|M M^-1 - I| about 1e-16 times the condition number). When the exact
// inverse overflows, a non-zero multiple of it (the same transform) is returned; when no multiple fits in
// double precision: Errc::Range. Never NaN or Inf.
Result<Mat3> inverse(const Mat3& m, double tol = 1e-9);
double det(const Mat3& m);                             // never -0; may overflow to inf (display says so)

// ---- 5. Numerics: one tolerance, scale-free measures ---------------------------------------------------
// A homogeneous matrix is defined up to a non-zero factor, so every decision below is unchanged when M is
// multiplied by any k != 0 (and none of them depends on how far a translation moves the plane):
//   affine     the bottom row (g, h, w) has |g|, |h| <= tol * |w| and w != 0
//   rcond      affine: sigma_min / sigma_max of the linear part A (a translation never makes a map singular);
//              otherwise: sigma_min / sigma_max of the whole 3x3 (its reciprocal condition number)
//   invertible rcond > tol  (the one refusal rule for inverse(), classify() and solve's results)
//   rank       the number of singular values of the 3x3 above tol * sigma_max (affine: 1 + rank of A)
// tol is the one documented tolerance (kTol = 1e-9 by default; `transformlab classify --tol` sets it).
constexpr double kTol = 1e-9;
struct Conditioning {
    bool affine = false;
    double rcond = 0;                                  // in [0, 1]
    int rank = 0;                                      // 0..3
    double tol = kTol;
    bool invertible() const { return rcond > tol; }
};
Conditioning conditioning(const Mat3& m, double tol = kTol);   // precondition: all_finite(m)
// Singular values of the 3x3 divided by the largest one (1 >= s1 >= s2 >= 0; all 0 for the zero matrix),
// by one-sided Jacobi on M / max|m_ij| (no overflow, small ones accurate to about 1e-16 of the largest).
std::array<double, 3> relative_singular_values(const Mat3& m);
double max_abs(const Mat3& m);                         // largest |entry|
Mat3 without_negative_zero(Mat3 m);                    // every -0 entry as +0 (for printing and JSON)
// What a singular matrix does to the plane: "it collapses the whole plane onto a line", "... onto a single
// point", or "it is the zero matrix, ...".
std::string collapse_text(const Mat3& m, double tol = kTol);

}  // namespace tl

#include "classify.hpp"
#include "decompose.hpp"
#include "solve.hpp"
