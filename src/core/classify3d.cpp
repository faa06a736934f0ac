// classify3d.cpp — classes and preserved properties of a 3D transform (classify3d.hpp), decided by the
// scale-free measures of transform3d.hpp section 5, in the words of classify.cpp.
#include "classify3d.hpp"

#include <algorithm>
#include <cmath>

#include "display.hpp"
#include "rotation/expmap.hpp"

namespace tl {

namespace {

Classification degenerate3(const Mat4& m, double tol) {
    Classification c;
    c.kind = Kind::Degenerate;
    c.invertible = false;
    c.summary = std::string("Not invertible") + (det(m) == 0 ? " (det = 0)" : " (numerically singular)") + ": " +
                collapse_text(m, tol) + ", so it cannot be undone.";
    return c;
}


// "(x, y, z)" in short numbers, noise next to the largest coordinate shown as 0 (as display_point in 2D)
std::string point3(Vec3 p) {
    const double s = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    return "(" + display_short(p.x, s) + ", " + display_short(p.y, s) + ", " + display_short(p.z, s) + ")";
}

// What the orthogonal part R (A divided by its scale) does, in words: "" for none (R = I), "a rotation by
// 90° about (0, 0, 1)" (the log map's angle and axis),
// "a reflection across the plane through the origin with normal (0, 0, 1)", "a point reflection through
// the origin", "a rotation combined with a reflection (det < 0)".
std::string orthogonal_phrase(const Mat3& r, bool reflection) {
    if (!reflection) {
        if (max_abs(r - Mat3(1.0)) <= 1e-9) return "";
        const AxisAngle aa = log_map(r);  // the angle in [0, 180] about the axis (right-handed)
        return "a rotation by " + display_short(aa.angle_deg) + "° about " + point3(aa.axis);
    }
    if (max_abs(r - glm::transpose(r)) <= 1e-9) {
        const double tr = at(r, 0, 0) + at(r, 1, 1) + at(r, 2, 2);
        if (std::fabs(tr + 3) <= 1e-9) return "a point reflection through the origin";
        if (std::fabs(tr - 1) <= 1e-9) {
            // R = I - 2 n n^T: the normal is the longest column of (I - R) / 2
            const Mat3 p = (Mat3(1.0) - r) * 0.5;
            Vec3 n = p[0];
            for (int j = 1; j < 3; ++j)
                if (glm::length(p[j]) > glm::length(n)) n = p[j];
            n = glm::normalize(n);
            const int big = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z) ? 0 : std::fabs(n.y) >= std::fabs(n.z) ? 1 : 2;
            if (n[big] < 0) n = -n;
            return "a reflection across the plane through the origin with normal " + point3(n);
        }
    }
    return "a rotation combined with a reflection (det < 0)";
}

std::string affine_summary3(const Classification& c, const Mat3& a, Vec3 t, double scale, bool no_translation) {
    std::string motion;
    if (c.is_similarity) {
        motion = orthogonal_phrase(a * (1.0 / scale), c.reflection);
        if (!c.is_rigid) motion = (motion.empty() ? "" : motion + " and ") + "a scaling of every length by " + display_short(scale);
        if (!no_translation) motion = (motion.empty() ? "" : motion + ", then ") + "a translation by " + point3(t);
    }
    switch (c.kind) {
        case Kind::Identity: return "The identity: every point stays where it is.";
        case Kind::Rigid:
            return "Rigid (Euclidean): " + motion + "; lengths and angles are preserved" +
                   (c.reflection ? ", but orientation is reversed." : ".");
        case Kind::Similarity:
            return "Similarity: " + motion + "; angles and ratios of lengths are preserved, lengths are not" +
                   (c.reflection ? ", and orientation is reversed." : ".");
        case Kind::Linear:
            return std::string("Linear: the origin stays fixed and parallel lines stay parallel, but lengths and angles change") +
                   (c.reflection ? " and orientation is reversed." : ".");
        default:
            return "Affine: parallel lines stay parallel and ratios along a line are kept, but lengths and angles change" +
                   std::string(c.reflection ? ", and orientation is reversed." : ".");
    }
}

}  // namespace

Classification classify(const Mat4& m, double tol) {
    Classification c;
    if (!all_finite(m)) {
        c.kind = Kind::Degenerate;
        c.invertible = false;
        c.summary = "Not a transform: the matrix has an entry that is not a finite number.";
        return c;
    }
    const Conditioning cd = conditioning(m, tol);
    if (!cd.invertible()) return degenerate3(m, tol);

    if (cd.affine) {
        // A and t of M / w: divided, not multiplied by 1/w, so a tiny w does not overflow on the way
        const double w = at(m, 3, 3);
        Mat3 a = linear_part(m);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) set(a, i, j, at(m, i, j) / w);
        const Vec3 t(at(m, 0, 3) / w, at(m, 1, 3) / w, at(m, 2, 3) / w);
        const double sa = max_abs(a);
        if (!std::isfinite(sa) || !std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z)) {
            c.kind = Kind::Affine;
            c.is_affine = true;
            c.summary = "Affine, with entries too large for double precision once divided by m33: scale the matrix.";
            c.preserves = {"parallel lines", "ratios along a line", "ratios of volumes", "straight lines", "cross-ratios"};
            return c;
        }
        // |det A| and its sign from A / sa (entries at most 1: no overflow), the scale |det A|^(1/3)
        const Mat3 an = a * (1.0 / sa);
        const double det_n = det3(an);
        const double scale = sa * std::cbrt(std::fabs(det_n));
        const double abs_det = std::pow(sa, 3) * std::fabs(det_n);  // may over/underflow: only compared with 1
        const auto sv = relative_singular_values3(a);
        const bool no_translation = std::fabs(t.x) <= tol && std::fabs(t.y) <= tol && std::fabs(t.z) <= tol;
        c.is_affine = true;
        c.is_linear = no_translation;
        c.reflection = det_n < 0;
        c.is_similarity = sv[2] >= 1 - 2 * tol;
        c.is_rigid = c.is_similarity && std::fabs(scale - 1) <= tol;
        const bool ident = max_abs(a - Mat3(1.0)) <= tol && no_translation;
        if (ident) c.kind = Kind::Identity;
        else if (c.is_rigid) c.kind = Kind::Rigid;
        else if (c.is_similarity) c.kind = Kind::Similarity;
        else if (c.is_linear) c.kind = Kind::Linear;
        else c.kind = Kind::Affine;

        auto& p = c.preserves;
        if (ident) p.push_back("every point");
        if (c.is_rigid) p.push_back("lengths");
        if (c.is_similarity) { p.push_back("angles"); p.push_back("ratios of lengths"); }
        if (std::isfinite(abs_det) && std::fabs(abs_det - 1) <= tol) p.push_back("volumes");
        p.push_back("parallel lines");
        p.push_back("ratios along a line");
        p.push_back("ratios of volumes");
        p.push_back("straight lines");
        p.push_back("cross-ratios");
        if (!c.reflection) p.push_back("orientation");
        if (c.is_linear) p.push_back("the origin");
        c.summary = affine_summary3(c, a, t, scale, no_translation);
        return c;
    }
    // Projective: the bottom row (g, h, i, w) with (g, h, i) not small next to w. Work on M / max|m_ij|.
    c.kind = Kind::Projective;
    const double s = max_abs(m);
    const Mat4 n = m * (1.0 / s);
    const double g = at(n, 3, 0), h = at(n, 3, 1), i = at(n, 3, 2), w = at(n, 3, 3);
    // orientation near the origin: the Jacobian of x -> (A x + t) / (g.x + w) there has the sign of
    // det(w A - t g^T) = w^2 det M, so of det M itself (a 4x4: det(k M) = k^4 det M, whatever k's sign)
    c.reflection = det(n) < 0;
    c.preserves = {"straight lines", "cross-ratios"};
    if (w != 0 && std::fabs(at(n, 0, 3)) <= tol * std::fabs(w) && std::fabs(at(n, 1, 3)) <= tol * std::fabs(w) &&
        std::fabs(at(n, 2, 3)) <= tol * std::fabs(w))
        c.preserves.push_back("the origin");
    // the plane g x + h y + i z + w = 0, scaled so the constant is 1 when it is not tiny: "z + 1 = 0"
    const double big = std::max({std::fabs(g), std::fabs(h), std::fabs(i)});
    const double k = std::fabs(w) > 1e-12 * big ? w : big;
    const double lg = g / k, lh = h / k, li = i / k, lw = w / k;
    const double ls = std::max({std::fabs(lg), std::fabs(lh), std::fabs(li), std::fabs(lw)});
    std::string plane;
    auto term = [&](double v, const char* var) {
        if (std::fabs(v) <= 1e-12 * ls) return;
        const bool neg = v < 0;
        const std::string mag = std::fabs(std::fabs(v) - 1) <= 1e-12 && *var ? "" : display_short(std::fabs(v));
        plane += plane.empty() ? (neg ? "-" : "") : (neg ? " - " : " + ");
        plane += mag + var;
    };
    term(lg, "x");
    term(lh, "y");
    term(li, "z");
    term(lw, "");
    c.summary = "Projective: straight lines stay straight, but parallel lines may meet; the plane " + plane +
                " = 0 is sent to infinity.";
    return c;
}

}  // namespace tl
