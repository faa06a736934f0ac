// transform3d.cpp — the 3D transform engine on 4x4 homogeneous matrices (transform3d.hpp): the 2D
// engine's numerics (transform2d.cpp) one size up.
//
// Section index
//   1. Types and element access
//   2. Constructors (Rodrigues kept as its three terms)
//   3. Applying to points and directions
//   4. Determinant and inverse (exact rigid / translation / scale cases, scaled elimination otherwise)
//   5. Numerics: one-sided Jacobi singular values, conditioning, what a singular matrix collapses onto
#include "transform3d.hpp"
#include "numbers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "display.hpp"
#include "linalg.hpp"

namespace tl {

namespace {
}  // namespace

// ---- 1. Types and element access -----------------------------------------------------------------
Mat4 from_rows4(const std::array<double, 16>& r) {
    Mat4 m(1.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) set(m, i, j, r[i * 4 + j]);
    return m;
}

std::array<double, 16> to_rows(const Mat4& m) {
    std::array<double, 16> r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i * 4 + j] = at(m, i, j);
    return r;
}

bool all_finite(const Mat4& m) {
    for (double v : to_rows(m))
        if (!std::isfinite(v)) return false;
    return true;
}

double max_abs(const Mat4& m) {
    double s = 0;
    for (double v : to_rows(m)) s = std::max(s, std::fabs(v));
    return s;
}

// ---- 2. Constructors -----------------------------------------------------------------------------
Mat4 identity4() { return Mat4(1.0); }

Mat4 translate3(double tx, double ty, double tz) { return from_rows4({1, 0, 0, tx, 0, 1, 0, ty, 0, 0, 1, tz, 0, 0, 0, 1}); }

Mat4 scale3(double s) { return scale3(s, s, s); }
Mat4 scale3(double sx, double sy, double sz) { return from_rows4({sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, sz, 0, 0, 0, 0, 1}); }

Mat4 rotate_x(Angle a) {
    const double s = sin_deg(a.degrees()), c = cos_deg(a.degrees());
    return from_rows4({1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1});
}

Mat4 rotate_y(Angle a) {
    const double s = sin_deg(a.degrees()), c = cos_deg(a.degrees());
    return from_rows4({c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1});
}

Mat4 rotate_z(Angle a) {
    const double s = sin_deg(a.degrees()), c = cos_deg(a.degrees());
    return from_rows4({c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}

Result<Vec3> unit_axis(Vec3 k) {
    if (!std::isfinite(k.x) || !std::isfinite(k.y) || !std::isfinite(k.z))
        return Result<Vec3>::fail(Errc::Invalid, "the axis has a component that is not a finite number, so it has no direction");
    const double s = std::max({std::fabs(k.x), std::fabs(k.y), std::fabs(k.z)});
    if (s == 0) return Result<Vec3>::fail(Errc::Invalid, "the axis (0, 0, 0) has no direction");
    const Vec3 q = k / s;  // largest component +-1: no overflow or underflow in the length
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    Vec3 u = q / n;
    // an axis along a coordinate axis stays exactly on it (so rotate_axis(a, x) is rotate_x(a))
    for (int i = 0; i < 3; ++i)
        if (u[i] == 0) u[i] = 0.0;
    return u;
}

RodriguesTerms rodrigues_terms(Angle a, Vec3 k) {
    const double s = sin_deg(a.degrees()), c = cos_deg(a.degrees());
    RodriguesTerms t;
    t.cos_term = Mat3(c);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) set(t.axis_term, i, j, (1 - c) * k[i] * k[j]);
    // [k]x = [0 -kz ky; kz 0 -kx; -ky kx 0]
    const double K[9] = {0, -k.z, k.y, k.z, 0, -k.x, -k.y, k.x, 0};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) set(t.cross_term, i, j, s * K[i * 3 + j] == 0 ? 0.0 : s * K[i * 3 + j]);
    return t;
}

Mat3 rodrigues(Angle a, Vec3 k) {
    const double s = sin_deg(a.degrees()), c = cos_deg(a.degrees());
    // the same sum as rodrigues_terms, with the diagonal written k_i^2 + c (1 - k_i^2) so that an axis
    // along x, y or z gives exactly 1 on its own diagonal entry (and Rx/Ry/Rz bit for bit)
    const double K[9] = {0, -k.z, k.y, k.z, 0, -k.x, -k.y, k.x, 0};
    Mat3 r(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double v = i == j ? k[i] * k[i] + c * (1 - k[i] * k[i]) : (1 - c) * k[i] * k[j] + s * K[i * 3 + j];
            set(r, i, j, v == 0 ? 0.0 : v);
        }
    return r;
}

Mat4 rotate_axis(Angle a, Vec3 unit_k) { return from_linear(rodrigues(a, unit_k)); }

Mat4 rotate_axis_about(Angle a, Vec3 unit_k, Vec3 p) {
    // T(p) R T(-p) = [R, p - R p]
    const Mat3 r = rodrigues(a, unit_k);
    const Vec3 t = p - r * p;
    return from_linear(r, Vec3(t.x == 0 ? 0.0 : t.x, t.y == 0 ? 0.0 : t.y, t.z == 0 ? 0.0 : t.z));
}

Mat4 from_linear(const Mat3& l, Vec3 t) {
    Mat4 m(1.0);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) set(m, i, j, at(l, i, j));
        set(m, i, 3, t[i]);
    }
    return m;
}

Mat3 linear_part(const Mat4& m) {
    Mat3 l(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) set(l, i, j, at(m, i, j));
    return l;
}

Vec3 translation_part(const Mat4& m) { return Vec3(at(m, 0, 3), at(m, 1, 3), at(m, 2, 3)); }

Mat4 frame(Vec3 u, Vec3 v, Vec3 w, Vec3 o) {
    return from_rows4({u.x, v.x, w.x, o.x, u.y, v.y, w.y, o.y, u.z, v.z, w.z, o.z, 0, 0, 0, 1});
}

Mat4 rows_uvw(Vec3 u, Vec3 v, Vec3 w) {
    return from_rows4({u.x, u.y, u.z, 0, v.x, v.y, v.z, 0, w.x, w.y, w.z, 0, 0, 0, 0, 1});
}

Mat4 affine3(const std::array<double, 12>& r) {
    std::array<double, 16> a{};
    for (int i = 0; i < 12; ++i) a[i] = r[i];
    a[15] = 1;
    return from_rows4(a);
}

// ---- 3. Applying ---------------------------------------------------------------------------------
Image3 homogenize(Vec4 h, double w_noise) {
    Image3 im;
    im.homogeneous = h;
    if (h.x == 0 && h.y == 0 && h.z == 0 && h.w == 0) {
        im.vanishes = true;
        return im;
    }
    const Vec3 p = h.w == 0 ? Vec3(0.0) : Vec3(h.x / h.w, h.y / h.w, h.z / h.w);
    if (std::fabs(h.w) <= w_noise || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        im.at_infinity = true;
        im.direction = Vec3(h.x, h.y, h.z);
        return im;
    }
    im.point = p;
    return im;
}

Image3 apply(const Mat4& m, Vec4 h) {
    // |w'| at or below the rounding error of the dot product that made it is indistinguishable from 0.
    double noise = 0;
    for (int j = 0; j < 4; ++j) noise += std::fabs(at(m, 3, j) * h[j]);
    return homogenize(m * h, 3 * kEps * noise);
}

Image3 apply_point(const Mat4& m, Vec3 p) { return apply(m, Vec4(p, 1.0)); }

Vec3 apply_direction(const Mat4& m, Vec3 d) { return linear_part(m) * d; }

// ---- 4. Determinant and inverse ------------------------------------------------------------------
double det3(const Mat3& m) {
    const double a = at(m, 0, 0), b = at(m, 0, 1), c = at(m, 0, 2);
    const double d = at(m, 1, 0), e = at(m, 1, 1), f = at(m, 1, 2);
    const double g = at(m, 2, 0), h = at(m, 2, 1), i = at(m, 2, 2);
    const double r = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    return r == 0 ? 0.0 : r;  // never -0
}

double det(const Mat4& m) {
    // Laplace expansion along the bottom row (for an affine matrix that is w * det A, exactly as in the lecture)
    double r = 0;
    for (int j = 0; j < 4; ++j) {
        const double e = at(m, 3, j);
        if (e == 0) continue;
        Mat3 minor(1.0);
        for (int i = 0; i < 3; ++i)
            for (int k = 0, c = 0; k < 4; ++k)
                if (k != j) set(minor, i, c++, at(m, i, k));
        r += ((3 + j) % 2 == 0 ? 1.0 : -1.0) * e * det3(minor);
    }
    return r == 0 ? 0.0 : r;
}

namespace {

Mat4 without_negative_zero(Mat4 r) {
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            if (at(r, k, j) == 0) set(r, k, j, 0.0);
    return r;
}

// X with (A / s) X = I for an n x n block given row-major, by partial-pivoting elimination and one step of
// refinement per column. x[col][row].
template <int N>
std::array<std::array<double, N>, N> scaled_inverse(const std::array<std::array<double, N>, N>& n) {
    std::array<std::array<double, N>, N> x{};
    for (int c = 0; c < N; ++c) {
        std::array<double, N> e{};
        e[c] = 1;
        linalg::solve_refined<N>(n, e, x[c]);
    }
    return x;
}

bool finite_all(std::initializer_list<double> v) {
    for (double d : v)
        if (!std::isfinite(d)) return false;
    return true;
}

// [A t; 0 w]^-1 = [A^-1, -A^-1 t / w; 0, 1/w] (or a multiple when that overflows); the lecture's special
// cases exactly: a rigid map [R^T, -R^T t], a translation T(-t), a scale S(1/s).
Mat4 affine_inverse(const Mat4& m) {
    const Mat3 a = linear_part(m);
    const Vec3 t = translation_part(m);
    const double w = at(m, 3, 3);
    bool diagonal = true, orthonormal = w == 1;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (i != j && at(a, i, j) != 0) diagonal = false;
            double dot = 0;  // (A^T A)_ij
            for (int k = 0; k < 3; ++k) dot += at(a, k, i) * at(a, k, j);
            if (std::fabs(dot - (i == j ? 1.0 : 0.0)) > 4e-16) orthonormal = false;
        }
    Mat3 ia(1.0);  // A^-1 = X / sa (X from A / sa, bounded by the conditioning rule)
    double sa = 1;
    if (diagonal) {
        for (int i = 0; i < 3; ++i) set(ia, i, i, 1.0 / at(a, i, i));
    } else if (orthonormal) {
        ia = glm::transpose(a);
    } else {
        sa = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) sa = std::max(sa, std::fabs(at(a, i, j)));
        std::array<std::array<double, 3>, 3> n{};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) n[i][j] = at(a, i, j) / sa;
        const auto x = scaled_inverse<3>(n);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) set(ia, i, j, x[j][i]);
    }
    // candidates, the exact inverse first, then multiples of it (the same transform): k = 1, w, sa, sa * w
    const Vec3 xt = ia * t;  // X t (or A^-1 t when sa = 1)
    auto make = [&](double lin_div, double t_div, double w_val) {
        Mat4 r(1.0);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) set(r, i, j, at(ia, i, j) / lin_div);
            set(r, i, 3, -xt[i] / t_div);
        }
        set(r, 3, 3, w_val);
        return r;
    };
    if (w == 1 && sa == 1) {
        const Mat4 r = make(1, 1, 1);
        if (all_finite(r)) return r;
    }
    const Mat4 candidates[4] = {make(sa, sa * w, 1 / w), make(sa / w, sa, 1), make(1, w, sa / w), make(1 / w, 1, sa)};
    const double params[4][3] = {{sa, sa * w, 1 / w}, {sa / w, sa, 1}, {1, w, sa / w}, {1 / w, 1, sa}};
    for (int k = 0; k < 4; ++k) {
        bool usable = finite_all({xt.x, xt.y, xt.z});  // a divisor that under- or overflowed would hide the overflow
        for (double p : params[k]) usable = usable && std::isfinite(p) && p != 0;
        if (usable && all_finite(candidates[k])) return candidates[k];
    }
    return Mat4(std::numeric_limits<double>::infinity());  // the caller reports Errc::Range
}

// Gaussian elimination with partial pivoting on M / s, one refinement step, then / s (or s * M^-1).
Mat4 general_inverse(const Mat4& m) {
    const double s = max_abs(m);
    std::array<std::array<double, 4>, 4> n{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) n[i][j] = at(m, i, j) / s;
    const auto x = scaled_inverse<4>(n);
    Mat4 r(1.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) set(r, i, j, x[j][i] / s);
    if (all_finite(r)) return r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) set(r, i, j, x[j][i]);  // s * M^-1: the same transform
    return r;
}

}  // namespace

Result<Mat4> inverse(const Mat4& m, double tol) {
    if (!all_finite(m))
        return Result<Mat4>::fail(Errc::Invalid, "not invertible: the matrix has an entry that is not a finite number");
    const Conditioning c = conditioning(m, tol);
    if (!c.invertible()) {
        const double d = det(m);
        const std::string why = d == 0 || c.rcond == 0 ? "det = 0"
                                : "the matrix is numerically singular (its smallest singular value is " +
                                      display_short(c.rcond) + " of its largest, at or below the tolerance " +
                                      display_short(tol) + ")";
        return Result<Mat4>::fail(Errc::Singular, "not invertible: " + why + "; " + collapse_text(m, tol) +
                                                      ", so it cannot be undone (e.g. a scale by 0)");
    }
    const bool exact_affine = at(m, 3, 0) == 0 && at(m, 3, 1) == 0 && at(m, 3, 2) == 0;
    Mat4 r = exact_affine ? affine_inverse(m) : general_inverse(m);
    if (!all_finite(r) && exact_affine) r = general_inverse(m);
    if (!all_finite(r))
        return Result<Mat4>::fail(Errc::Range, "not invertible in double precision: the inverse overflows (scale the matrix)");
    return without_negative_zero(r);
}

// ---- 5. Numerics -----------------------------------------------------------------------------------
namespace {

// Singular values of the N x N column set (col[j] = column j, already scaled to entries <= 1) by one-sided
// Jacobi, divided by the largest and sorted descending; all 0 for the zero matrix.
template <int N>
std::array<double, N> jacobi_relative(double (&col)[N][N]) {
    for (int sweep = 0; sweep < 60; ++sweep) {
        bool rotated = false;
        for (int p = 0; p < N - 1; ++p)
            for (int q = p + 1; q < N; ++q) {
                double al = 0, be = 0, ga = 0;
                for (int i = 0; i < N; ++i) {
                    al += col[p][i] * col[p][i];
                    be += col[q][i] * col[q][i];
                    ga += col[p][i] * col[q][i];
                }
                if (ga == 0 || std::fabs(ga) <= 1e-17 * std::sqrt(al * be)) continue;
                rotated = true;
                const double zeta = (be - al) / (2 * ga);
                const double t = (zeta >= 0 ? 1.0 : -1.0) / (std::fabs(zeta) + std::sqrt(1 + zeta * zeta));
                const double cs = 1 / std::sqrt(1 + t * t), sn = cs * t;
                for (int i = 0; i < N; ++i) {
                    const double x = col[p][i], y = col[q][i];
                    col[p][i] = cs * x - sn * y;
                    col[q][i] = sn * x + cs * y;
                }
            }
        if (!rotated) break;
    }
    std::array<double, N> sv{};
    for (int j = 0; j < N; ++j) {
        double ss = 0;
        for (int i = 0; i < N; ++i) ss += col[j][i] * col[j][i];
        sv[j] = std::sqrt(ss);
    }
    std::sort(sv.begin(), sv.end(), [](double x, double y) { return x > y; });
    std::array<double, N> out{};
    if (!(sv[0] > 0)) return out;
    out[0] = 1.0;
    for (int j = 1; j < N; ++j) out[j] = std::min(1.0, sv[j] / sv[0]);
    return out;
}

}  // namespace

std::array<double, 4> relative_singular_values(const Mat4& m) {
    const double s = max_abs(m);
    if (!(s > 0) || !std::isfinite(s)) return {0, 0, 0, 0};
    double col[4][4];
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) col[j][i] = at(m, i, j) / s;
    return jacobi_relative<4>(col);
}

std::array<double, 3> relative_singular_values3(const Mat3& m) {
    double s = 0;
    for (double v : to_rows(m)) s = std::max(s, std::fabs(v));
    if (!(s > 0) || !std::isfinite(s)) return {0, 0, 0};
    double col[3][3];
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) col[j][i] = at(m, i, j) / s;
    return jacobi_relative<3>(col);
}

Conditioning conditioning(const Mat4& m, double tol) {
    Conditioning c;
    c.tol = tol;
    const double s = max_abs(m);
    if (!(s > 0) || !std::isfinite(s)) return c;  // zero (or not finite): rank 0, rcond 0
    const double g = at(m, 3, 0) / s, h = at(m, 3, 1) / s, i = at(m, 3, 2) / s, w = at(m, 3, 3) / s;
    c.affine = w != 0 && std::fabs(g) <= tol * std::fabs(w) && std::fabs(h) <= tol * std::fabs(w) &&
               std::fabs(i) <= tol * std::fabs(w);
    if (c.affine) {
        const auto sv = relative_singular_values3(linear_part(m));
        if (sv[0] == 0) { c.rank = 1; return c; }
        c.rcond = sv[2];
        c.rank = 1 + 1 + (sv[1] > tol) + (sv[2] > tol);
        return c;
    }
    const auto sv = relative_singular_values(m);
    c.rcond = sv[3];
    c.rank = 1 + (sv[1] > tol) + (sv[2] > tol) + (sv[3] > tol);
    return c;
}

std::string collapse_text(const Mat4& m, double tol) {
    const int r = conditioning(m, tol).rank;
    if (r >= 4) return "it keeps space three-dimensional (it is invertible)";
    if (r == 3) return "it collapses space onto a plane";
    if (r == 2) return "it collapses space onto a line";
    if (r == 1) return "it collapses space onto a single point";
    return "it is the zero matrix, which sends every point nowhere (w = 0)";
}

}  // namespace tl
