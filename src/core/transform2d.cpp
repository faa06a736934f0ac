// transform2d.cpp — the 2D transform engine's base: types, constructors, applying, inverse and the
// scale-free measures (transform2d.hpp). Classes: classify.cpp; decompositions: decompose.cpp; solving
// from point pairs: solve.cpp.
//
// Section index
//   1. Types and element access, exact sin/cos in degrees
//   2. Constructors
//   3. Applying to points and directions
//   4. Composition, determinant, inverse
//   5. Numerics: singular values, conditioning, what a singular matrix collapses onto
#include "transform2d.hpp"
#include "numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "display.hpp"
#include "linalg.hpp"

namespace tl {

// Angle in degrees normalized to (-180, 180].
double wrap_deg(double d) {
    d = std::fmod(d, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d <= -180.0) d += 360.0;
    if (std::fabs(d) < 1e-12) d = 0;
    return d;
}

// ---- 1. Types and element access -----------------------------------------------------------------
Mat3 from_rows(const std::array<double, 9>& r) {
    Mat3 m(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) set(m, i, j, r[i * 3 + j]);
    return m;
}

std::array<double, 9> to_rows(const Mat3& m) {
    std::array<double, 9> r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i * 3 + j] = at(m, i, j);
    return r;
}

bool all_finite(const Mat3& m) {
    for (double v : to_rows(m))
        if (!std::isfinite(v)) return false;
    return true;
}

Angle Angle::deg(double d) { return Angle{d * (kPi / 180.0)}; }
double Angle::degrees() const { return radians * (180.0 / kPi); }

namespace {
// sin and cos of an angle in degrees, exact at multiples of 30 and 45 (within 1e-9 degrees).
void sincos_deg(double deg, double& s, double& c) {
    double r = std::fmod(deg, 360.0);
    if (r < 0) r += 360.0;
    double k15 = std::round(r / 15.0);
    if (std::fabs(r - k15 * 15.0) <= 1e-9 && (static_cast<long>(k15) % 2 == 0 || static_cast<long>(k15) % 3 == 0)) {
        // multiples of 30 (k even) and of 45 (k multiple of 3)
        static const double h = 0.5, r3 = std::sqrt(3.0) / 2.0, r2 = std::sqrt(0.5);
        static const double table_s[24] = {0, 0, h, r2, r3, 0, 1, 0, r3, r2, h, 0,
                                           0, 0, -h, -r2, -r3, 0, -1, 0, -r3, -r2, -h, 0};
        int k = static_cast<int>(k15) % 24;
        s = table_s[k];
        c = table_s[(k + 6) % 24];  // cos x = sin(x + 90)
        return;
    }
    double rad = deg * (kPi / 180.0);
    s = std::sin(rad);
    c = std::cos(rad);
}
}  // namespace

double sin_deg(double deg) { double s, c; sincos_deg(deg, s, c); return s; }
double cos_deg(double deg) { double s, c; sincos_deg(deg, s, c); return c; }

// ---- 2. Constructors -----------------------------------------------------------------------------
Mat3 identity() { return Mat3(1.0); }

Mat3 translate(double tx, double ty) { return from_rows({1, 0, tx, 0, 1, ty, 0, 0, 1}); }

Mat3 rotate(Angle a) {
    double s, c;
    sincos_deg(a.degrees(), s, c);
    return from_rows({c, -s, 0, s, c, 0, 0, 0, 1});
}

Mat3 rotate_about(Angle a, Vec2 p) { return translate(p.x, p.y) * rotate(a) * translate(-p.x, -p.y); }

Mat3 scale(double s) { return scale(s, s); }
Mat3 scale(double sx, double sy) { return from_rows({sx, 0, 0, 0, sy, 0, 0, 0, 1}); }
Mat3 scale_about(double sx, double sy, Vec2 p) { return translate(p.x, p.y) * scale(sx, sy) * translate(-p.x, -p.y); }

Mat3 reflect_x() { return from_rows({1, 0, 0, 0, -1, 0, 0, 0, 1}); }
Mat3 reflect_y() { return from_rows({-1, 0, 0, 0, 1, 0, 0, 0, 1}); }

Mat3 reflect_line(Angle a) {
    double s, c;
    sincos_deg(2.0 * a.degrees(), s, c);  // [cos 2a, sin 2a; sin 2a, -cos 2a]
    return from_rows({c, s, 0, s, -c, 0, 0, 0, 1});
}

Mat3 shear_x(double k) { return from_rows({1, k, 0, 0, 1, 0, 0, 0, 1}); }
Mat3 shear_y(double k) { return from_rows({1, 0, 0, k, 1, 0, 0, 0, 1}); }
Mat3 shear(double shx, double shy) { return from_rows({1, shx, 0, shy, 1, 0, 0, 0, 1}); }
Mat3 affine(double a, double b, double c, double d, double e, double f) { return from_rows({a, b, c, d, e, f, 0, 0, 1}); }
Mat3 projective(const std::array<double, 9>& rows) { return from_rows(rows); }

// ---- 3. Applying ---------------------------------------------------------------------------------
Image homogenize(Vec3 h, double w_noise) {
    Image im;
    im.homogeneous = h;
    if (h.x == 0 && h.y == 0 && h.z == 0) {
        im.vanishes = true;
        return im;
    }
    const double x = h.z == 0 ? 0.0 : h.x / h.z, y = h.z == 0 ? 0.0 : h.y / h.z;
    if (std::fabs(h.z) <= w_noise || !std::isfinite(x) || !std::isfinite(y)) {
        im.at_infinity = true;
        im.direction = Vec2(h.x, h.y);
        return im;
    }
    im.point = Vec2(x, y);
    return im;
}

Image apply(const Mat3& m, Vec3 h) {
    // |w'| at or below the rounding error of the dot product that made it is indistinguishable from 0.
    const double noise = 2 * kEps * (std::fabs(at(m, 2, 0) * h.x) + std::fabs(at(m, 2, 1) * h.y) + std::fabs(at(m, 2, 2) * h.z));
    Vec3 r = m * h;
    return homogenize(r, noise);
}
Image apply_point(const Mat3& m, Vec2 p) { return apply(m, Vec3(p, 1.0)); }

Vec2 apply_direction(const Mat3& m, Vec2 d) {
    return Vec2(at(m, 0, 0) * d.x + at(m, 0, 1) * d.y, at(m, 1, 0) * d.x + at(m, 1, 1) * d.y);
}

// ---- 4. Composition and inverse ------------------------------------------------------------------
Mat3 compose(const Mat3& first, const Mat3& then) { return then * first; }

double det(const Mat3& m) {
    const double a = at(m, 0, 0), b = at(m, 0, 1), c = at(m, 0, 2);
    const double d = at(m, 1, 0), e = at(m, 1, 1), f = at(m, 1, 2);
    const double g = at(m, 2, 0), h = at(m, 2, 1), i = at(m, 2, 2);
    const double r = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    return r == 0 ? 0.0 : r;  // never -0
}

namespace {


// [A t; 0 w]^-1 = [A^-1, -A^-1 t / w; 0, 1/w] (or w times that when 1/w overflows), A^-1 from the 2x2 scaled
// to its largest entry; the lecture's special cases exactly.
Mat3 affine_inverse(const Mat3& m) {
    const double a = at(m, 0, 0), b = at(m, 0, 1), c = at(m, 0, 2);
    const double d = at(m, 1, 0), e = at(m, 1, 1), f = at(m, 1, 2);
    const double w = at(m, 2, 2);
    double ia, ib, id, ie;
    const bool diagonal = b == 0 && d == 0;
    const bool orthonormal = w == 1 && std::fabs(a * a + d * d - 1) <= 4e-16 && std::fabs(b * b + e * e - 1) <= 4e-16 &&
                             std::fabs(a * b + d * e) <= 4e-16 && std::fabs(a * e - b * d - 1) <= 4e-16;
    if (diagonal) {                    // scale (or identity / translation): S(s) -> S(1/s)
        ia = 1.0 / a; ib = 0; id = 0; ie = 1.0 / e;
    } else if (orthonormal) {          // rotation: the inverse is the transpose
        ia = a; ib = d; id = b; ie = e;
    } else {
        const double s = std::max({std::fabs(a), std::fabs(b), std::fabs(d), std::fabs(e)});
        const double a_ = a / s, b_ = b / s, d_ = d / s, e_ = e / s;
        const double d2 = a_ * e_ - b_ * d_;
        ia = e_ / d2 / s; ib = -b_ / d2 / s; id = -d_ / d2 / s; ie = a_ / d2 / s;
    }
    const double tx = -(ia * c + ib * f), ty = -(id * c + ie * f);
    if (w == 1) return from_rows({ia, ib, tx, id, ie, ty, 0, 0, 1});
    Mat3 r = from_rows({ia, ib, tx / w, id, ie, ty / w, 0, 0, 1 / w});
    if (all_finite(r)) return r;
    return from_rows({ia * w, ib * w, tx, id * w, ie * w, ty, 0, 0, 1});  // w * M^-1: the same transform
}

// Gaussian elimination with partial pivoting on M / s, one refinement step, then / s.
Mat3 general_inverse(const Mat3& m) {
    const double s = max_abs(m);
    std::array<std::array<double, 3>, 3> n{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) n[i][j] = at(m, i, j) / s;
    const linalg::Lu<3> lu(n);
    std::array<std::array<double, 3>, 3> x{};  // x[col] = column of N^-1
    for (int c = 0; c < 3; ++c) {
        std::array<double, 3> e{0, 0, 0};
        e[c] = 1;
        x[c] = lu.solve(e);
        std::array<double, 3> r{};
        for (int i = 0; i < 3; ++i) {
            double v = e[i];
            for (int j = 0; j < 3; ++j) v -= n[i][j] * x[c][j];
            r[i] = v;
        }
        const auto dx = lu.solve(r);
        for (int i = 0; i < 3; ++i) x[c][i] += dx[i];
    }
    Mat3 r(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) set(r, i, j, x[j][i] / s);
    if (all_finite(r)) return r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) set(r, i, j, x[j][i]);  // s * M^-1: the same transform
    return r;
}

}  // namespace

Result<Mat3> inverse(const Mat3& m, double tol) {
    if (!all_finite(m))
        return Result<Mat3>::fail(Errc::Invalid, "not invertible: the matrix has an entry that is not a finite number");
    const Conditioning c = conditioning(m, tol);
    if (!c.invertible()) {
        const double d = det(m);
        const std::string why = d == 0 || c.rcond == 0 ? "det = 0"
                                : "the matrix is numerically singular (its smallest singular value is " +
                                      display_short(c.rcond) + " of its largest, at or below the tolerance " +
                                      display_short(tol) + ")";
        return Result<Mat3>::fail(Errc::Singular, "not invertible: " + why + "; " + collapse_text(m, tol) +
                                                      ", so it cannot be undone (e.g. a scale by 0)");
    }
    const bool exact_affine = at(m, 2, 0) == 0 && at(m, 2, 1) == 0;
    const Mat3 r = exact_affine ? affine_inverse(m) : general_inverse(m);
    if (!all_finite(r))
        return Result<Mat3>::fail(Errc::Range, "not invertible in double precision: the inverse overflows (scale the matrix)");
    return without_negative_zero(r);
}

// ---- 5. Numerics -----------------------------------------------------------------------------------
double max_abs(const Mat3& m) {
    double s = 0;
    for (double v : to_rows(m)) s = std::max(s, std::fabs(v));
    return s;
}

std::array<double, 3> relative_singular_values(const Mat3& m) {
    const double s = max_abs(m);
    if (!(s > 0) || !std::isfinite(s)) return {0, 0, 0};
    double col[3][3];  // col[j] = column j of M / s
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) col[j][i] = at(m, i, j) / s;
    for (int sweep = 0; sweep < 40; ++sweep) {
        bool rotated = false;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                double al = 0, be = 0, ga = 0;
                for (int i = 0; i < 3; ++i) {
                    al += col[p][i] * col[p][i];
                    be += col[q][i] * col[q][i];
                    ga += col[p][i] * col[q][i];
                }
                if (ga == 0 || std::fabs(ga) <= 1e-17 * std::sqrt(al * be)) continue;
                rotated = true;
                const double zeta = (be - al) / (2 * ga);
                const double t = (zeta >= 0 ? 1.0 : -1.0) / (std::fabs(zeta) + std::sqrt(1 + zeta * zeta));
                const double cs = 1 / std::sqrt(1 + t * t), sn = cs * t;
                for (int i = 0; i < 3; ++i) {
                    const double x = col[p][i], y = col[q][i];
                    col[p][i] = cs * x - sn * y;
                    col[q][i] = sn * x + cs * y;
                }
            }
        if (!rotated) break;
    }
    std::array<double, 3> sv{};
    for (int j = 0; j < 3; ++j) sv[j] = std::sqrt(col[j][0] * col[j][0] + col[j][1] * col[j][1] + col[j][2] * col[j][2]);
    std::sort(sv.begin(), sv.end(), [](double x, double y) { return x > y; });
    if (sv[0] == 0) return {0, 0, 0};
    return {1.0, sv[1] / sv[0], sv[2] / sv[0]};
}

Conditioning conditioning(const Mat3& m, double tol) {
    Conditioning c;
    c.tol = tol;
    const double s = max_abs(m);
    if (!(s > 0) || !std::isfinite(s)) return c;  // zero (or not finite): rank 0, rcond 0
    const double g = at(m, 2, 0) / s, h = at(m, 2, 1) / s, w = at(m, 2, 2) / s;
    c.affine = w != 0 && std::fabs(g) <= tol * std::fabs(w) && std::fabs(h) <= tol * std::fabs(w);
    if (c.affine) {
        // sigma_min / sigma_max of A, scaled to its largest entry: sigma1 = q + r, sigma2 = |det| / sigma1.
        const double sa = std::max({std::fabs(at(m, 0, 0)), std::fabs(at(m, 0, 1)), std::fabs(at(m, 1, 0)), std::fabs(at(m, 1, 1))});
        if (sa == 0) { c.rank = 1; return c; }
        const double a = at(m, 0, 0) / sa, b = at(m, 0, 1) / sa, d = at(m, 1, 0) / sa, e = at(m, 1, 1) / sa;
        const double E = (a + e) / 2, F = (a - e) / 2, G = (d + b) / 2, H = (d - b) / 2;
        const double s1 = std::sqrt(E * E + H * H) + std::sqrt(F * F + G * G);
        const double s2 = std::fabs(a * e - b * d) / s1;
        c.rcond = std::min(1.0, s2 / s1);
        c.rank = c.rcond > tol ? 3 : 2;
        return c;
    }
    const auto sv = relative_singular_values(m);
    c.rcond = sv[2];
    c.rank = 1 + (sv[1] > tol) + (sv[2] > tol);
    return c;
}

std::string collapse_text(const Mat3& m, double tol) {
    const int r = conditioning(m, tol).rank;
    if (r >= 2) return "it collapses the whole plane onto a line";
    if (r == 1) return "it collapses the whole plane onto a single point";
    return "it is the zero matrix, which sends every point nowhere (w = 0)";
}

Mat3 without_negative_zero(Mat3 r) {
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            if (at(r, k, j) == 0) set(r, k, j, 0.0);
    return r;
}

}  // namespace tl
