// transform2d.cpp — the 2D transform engine; see transform2d.hpp for the API and conventions.
//
// Section index
//   0. Helpers (short number text for messages, scale of a matrix, rank)
//   1. Types and element access, exact sin/cos in degrees
//   2. Constructors
//   3. Applying to points and directions
//   4. Composition, determinant, inverse
//   5. Classification (kinds, preserved properties, one-sentence summary)
//   6. Decompositions of the linear part (polar, SVD, eigen, rotation x upper-triangular)
//   7. Solving from point pairs (affine from 3, projective from 4)
#include "transform2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "expr.hpp"

namespace tl {

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- 0. Helpers ----------------------------------------------------------------------------------

// A short, human number for messages and summaries: 6 significant digits, no "-0", '.' as decimal point.
std::string short_num(double v) {
    if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "infinity" : "-infinity");
    if (std::fabs(v) < 5e-13) v = 0;  // rounding noise such as 1e-17 reads as 0 in a sentence
    const std::string s = g_format(v + 0.0, 6);  // '.' in any locale, "1e+06" -> "1e6" (expr.hpp)
    return s == "-0" ? "0" : s;
}

std::string point_text(double x, double y) { return "(" + short_num(x) + ", " + short_num(y) + ")"; }

double max_abs(const Mat3& m) {
    double s = 0;
    for (double v : to_rows(m)) s = std::max(s, std::fabs(v));
    return s;
}

// Rank of a 3x3 with a tolerance relative to its largest entry (0..3).
int rank3(const Mat3& m, double tol) {
    double s = max_abs(m);
    if (s == 0) return 0;
    Mat3 n = m * (1.0 / s);
    if (std::fabs(det(n)) > tol) return 3;
    for (int r0 = 0; r0 < 3; ++r0)
        for (int r1 = r0 + 1; r1 < 3; ++r1)
            for (int c0 = 0; c0 < 3; ++c0)
                for (int c1 = c0 + 1; c1 < 3; ++c1) {
                    double minor = at(n, r0, c0) * at(n, r1, c1) - at(n, r0, c1) * at(n, r1, c0);
                    if (std::fabs(minor) > tol) return 2;
                }
    return 1;
}

// Angle in degrees normalized to (-180, 180].
double wrap_deg(double d) {
    d = std::fmod(d, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d <= -180.0) d += 360.0;
    if (std::fabs(d) < 1e-12) d = 0;
    return d;
}

double atan2_deg(double y, double x) { return wrap_deg(std::atan2(y, x) * (180.0 / kPi)); }

// True when the bottom row is (0, 0, w) with w != 0 (relative to the matrix's scale).
bool is_affine_form(const Mat3& m, double tol) {
    double s = max_abs(m);
    if (s == 0) return false;
    return std::fabs(at(m, 2, 0)) <= tol * s && std::fabs(at(m, 2, 1)) <= tol * s && std::fabs(at(m, 2, 2)) > tol * s;
}

// m scaled so that m22 = 1 when m22 is not (nearly) zero; else m unchanged.
Mat3 normalized_w(const Mat3& m) {
    double s = max_abs(m);
    double w = at(m, 2, 2);
    if (s == 0 || std::fabs(w) <= 1e-12 * s) return m;
    Mat3 r = m * (1.0 / w);
    set(r, 2, 2, 1.0);
    return r;
}

// "onto a line" / "onto a single point" for a singular matrix.
std::string collapse_text(const Mat3& m) {
    int r = rank3(m, 1e-9);
    if (r >= 2) return "it collapses the whole plane onto a line";
    if (r == 1) return "it collapses the whole plane onto a single point";
    return "it is the zero matrix, which sends every point nowhere (w = 0)";
}

}  // namespace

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
Image homogenize(Vec3 h, double tol) {
    Image im;
    im.homogeneous = h;
    double x = h.x / (h.z == 0 ? 1.0 : h.z), y = h.y / (h.z == 0 ? 1.0 : h.z);
    if (std::fabs(h.z) <= tol || !std::isfinite(x) || !std::isfinite(y)) {
        im.at_infinity = true;
        im.direction = Vec2(h.x, h.y);
        return im;
    }
    im.point = Vec2(x, y);
    return im;
}

Image apply(const Mat3& m, Vec3 h) { return homogenize(m * h); }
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

Result<Mat3> inverse(const Mat3& m, double tol) {
    if (!all_finite(m)) return Result<Mat3>::fail("not invertible: the matrix has an entry that is not a finite number");
    const double s = max_abs(m);
    const double d = det(m);
    // |det| relative to the matrix's own scale, so that k*M (the same homogeneous transform) behaves like M.
    if (s == 0 || std::fabs(d) <= tol * s * s * s) {
        std::string why = d == 0 ? "det = 0" : "det = " + short_num(d) + " (numerically 0)";
        return Result<Mat3>::fail("not invertible: " + why + "; " + collapse_text(m) +
                                  ", so it cannot be undone (e.g. a scale by 0)");
    }
    const double a = at(m, 0, 0), b = at(m, 0, 1), c = at(m, 0, 2);
    const double dd = at(m, 1, 0), e = at(m, 1, 1), f = at(m, 1, 2);
    const double g = at(m, 2, 0), h = at(m, 2, 1), i = at(m, 2, 2);
    Mat3 r(1.0);
    if (g == 0 && h == 0 && i == 1) {
        // Affine: [A t; 0 1]^-1 = [A^-1, -A^-1 t; 0 1], with the lecture's special cases exact.
        double ia, ib, id, ie;
        const bool diagonal = b == 0 && dd == 0;
        const bool orthonormal = std::fabs(a * a + dd * dd - 1) <= 4e-16 && std::fabs(b * b + e * e - 1) <= 4e-16 &&
                                 std::fabs(a * b + dd * e) <= 4e-16 && std::fabs(a * e - b * dd - 1) <= 4e-16;
        if (diagonal) {                    // scale (or identity / translation): S(s) -> S(1/s)
            ia = 1.0 / a; ib = 0; id = 0; ie = 1.0 / e;
        } else if (orthonormal) {          // rotation: the inverse is the transpose
            ia = a; ib = dd; id = b; ie = e;
        } else {
            const double d2 = a * e - b * dd;
            ia = e / d2; ib = -b / d2; id = -dd / d2; ie = a / d2;
        }
        r = from_rows({ia, ib, -(ia * c + ib * f), id, ie, -(id * c + ie * f), 0, 0, 1});
    } else {
        // General 3x3: adjugate / det.
        r = from_rows({(e * i - f * h) / d, -(b * i - c * h) / d, (b * f - c * e) / d,
                       -(dd * i - f * g) / d, (a * i - c * g) / d, -(a * f - c * dd) / d,
                       (dd * h - e * g) / d, -(a * h - b * g) / d, (a * e - b * dd) / d});
    }
    if (!all_finite(r)) return Result<Mat3>::fail("not invertible in double precision: the inverse overflows");
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            if (at(r, k, j) == 0) set(r, k, j, 0.0);  // no -0 entries
    return r;
}

// ---- 5. Classification ---------------------------------------------------------------------------
std::string kind_name(Kind k) {
    switch (k) {
        case Kind::Identity: return "identity";
        case Kind::Rigid: return "rigid";
        case Kind::Similarity: return "similarity";
        case Kind::Linear: return "linear";
        case Kind::Affine: return "affine";
        case Kind::Projective: return "projective";
        case Kind::Degenerate: return "degenerate";
    }
    return "projective";
}

Classification classify(const Mat3& m_in, double tol) {
    Classification c;
    if (!all_finite(m_in)) {
        c.kind = Kind::Degenerate;
        c.invertible = false;
        c.summary = "Not a transform: the matrix has an entry that is not a finite number.";
        return c;
    }
    const bool affine_form = is_affine_form(m_in, tol);
    const Mat3 m = normalized_w(m_in);  // homogeneous: k*M is the same transform as M
    const double a = at(m, 0, 0), b = at(m, 0, 1), tx = at(m, 0, 2);
    const double d = at(m, 1, 0), e = at(m, 1, 1), ty = at(m, 1, 2);
    const double detA = a * e - b * d;

    c.invertible = inverse(m_in).ok();
    if (!c.invertible) {
        c.kind = Kind::Degenerate;
        c.is_affine = false;
        c.summary = "Not invertible (det = 0): " + collapse_text(m_in) + ", so it cannot be undone.";
        return c;
    }
    const bool no_translation = std::fabs(tx) <= tol && std::fabs(ty) <= tol;
    if (affine_form) {
        c.is_affine = true;
        c.is_linear = no_translation;
        const double n2 = a * a + b * b + d * d + e * e;
        const bool conformal = std::fabs(a * a + d * d - (b * b + e * e)) <= tol * n2 && std::fabs(a * b + d * e) <= tol * n2;
        c.is_similarity = conformal;
        c.is_rigid = conformal && std::fabs(a * a + d * d - 1) <= tol && std::fabs(b * b + e * e - 1) <= tol;
        c.reflection = detA < 0;
        const bool ident = std::fabs(a - 1) <= tol && std::fabs(e - 1) <= tol && std::fabs(b) <= tol &&
                           std::fabs(d) <= tol && no_translation;
        if (ident) c.kind = Kind::Identity;
        else if (c.is_rigid) c.kind = Kind::Rigid;
        else if (c.is_similarity) c.kind = Kind::Similarity;
        else if (c.is_linear) c.kind = Kind::Linear;
        else c.kind = Kind::Affine;

        auto& p = c.preserves;
        if (ident) p.push_back("every point");
        if (c.is_rigid) p.push_back("lengths");
        if (c.is_similarity) { p.push_back("angles"); p.push_back("ratios of lengths"); }
        if (std::fabs(std::fabs(detA) - 1) <= tol) p.push_back("areas");
        p.push_back("parallel lines");
        p.push_back("ratios along a line");
        p.push_back("ratios of areas");
        p.push_back("straight lines");
        if (!c.reflection) p.push_back("orientation");
        if (c.is_linear) p.push_back("the origin");

        // One sentence for the UI.
        const std::string t = point_text(tx, ty);
        const double k = std::sqrt(std::fabs(detA));
        const std::string rot = short_num(atan2_deg(d, a));
        const std::string mirror = short_num(wrap_deg(atan2_deg(d, a) / 2.0));
        const bool pure_turn = std::fabs(atan2_deg(d, a)) <= 1e-9;
        std::string motion;
        if (c.is_similarity) {
            // A rotation and/or scaling with a translation has a fixed point c = (I - A)^-1 t: name it.
            const double i00 = 1 - a, i01 = -b, i10 = -d, i11 = 1 - e;
            const double dI = i00 * i11 - i01 * i10;
            const bool has_center = !c.reflection && !no_translation && std::fabs(dI) > 1e-9;
            std::string about = " about the origin";
            if (has_center) {
                const double cx = (i11 * tx - i01 * ty) / dI, cy = (-i10 * tx + i00 * ty) / dI;
                about = " about the point " + point_text(cx, cy);
            }
            if (c.reflection) {
                const double ang = wrap_deg(atan2_deg(d, a) / 2.0);
                motion = std::fabs(ang) <= 1e-9 ? "a reflection across the x axis"
                         : std::fabs(std::fabs(ang) - 90) <= 1e-9 ? "a reflection across the y axis"
                                                                  : "a reflection across the line through the origin at " + mirror + "°";
            } else if (!pure_turn) {
                motion = "a rotation by " + rot + "°" + (c.is_rigid ? about : "");
            }
            if (!c.is_rigid)
                motion = (motion.empty() ? "" : motion + " and ") + "a scaling of every length by " + short_num(k) +
                         (c.reflection ? "" : about);
            if (!no_translation && !has_center) motion = (motion.empty() ? "" : motion + ", then ") + "a translation by " + t;
        }
        switch (c.kind) {
            case Kind::Identity:
                c.summary = "The identity: every point stays where it is.";
                break;
            case Kind::Rigid:
                c.summary = "Rigid (Euclidean): " + motion + "; lengths and angles are preserved" +
                            (c.reflection ? ", but orientation is reversed." : ".");
                break;
            case Kind::Similarity:
                c.summary = "Similarity: " + motion + "; angles and ratios of lengths are preserved, lengths are not" +
                            (c.reflection ? ", and orientation is reversed." : ".");
                break;
            case Kind::Linear:
                c.summary = std::string("Linear: the origin stays fixed and parallel lines stay parallel, but lengths and angles change") +
                            (c.reflection ? " and orientation is reversed." : ".");
                break;
            default:
                c.summary = "Affine: parallel lines stay parallel and ratios along a line are kept, but lengths and angles change" +
                            std::string(c.reflection ? ", and orientation is reversed." : ".");
                break;
        }
        return c;
    }
    // Projective: the bottom row (g, h, i) with (g, h) != 0.
    c.kind = Kind::Projective;
    const double g = at(m, 2, 0), h = at(m, 2, 1), i = at(m, 2, 2);
    c.reflection = det(m) * (i >= 0 ? 1.0 : -1.0) < 0;  // orientation near the origin (where w has the sign of i)
    c.preserves = {"straight lines", "cross-ratios"};
    if (no_translation && std::fabs(i) > tol) c.preserves.push_back("the origin");
    // the line g x + h y + i = 0, written the way a person would: "y + 1 = 0", "x - 2y = 0"
    std::string line;
    auto term = [&](double k, const char* var) {
        if (std::fabs(k) <= 1e-12 * max_abs(m)) return;
        const bool neg = k < 0;
        const std::string mag = std::fabs(std::fabs(k) - 1) <= 1e-12 && *var ? "" : short_num(std::fabs(k));
        line += line.empty() ? (neg ? "-" : "") : (neg ? " - " : " + ");
        line += mag + var;
    };
    term(g, "x");
    term(h, "y");
    term(i, "");
    c.summary = "Projective: straight lines stay straight, but parallel lines may meet; the line " + line +
                " = 0 is sent to infinity.";
    return c;
}

// ---- 6. Decompositions ---------------------------------------------------------------------------
Decomposition decompose(const Mat3& m_in) {
    Decomposition r;
    if (!all_finite(m_in)) return r;
    const Mat3 m = normalized_w(m_in);
    const double a = at(m, 0, 0), b = at(m, 0, 1), c = at(m, 1, 0), d = at(m, 1, 1);
    r.translation = Vec2(at(m, 0, 2), at(m, 1, 2));
    const double detA = a * d - b * c;
    r.reflection = detA < 0;

    // SVD, closed form: A = R(alpha) diag(s1, s2) R(beta), s1 = Q + R >= |s2| = |Q - R|.
    const double E = (a + d) / 2, F = (a - d) / 2, G = (c + b) / 2, H = (c - b) / 2;
    const double Q = std::hypot(E, H), Rr = std::hypot(F, G);
    r.sigma1 = Q + Rr;
    r.sigma2 = Q - Rr;
    const double a1 = std::atan2(G, F), a2 = std::atan2(H, E);
    double beta = (a2 - a1) / 2, alpha = (a2 + a1) / 2;
    r.svd_alpha_deg = alpha * (180.0 / kPi);
    r.svd_beta_deg = beta * (180.0 / kPi);

    // Polar from the SVD: P = R(-beta) diag(s1, |s2|) R(beta); Q = R(alpha) diag(1, sign s2) R(beta).
    auto rot2 = [](double rad) { double s = std::sin(rad), co = std::cos(rad); Mat2 q(1.0); q[0][0] = co; q[0][1] = s; q[1][0] = -s; q[1][1] = co; return q; };
    Mat2 diag(1.0);
    diag[0][0] = r.sigma1;
    diag[1][1] = std::fabs(r.sigma2);
    Mat2 flip(1.0);
    flip[1][1] = r.sigma2 < 0 ? -1.0 : 1.0;
    r.polar_p = rot2(-beta) * diag * rot2(beta);
    r.polar_q = rot2(alpha) * flip * rot2(beta);
    // make P exactly symmetric
    const double off = (r.polar_p[1][0] + r.polar_p[0][1]) / 2;
    r.polar_p[1][0] = r.polar_p[0][1] = off;
    r.rotation_deg = wrap_deg((r.sigma2 < 0 ? alpha - beta : alpha + beta) * (180.0 / kPi));

    // Eigenvalues: roots of x^2 - tr x + det, when real.
    const double tr = a + d;
    const double disc = tr * tr / 4 - detA;
    const double scale2 = std::max({a * a, b * b, c * c, d * d, 1e-300});
    if (disc >= -1e-12 * scale2) {
        r.eigen_real = true;
        const double sq = std::sqrt(std::max(disc, 0.0));
        const double q = tr / 2 + (tr >= 0 ? sq : -sq);  // the larger-magnitude root, no cancellation
        double l1 = q, l2 = q != 0 ? detA / q : tr / 2 - (tr >= 0 ? sq : -sq);
        if (l2 > l1) std::swap(l1, l2);
        r.eigenvalues = {l1, l2};
        auto vec_for = [&](double l) {
            // a row of (A - l I) is orthogonal to the eigenvector; take the longer row for accuracy
            const double r0x = a - l, r0y = b, r1x = c, r1y = d - l;
            Vec2 v;
            if (std::hypot(r0x, r0y) >= std::hypot(r1x, r1y)) v = Vec2(-r0y, r0x);
            else v = Vec2(-r1y, r1x);
            double n = std::hypot(v.x, v.y);
            if (n <= 1e-12 * std::sqrt(scale2)) return Vec2(0.0);  // A = l I: every vector
            v /= n;
            if (v.x < 0 || (v.x == 0 && v.y < 0)) v = -v;
            return v;
        };
        Vec2 v1 = vec_for(l1), v2 = vec_for(l2);
        if (v1 == Vec2(0.0) && v2 == Vec2(0.0)) {  // a multiple of the identity
            v1 = Vec2(1, 0);
            v2 = Vec2(0, 1);
        } else if (v1 == Vec2(0.0)) {
            v1 = v2;
        } else if (v2 == Vec2(0.0)) {
            v2 = v1;
        }
        r.eigenvectors = {v1, v2};
        r.eigen_diagonalizable = std::fabs(v1.x * v2.y - v1.y * v2.x) > 1e-9;
    }

    // A = R(theta) [sx k; 0 sy]  (Gram-Schmidt on the columns)
    r.scale_x = std::hypot(a, c);
    if (r.scale_x > 0) {
        const double th = std::atan2(c, a);
        const double co = a / r.scale_x, s = c / r.scale_x;
        r.theta_deg = wrap_deg(th * (180.0 / kPi));
        r.shear = co * b + s * d;
        r.scale_y = -s * b + co * d;
    } else {
        r.theta_deg = 0;
        r.shear = b;
        r.scale_y = d;
    }
    return r;
}

// ---- 7. Solving from point pairs -----------------------------------------------------------------
namespace {

// Checks that no point repeats and (when `triples`) that no 3 are collinear; "source" or "image" names them.
Result<bool> check_points(const std::vector<Vec2>& p, const char* what, bool triples, double tol) {
    double s = 0;
    for (const auto& q : p) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y))
            return Result<bool>::fail(std::string(what) + " point has a coordinate that is not a finite number");
        s = std::max({s, std::fabs(q.x), std::fabs(q.y)});
    }
    const double sc = std::max(s, 1e-300);
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j)
            if (std::hypot(p[i].x - p[j].x, p[i].y - p[j].y) <= tol * sc)
                return Result<bool>::fail(std::string(what) + " points " + std::to_string(i + 1) + " and " +
                                          std::to_string(j + 1) + " are the same point " + point_text(p[i].x, p[i].y) +
                                          ": every point must be different");
    if (!triples) return true;
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j)
            for (size_t k = j + 1; k < p.size(); ++k) {
                const Vec2 u = p[j] - p[i], v = p[k] - p[i];
                const double cr = u.x * v.y - u.y * v.x;
                const double nu = std::hypot(u.x, u.y), nv = std::hypot(v.x, v.y);
                if (std::fabs(cr) <= std::max(tol, 1e-12) * nu * nv)
                    return Result<bool>::fail(std::string(what) + " points " + std::to_string(i + 1) + ", " +
                                              std::to_string(j + 1) + " and " + std::to_string(k + 1) +
                                              " are collinear (on one line): no 3 of them may lie on a line");
            }
    return true;
}

// The 3x3 whose columns are the homogeneous points p1, p2, p3 scaled so that p4 = their sum
// (maps e1, e2, e3, (1,1,1) to p1..p4). Precondition: no 3 collinear.
Mat3 frame(const std::array<Vec2, 4>& p) {
    Mat3 B(1.0);
    for (int k = 0; k < 3; ++k) B[k] = Vec3(p[k], 1.0);  // column k
    Vec3 lam = glm::inverse(B) * Vec3(p[3], 1.0);
    for (int k = 0; k < 3; ++k) B[k] *= lam[k];
    return B;
}

}  // namespace

Result<Mat3> solve_affine(const std::array<PointPair, 3>& pairs, double tol) {
    std::vector<Vec2> src, dst;
    for (const auto& pp : pairs) { src.push_back(pp.from); dst.push_back(pp.to); }
    auto ok = check_points(src, "source", true, tol);
    if (!ok) return Result<Mat3>::fail(ok.error() + ", so the affine map is not determined");
    auto okd = check_points(dst, "image", false, 0);  // images may coincide (a degenerate map), but must be finite
    if (!okd && okd.error().find("finite") != std::string::npos) return Result<Mat3>::fail(okd.error());
    // Solve [x y 1] [a b c]^T = u and [x y 1] [d e f]^T = v relative to point 1 for accuracy:
    // A (p2 - p1) = q2 - q1, A (p3 - p1) = q3 - q1, t = q1 - A p1.
    const Vec2 u = src[1] - src[0], v = src[2] - src[0];
    const Vec2 du = dst[1] - dst[0], dv = dst[2] - dst[0];
    const double D = u.x * v.y - u.y * v.x;
    // A [u v] = [du dv]  =>  A = [du dv] [u v]^-1
    const double i00 = v.y / D, i01 = -v.x / D, i10 = -u.y / D, i11 = u.x / D;
    const double A00 = du.x * i00 + dv.x * i10, A01 = du.x * i01 + dv.x * i11;
    const double A10 = du.y * i00 + dv.y * i10, A11 = du.y * i01 + dv.y * i11;
    const double tx = dst[0].x - (A00 * src[0].x + A01 * src[0].y);
    const double ty = dst[0].y - (A10 * src[0].x + A11 * src[0].y);
    Mat3 m = affine(A00, A01, tx, A10, A11, ty);
    if (!all_finite(m)) return Result<Mat3>::fail("the affine map overflows double precision");
    return m;
}

Result<Mat3> solve_projective(const std::array<PointPair, 4>& pairs, double tol) {
    std::array<Vec2, 4> src, dst;
    for (int k = 0; k < 4; ++k) { src[k] = pairs[k].from; dst[k] = pairs[k].to; }
    auto ok = check_points({src.begin(), src.end()}, "source", true, tol);
    if (!ok) return Result<Mat3>::fail(ok.error() + ", so the homography is not determined");
    auto okd = check_points({dst.begin(), dst.end()}, "image", true, tol);
    if (!okd) return Result<Mat3>::fail(okd.error() + ", so no invertible homography maps onto them");
    // H = F_dst * F_src^-1, where F maps the standard frame to the 4 points.
    Mat3 H = frame(dst) * glm::inverse(frame(src));
    const double s = max_abs(H);
    const double w = at(H, 2, 2);
    if (std::fabs(w) > 1e-10 * s) {
        H = H * (1.0 / w);
        set(H, 2, 2, 1.0);
    } else {
        // m22 = 0 (the origin is sent to infinity): scale to unit Frobenius norm, first large entry positive.
        double n = 0;
        for (double x : to_rows(H)) n += x * x;
        n = std::sqrt(n);
        double sign = 1;
        for (double x : to_rows(H))
            if (std::fabs(x) > 1e-9 * s) { sign = x < 0 ? -1 : 1; break; }
        H = H * (sign / n);
    }
    if (!all_finite(H)) return Result<Mat3>::fail("the homography overflows double precision");
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            if (at(H, k, j) == 0) set(H, k, j, 0.0);
    return H;
}

}  // namespace tl
