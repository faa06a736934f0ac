// diagnose.cpp — naming the mistake in a wrong answer (see diagnose.hpp).
//
// Section index
//   1. Candidates: the wrong answers each mistake makes from this reference, with their messages
//   2. The wrong answer of one built-in mistake (validator, tests)
//   3. Diagnosing a matrix
//   4. Diagnosing a point or direction
#include "display.hpp"
#include "worksheet/diagnose.hpp"

#include <algorithm>
#include <cmath>

#include "worksheet/compare.hpp"
#include "worksheet/mistakes.hpp"
#include "worksheet/render.hpp"

namespace tl::ws {

namespace {

// ---- 1. Candidates -------------------------------------------------------------------------------
struct Candidate {
    Diagnosis d;
    Mat3 m{1.0};
};

std::string rendered_message(const std::string& text, const Params& params) {
    auto t = substitute_text(text, params);
    return t ? *t : text;
}

Diagnosis reversed(const Reference& ref) {
    const auto& f = ref.factors;
    const std::string asked = print(product_of(f)), yours = print(reversed_factors(f));
    Diagnosis d{"reversed_order", "The order is reversed", ""};
    if (f.size() == 2)
        d.detail = "your matrix " + describe_factor(f.front()) + " first and then " + describe_factor(f.back()) +
                   " (that is " + yours + "). This step applies " + noun_factor(f.back()) + " first, then " +
                   noun_factor(f.front()) + ". With p' = M p the transform applied first stands on the right: " + asked + ".";
    else
        d.detail = "your matrix applies " + noun_factor(f.front()) + " first (that is " + yours + "). This step applies " +
                   noun_factor(f.back()) + " first and " + noun_factor(f.front()) +
                   " last; the transform applied first stands on the right: " + asked + ".";
    return d;
}

Diagnosis wrong_direction() {
    return {"wrong_direction", "The rotation turns the wrong way",
            "Positive angles turn counter-clockwise: R(\xCE\xB8) = [cos \xCE\xB8, \xE2\x88\x92sin \xCE\xB8; sin \xCE\xB8, cos \xCE\xB8] "
            "\xE2\x80\x94 the minus sign belongs to the sin in the first row. Your matrix rotates clockwise.",
            ". "};
}

Diagnosis degrees_radians(bool had_rad) {
    return {"degrees_radians", "The angle is in the wrong unit",
            had_rad ? "it is given in radians, but your matrix reads the number as degrees. Convert first "
                      "(\xCF\x80 rad = 180\xC2\xB0), or write it with 'rad' in a cell, e.g. cos(pi/4 rad)."
                    : "it is in degrees, but your numbers are the sin and cos of that many radians (a calculator in "
                      "radian mode). cos(45\xC2\xB0) = 0.7071 while cos(45 rad) = 0.5253. Switch to degrees \xE2\x80\x94 or "
                      "type cos(45) in a cell: cells read angles in degrees."};
}

std::vector<Candidate> candidates(const Reference& ref, const Step& step, const Params& params) {
    std::vector<Candidate> out;
    const Mat3& e = ref.matrix;
    // the author's own mistakes with explicit answers come first
    for (const auto& mk : step.mistakes) {
        if (!mk.answer) continue;
        auto m = eval_param_transform(*mk.answer, params);
        if (!m) continue;
        out.push_back({{mk.id, mk.message.empty() ? "" : rendered_message(mk.message, params), ""}, *m});
    }
    const auto& f = ref.factors;
    if (f.size() >= 2) {
        auto rev = evaluate(reversed_factors(f));
        if (rev) out.push_back({reversed(ref), *rev});
        for (std::size_t k = 0; k < f.size(); ++k) {
            auto m = evaluate(without_factor(f, k));
            if (!m) continue;
            Diagnosis d{"missing_factor", "Your matrix leaves out " + noun_factor(f[k]),
                        "it is the product of the other factors only. The answer multiplies all of " +
                            print(product_of(f)) + "."};
            d.factor = static_cast<int>(k);
            out.push_back({d, *m});
        }
    }
    if (ref.expr) {
        if (auto w = angles_negated(*ref.expr))
            if (auto m = evaluate(*w)) out.push_back({wrong_direction(), *m});
        if (auto w = angle_units_swapped(*ref.expr))
            if (auto m = evaluate(*w)) out.push_back({degrees_radians(has_radians(*ref.expr)), *m});
    }
    if (auto rv = row_vector_layout(e))
        out.push_back({{"row_vector", "The translation is in the bottom row",
                        "that is the row-vector convention (p' = p M, used by some books and by DirectX). This course "
                        "uses column vectors, p' = M p, so the translation goes in the last column (tx, ty, 1)\xE1\xB5\x80 "
                        "and the bottom row stays 0 0 1."},
                       *rv});
    if (auto inv = inverse(e))
        out.push_back({{"inverse", "That is the inverse of the answer",
                        "it undoes the transform instead of doing it. Check each direction: a translation by (+tx, +ty) "
                        "puts +tx, +ty in the last column; a rotation by +\xCE\xB8 turns counter-clockwise."},
                       *inv});
    out.push_back({{"transpose", "Your matrix is the transpose of the answer",
                    "rows and columns are swapped. Row 1 holds the coefficients of x' = a x + b y + c, so (a b c) is "
                    "the first row and the translation is the last column."},
                   transposed(e)});
    return out;
}

}  // namespace

// ---- 2. The wrong answer of one built-in mistake ---------------------------------------------------
Result<Mat3> mistaken_matrix(const std::string& id, const Reference& ref) {
    using R = Result<Mat3>;
    const Mat3& e = ref.matrix;
    auto differs = [&](const Mat3& m, const std::string& why) -> R {
        if (same_matrix(m, e)) return R::fail(Errc::NotFound, id + " gives the same matrix as the answer here (" + why + ")");
        return m;
    };
    auto rewritten = [&](std::optional<Expr> w, const char* why) -> R {
        if (!ref.expr) return R::fail(Errc::NotFound, "the answer is not an expression with a rotation R(...)");
        if (!w) return R::fail(Errc::NotFound, "the answer has no rotation R(...)");
        auto m = evaluate(*w);
        if (!m) return R::fail(m.code(), "cannot evaluate " + print(*w) + ": " + m.error());
        return differs(*m, why);
    };
    if (id == "transpose") return differs(transposed(e), "the answer is symmetric");
    if (id == "reversed_order" || id == "missing_factor") {
        if (ref.factors.size() < 2) return R::fail(Errc::NotFound, id + " needs an answer that is a product of 2 or more factors");
        auto m = evaluate(id == "reversed_order" ? reversed_factors(ref.factors) : without_factor(ref.factors, 0));
        if (!m) return R(m.err());
        return differs(*m, id == "reversed_order" ? "the factors commute" : "the first factor is the identity");
    }
    if (id == "inverse") {
        auto inv = inverse(e);
        if (!inv) return R::fail(Errc::NotFound, "the answer has no inverse");
        return differs(*inv, "the answer is its own inverse");
    }
    if (id == "wrong_direction")
        return rewritten(ref.expr ? angles_negated(*ref.expr) : std::nullopt, "the rotation is by 0 or 180 degrees");
    if (id == "degrees_radians")
        return rewritten(ref.expr ? angle_units_swapped(*ref.expr) : std::nullopt, "the angle is 0");
    if (id == "row_vector") {
        if (!is_affine(e)) return R::fail(Errc::NotFound, "row_vector needs an affine answer");
        auto rv = row_vector_layout(e);
        if (!rv) return R::fail(Errc::NotFound, "row_vector needs an answer with a translation");
        return *rv;
    }
    if (id == "homogeneous_row") {
        auto m = bottom_row_dropped(e);
        if (!m) return R::fail(Errc::NotFound, "homogeneous_row needs an affine answer (bottom row 0 0 1)");
        return *m;
    }
    if (id == "sign_error") {
        auto m = sign_flipped(e);
        if (!m) return R::fail(Errc::NotFound, "sign_error needs a non-zero entry in the first two rows");
        return *m;
    }
    if (id == "scaled") {
        if (!is_affine(e)) return R::fail(Errc::NotFound, "scaled applies to affine answers");
        return Mat3(e * 2.0);
    }
    if (id == "direction_point" || id == "no_divide" || id == "opposite_direction")
        return R::fail(Errc::NotFound, id + " applies to point steps");
    return R::fail(Errc::NotFound, "unknown mistake id \"" + id + "\"");
}

Result<Vec3> mistaken_point(const std::string& id, const Reference& ref) {
    using R = Result<Vec3>;
    Vec3 want = ref.point;
    auto differs = [&](const Vec3& p, const std::string& why) -> R {
        if (glm::length(p - want) < 1e-9 * (1 + glm::length(want)))
            return R::fail(Errc::NotFound, id + " gives the same point here (" + why + ")");
        return p;
    };
    if (id == "no_divide") {
        if (std::fabs(want.z - 1) < 1e-9 || std::fabs(want.z) < 1e-12)
            return R::fail(Errc::NotFound, "no_divide needs an image with w other than 0 and 1");
        return Vec3(want.x, want.y, 1.0);
    }
    if (id == "direction_point") {
        Vec3 img = ref.matrix * Vec3(ref.from.x, ref.from.y, 0.0);
        return differs(Vec3(img.x, img.y, 1.0) * (want.z != 0 ? want.z : 1.0), "the transform has no translation");
    }
    if (id == "opposite_direction") {
        if (!ref.direction()) return R::fail(Errc::NotFound, "opposite_direction needs a step that maps a direction (w = 0)");
        return differs(-want, "the direction is 0");
    }
    if (id == "sign_error") {
        for (int i = 0; i < 2; ++i)
            if (std::fabs(want[i]) > 1e-9) {
                Vec3 p = want;
                p[i] = -p[i];
                return p;
            }
        return R::fail(Errc::NotFound, "sign_error needs a non-zero coordinate");
    }
    auto m = mistaken_matrix(id == "row_vector" ? "transpose" : id, ref);
    if (!m) return R(m.err());
    return differs(*m * ref.from, "the wrong matrix maps this point to the same place");
}

namespace {
void add_once(std::vector<Diagnosis>& out, Diagnosis d) {
    for (const auto& x : out)
        if (x.id == d.id) return;
    out.push_back(std::move(d));
}
}  // namespace

// ---- 3. Diagnosing a matrix ------------------------------------------------------------------------
std::vector<Diagnosis> diagnose_matrix(const Mat3& given, const Reference& ref, const Step& step, const Params& params) {
    std::vector<Diagnosis> out;
    for (auto& c : candidates(ref, step, params)) {
        if (same_matrix(c.m, ref.matrix)) continue;  // this mistake changes nothing here
        if (!compare_matrix(given, c.m, step.tol, step.projective).correct) continue;
        if (c.d.headline.empty())
            for (const auto& mk : step.mistakes)
                if (mk.id == c.d.id && !mk.message.empty()) c.d.headline = mk.message;
        add_once(out, c.d);
    }
    MatrixMatch v = compare_matrix(given, ref.matrix, step.tol, step.projective);
    // structural mistakes: the bottom row
    if (is_affine(ref.matrix) && !step.projective) {
        bool top_ok = true, bottom_bad = false, bottom_zero = true;
        for (int c = 0; c < 3; ++c) {
            top_ok = top_ok && !v.wrong[c] && !v.wrong[3 + c];
            bottom_bad = bottom_bad || v.wrong[6 + c];
            bottom_zero = bottom_zero && std::fabs(at(given, 2, c)) < 1e-12;
        }
        if (top_ok && bottom_bad)
            add_once(out, bottom_zero
                              ? Diagnosis{"homogeneous_row", "The bottom row is missing",
                                          "an affine transform in homogeneous coordinates has the bottom row 0 0 1, which "
                                          "keeps w = 1. Your first two rows are right."}
                              : Diagnosis{"homogeneous_row", "The bottom row must be 0 0 1 for an affine transform",
                                          "(it keeps w = 1, so points stay points). Your first two rows are right.", " "});
    }
    // one entry with the wrong sign
    if (v.wrong_count == 1) {
        for (int k = 0; k < 9; ++k)
            if (v.wrong[k]) {
                int r = k / 3, c = k % 3;
                double want = at(ref.matrix, r, c);
                if (std::fabs(want) > 1e-9 && close(-v.scale * at(given, r, c), want, step.tol))
                    add_once(out, {"sign_error", "Almost",
                                   "one entry has the wrong sign, row " + std::to_string(r + 1) + ", column " +
                                       std::to_string(c + 1) + ". Everything else is right."});
            }
    }
    // a multiple of the answer where the normalized form is asked
    if (!step.projective && is_affine(ref.matrix)) {
        MatrixMatch s = compare_matrix(given, ref.matrix, step.tol, true);
        if (s.correct && std::fabs(s.scale - 1) > 1e-6 && s.scale != 0)
            add_once(out, {"scaled", "Your matrix is " + display_decimals(1 / s.scale) + " times the answer",
                           "As homogeneous coordinates that is the same transform, but write it with the bottom row 0 0 1 "
                           "(divide every entry by " + display_decimals(1 / s.scale) + ").",
                           ". "});
    }
    // the author's custom mistakes first, then the specific built-ins, then the generic ones
    static const std::vector<std::string> priority = {"reversed_order", "missing_factor", "wrong_direction", "degrees_radians",
                                                      "row_vector",     "inverse",        "transpose",       "homogeneous_row",
                                                      "sign_error",     "scaled"};
    auto rank = [&](const std::string& id) {
        for (std::size_t k = 0; k < priority.size(); ++k)
            if (priority[k] == id) return static_cast<int>(k) + 1;
        return 0;
    };
    std::stable_sort(out.begin(), out.end(), [&](const Diagnosis& a, const Diagnosis& b) { return rank(a.id) < rank(b.id); });
    return out;
}

// ---- 4. Diagnosing a point or direction ------------------------------------------------------------
std::vector<Diagnosis> diagnose_point(const Vec3& given, const Reference& ref, const Step& step, const Params& params) {
    std::vector<Diagnosis> out;
    const bool proj = step.homogeneous;
    const Vec3 want = proj ? ref.point : Vec3(ref.point.x / ref.point.z, ref.point.y / ref.point.z, 1.0);
    auto matches = [&](const Vec3& wrong) {
        Vec3 w = wrong;
        if (!proj) {
            if (std::fabs(w.z) < 1e-12) return false;
            w = Vec3(w.x / w.z, w.y / w.z, 1.0);
        }
        if (glm::length(w - want) < 1e-9) return false;  // the mistake changes nothing here
        return same_point(given, w, step.tol, proj);
    };
    if (ref.direction() && same_point(given, ref.point, step.tol, true))  // a negative multiple of the direction
        add_once(out, {"opposite_direction", "That is the opposite direction",
                       "a direction (w = 0) is the same only up to a positive factor: (" + display_decimals(-ref.point.x) +
                           ", " + display_decimals(-ref.point.y) + ", 0) points the other way. Check the signs of x and y."});
    for (const auto& mk : step.mistakes) {
        if (!mk.answer) continue;
        auto m = eval_param_transform(*mk.answer, params);
        if (!m) continue;
        if (matches(*m * ref.from)) add_once(out, {mk.id, rendered_message(mk.message, params), ""});
    }
    {
        Vec3 img = ref.matrix * Vec3(ref.from.x, ref.from.y, 0.0);
        bool translates = std::fabs(at(ref.matrix, 0, 2)) > 1e-12 || std::fabs(at(ref.matrix, 1, 2)) > 1e-12;
        if (translates && ref.from.z != 0 && matches(Vec3(img.x, img.y, 1.0) * ref.from.z))
            add_once(out, {"direction_point", "You treated the point as a direction (w = 0), so the translation was dropped",
                           "A point has w = 1: (x, y, 1), and the last column of M adds the translation.", ". "});
    }
    for (const auto& c : candidates(ref, step, params)) {
        if (c.d.id == "transpose" || c.d.id == "row_vector") {
            if (matches(c.m * ref.from) && c.d.id == "transpose")
                add_once(out, {"row_vector", "You multiplied the point as a row, p M (the row-vector convention)",
                               "Here points are columns: p' = M p, so the new x is row 1 of M times (x, y, 1).", ". "});
            continue;
        }
        if (c.d.headline.empty()) continue;
        if (matches(c.m * ref.from)) add_once(out, c.d);
    }
    if (!proj && std::fabs(ref.point.z - 1) > 1e-9 && std::fabs(ref.point.z) > 1e-12 &&
        same_point(given, Vec3(ref.point.x, ref.point.y, 1.0), step.tol, false))
        add_once(out, {"no_divide", "You stopped at (x, y, w) with w = " + display_decimals(ref.point.z),
                       "divide x and y by w to get the point in the plane (homogenize)."});
    // one coordinate with the wrong sign
    for (int i = 0; i < (proj ? 3 : 2); ++i) {
        Vec3 p = want;
        p[i] = -p[i];
        if (std::fabs(want[i]) > 1e-9 && same_point(given, p, step.tol, proj)) {
            static const char* names[] = {"x", "y", "w"};
            add_once(out, {"sign_error", "Almost", std::string("the ") + names[i] + " coordinate has the wrong sign."});
        }
    }
    return out;
}

}  // namespace tl::ws
