// mistakes.cpp — the built-in mistakes as rewrites of the answer's tree or matrix (see mistakes.hpp).
//
// Section index
//   1. Ids
//   2. Tree rewrites
//   3. Matrix rewrites
//   4. Naming factors
#include "worksheet/mistakes.hpp"

#include <algorithm>
#include <cmath>

namespace tl::ws {

// ---- 1. Ids ------------------------------------------------------------------------------------
const std::vector<std::string>& mistake_ids() {
    static const std::vector<std::string> ids = {"transpose",      "reversed_order", "inverse",        "degrees_radians",
                                                 "wrong_direction", "row_vector",     "homogeneous_row", "sign_error",
                                                 "missing_factor",  "scaled",         "direction_point", "no_divide",
                                                 "opposite_direction"};
    return ids;
}

bool is_builtin_mistake(const std::string& id) {
    for (const auto& m : mistake_ids())
        if (m == id) return true;
    return false;
}

// ---- 2. Tree rewrites --------------------------------------------------------------------------
Expr reversed_factors(const std::vector<Expr>& factors) {
    return product_of(std::vector<Expr>(factors.rbegin(), factors.rend()));
}

Expr without_factor(const std::vector<Expr>& factors, std::size_t k) {
    std::vector<Expr> rest;
    for (std::size_t j = 0; j < factors.size(); ++j)
        if (j != k) rest.push_back(factors[j]);
    return product_of(std::move(rest));
}

Expr inverted(const Expr& e) { return inverse_node(e); }

namespace {
// A literal, or the negation of one: its value.
bool literal_value(const NumExpr& a, double& v) {
    if (a.op == NumExpr::Lit) { v = a.value; return true; }
    if (a.op == NumExpr::Neg && a.kids[0].op == NumExpr::Lit) { v = -a.kids[0].value; return true; }
    return false;
}
// -a, folded when a is a number: -(3) -> -3, -(-3) -> 3.
NumExpr negated(const NumExpr& a) {
    double v = 0;
    if (literal_value(a, v)) return number_literal(-v);
    NumExpr n;
    n.op = NumExpr::Neg;
    n.col = a.col;
    n.kids.push_back(a);
    return n;
}
// 1/a, folded when a is a whole number or its reciprocal is: 1/1 -> 1, 1/0.5 -> 2, 1/(-2) -> -1/2.
NumExpr reciprocal(const NumExpr& a) {
    double v = 0;
    if (literal_value(a, v) && v != 0) {
        const double r = 1 / v;
        if (r == std::round(r)) return number_literal(r);
        if (v == std::round(v) && v < 0) return negated(reciprocal(number_literal(-v)));
    }
    NumExpr n;
    n.op = NumExpr::Div;
    n.col = a.col;
    n.kids.push_back(number_literal(1));
    n.kids.push_back(a);
    return n;
}
}  // namespace

Expr inverse_primitive(const Expr& f) {
    if (f.kind != Expr::Call) return inverse_node(f);
    Expr g = f;
    const std::string& n = f.name;
    const std::size_t c = f.args.size();
    if (n == "T" || n == "Hx" || n == "Hy") {
        for (auto& a : g.args) a = negated(a);
    } else if (n == "R" && (c == 1 || c == 3)) {
        g.args[0] = negated(f.args[0]);                          // about the same centre
    } else if (n == "S" && (c == 1 || c == 2 || c == 4)) {
        for (std::size_t k = 0; k < std::min<std::size_t>(c, 2); ++k) g.args[k] = reciprocal(f.args[k]);
    } else if (n == "Rex" || n == "Rey" || n == "Rl" || n == "I") {
        // a reflection undoes itself
    } else {
        return inverse_node(f);
    }
    return g;
}

namespace {

// The rotations R(a) and R(a, cx, cy) (a line reflection Rl is not turned "the wrong way").
bool takes_angle(const Expr& e) { return e.kind == Expr::Call && e.name == "R" && !e.args.empty(); }

// Applies f to the angle argument of every rotation and line reflection; false when there is none.
template <class F>
bool rewrite_angles(Expr& e, F&& f) {
    bool any = false;
    if (takes_angle(e)) {
        f(e.args[0]);
        any = true;
    }
    for (auto& k : e.kids) any = rewrite_angles(k, f) || any;
    return any;
}

NumExpr wrap(NumExpr::Op op, NumExpr kid) {
    NumExpr n;
    n.op = op;
    n.col = kid.col;
    n.kids.push_back(std::move(kid));
    return n;
}

}  // namespace

std::optional<Expr> angles_negated(const Expr& e) {
    Expr out = e;
    // R(a rad) -> R(-a rad): the unit stays where it was
    bool any = rewrite_angles(out, [](NumExpr& a) {
        if (a.op == NumExpr::Rad || a.op == NumExpr::Deg) a.kids[0] = wrap(NumExpr::Neg, a.kids[0]);
        else a = wrap(NumExpr::Neg, a);
    });
    if (!any) return std::nullopt;
    return out;
}

std::optional<Expr> angle_units_swapped(const Expr& e) {
    Expr out = e;
    bool any = rewrite_angles(out, [](NumExpr& a) {
        if (a.op == NumExpr::Rad) {                     // radians read as degrees
            NumExpr inner = std::move(a.kids[0]);         // (a = a.kids[0] would read a freed child)
            a = std::move(inner);
        }
        else a = wrap(NumExpr::Rad, a);                 // degrees read as radians
    });
    if (!any) return std::nullopt;
    return out;
}

bool has_radians(const Expr& e) {
    struct V : ExprVisitor {
        bool rad = false;
        void number(const NumExpr& n) override { rad = rad || n.op == NumExpr::Rad; }
    } v;
    walk(e, v);
    return v.rad;
}

// ---- 3. Matrix rewrites ------------------------------------------------------------------------
Mat3 transposed(const Mat3& m) { return glm::transpose(m); }

bool is_affine(const Mat3& m) {
    return std::fabs(at(m, 2, 0)) < 1e-12 && std::fabs(at(m, 2, 1)) < 1e-12 && std::fabs(at(m, 2, 2) - 1) < 1e-12;
}

bool same_matrix(const Mat3& a, const Mat3& b, double eps) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (std::fabs(at(a, r, c) - at(b, r, c)) > eps * (1 + std::fabs(at(b, r, c)))) return false;
    return true;
}

std::optional<Mat3> row_vector_layout(const Mat3& e) {
    if (!is_affine(e) || (std::fabs(at(e, 0, 2)) <= 1e-12 && std::fabs(at(e, 1, 2)) <= 1e-12)) return std::nullopt;
    Mat3 rv = e;
    set(rv, 2, 0, at(e, 0, 2));
    set(rv, 2, 1, at(e, 1, 2));
    set(rv, 0, 2, 0);
    set(rv, 1, 2, 0);
    return rv;
}

std::optional<Mat3> bottom_row_dropped(const Mat3& e) {
    if (!is_affine(e)) return std::nullopt;
    Mat3 m = e;
    set(m, 2, 2, 0);
    return m;
}

std::optional<Mat3> sign_flipped(const Mat3& e, int* row, int* col) {
    // a translation, else an off-diagonal, else a diagonal entry
    static const int order[][2] = {{0, 2}, {1, 2}, {0, 1}, {1, 0}, {0, 0}, {1, 1}};
    for (const auto& rc : order)
        if (std::fabs(at(e, rc[0], rc[1])) > 1e-9) {
            Mat3 m = e;
            set(m, rc[0], rc[1], -at(e, rc[0], rc[1]));
            if (row) *row = rc[0];
            if (col) *col = rc[1];
            return m;
        }
    return std::nullopt;
}

// ---- 4. Naming factors -------------------------------------------------------------------------
std::string describe_factor(const Expr& f) {
    std::vector<std::string> a;
    for (const auto& n : f.args) a.push_back(print(n));
    const std::string deg = "\xC2\xB0";
    auto angle = [&](std::size_t k) { return a[k] + (f.args[k].op == NumExpr::Rad ? "" : deg); };
    if (f.kind == Expr::Inv) return "undoes " + print(f.kids[0]);
    if (f.kind != Expr::Call) return "applies " + print(f);
    const std::string& name = f.name;
    if (name == "T" && a.size() == 2) return "translates by (" + a[0] + ", " + a[1] + ")";
    if (name == "S" && a.size() == 1) return "scales by " + a[0];
    if (name == "S" && a.size() == 2) return "scales by (" + a[0] + ", " + a[1] + ")";
    if (name == "S" && a.size() == 4) return "scales by (" + a[0] + ", " + a[1] + ") about (" + a[2] + ", " + a[3] + ")";
    if (name == "R" && a.size() == 1) return "rotates by " + angle(0);
    if (name == "R" && a.size() == 3) return "rotates by " + angle(0) + " about (" + a[1] + ", " + a[2] + ")";
    if (name == "H" && a.size() == 2) return "shears by (" + a[0] + ", " + a[1] + ")";
    if (name == "Hx" && a.size() == 1) return "shears x by " + a[0];
    if (name == "Hy" && a.size() == 1) return "shears y by " + a[0];
    if (name == "Rex") return "reflects across the x axis";
    if (name == "Rey") return "reflects across the y axis";
    if (name == "Rl" && a.size() == 1) return "reflects across the line at " + a[0] + deg;
    return "applies " + print(f);
}

std::string noun_factor(const Expr& f) {
    const std::string p = print(f);
    if (f.kind != Expr::Call) return p;
    const std::string& n = f.name;
    if (n == "T") return "the translation " + p;
    if (n == "S") return "the scale " + p;
    if (n == "R") return "the rotation " + p;
    if (n == "H" || n == "Hx" || n == "Hy") return "the shear " + p;
    if (n == "Rex" || n == "Rey" || n == "Rl") return "the reflection " + p;
    return p;
}

}  // namespace tl::ws
