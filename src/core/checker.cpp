// checker.cpp — answer checking, mistake diagnosis, worked solutions, validation (see checker.hpp).
//
// Section index
//   1. Helpers (formatting, matrices, expression rewriting)
//   2. Comparisons and cell reading
//   3. Reference answers
//   4. Mistakes: generation and diagnosis
//   5. Checking a step
//   6. Worked solutions
//   7. Validation
//   8. String API
#include "checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "chaos.hpp"
#include "expr.hpp"
#include "ifs.hpp"

namespace tl::ws {
using nlohmann::json;

// ---- 1. Helpers ------------------------------------------------------------------------------------
namespace {

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

// Short display of a number: integers plain, others to 4 decimals (trailing zeros dropped).
std::string num(double v) {
    if (std::fabs(v) < 5e-13) return "0";
    char buf[48];
    double r = std::round(v);
    if (std::fabs(v - r) < 1e-9 * (1 + std::fabs(v))) {
        std::snprintf(buf, sizeof buf, "%.0f", r);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%.4f", v);
    std::string s = buf;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

// Full precision (for machine-made answers in the validator).
std::string exact(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

Mat3 transpose3(const Mat3& m) { return glm::transpose(m); }

Mat3 product(const std::vector<Mat3>& fs) {  // leftmost first: F0 F1 … Fn-1
    Mat3 acc(1.0);
    for (const auto& f : fs) acc = acc * f;
    return acc;
}

bool is_affine(const Mat3& m) {
    return std::fabs(at(m, 2, 0)) < 1e-12 && std::fabs(at(m, 2, 1)) < 1e-12 && std::fabs(at(m, 2, 2) - 1) < 1e-12;
}

bool same(const Mat3& a, const Mat3& b, double eps = 1e-9) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (std::fabs(at(a, r, c) - at(b, r, c)) > eps * (1 + std::fabs(at(b, r, c)))) return false;
    return true;
}

std::string trim(const std::string& s) {
    std::size_t a = s.find_first_not_of(" \t\n"), b = s.find_last_not_of(" \t\n");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// "T((-3),1)" -> "T(-3, 1)", trimmed (tidy_expr: worksheet.hpp).
std::string tidy(const std::string& e) { return trim(tidy_expr(e)); }

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Rewrite the first argument of every rotation R(...) in `expr`. mode 0: negate (wrong direction);
// mode 1: toggle the unit (degrees read as radians, or radians read as degrees). "" when no R.
std::string rewrite_rotations(const std::string& expr, int mode) {
    std::string out;
    bool any = false;
    std::size_t i = 0;
    while (i < expr.size()) {
        bool at_r = expr[i] == 'R' && (i == 0 || !ident_char(expr[i - 1])) && i + 1 < expr.size();
        if (at_r) {
            std::size_t j = i + 1;
            while (j < expr.size() && expr[j] == ' ') ++j;
            if (j < expr.size() && expr[j] == '(') {
                // first argument: up to ',' or ')' at depth 0
                std::size_t k = j + 1;
                int depth = 0;
                while (k < expr.size()) {
                    char c = expr[k];
                    if (c == '(' || c == '[') ++depth;
                    else if (c == ')' || c == ']') { if (depth == 0) break; --depth; }
                    else if (c == ',' && depth == 0) break;
                    ++k;
                }
                std::string arg = trim(expr.substr(j + 1, k - j - 1));
                bool rad = false, deg = false;
                if (arg.size() > 3 && arg.compare(arg.size() - 3, 3, "rad") == 0 && !ident_char(arg[arg.size() - 4])) {
                    rad = true;
                    arg = trim(arg.substr(0, arg.size() - 3));
                } else if (arg.size() > 3 && arg.compare(arg.size() - 3, 3, "deg") == 0 && !ident_char(arg[arg.size() - 4])) {
                    deg = true;
                    arg = trim(arg.substr(0, arg.size() - 3));
                }
                std::string next;
                if (mode == 0) next = "-(" + arg + ")" + (rad ? " rad" : "");
                else next = rad ? "(" + arg + ")" : "(" + arg + ") rad";
                (void)deg;
                out += "R(" + next;
                any = true;
                i = k;
                continue;
            }
        }
        out += expr[i++];
    }
    return any ? out : "";
}

// Join factors as an expression.
std::string join_factors(const std::vector<std::string>& fs) {
    std::string s;
    for (const auto& f : fs) s += (s.empty() ? "" : " ") + f;
    return s;
}

std::string cell_name(int r, int c) { return "row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1); }

}  // namespace

// ---- 2. Comparisons and cell reading -------------------------------------------------------------
bool close(double a, double b, const Tolerance& tol) {
    if (!std::isfinite(a) || !std::isfinite(b)) return false;
    return std::fabs(a - b) <= tol.abs + tol.rel * std::fabs(b);
}

MatrixVerdict compare_matrix(const Mat3& given, const Mat3& expected, const Tolerance& tol, bool projective) {
    MatrixVerdict v;
    double k = 1;
    if (projective) {
        double gg = 0, ge = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                gg += at(given, r, c) * at(given, r, c);
                ge += at(given, r, c) * at(expected, r, c);
            }
        k = gg > 0 ? ge / gg : 0;
    }
    v.scale = k;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            bool bad = !close(k * at(given, r, c), at(expected, r, c), tol) || (projective && k == 0);
            v.wrong[r * 3 + c] = bad;
            v.wrong_count += bad ? 1 : 0;
        }
    v.correct = v.wrong_count == 0;
    return v;
}

bool same_point(const Vec3& given, const Vec3& expected, const Tolerance& tol, bool projective) {
    double k = 1;
    if (projective) {
        double gg = glm::dot(given, given), ge = glm::dot(given, expected);
        if (!(gg > 0)) return false;
        k = ge / gg;
        if (k == 0) return false;
    }
    for (int i = 0; i < 3; ++i)
        if (!close(k * given[i], expected[i], tol)) return false;
    return true;
}

ReadCells read_cells(const json& cells) {
    ReadCells out;
    if (!cells.is_array() || cells.size() != 3) {
        out.errors.push_back({0, 0, "expected 3 rows of 3 cells"});
        return out;
    }
    for (int r = 0; r < 3; ++r) {
        const json& row = cells[r];
        if (!row.is_array() || row.size() != 3) {
            out.errors.push_back({r, 0, "row " + std::to_string(r + 1) + " needs 3 cells"});
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            const json& cell = row[c];
            double v = 0;
            if (cell.is_number()) v = cell.get<double>();
            else if (cell.is_string()) {
                std::string t = trim(cell.get<std::string>());
                if (t.empty()) { out.errors.push_back({r, c, cell_name(r, c) + " is empty"}); continue; }
                auto n = eval_number(t);
                if (!n) { out.errors.push_back({r, c, cell_name(r, c) + ": " + n.error()}); continue; }
                v = *n;
            } else {
                out.errors.push_back({r, c, cell_name(r, c) + " must be a number"});
                continue;
            }
            if (!std::isfinite(v)) { out.errors.push_back({r, c, cell_name(r, c) + " is not a finite number"}); continue; }
            set(out.m, r, c, v);
        }
    }
    out.ok = out.errors.empty();
    return out;
}

// ---- 3. Reference answers ------------------------------------------------------------------------------
std::vector<std::string> split_factors(const std::string& expr) {
    std::vector<std::string> out;
    const std::string& s = expr;
    std::size_t i = 0;
    auto balanced = [&](std::size_t& k, char open, char close) {
        int depth = 0;
        while (k < s.size()) {
            if (s[k] == open) ++depth;
            else if (s[k] == close && --depth == 0) { ++k; return true; }
            ++k;
        }
        return false;
    };
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '*' || s[i] == '\t')) ++i;
        if (i >= s.size()) break;
        std::size_t start = i;
        if (std::isalpha(static_cast<unsigned char>(s[i]))) {
            while (i < s.size() && ident_char(s[i])) ++i;
            std::size_t j = i;
            while (j < s.size() && s[j] == ' ') ++j;
            if (j < s.size() && s[j] == '(') { i = j; if (!balanced(i, '(', ')')) return {trim(expr)}; }
        } else if (s[i] == '(') {
            if (!balanced(i, '(', ')')) return {trim(expr)};
        } else if (s[i] == '[') {
            if (!balanced(i, '[', ']')) return {trim(expr)};
        } else {
            return {trim(expr)};
        }
        // a power suffix stays with its factor: R(30)^3
        std::size_t j = i;
        while (j < s.size() && s[j] == ' ') ++j;
        if (j < s.size() && s[j] == '^') {
            i = j + 1;
            while (i < s.size() && s[i] == ' ') ++i;
            if (i < s.size() && s[i] == '-') ++i;
            while (i < s.size() && std::isalnum(static_cast<unsigned char>(s[i]))) ++i;
        }
        out.push_back(trim(s.substr(start, i - start)));
    }
    if (out.empty()) out.push_back(trim(expr));
    return out;
}

std::string describe_factor(const std::string& factor) {
    std::string f = tidy(factor);
    auto open = f.find('(');
    std::string name = trim(f.substr(0, open));
    std::string args = open == std::string::npos || f.back() != ')' ? "" : f.substr(open + 1, f.size() - open - 2);
    std::vector<std::string> a;
    {
        int depth = 0;
        std::string cur;
        for (char c : args) {
            if (c == '(') ++depth;
            if (c == ')') --depth;
            if (c == ',' && depth == 0) { a.push_back(trim(cur)); cur.clear(); continue; }
            cur += c;
        }
        if (!trim(cur).empty()) a.push_back(trim(cur));
    }
    std::string deg = "\xC2\xB0";
    if (name == "T" && a.size() == 2) return "translates by (" + a[0] + ", " + a[1] + ")";
    if (name == "S" && a.size() == 1) return "scales by " + a[0];
    if (name == "S" && a.size() == 2) return "scales by (" + a[0] + ", " + a[1] + ")";
    if (name == "S" && a.size() == 4) return "scales by (" + a[0] + ", " + a[1] + ") about (" + a[2] + ", " + a[3] + ")";
    if (name == "R" && a.size() == 1) return "rotates by " + a[0] + (a[0].find("rad") == std::string::npos ? deg : "");
    if (name == "R" && a.size() == 3)
        return "rotates by " + a[0] + (a[0].find("rad") == std::string::npos ? deg : "") + " about (" + a[1] + ", " + a[2] + ")";
    if (name == "H" && a.size() == 2) return "shears by (" + a[0] + ", " + a[1] + ")";
    if (name == "Hx" && a.size() == 1) return "shears x by " + a[0];
    if (name == "Hy" && a.size() == 1) return "shears y by " + a[0];
    if (name == "Rx") return "reflects across the x axis";
    if (name == "Ry") return "reflects across the y axis";
    if (name == "Rl" && a.size() == 1) return "reflects across the line at " + a[0] + deg;
    if (name == "inv" && a.size() == 1) return "undoes " + a[0];
    return "applies " + f;
}

namespace {

// The noun for a factor: "the translation T(3,1)".
std::string noun_factor(const std::string& factor) {
    std::string f = tidy(factor);
    std::string name = trim(f.substr(0, f.find('(')));
    if (name == "T") return "the translation " + f;
    if (name == "S") return "the scale " + f;
    if (name == "R") return "the rotation " + f;
    if (name == "H" || name == "Hx" || name == "Hy") return "the shear " + f;
    if (name == "Rx" || name == "Ry" || name == "Rl") return "the reflection " + f;
    return f;
}

Result<double> eval_param_number(const std::string& text, const Params& p) {
    auto e = substitute_expr(text, p);
    if (!e) return Result<double>::fail(e.error());
    auto v = eval_number(*e);
    if (!v) return Result<double>::fail("\"" + text + "\": " + v.error());
    return v;
}

Result<Mat3> eval_param_transform(const std::string& text, const Params& p, std::string* substituted = nullptr) {
    auto e = substitute_expr(text, p);
    if (!e) return Result<Mat3>::fail(e.error());
    if (substituted) *substituted = tidy(*e);
    auto m = eval_transform(*e);
    if (!m) return Result<Mat3>::fail("\"" + tidy(*e) + "\": " + m.error());
    return m;
}

// Property names the core's classify() can report (choice steps on "preserves").
const std::set<std::string>& known_properties() {
    static const std::set<std::string> p = {"every point", "lengths", "angles", "ratios of lengths", "areas",
                                            "parallel lines", "ratios along a line", "ratios of areas",
                                            "straight lines", "orientation", "the origin", "cross-ratios"};
    return p;
}

}  // namespace

Result<Reference> reference_answer(const Step& step, const Params& params) {
    using R = Result<Reference>;
    Reference ref;
    const AnswerSpec& a = step.answer;
    auto set_factors = [&](const std::vector<std::string>& fs) -> std::string {
        ref.factor_exprs.clear();
        ref.factors.clear();
        for (const auto& f : fs) {
            std::string sub;
            auto m = eval_param_transform(f, params, &sub);
            if (!m) return m.error();
            ref.factor_exprs.push_back(sub);
            ref.factors.push_back(*m);
        }
        return "";
    };
    if (!a.expr.empty() || !a.apply.empty()) {
        const std::string& text = a.expr.empty() ? a.apply : a.expr;
        ref.how = a.expr.empty() ? "apply" : "expr";
        std::string sub;
        auto m = eval_param_transform(text, params, &sub);
        if (!m) return R::fail(m.error());
        ref.matrix = *m;
        ref.expr = sub;
        std::string err = set_factors(a.factors.empty() ? split_factors(sub) : a.factors);
        if (!err.empty()) return R::fail("factors: " + err);
        if (!a.expr.empty()) return ref;
        // apply: the image of a point
        std::vector<double> c;
        for (const auto& s : a.apply_to) {
            auto v = eval_param_number(s, params);
            if (!v) return R::fail("\"to\": " + v.error());
            c.push_back(*v);
        }
        ref.from = Vec3(c[0], c[1], c.size() > 2 ? c[2] : 1.0);
        ref.point = ref.matrix * ref.from;
        return ref;
    }
    if (!a.inverse_of.empty()) {
        ref.how = "inverse";
        std::string sub;
        auto m = eval_param_transform(a.inverse_of, params, &sub);
        if (!m) return R::fail(m.error());
        auto inv = inverse(*m);
        if (!inv) return R::fail("the inverse of " + sub + " does not exist: " + inv.error());
        ref.matrix = *inv;
        // (A B)^-1 = B^-1 A^-1: the factors of the inverse are the inverted factors, reversed
        std::vector<std::string> fs = a.factors;
        if (fs.empty()) {
            auto parts = split_factors(sub);
            for (auto it = parts.rbegin(); it != parts.rend(); ++it) fs.push_back("inv(" + *it + ")");
        }
        std::string err = set_factors(fs);
        if (!err.empty()) return R::fail("factors: " + err);
        ref.expr = join_factors(ref.factor_exprs);
        return ref;
    }
    if (!a.solve_from.empty()) {
        ref.how = "solve";
        std::vector<double> from, to;
        for (const auto& s : a.solve_from) {
            auto v = eval_param_number(s, params);
            if (!v) return R::fail("solve.from: " + v.error());
            from.push_back(*v);
        }
        for (const auto& s : a.solve_to) {
            auto v = eval_param_number(s, params);
            if (!v) return R::fail("solve.to: " + v.error());
            to.push_back(*v);
        }
        std::size_t n = from.size() / 2;
        if (n == 3) {
            std::array<PointPair, 3> pp;
            for (std::size_t k = 0; k < 3; ++k) pp[k] = {Vec2(from[2 * k], from[2 * k + 1]), Vec2(to[2 * k], to[2 * k + 1])};
            auto m = solve_affine(pp);
            if (!m) return R::fail("solve: " + m.error());
            ref.matrix = *m;
        } else if (n == 4) {
            std::array<PointPair, 4> pp;
            for (std::size_t k = 0; k < 4; ++k) pp[k] = {Vec2(from[2 * k], from[2 * k + 1]), Vec2(to[2 * k], to[2 * k + 1])};
            auto m = solve_projective(pp);
            if (!m) return R::fail("solve: " + m.error());
            ref.matrix = *m;
        } else {
            return R::fail("solve needs 3 or 4 point pairs");
        }
        if (!a.factors.empty()) {
            std::string err = set_factors(a.factors);
            if (!err.empty()) return R::fail("factors: " + err);
            ref.expr = join_factors(ref.factor_exprs);
        }
        return ref;
    }
    if (!a.classify.empty() || !a.preserves.empty() || !a.invertible.empty()) {
        const std::string& text = !a.classify.empty() ? a.classify : !a.preserves.empty() ? a.preserves : a.invertible;
        std::string sub;
        auto m = eval_param_transform(text, params, &sub);
        if (!m) return R::fail(m.error());
        ref.matrix = *m;
        ref.expr = sub;
        if (!a.classify.empty()) {
            ref.how = "classify";
            ref.choice = {kind_name(classify(*m).kind)};
        } else if (!a.preserves.empty()) {
            ref.how = "preserves";
            auto c = classify(*m);
            for (const auto& p : c.preserves)
                for (const auto& op : step.options)
                    if (op.id == p) ref.choice.push_back(p);
        } else {
            ref.how = "invertible";
            ref.choice = {inverse(*m).ok() ? "yes" : "no"};
        }
        std::sort(ref.choice.begin(), ref.choice.end());
        return ref;
    }
    if (!a.correct.empty()) {
        ref.how = "correct";
        ref.choice = a.correct;
        std::sort(ref.choice.begin(), ref.choice.end());
        return ref;
    }
    if (!a.ifs_maps.empty()) {
        ref.how = "maps";
        for (const auto& m : a.ifs_maps) {
            std::string sub;
            auto mm = eval_param_transform(m, params, &sub);
            if (!mm) return R::fail(mm.error());
            ref.ifs_maps.push_back(*mm);
            ref.factor_exprs.push_back(sub);
        }
        return ref;
    }
    return R::fail("the step has no answer");
}

// ---- 4. Mistakes ------------------------------------------------------------------------------------
// (mistake_ids() and is_builtin_mistake() live in worksheet.cpp, beside the schema that checks them.)
namespace {

struct Candidate {
    std::string id;
    Mat3 m{1.0};
    std::string message;
};

Result<Mat3> rewritten(const Reference& ref, int mode) {
    if (ref.expr.empty()) return Result<Mat3>::fail("the answer is not an expression with a rotation R(...)");
    std::string e = rewrite_rotations(ref.expr, mode);
    if (e.empty()) return Result<Mat3>::fail("the answer has no rotation R(...)");
    auto m = eval_transform(e);
    if (!m) return Result<Mat3>::fail("cannot evaluate " + e + ": " + m.error());
    return m;
}

std::string reversed_message(const Reference& ref) {
    const auto& f = ref.factor_exprs;
    std::string first_asked = tidy(f.back()), then_asked = tidy(f.front());
    std::vector<std::string> rev(f.rbegin(), f.rend());
    if (f.size() == 2)
        return "The order is reversed: your matrix " + describe_factor(f.front()) + " first and then " +
               describe_factor(f.back()) + " (that is " + tidy(join_factors(rev)) + "). This step applies " +
               noun_factor(first_asked) + " first, then " + noun_factor(then_asked) +
               ". With p' = M p the transform applied first stands on the right: " + tidy(join_factors(f)) + ".";
    return "The order is reversed: your matrix applies " + noun_factor(then_asked) + " first (that is " +
           tidy(join_factors(rev)) + "). This step applies " + noun_factor(first_asked) +
           " first and " + noun_factor(then_asked) + " last; the transform applied first stands on the right: " +
           tidy(join_factors(f)) + ".";
}

std::vector<Candidate> candidates(const Reference& ref, const Step& step, const Params& params) {
    std::vector<Candidate> out;
    const Mat3& e = ref.matrix;
    // 1. the author's own mistakes with explicit answers come first
    for (const auto& mk : step.mistakes) {
        if (mk.answer.empty()) continue;
        auto m = eval_param_transform(mk.answer, params);
        if (!m) continue;
        std::string msg = mk.message;
        if (!msg.empty()) {
            auto t = substitute_text(msg, params);
            if (t) msg = *t;
        }
        out.push_back({mk.id, *m, msg});
    }
    const auto& f = ref.factor_exprs;
    if (ref.factors.size() >= 2) {
        std::vector<Mat3> rev(ref.factors.rbegin(), ref.factors.rend());
        out.push_back({"reversed_order", product(rev), reversed_message(ref)});
        for (std::size_t k = 0; k < ref.factors.size(); ++k) {
            std::vector<Mat3> rest;
            for (std::size_t j = 0; j < ref.factors.size(); ++j)
                if (j != k) rest.push_back(ref.factors[j]);
            out.push_back({"missing_factor", product(rest),
                           "Your matrix leaves out " + noun_factor(f[k]) + ": it is the product of the other factors only. "
                           "The answer multiplies all of " + tidy(join_factors(f)) + "."});
        }
    }
    if (auto m = rewritten(ref, 0))
        out.push_back({"wrong_direction", *m,
                       "The rotation turns the wrong way. Positive angles turn counter-clockwise: "
                       "R(\xCE\xB8) = [cos \xCE\xB8, \xE2\x88\x92sin \xCE\xB8; sin \xCE\xB8, cos \xCE\xB8] \xE2\x80\x94 the minus sign belongs to the "
                       "sin in the first row. Your matrix rotates clockwise."});
    if (auto m = rewritten(ref, 1)) {
        bool had_rad = ref.expr.find("rad") != std::string::npos;
        out.push_back({"degrees_radians", *m,
                       had_rad ? "The angle is in the wrong unit: it is given in radians, but your matrix reads the number as degrees."
                                 " Convert first (\xCF\x80 rad = 180\xC2\xB0), or write it with 'rad' in a cell, e.g. cos(pi/4 rad)."
                               : "The angle is in the wrong unit: it is in degrees, but your numbers are the sin and cos of that many "
                                 "radians (a calculator in radian mode). cos(45\xC2\xB0) = 0.7071 while cos(45 rad) = 0.5253. "
                                 "Switch to degrees \xE2\x80\x94 or type cos(45) in a cell: cells read angles in degrees."});
    }
    if (is_affine(e) && (std::fabs(at(e, 0, 2)) > 1e-12 || std::fabs(at(e, 1, 2)) > 1e-12)) {
        Mat3 rv = e;
        set(rv, 2, 0, at(e, 0, 2));
        set(rv, 2, 1, at(e, 1, 2));
        set(rv, 0, 2, 0);
        set(rv, 1, 2, 0);
        out.push_back({"row_vector", rv,
                       "The translation is in the bottom row: that is the row-vector convention (p' = p M, used by some "
                       "books and by DirectX). This course uses column vectors, p' = M p, so the translation goes in the "
                       "last column (tx, ty, 1)\xE1\xB5\x80 and the bottom row stays 0 0 1."});
    }
    if (auto inv = inverse(e))
        out.push_back({"inverse", *inv,
                       "That is the inverse of the answer: it undoes the transform instead of doing it. "
                       "Check each direction: a translation by (+tx, +ty) puts +tx, +ty in the last column; "
                       "a rotation by +\xCE\xB8 turns counter-clockwise."});
    out.push_back({"transpose", transpose3(e),
                   "Your matrix is the transpose of the answer: rows and columns are swapped. Row 1 holds the "
                   "coefficients of x' = a x + b y + c, so (a b c) is the first row and the translation is the last column."});
    return out;
}

}  // namespace

Result<Mat3> mistaken_matrix(const std::string& id, const Reference& ref) {
    using R = Result<Mat3>;
    const Mat3& e = ref.matrix;
    auto differs = [&](const Mat3& m, const std::string& why) -> R {
        if (same(m, e)) return R::fail(id + " gives the same matrix as the answer here (" + why + ")");
        return m;
    };
    if (id == "transpose") return differs(transpose3(e), "the answer is symmetric");
    if (id == "reversed_order") {
        if (ref.factors.size() < 2) return R::fail("reversed_order needs an answer that is a product of 2 or more factors");
        std::vector<Mat3> rev(ref.factors.rbegin(), ref.factors.rend());
        return differs(product(rev), "the factors commute");
    }
    if (id == "missing_factor") {
        if (ref.factors.size() < 2) return R::fail("missing_factor needs an answer that is a product of 2 or more factors");
        std::vector<Mat3> rest(ref.factors.begin() + 1, ref.factors.end());
        return differs(product(rest), "the first factor is the identity");
    }
    if (id == "inverse") {
        auto inv = inverse(e);
        if (!inv) return R::fail("the answer has no inverse");
        return differs(*inv, "the answer is its own inverse");
    }
    if (id == "wrong_direction") {
        auto m = rewritten(ref, 0);
        if (!m) return m;
        return differs(*m, "the rotation is by 0 or 180 degrees");
    }
    if (id == "degrees_radians") {
        auto m = rewritten(ref, 1);
        if (!m) return m;
        return differs(*m, "the angle is 0");
    }
    if (id == "row_vector") {
        if (!is_affine(e)) return R::fail("row_vector needs an affine answer");
        if (std::fabs(at(e, 0, 2)) < 1e-12 && std::fabs(at(e, 1, 2)) < 1e-12)
            return R::fail("row_vector needs an answer with a translation");
        Mat3 rv = e;
        set(rv, 2, 0, at(e, 0, 2));
        set(rv, 2, 1, at(e, 1, 2));
        set(rv, 0, 2, 0);
        set(rv, 1, 2, 0);
        return rv;
    }
    if (id == "homogeneous_row") {
        if (!is_affine(e)) return R::fail("homogeneous_row needs an affine answer (bottom row 0 0 1)");
        Mat3 m = e;
        set(m, 2, 2, 0);  // the bottom row left empty
        return m;
    }
    if (id == "sign_error") {
        // flip the most telling non-zero entry: a translation, else an off-diagonal, else a diagonal one
        static const int order[][2] = {{0, 2}, {1, 2}, {0, 1}, {1, 0}, {0, 0}, {1, 1}};
        for (const auto& rc : order)
            if (std::fabs(at(e, rc[0], rc[1])) > 1e-9) {
                Mat3 m = e;
                set(m, rc[0], rc[1], -at(e, rc[0], rc[1]));
                return m;
            }
        return R::fail("sign_error needs a non-zero entry in the first two rows");
    }
    if (id == "scaled") {
        if (!is_affine(e)) return R::fail("scaled applies to affine answers");
        return Mat3(e * 2.0);
    }
    if (id == "direction_point") return R::fail("direction_point applies to point steps");
    return R::fail("unknown mistake id \"" + id + "\"");
}

std::vector<Diagnosis> diagnose_matrix(const Mat3& given, const Reference& ref, const Step& step, const Params& params) {
    std::vector<Diagnosis> out;
    auto add = [&](const std::string& id, const std::string& msg) {
        for (const auto& d : out)
            if (d.id == id) return;
        out.push_back({id, msg});
    };
    // the given answer, compared in the step's own way (projective = up to scale)
    for (const auto& c : candidates(ref, step, params)) {
        if (same(c.m, ref.matrix)) continue;  // this mistake changes nothing here
        if (compare_matrix(given, c.m, step.tol, step.projective).correct) {
            std::string msg = c.message;
            if (msg.empty()) {
                for (const auto& mk : step.mistakes)
                    if (mk.id == c.id && !mk.message.empty()) msg = mk.message;
            }
            add(c.id, msg);
        }
    }
    MatrixVerdict v = compare_matrix(given, ref.matrix, step.tol, step.projective);
    // structural mistakes: the bottom row
    if (is_affine(ref.matrix) && !step.projective) {
        bool top_ok = true, bottom_bad = false, bottom_zero = true;
        for (int c = 0; c < 3; ++c) {
            top_ok = top_ok && !v.wrong[c] && !v.wrong[3 + c];
            bottom_bad = bottom_bad || v.wrong[6 + c];
            bottom_zero = bottom_zero && std::fabs(at(given, 2, c)) < 1e-12;
        }
        if (top_ok && bottom_bad)
            add("homogeneous_row", bottom_zero
                                       ? "The bottom row is missing: an affine transform in homogeneous coordinates has "
                                         "the bottom row 0 0 1, which keeps w = 1. Your first two rows are right."
                                       : "The bottom row must be 0 0 1 for an affine transform (it keeps w = 1, so points "
                                         "stay points). Your first two rows are right.");
    }
    // one entry with the wrong sign
    if (v.wrong_count == 1) {
        for (int k = 0; k < 9; ++k)
            if (v.wrong[k]) {
                int r = k / 3, c = k % 3;
                double want = at(ref.matrix, r, c);
                if (std::fabs(want) > 1e-9 && close(-v.scale * at(given, r, c), want, step.tol))
                    add("sign_error", "Almost: one entry has the wrong sign, " + cell_name(r, c) +
                                          ". Everything else is right.");
            }
    }
    // a multiple of the answer where the normalized form is asked
    if (!step.projective && is_affine(ref.matrix)) {
        MatrixVerdict s = compare_matrix(given, ref.matrix, step.tol, true);
        if (s.correct && std::fabs(s.scale - 1) > 1e-6 && s.scale != 0)
            add("scaled", "Your matrix is " + num(1 / s.scale) + " times the answer. As homogeneous coordinates that is "
                          "the same transform, but write it with the bottom row 0 0 1 (divide every entry by " +
                              num(1 / s.scale) + ").");
    }
    // prefer the author's custom mistakes, then the specific built-ins, then the generic ones
    static const std::vector<std::string> priority = {"reversed_order", "missing_factor", "wrong_direction", "degrees_radians",
                                                      "row_vector",     "inverse",        "transpose",       "homogeneous_row",
                                                      "sign_error",     "scaled"};
    auto rank = [&](const std::string& id) {
        for (std::size_t k = 0; k < priority.size(); ++k)
            if (priority[k] == id) return static_cast<int>(k) + 1;
        return 0;  // custom ids first
    };
    std::stable_sort(out.begin(), out.end(), [&](const Diagnosis& a, const Diagnosis& b) { return rank(a.id) < rank(b.id); });
    return out;
}

Result<Vec3> mistaken_point(const std::string& id, const Reference& ref) {
    using R = Result<Vec3>;
    Vec3 want = ref.point;
    auto differs = [&](const Vec3& p, const std::string& why) -> R {
        if (glm::length(p - want) < 1e-9 * (1 + glm::length(want))) return R::fail(id + " gives the same point here (" + why + ")");
        return p;
    };
    if (id == "no_divide") {
        if (std::fabs(want.z - 1) < 1e-9 || std::fabs(want.z) < 1e-12)
            return R::fail("no_divide needs an image with w other than 0 and 1");
        return Vec3(want.x, want.y, 1.0);
    }
    if (id == "direction_point") {
        Vec3 d(ref.from.x, ref.from.y, 0.0);
        Vec3 img = ref.matrix * d;
        return differs(Vec3(img.x, img.y, 1.0) * (want.z != 0 ? want.z : 1.0), "the transform has no translation");
    }
    if (id == "sign_error") {
        for (int i = 0; i < 2; ++i)
            if (std::fabs(want[i]) > 1e-9) {
                Vec3 p = want;
                p[i] = -p[i];
                return p;
            }
        return R::fail("sign_error needs a non-zero coordinate");
    }
    auto m = mistaken_matrix(id == "row_vector" ? "transpose" : id, ref);
    if (!m) return R::fail(m.error());
    return differs(*m * ref.from, "the wrong matrix maps this point to the same place");
}

std::vector<Diagnosis> diagnose_point(const Vec3& given, const Reference& ref, const Step& step, const Params& params) {
    std::vector<Diagnosis> out;
    auto add = [&](const std::string& id, const std::string& msg) {
        for (const auto& d : out)
            if (d.id == id) return;
        out.push_back({id, msg});
    };
    const bool proj = step.homogeneous;
    auto matches = [&](const Vec3& wrong) {
        Vec3 w = wrong;
        if (!proj) {
            if (std::fabs(w.z) < 1e-12) return false;
            w = Vec3(w.x / w.z, w.y / w.z, 1.0);
        }
        if (glm::length(w - (proj ? ref.point : Vec3(ref.point.x / ref.point.z, ref.point.y / ref.point.z, 1.0))) < 1e-9)
            return false;  // the mistake changes nothing here
        return same_point(given, w, step.tol, proj);
    };
    for (const auto& mk : step.mistakes) {
        if (mk.answer.empty()) continue;
        auto m = eval_param_transform(mk.answer, params);
        if (!m) continue;
        if (matches(*m * ref.from)) {
            auto t = substitute_text(mk.message, params);
            add(mk.id, t ? *t : mk.message);
        }
    }
    {
        Vec3 img = ref.matrix * Vec3(ref.from.x, ref.from.y, 0.0);
        bool translates = std::fabs(at(ref.matrix, 0, 2)) > 1e-12 || std::fabs(at(ref.matrix, 1, 2)) > 1e-12;
        if (translates && ref.from.z != 0 && matches(Vec3(img.x, img.y, 1.0) * ref.from.z))
            add("direction_point", "You treated the point as a direction (w = 0), so the translation was dropped. "
                                   "A point has w = 1: (x, y, 1), and the last column of M adds the translation.");
    }
    for (const auto& c : candidates(ref, step, params)) {
        if (c.id == "transpose" || c.id == "row_vector") {
            if (matches(c.m * ref.from) && c.id == "transpose")
                add("row_vector", "You multiplied the point as a row, p M (the row-vector convention). Here points are "
                                  "columns: p' = M p, so the new x is row 1 of M times (x, y, 1).");
            continue;
        }
        if (c.message.empty()) continue;
        if (matches(c.m * ref.from)) add(c.id, c.message);
    }
    if (!proj && std::fabs(ref.point.z - 1) > 1e-9 && std::fabs(ref.point.z) > 1e-12 &&
        same_point(given, Vec3(ref.point.x, ref.point.y, 1.0), step.tol, false))
        add("no_divide", "You stopped at (x, y, w) with w = " + num(ref.point.z) +
                             ": divide x and y by w to get the point in the plane (homogenize).");
    // one coordinate with the wrong sign
    Vec3 want = proj ? ref.point : Vec3(ref.point.x / ref.point.z, ref.point.y / ref.point.z, 1.0);
    for (int i = 0; i < (proj ? 3 : 2); ++i) {
        Vec3 p = want;
        p[i] = -p[i];
        if (std::fabs(want[i]) > 1e-9 && same_point(given, p, step.tol, proj)) {
            static const char* names[] = {"x", "y", "w"};
            add("sign_error", std::string("Almost: the ") + names[i] + " coordinate has the wrong sign.");
        }
    }
    return out;
}

// ---- 5. Checking a step -------------------------------------------------------------------------------
namespace {

json fail_json(const std::string& msg) { return {{"ok", false}, {"error", msg}}; }

json rows_json(const Mat3& m) { return matrix_rows(m); }

json base_result(const Worksheet& ws, const Step& step, int attempts, bool correct) {
    int wrong = attempts + (correct ? 0 : 1);
    json r;
    r["ok"] = true;
    r["correct"] = correct;
    r["cell_errors"] = json::array();
    r["wrong_cells"] = json::array();
    r["diagnosis"] = nullptr;
    r["also"] = json::array();
    r["hint_available"] = !step.hints.empty();
    r["solution_available"] = step.kind != StepKind::Explore;
    r["offer_hint"] = !correct && !step.hints.empty() && wrong >= ws.hint_after;
    r["offer_solution"] = !correct && step.kind != StepKind::Explore && wrong >= ws.solution_after;
    r["other_way"] = nullptr;
    return r;
}

void put_diagnoses(json& r, const std::vector<Diagnosis>& ds) {
    if (ds.empty()) return;
    r["diagnosis"] = {{"id", ds[0].id}, {"message", ds[0].message}};
    for (std::size_t k = 1; k < ds.size(); ++k) r["also"].push_back(ds[k].id);
}

std::string rendered(const std::string& text, const Params& p) {
    if (text.empty()) return "";
    json segs = render_text(text, p);
    std::string s;
    for (const auto& g : segs) s += g.value("text", "");
    return s;
}

// The check of a matrix-like answer already read into `given` (form: "matrix" or "expression").
json check_matrix_value(const Worksheet& ws, const Step& step, const Reference& ref, const Params& p,
                        const Mat3& given, const std::string& form, int attempts) {
    MatrixVerdict v = compare_matrix(given, ref.matrix, step.tol, step.projective);
    json r = base_result(ws, step, attempts, v.correct);
    r["form"] = form;
    r["value"] = {{"matrix", rows_json(given)}};
    if (v.correct) {
        r["message"] = step.projective && std::fabs(v.scale - 1) > 1e-9
                           ? "Correct \xE2\x80\x94 your matrix is a multiple of the answer, which is the same projective transform."
                           : "Correct.";
        // "solve it another way": offer the other form
        std::string explanation = rendered(step.other_way, p);
        if (step.accept.size() > 1 || !explanation.empty()) {
            json o;
            if (form == "matrix" && !ref.expr.empty()) {
                o["form"] = "expression";
                o["text"] = tidy(ref.expr);
            } else {
                o["form"] = "matrix";
                o["matrix"] = rows_json(ref.matrix);
                o["mathml"] = mathml_matrix(matrix_rows(ref.matrix));
            }
            o["explanation"] = explanation;
            r["other_way"] = o;
        }
        return r;
    }
    for (int k = 0; k < 9; ++k)
        if (v.wrong[k]) r["wrong_cells"].push_back({k / 3, k % 3});
    put_diagnoses(r, diagnose_matrix(given, ref, step, p));
    r["message"] = "Not yet \xE2\x80\x94 " + std::to_string(v.wrong_count) + (v.wrong_count == 1 ? " cell is" : " cells are") +
                   " wrong (marked).";
    return r;
}

json check_point_value(const Worksheet& ws, const Step& step, const Reference& ref, const Params& p, const Vec3& given,
                       int attempts) {
    const bool proj = step.homogeneous;
    Vec3 want = ref.point;
    if (!proj) {
        if (std::fabs(want.z) < 1e-12) return fail_json("the image is a point at infinity: make this step \"homogeneous\"");
        want = Vec3(want.x / want.z, want.y / want.z, 1.0);
    }
    bool ok = same_point(given, want, step.tol, proj);
    json r = base_result(ws, step, attempts, ok);
    r["form"] = "point";
    r["value"] = {{"point", proj ? json{given.x, given.y, given.z} : json{given.x, given.y}}};
    r["wrong_coords"] = json::array();
    if (ok) {
        r["message"] = "Correct.";
        std::string explanation = rendered(step.other_way, p);
        if (!explanation.empty()) r["other_way"] = {{"form", "text"}, {"explanation", explanation}};
        return r;
    }
    double k = 1;
    if (proj && glm::dot(given, given) > 0) k = glm::dot(given, want) / glm::dot(given, given);
    for (int i = 0; i < (proj ? 3 : 2); ++i)
        if (!close(k * given[i], want[i], step.tol)) r["wrong_coords"].push_back(i);
    put_diagnoses(r, diagnose_point(given, ref, step, p));
    r["message"] = "Not yet \xE2\x80\x94 that is not where the point goes.";
    return r;
}

Result<Mat3> read_matrix_answer(const json& answer, std::string& form, json& cell_errors) {
    if (answer.contains("expression")) {
        form = "expression";
        if (!answer["expression"].is_string()) return Result<Mat3>::fail("\"expression\" must be a string");
        std::string t = trim(answer["expression"].get<std::string>());
        if (t.empty()) return Result<Mat3>::fail("the expression is empty");
        auto m = eval_transform(t);
        if (!m) return Result<Mat3>::fail(m.error(), m.column());
        return m;
    }
    if (answer.contains("cells") || answer.contains("matrix")) {
        form = "matrix";
        ReadCells rc = read_cells(answer.contains("cells") ? answer["cells"] : answer["matrix"]);
        if (!rc.ok) {
            for (const auto& e : rc.errors) cell_errors.push_back({{"row", e.row}, {"col", e.col}, {"message", e.message}});
            return Result<Mat3>::fail(rc.errors.size() == 1 ? rc.errors[0].message
                                                            : std::to_string(rc.errors.size()) + " cells cannot be read");
        }
        return rc.m;
    }
    form = "";
    return Result<Mat3>::fail("the answer needs \"cells\", \"matrix\" or \"expression\"");
}

// IFS coverage overlap of the student's maps vs the target maps.
json check_ifs(const Worksheet& ws, const Step& step, const Reference& ref, const json& answer, int attempts) {
    if (!answer.contains("maps") || !answer["maps"].is_array()) return fail_json("the answer needs \"maps\": [...]");
    const json& maps = answer["maps"];
    std::vector<Mat3> given;
    json errors = json::array();
    for (std::size_t k = 0; k < maps.size(); ++k) {
        if (maps[k].is_string()) {
            auto m = eval_transform(maps[k].get<std::string>());
            if (!m) errors.push_back({{"map", k}, {"message", "map " + std::to_string(k + 1) + ": " + m.error()}});
            else given.push_back(*m);
        } else {
            ReadCells rc = read_cells(maps[k]);
            if (!rc.ok) errors.push_back({{"map", k}, {"message", "map " + std::to_string(k + 1) + ": " + rc.errors[0].message}});
            else given.push_back(rc.m);
        }
    }
    json r = base_result(ws, step, attempts, false);
    r["form"] = "maps";
    r["map_errors"] = errors;
    if (!errors.empty()) {
        r["message"] = errors[0]["message"];
        return r;
    }
    int n = static_cast<int>(given.size());
    if (n < step.min_maps || n > step.max_maps) {
        r["message"] = "Give " + (step.min_maps == step.max_maps ? std::to_string(step.min_maps)
                                                                 : std::to_string(step.min_maps) + " to " + std::to_string(step.max_maps)) +
                       " maps (you gave " + std::to_string(n) + ").";
        r["diagnosis"] = {{"id", "map_count"}, {"message", r["message"]}};
        return r;
    }
    auto make = [](const std::vector<Mat3>& ms) {
        Ifs f;
        f.name = "worksheet";
        f.mode = ProbMode::Det;
        for (const auto& m : ms) f.maps.push_back(map_from_mat3(m, 1));
        return f;
    };
    Ifs target = make(ref.ifs_maps), mine = make(given);
    for (std::size_t k = 0; k < given.size(); ++k) {
        if (!is_affine(given[k])) {
            r["message"] = "Map " + std::to_string(k + 1) + " is not affine: its bottom row must be 0 0 1.";
            r["diagnosis"] = {{"id", "homogeneous_row"}, {"message", r["message"]}};
            return r;
        }
        double f = contraction_factor(mine.maps[k], 2);
        if (!(f < 1)) {
            r["message"] = "Map " + std::to_string(k + 1) + " does not shrink (contraction factor " + num(f) +
                           " \xE2\x89\xA5 1): every map of an IFS must be a contraction, or the points run away.";
            r["diagnosis"] = {{"id", "non_contractive"}, {"message", r["message"]}, {"map", k}};
            return r;
        }
    }
    auto bounds = attractor_bounds(target, 60000, 7);
    if (!bounds) return fail_json("the target IFS cannot be framed: " + bounds.error());
    Bounds2 view = frame_view(bounds->padded(0.05), 96, 96, 0.05);
    auto a = coverage_mask(target, 96, 96, view, 300000, 11);
    auto b = coverage_mask(mine, 96, 96, view, 300000, 13);
    if (!a || !b) return fail_json(!a ? a.error() : b.error());
    double overlap = iou(dilate(*a, 1), dilate(*b, 1));
    r["overlap"] = overlap;
    r["correct"] = overlap >= step.threshold;
    r["offer_hint"] = !r["correct"].get<bool>() && !step.hints.empty() && attempts + 1 >= ws.hint_after;
    r["offer_solution"] = !r["correct"].get<bool>() && attempts + 1 >= ws.solution_after;
    if (r["correct"].get<bool>()) {
        r["message"] = "Correct \xE2\x80\x94 your attractor covers the target (overlap " + num(overlap * 100) + "%).";
    } else {
        r["message"] = "Not yet \xE2\x80\x94 your attractor overlaps the target by " + num(std::round(overlap * 100)) +
                       "%; " + num(std::round(step.threshold * 100)) + "% is needed.";
        r["diagnosis"] = {{"id", "low_overlap"},
                          {"message", "Compare the two pictures: each map should carry the whole target onto one of its "
                                      "self-similar pieces. Check the scale and where each piece sits (the translation)."}};
    }
    return r;
}

}  // namespace

json check_step(const Worksheet& ws, std::uint32_t variant, int step_index, const json& answer, int attempts) {
    if (step_index < 0 || step_index >= static_cast<int>(ws.steps.size()))
        return fail_json("no step " + std::to_string(step_index) + " (0-based) in worksheet " + ws.id);
    if (!answer.is_object()) return fail_json("the answer must be a JSON object");
    const Step& step = ws.steps[step_index];
    auto params = variant_params(ws, variant);
    if (!params) return fail_json(params.error());
    if (step.kind == StepKind::Explore) {
        json r = base_result(ws, step, attempts, true);
        r["form"] = "explore";
        r["message"] = "Done.";
        return r;
    }
    auto ref = reference_answer(step, *params);
    if (!ref) return fail_json("this step's answer cannot be computed: " + ref.error());
    switch (step.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate: {
            std::string form;
            json cell_errors = json::array();
            auto m = read_matrix_answer(answer, form, cell_errors);
            if (!form.empty() && std::find(step.accept.begin(), step.accept.end(), form) == step.accept.end()) {
                json r = base_result(ws, step, attempts, false);
                r["form"] = form;
                r["message"] = "This step asks for " + std::string(step.accept[0] == "matrix" ? "a matrix" : "an expression such as T(3,1) S(2,2)") + ".";
                return r;
            }
            if (!m) {
                json r = base_result(ws, step, attempts, false);
                r["form"] = form;
                r["cell_errors"] = cell_errors;
                r["message"] = m.error();
                if (m.column() > 0) r["column"] = m.column();
                r["offer_hint"] = false;
                r["offer_solution"] = false;
                r["input_error"] = true;
                return r;
            }
            return check_matrix_value(ws, step, *ref, *params, *m, form, attempts);
        }
        case StepKind::Point: {
            if (!answer.contains("point") || !answer["point"].is_array())
                return fail_json("the answer needs \"point\": [x, y]");
            const json& pt = answer["point"];
            std::size_t dims = step.homogeneous ? 3 : 2;
            json r = base_result(ws, step, attempts, false);
            r["form"] = "point";
            r["wrong_coords"] = json::array();
            if (pt.size() != dims) {
                r["message"] = "Give " + std::string(dims == 3 ? "x, y and w" : "x and y") + ".";
                r["input_error"] = true;
                r["offer_hint"] = false;
                r["offer_solution"] = false;
                return r;
            }
            Vec3 g(0.0, 0.0, 1.0);
            static const char* names[] = {"x", "y", "w"};
            for (std::size_t i = 0; i < dims; ++i) {
                double v = 0;
                if (pt[i].is_number()) v = pt[i].get<double>();
                else if (pt[i].is_string()) {
                    auto n = eval_number(trim(pt[i].get<std::string>()));
                    if (!n) {
                        r["cell_errors"].push_back({{"row", 0}, {"col", i}, {"message", std::string(names[i]) + ": " + n.error()}});
                        continue;
                    }
                    v = *n;
                } else {
                    r["cell_errors"].push_back({{"row", 0}, {"col", i}, {"message", std::string(names[i]) + " must be a number"}});
                    continue;
                }
                g[static_cast<int>(i)] = v;
            }
            if (!r["cell_errors"].empty()) {
                r["message"] = r["cell_errors"][0]["message"];
                r["input_error"] = true;
                r["offer_hint"] = false;
                r["offer_solution"] = false;
                return r;
            }
            return check_point_value(ws, step, *ref, *params, g, attempts);
        }
        case StepKind::Choice: {
            if (!answer.contains("choice") || !answer["choice"].is_array()) return fail_json("the answer needs \"choice\": [ids]");
            std::vector<std::string> chosen;
            for (const auto& c : answer["choice"])
                if (c.is_string()) chosen.push_back(c.get<std::string>());
            std::sort(chosen.begin(), chosen.end());
            chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
            bool ok = chosen == ref->choice;
            json r = base_result(ws, step, attempts, ok);
            r["form"] = "choice";
            r["value"] = {{"choice", chosen}};
            r["wrong_options"] = json::array();
            if (chosen.empty()) {
                r["message"] = step.multiple ? "Choose one or more options." : "Choose an option.";
                r["input_error"] = true;
                r["offer_hint"] = false;
                r["offer_solution"] = false;
                return r;
            }
            if (ok) {
                r["message"] = "Correct.";
                std::string explanation = rendered(step.other_way, *params);
                if (!explanation.empty()) r["other_way"] = {{"form", "text"}, {"explanation", explanation}};
                return r;
            }
            int missing = 0;
            for (const auto& id : ref->choice)
                if (!std::binary_search(chosen.begin(), chosen.end(), id)) ++missing;
            std::vector<Diagnosis> ds;
            for (const auto& id : chosen)
                if (!std::binary_search(ref->choice.begin(), ref->choice.end(), id)) {
                    r["wrong_options"].push_back(id);
                    for (const auto& op : step.options)
                        if (op.id == id && !op.feedback.empty()) ds.push_back({"option:" + id, rendered(op.feedback, *params)});
                }
            put_diagnoses(r, ds);
            if (step.multiple) {
                std::string msg = "Not yet \xE2\x80\x94 ";
                int wrong = static_cast<int>(r["wrong_options"].size());
                if (wrong) msg += std::to_string(wrong) + (wrong == 1 ? " choice is" : " choices are") + " wrong (marked)";
                if (wrong && missing) msg += " and ";
                if (missing) msg += std::to_string(missing) + (missing == 1 ? " right option is" : " right options are") + " missing";
                r["message"] = msg + ".";
                r["missing"] = missing;
            } else {
                r["message"] = "Not yet \xE2\x80\x94 that is not the right option.";
            }
            return r;
        }
        case StepKind::Ifs: return check_ifs(ws, step, *ref, answer, attempts);
        case StepKind::Explore: break;
    }
    return fail_json("unknown step kind");
}

// ---- 6. Worked solutions -------------------------------------------------------------------------------
json product_steps(const Mat3& left, const Mat3& right, const std::string& left_label, const std::string& right_label) {
    json p;
    p["left_label"] = left_label;
    p["right_label"] = right_label;
    p["left"] = rows_json(left);
    p["right"] = rows_json(right);
    Mat3 res = left * right;
    p["result"] = rows_json(res);
    p["mathml"] = {{"left", mathml_matrix(matrix_rows(left))}, {"right", mathml_matrix(matrix_rows(right))},
                   {"result", mathml_matrix(matrix_rows(res))}};
    p["entries"] = json::array();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            json terms = json::array();
            std::string text;
            for (int k = 0; k < 3; ++k) {
                double a = at(left, r, k), b = at(right, k, c);
                terms.push_back({std::fabs(a) < 1e-15 ? 0.0 : a, std::fabs(b) < 1e-15 ? 0.0 : b});
                text += (k ? " + " : "") + num(a) + "\xC2\xB7" + num(b);
            }
            text += " = " + num(at(res, r, c));
            p["entries"].push_back({{"row", r}, {"col", c}, {"terms", terms}, {"text", text}, {"value", at(res, r, c)}});
        }
    return p;
}

json solution(const Worksheet& ws, std::uint32_t variant, int step_index) {
    if (step_index < 0 || step_index >= static_cast<int>(ws.steps.size()))
        return fail_json("no step " + std::to_string(step_index) + " (0-based) in worksheet " + ws.id);
    const Step& step = ws.steps[step_index];
    auto params = variant_params(ws, variant);
    if (!params) return fail_json(params.error());
    json out;
    out["ok"] = true;
    out["kind"] = kind_name(step.kind);
    out["text"] = render_text(step.explanation, *params);
    out["products"] = json::array();
    out["point"] = nullptr;
    out["equations"] = json::array();
    if (step.kind == StepKind::Explore) {
        out["answer"] = nullptr;
        return out;
    }
    auto ref = reference_answer(step, *params);
    if (!ref) return fail_json(ref.error());
    auto products_of = [&](const Reference& rf) {
        if (rf.factors.size() < 2) return;
        // right to left: the rightmost factor is applied first
        Mat3 acc = rf.factors.back();
        std::string label = tidy(rf.factor_exprs.back());
        for (int k = static_cast<int>(rf.factors.size()) - 2; k >= 0; --k) {
            std::string l = tidy(rf.factor_exprs[k]);
            out["products"].push_back(product_steps(rf.factors[k], acc, l, label));
            acc = rf.factors[k] * acc;
            label = l + " " + label;
        }
    };
    switch (step.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate: {
            out["answer"] = {{"matrix", rows_json(ref->matrix)}, {"mathml", mathml_matrix(matrix_rows(ref->matrix))},
                             {"expression", ref->expr.empty() ? json(nullptr) : json(tidy(ref->expr))}};
            products_of(*ref);
            if (ref->how == "solve") {
                const auto& a = step.answer;
                std::size_t n = a.solve_from.size() / 2;
                for (std::size_t k = 0; k < n; ++k) {
                    auto x = eval_param_number(a.solve_from[2 * k], *params), y = eval_param_number(a.solve_from[2 * k + 1], *params);
                    auto u = eval_param_number(a.solve_to[2 * k], *params), v = eval_param_number(a.solve_to[2 * k + 1], *params);
                    if (!x || !y || !u || !v) continue;
                    std::string X = num(*x), Y = num(*y);
                    if (n == 3) {
                        out["equations"].push_back("a\xC2\xB7" + X + " + b\xC2\xB7" + Y + " + c = " + num(*u));
                        out["equations"].push_back("d\xC2\xB7" + X + " + e\xC2\xB7" + Y + " + f = " + num(*v));
                    } else {
                        std::string den = "(g\xC2\xB7" + X + " + h\xC2\xB7" + Y + " + 1)";
                        out["equations"].push_back("a\xC2\xB7" + X + " + b\xC2\xB7" + Y + " + c = " + num(*u) + "\xC2\xB7" + den);
                        out["equations"].push_back("d\xC2\xB7" + X + " + e\xC2\xB7" + Y + " + f = " + num(*v) + "\xC2\xB7" + den);
                    }
                }
            }
            break;
        }
        case StepKind::Point: {
            Vec3 img = ref->point;
            json pt;
            pt["matrix"] = rows_json(ref->matrix);
            pt["from"] = {ref->from.x, ref->from.y, ref->from.z};
            pt["result"] = {img.x, img.y, img.z};
            pt["entries"] = json::array();
            static const char* names[] = {"x'", "y'", "w'"};
            for (int r = 0; r < 3; ++r) {
                std::string text = names[r] + std::string(" = ");
                for (int k = 0; k < 3; ++k) text += (k ? " + " : "") + num(at(ref->matrix, r, k)) + "\xC2\xB7" + num(ref->from[k]);
                text += " = " + num(img[r]);
                pt["entries"].push_back({{"row", r}, {"text", text}, {"value", img[r]}});
            }
            if (std::fabs(img.z) > 1e-12) pt["homogenized"] = {img.x / img.z, img.y / img.z};
            else pt["at_infinity"] = true;
            out["point"] = pt;
            out["answer"] = {{"point", step.homogeneous || std::fabs(img.z) < 1e-12 ? json{img.x, img.y, img.z}
                                                                                     : json{img.x / img.z, img.y / img.z}}};
            products_of(*ref);
            break;
        }
        case StepKind::Choice: {
            json labels = json::array();
            for (const auto& id : ref->choice)
                for (const auto& op : step.options)
                    if (op.id == id) labels.push_back(rendered(op.label, *params));
            out["answer"] = {{"choice", ref->choice}, {"labels", labels}};
            if (ref->how == "classify" || ref->how == "preserves") out["summary"] = classify(ref->matrix).summary;
            break;
        }
        case StepKind::Ifs: {
            json maps = json::array();
            for (std::size_t k = 0; k < ref->ifs_maps.size(); ++k)
                maps.push_back({{"expression", tidy(ref->factor_exprs[k])}, {"matrix", rows_json(ref->ifs_maps[k])}});
            out["answer"] = {{"maps", maps}};
            break;
        }
        case StepKind::Explore: break;
    }
    return out;
}

// ---- 7. Validation ---------------------------------------------------------------------------------------
namespace {

json cells_of(const Mat3& m) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r) {
        json row = json::array();
        for (int c = 0; c < 3; ++c) row.push_back(exact(at(m, r, c)));
        rows.push_back(row);
    }
    return rows;
}

void check_texts(const Step& st, const Params& p, std::uint32_t v, std::vector<Problem>& out) {
    std::vector<std::string> texts = {st.title, st.prompt, st.explanation, st.other_way};
    texts.insert(texts.end(), st.hints.begin(), st.hints.end());
    texts.insert(texts.end(), st.tries.begin(), st.tries.end());
    for (const auto& o : st.options) { texts.push_back(o.label); texts.push_back(o.feedback); }
    for (const auto& m : st.mistakes) texts.push_back(m.message);
    for (const auto& t : texts) {
        std::string err;
        render_text(t, p, &err);
        if (!err.empty()) {
            out.push_back({st.line, "step \"" + st.id + "\", variant " + std::to_string(v) + ": text: " + err});
            return;
        }
    }
}

}  // namespace

std::vector<Problem> validate_worksheet(const Worksheet& ws, const std::string& json_text, int variants) {
    std::vector<Problem> out;
    // The same problem in several variants is reported once: "variants 2, 5: …".
    std::vector<std::string> keys;
    std::vector<std::vector<int>> in_variants;
    int current_variant = 0;
    auto add = [&](int line, const std::string& msg) {
        std::string key = msg;
        std::string tag = "variant " + std::to_string(current_variant) + ": ";
        auto pos = key.find(tag);
        bool per_variant = pos != std::string::npos;
        if (per_variant) key.erase(pos, tag.size());
        key = std::to_string(line) + "|" + key;
        for (std::size_t k = 0; k < keys.size(); ++k)
            if (keys[k] == key) {
                if (per_variant && (in_variants[k].empty() || in_variants[k].back() != current_variant)) {
                    in_variants[k].push_back(current_variant);
                    std::string m = msg;
                    m.erase(pos, tag.size());
                    std::string list;
                    for (int v : in_variants[k]) list += (list.empty() ? "" : ", ") + std::to_string(v);
                    m.insert(pos, "variants " + list + ": ");
                    out[k].message = m;
                }
                return;
            }
        keys.push_back(key);
        in_variants.push_back(per_variant ? std::vector<int>{current_variant} : std::vector<int>{});
        out.push_back({line, msg});
    };
    int params_line = line_of(json_text, "/params");
    {
        std::string err;
        render_text(ws.intro, Params{}, &err);  // only syntax here; params are checked per variant below
    }
    for (int v = 1; v <= variants; ++v) {
        current_variant = v;
        auto params = variant_params(ws, static_cast<std::uint32_t>(v));
        if (!params) {
            int line = params_line > 0 ? params_line : 1;
            for (const auto& c : ws.constraints)
                if (params.error().find("\"" + c.text + "\"") != std::string::npos && c.line > 0) line = c.line;
            add(line, params.error());  // the message names the variant
            continue;
        }
        const Params& p = *params;
        std::string vs = "variant " + std::to_string(v) + ": ";
        {
            std::string err;
            render_text(ws.intro, p, &err);
            if (!err.empty()) add(line_of(json_text, "/intro"), vs + "intro: " + err);
        }
        for (std::size_t k = 0; k < ws.steps.size(); ++k) {
            const Step& st = ws.steps[k];
            std::string sid = "step " + std::to_string(k + 1) + " (\"" + st.id + "\"), ";
            {
                std::vector<Problem> texts;
                check_texts(st, p, static_cast<std::uint32_t>(v), texts);
                for (const auto& t : texts) add(t.line, t.message);
            }
            if (!st.figure.is_null()) {
                for (auto it = st.figure.begin(); it != st.figure.end(); ++it)
                    if (it.value().is_string() && it.key() != "figure") {
                        auto s = substitute_expr(it.value().get<std::string>(), p);
                        if (!s) add(line_of(json_text, "/steps/" + std::to_string(k) + "/figure/" + it.key()), sid + vs + "figure." + it.key() + ": " + s.error());
                    }
            }
            if (st.kind == StepKind::Explore) continue;
            int aline = st.answer.line > 0 ? st.answer.line : st.line;
            auto ref = reference_answer(st, p);
            if (!ref) { add(aline, sid + vs + "the answer cannot be computed: " + ref.error()); continue; }
            // factors given explicitly must multiply to the answer
            if (!st.answer.factors.empty() && ref->how != "maps" && ref->how != "correct" && !ref->factors.empty()) {
                Mat3 prod = product(ref->factors);
                if (!compare_matrix(prod, ref->matrix, Tolerance{1e-9, 1e-9}, true).correct)
                    add(line_of(json_text, "/steps/" + std::to_string(k) + "/answer/factors"),
                        sid + vs + "the \"factors\" do not multiply to the answer");
            }
            // the reference passes, in every accepted form
            auto expect_correct = [&](const json& answer, const std::string& what) {
                json r = check_step(ws, static_cast<std::uint32_t>(v), static_cast<int>(k), answer, 0);
                if (!r.value("ok", false)) add(aline, sid + vs + "checking the reference " + what + " failed: " + r.value("error", std::string("?")));
                else if (!r.value("correct", false))
                    add(aline, sid + vs + "the reference " + what + " does not pass the checker: " + r.value("message", std::string("")));
            };
            switch (st.kind) {
                case StepKind::Matrix:
                case StepKind::Expression:
                case StepKind::Manipulate:
                    if (!all_finite(ref->matrix)) { add(aline, sid + vs + "the answer is not finite"); break; }
                    for (const auto& f : st.accept) {
                        if (f == "matrix") expect_correct({{"cells", cells_of(ref->matrix)}}, "matrix");
                        else if (!ref->expr.empty()) expect_correct({{"expression", ref->expr}}, "expression");
                        else if (st.accept.size() == 1 || st.kind == StepKind::Expression)
                            add(aline, sid + "accepts an expression but its answer (\"solve\") gives none: add \"factors\"");
                    }
                    break;
                case StepKind::Point: {
                    Vec3 pt = ref->point;
                    if (!st.homogeneous && std::fabs(pt.z) < 1e-12) { add(aline, sid + vs + "the image is at infinity: set \"homogeneous\": true"); break; }
                    json given = st.homogeneous ? json{exact(pt.x), exact(pt.y), exact(pt.z)}
                                                : json{exact(pt.x / pt.z), exact(pt.y / pt.z)};
                    expect_correct({{"point", given}}, "point");
                    break;
                }
                case StepKind::Choice: {
                    for (const auto& id : ref->choice) {
                        bool known = false;
                        for (const auto& op : st.options) known = known || op.id == id;
                        if (!known) add(aline, sid + vs + "the right answer \"" + id + "\" is not among the options");
                    }
                    if (ref->choice.empty()) add(aline, sid + vs + "no option is right (for \"preserves\", option ids are property names)");
                    if (!st.multiple && ref->choice.size() > 1) add(aline, sid + "several options are right: set \"multiple\": true");
                    if (ref->how == "preserves")
                        for (const auto& op : st.options)
                            if (!known_properties().count(op.id)) {
                                std::string list;
                                for (const auto& kp : known_properties()) list += (list.empty() ? "" : ", ") + kp;
                                add(line_of(json_text, "/steps/" + std::to_string(k) + "/options"),
                                    sid + "option \"" + op.id + "\" is not a property the core reports (" + list + ")");
                            }
                    if (ref->how == "classify")
                        for (const auto& op : st.options) {
                            static const std::set<std::string> kinds = {"identity", "rigid", "similarity", "linear",
                                                                        "affine", "projective", "degenerate"};
                            if (!kinds.count(op.id))
                                add(line_of(json_text, "/steps/" + std::to_string(k) + "/options"),
                                    sid + "option \"" + op.id + "\" is not a class (identity, rigid, similarity, linear, affine, projective, degenerate)");
                        }
                    if (ref->how == "invertible")
                        for (const auto& op : st.options)
                            if (op.id != "yes" && op.id != "no")
                                add(line_of(json_text, "/steps/" + std::to_string(k) + "/options"), sid + "an \"invertible\" step has the options \"yes\" and \"no\"");
                    if (ref->choice.size() <= 1 || st.multiple) {
                        json ids = ref->choice;
                        expect_correct({{"choice", ids}}, "choice");
                    }
                    break;
                }
                case StepKind::Ifs: {
                    json maps = json::array();
                    for (const auto& e : ref->factor_exprs) maps.push_back(e);
                    int n = static_cast<int>(maps.size());
                    if (n < st.min_maps || n > st.max_maps)
                        add(aline, sid + "the target has " + std::to_string(n) + " maps, outside min_maps..max_maps");
                    else expect_correct({{"maps", maps}}, "maps");
                    break;
                }
                case StepKind::Explore: break;
            }
            // every listed mistake is diagnosed as itself
            for (const auto& mk : st.mistakes) {
                std::string mid = sid + vs + "mistake \"" + mk.id + "\": ";
                json r;
                if (st.kind == StepKind::Point) {
                    Vec3 wrong;
                    if (!mk.answer.empty()) {
                        auto m = eval_param_transform(mk.answer, p);
                        if (!m) { add(mk.line, mid + m.error()); continue; }
                        wrong = *m * ref->from;
                    } else {
                        auto w = mistaken_point(mk.id, *ref);
                        if (!w) { add(mk.line, mid + "does not apply here: " + w.error()); continue; }
                        wrong = *w;
                    }
                    if (!st.homogeneous) {
                        if (std::fabs(wrong.z) < 1e-12) { add(mk.line, mid + "the wrong point is at infinity"); continue; }
                        wrong = Vec3(wrong.x / wrong.z, wrong.y / wrong.z, 1.0);
                    }
                    r = check_point_value(ws, st, *ref, p, wrong, 0);
                } else {
                    Mat3 wrong;
                    if (!mk.answer.empty()) {
                        auto m = eval_param_transform(mk.answer, p);
                        if (!m) { add(mk.line, mid + m.error()); continue; }
                        wrong = *m;
                    } else {
                        auto m = mistaken_matrix(mk.id, *ref);
                        if (!m) { add(mk.line, mid + "does not apply here: " + m.error()); continue; }
                        wrong = *m;
                    }
                    r = check_matrix_value(ws, st, *ref, p, wrong, "matrix", 0);
                }
                if (!r.value("ok", false)) { add(mk.line, mid + r.value("error", std::string("?"))); continue; }
                if (r.value("correct", false)) { add(mk.line, mid + "the wrong answer passes the checker"); continue; }
                std::string got = r["diagnosis"].is_object() ? r["diagnosis"].value("id", std::string()) : std::string();
                bool listed = got == mk.id;  // shown, or an equivalent mistake (same wrong answer) shown first
                for (const auto& a : r["also"]) listed = listed || (a.is_string() && a.get<std::string>() == mk.id);
                if (!listed)
                    add(mk.line, mid + "is diagnosed as " + (got.empty() ? "no mistake" : "\"" + got + "\"") +
                                     " (make the variants distinguish them, e.g. with a constraint)");
            }
        }
    }
    return out;
}

std::vector<Problem> validate_text(const std::string& json_text, int variants) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return l.problems;
    return validate_worksheet(l.ws, json_text, variants);
}

// ---- 8. String API -----------------------------------------------------------------------------------------
namespace {
Result<Worksheet> load_for_api(const std::string& text) {
    Loaded l = load_worksheet(text);
    if (!l.ok()) return Result<Worksheet>::fail("line " + std::to_string(l.problems[0].line) + ": " + l.problems[0].message);
    return l.ws;
}
}  // namespace

std::string ws_check(const std::string& json_text, std::uint32_t variant, int step, const std::string& answer_json,
                     int attempts) {
    auto ws = load_for_api(json_text);
    if (!ws) return dump(fail_json(ws.error()));
    json answer = json::parse(answer_json, nullptr, false);
    if (answer.is_discarded()) return dump(fail_json("the answer is not valid JSON"));
    return dump(check_step(*ws, variant, step, answer, attempts));
}

std::string ws_solution(const std::string& json_text, std::uint32_t variant, int step) {
    auto ws = load_for_api(json_text);
    if (!ws) return dump(fail_json(ws.error()));
    return dump(solution(*ws, variant, step));
}

}  // namespace tl::ws
