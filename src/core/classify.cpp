// classify.cpp — classes and preserved properties of a 2D transform (classify.hpp), decided by the
// scale-free measures of transform2d.hpp section 5.
#include "classify.hpp"
#include "numbers.hpp"

#include <algorithm>
#include <cmath>

#include "display.hpp"

namespace tl {

namespace {



double atan2_deg(double y, double x) { return wrap_deg(std::atan2(y, x) * (180.0 / kPi)); }

Classification degenerate(const Mat3& m, double tol) {
    Classification c;
    c.kind = Kind::Degenerate;
    c.invertible = false;
    c.summary = std::string("Not invertible") + (det(m) == 0 ? " (det = 0)" : " (numerically singular)") + ": " +
                collapse_text(m, tol) + ", so it cannot be undone.";
    return c;
}

// The one-sentence summary of an affine class.
std::string affine_summary(const Classification& c, double a, double b, double d, double e, double tx, double ty,
                           double scale, bool no_translation) {
    const std::string t = display_point(tx, ty);
    const std::string rot = display_short(atan2_deg(d, a));
    const std::string mirror = display_short(wrap_deg(atan2_deg(d, a) / 2.0));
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
            about = " about the point " + display_point(cx, cy);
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
            motion = (motion.empty() ? "" : motion + " and ") + "a scaling of every length by " + display_short(scale) +
                     (c.reflection ? "" : about);
        if (!no_translation && !has_center) motion = (motion.empty() ? "" : motion + ", then ") + "a translation by " + t;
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

Classification classify(const Mat3& m, double tol) {
    Classification c;
    if (!all_finite(m)) {
        c.kind = Kind::Degenerate;
        c.invertible = false;
        c.summary = "Not a transform: the matrix has an entry that is not a finite number.";
        return c;
    }
    const Conditioning cd = conditioning(m, tol);
    if (!cd.invertible()) return degenerate(m, tol);

    if (cd.affine) {
        // A and t of M / w: divided, not multiplied by 1/w, so a tiny w does not overflow on the way.
        const double w = at(m, 2, 2);
        const double a = at(m, 0, 0) / w, b = at(m, 0, 1) / w, tx = at(m, 0, 2) / w;
        const double d = at(m, 1, 0) / w, e = at(m, 1, 1) / w, ty = at(m, 1, 2) / w;
        const double sa = std::max({std::fabs(a), std::fabs(b), std::fabs(d), std::fabs(e)});
        if (!std::isfinite(sa) || !std::isfinite(tx) || !std::isfinite(ty)) {
            // finite M whose M / w is not: a map too large for double precision
            c.kind = Kind::Affine;
            c.is_affine = true;
            c.summary = "Affine, with entries too large for double precision once divided by m22: scale the matrix.";
            c.preserves = {"parallel lines", "ratios along a line", "ratios of areas", "straight lines", "cross-ratios"};
            return c;
        }
        // Conformal and anti-conformal parts of A / sa: similarity iff one of them vanishes (relative to the other).
        const double a_ = a / sa, b_ = b / sa, d_ = d / sa, e_ = e / sa;
        const double q = std::hypot((a_ + e_) / 2, (d_ - b_) / 2), r = std::hypot((a_ - e_) / 2, (d_ + b_) / 2);
        const double detA_ = a_ * e_ - b_ * d_;
        const double sigma1 = (q + r) * sa, sigma2 = std::fabs(detA_) / (q + r) * sa;
        const double abs_det = sigma1 * sigma2;  // |det A|, without forming a*e - b*d at full scale
        const bool no_translation = std::fabs(tx) <= tol && std::fabs(ty) <= tol;
        c.is_affine = true;
        c.is_linear = no_translation;
        c.reflection = detA_ < 0;
        c.is_similarity = std::min(q, r) <= tol * std::max(q, r);
        c.is_rigid = c.is_similarity && std::fabs(sigma1 - 1) <= tol && std::fabs(sigma2 - 1) <= tol;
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
        if (std::fabs(abs_det - 1) <= tol) p.push_back("areas");
        p.push_back("parallel lines");
        p.push_back("ratios along a line");
        p.push_back("ratios of areas");
        p.push_back("straight lines");
        p.push_back("cross-ratios");
        if (!c.reflection) p.push_back("orientation");
        if (c.is_linear) p.push_back("the origin");
        c.summary = affine_summary(c, a, b, d, e, tx, ty, std::sqrt(sigma1) * std::sqrt(sigma2), no_translation);
        return c;
    }
    // Projective: the bottom row (g, h, i) with (g, h) not small next to i. Work on M / max|m_ij|.
    c.kind = Kind::Projective;
    const double s = max_abs(m);
    const Mat3 n = m * (1.0 / s);
    const double g = at(n, 2, 0), h = at(n, 2, 1), i = at(n, 2, 2);
    c.reflection = det(n) * (i >= 0 ? 1.0 : -1.0) < 0;  // orientation near the origin (where w has the sign of i)
    c.preserves = {"straight lines", "cross-ratios"};
    if (i != 0 && std::fabs(at(n, 0, 2)) <= tol * std::fabs(i) && std::fabs(at(n, 1, 2)) <= tol * std::fabs(i))
        c.preserves.push_back("the origin");
    // the line g x + h y + i = 0, scaled so i = 1 when i is not tiny, written the way a person would:
    // "y + 1 = 0", "x - 2y = 0"
    const double k = std::fabs(i) > 1e-12 * std::max(std::fabs(g), std::fabs(h)) ? i : std::max(std::fabs(g), std::fabs(h));
    const double lg = g / k, lh = h / k, li = i / k;
    const double ls = std::max({std::fabs(lg), std::fabs(lh), std::fabs(li)});
    std::string line;
    auto term = [&](double v, const char* var) {
        if (std::fabs(v) <= 1e-12 * ls) return;
        const bool neg = v < 0;
        const std::string mag = std::fabs(std::fabs(v) - 1) <= 1e-12 && *var ? "" : display_short(std::fabs(v));
        line += line.empty() ? (neg ? "-" : "") : (neg ? " - " : " + ");
        line += mag + var;
    };
    term(lg, "x");
    term(lh, "y");
    term(li, "");
    c.summary = "Projective: straight lines stay straight, but parallel lines may meet; the line " + line +
                " = 0 is sent to infinity.";
    return c;
}

}  // namespace tl
