// check3d.cpp — the 3D worksheet engine: references, reading the cells, comparing, the built-in 3D
// mistakes, one verdict (see engine3d.hpp; reached only through the hook, space3d.hpp).
//
// Section index
//   1. Expressions of a 3D sheet (evaluate, dimension, rotation part)
//   2. References: one case per kind of answer
//   3. Reading cells (every bad cell named)
//   4. Matrix-like steps: compare (4x4 or the 3x3 linear part), the built-in 3D mistakes
//   5. Points and directions
//   6. Quaternions, Euler angles, axis-angle / rotation vectors, a rotation's angle
//   7. check3d(): the path of one answer
#include "worksheet/engine3d.hpp"
#include "../numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "display.hpp"
#include "rotation/expmap.hpp"
#include "rotation/rotation_report.hpp"
#include "worksheet/check.hpp"
#include "worksheet/compare.hpp"
#include "expr.hpp"
#include "worksheet/mistakes.hpp"
#include "worksheet/policy.hpp"
#include "worksheet/render.hpp"

namespace tl::ws::d3 {
using nlohmann::json;

namespace {
constexpr double kDeg = kPi / 180;

}  // namespace

// ---- 1. Expressions of a 3D sheet --------------------------------------------------------------------
Result<Mat4> eval3(const Expr& e, const Params& params, Expr* substituted) {
    auto s = substitute(e, params);
    if (!s) return Result<Mat4>(s.err());
    if (substituted) *substituted = *s;
    auto m = evaluate3d(*s, Params{});
    if (!m) return Result<Mat4>::fail(m.code(), "\"" + print(*s) + "\": " + m.error());
    if (!all_finite(*m)) return Result<Mat4>::fail(Errc::Range, "\"" + print(*s) + "\": the matrix is not finite");
    return m;
}

std::optional<std::string> dimension_problem(const Expr& e) {
    auto d = dimension(e);
    if (!d) return d.error();
    if (*d != Dim::Two) return std::nullopt;   // 3D, or "either" (S(2), I)
    return std::string("a 2D transform in a 3D worksheet (\"space\": \"3d\"): write the 3D one, e.g. Rz(a) for "
                       "R(a), T(x, y, z) for T(x, y), S(sx, sy, sz) for S(sx, sy)");
}

Result<Mat3> rotation_of(const Mat4& m, const std::string& what) {
    auto r = rotation_part(m);
    if (!r) return Result<Mat3>::fail(r.code(), what + " is not a rotation: " + r.error());
    return r;
}

std::vector<std::vector<double>> rows_of(const Mat4& m, int size) {
    std::vector<std::vector<double>> rows;
    for (int r = 0; r < size; ++r) {
        std::vector<double> row;
        for (int c = 0; c < size; ++c) {
            const double v = at(m, r, c);
            row.push_back(v == 0 ? 0.0 : v);   // no -0 printed
        }
        rows.push_back(row);
    }
    return rows;
}

std::vector<std::vector<double>> rows3(const Mat3& m) { return rows_of(from_linear(m), 3); }

// ---- 2. References -----------------------------------------------------------------------------------
namespace {
using R = Result<Ref3>;

Result<void> set_factors(Ref3& ref, const std::vector<Expr>& fs, const Params& p) {
    ref.factors.clear();
    ref.factor_matrices.clear();
    for (const auto& f : fs) {
        Expr sub;
        auto m = eval3(f, p, &sub);
        if (!m) return Result<void>::fail(m.code(), "factors: " + m.error());
        ref.factors.push_back(std::move(sub));
        ref.factor_matrices.push_back(*m);
    }
    return {};
}

R transform_ref(const Step& step, const Expr& e, const Params& p) {
    Ref3 ref;
    Expr sub;
    auto m = eval3(e, p, &sub);
    if (!m) return R(m.err());
    ref.matrix = *m;
    ref.expr = sub;
    auto f = set_factors(ref, step.factors.empty() ? factors(e) : step.factors, p);
    if (!f) return R(f.err());
    return ref;
}

R rotation_ref(const Step& step, const Expr& e, const Params& p) {
    auto r = transform_ref(step, e, p);
    if (!r) return r;
    auto rot = rotation_of(r->matrix, "\"" + print(*r->expr) + "\"");
    if (!rot) return R(rot.err());
    r->rotation = *rot;
    return r;
}
}  // namespace

Result<Ref3> reference3d(const Step& step, const Params& params) {
    if (const auto* a = std::get_if<TransformAnswer>(&step.answer)) return transform_ref(step, a->expr, params);
    if (const auto* a = std::get_if<InverseAnswer>(&step.answer)) {
        auto r = transform_ref(step, a->of, params);
        if (!r) return r;
        auto inv = inverse(r->matrix);
        if (!inv) return R::fail(Errc::Singular, "the inverse of " + print(*r->expr) + " does not exist: " + inv.error());
        r->matrix = *inv;
        std::vector<Expr> fs;
        for (const auto& f : r->factors) fs.insert(fs.begin(), inverse_node(f));
        auto f = set_factors(*r, fs, params);
        if (!f) return R(f.err());
        r->expr = product_of(r->factors);
        return r;
    }
    if (const auto* a = std::get_if<ImageAnswer>(&step.answer)) {
        auto r = transform_ref(step, a->by, params);
        if (!r) return r;
        std::vector<double> c;
        for (const auto& s : a->to) {
            auto v = evaluate(s, params);
            if (!v) return R::fail(v.code(), "\"to\": \"" + print(s) + "\": " + v.error());
            c.push_back(*v);
        }
        r->from = Vec4(c[0], c[1], c[2], c.size() > 3 ? c[3] : 1.0);
        r->image = r->matrix * r->from;
        return r;
    }
    if (const auto* a = std::get_if<QuaternionAnswer>(&step.answer)) {
        auto r = rotation_ref(step, a->of, params);
        if (!r) return r;
        r->q = quat_from_matrix(r->rotation);
        if (a->slerp_to) {
            auto b = rotation_ref(step, *a->slerp_to, params);
            if (!b) return b;
            auto t = evaluate(a->t, params);
            if (!t) return R::fail(t.code(), "\"t\": " + t.error());
            if (!(*t >= 0 && *t <= 1)) return R::fail(Errc::Range, "\"t\" must be in [0, 1], not " + display_number(*t));
            r->slerp = true;
            r->qa = r->q;
            r->qb = quat_from_matrix(b->rotation);
            r->t = *t;
            r->q = slerp(r->qa, r->qb, r->t);
            r->rotation = to_matrix(r->q);
        }
        return r;
    }
    if (const auto* a = std::get_if<EulerAnswer>(&step.answer)) {
        auto r = rotation_ref(step, a->of, params);
        if (!r) return r;
        auto o = parse_euler_order(a->order);
        if (!o) return R::fail(o.code(), "\"order\": " + o.error());
        r->order = *o;
        r->angles = matrix_to_euler(r->rotation, *o).angles;
        return r;
    }
    if (const auto* a = std::get_if<AxisAngleAnswer>(&step.answer)) {
        auto r = rotation_ref(step, a->of, params);
        if (!r) return r;
        AxisAngle aa = log_map(r->rotation);
        r->axis = a->rotation_vector ? aa.rotation_vector_deg : aa.axis;
        r->angle = aa.angle_deg;
        return r;
    }
    if (const auto* a = std::get_if<AngleOfAnswer>(&step.answer)) {
        auto r = rotation_ref(step, a->of, params);
        if (!r) return r;
        r->angle = log_map(r->rotation).angle_deg;
        return r;
    }
    if (const auto* a = std::get_if<ChoiceAnswer>(&step.answer)) {
        (void)a;
        return Ref3{};
    }
    return R::fail(Errc::Invalid, "this step has no answer a 3D worksheet can check");
}

std::vector<std::string> cell_labels(const Step& step) {
    switch (step.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate: {
            std::vector<std::string> out;
            for (int r = 0; r < step.size; ++r)
                for (int c = 0; c < step.size; ++c) out.push_back("row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1));
            return out;
        }
        case StepKind::Point: return step.homogeneous ? std::vector<std::string>{"x", "y", "z", "w"}
                                                      : std::vector<std::string>{"x", "y", "z"};
        case StepKind::Quaternion: return {"w", "x", "y", "z"};
        case StepKind::Euler: {
            std::vector<std::string> out;
            const auto* a = std::get_if<EulerAnswer>(&step.answer);
            const std::string o = a && a->order.size() == 3 ? a->order : "123";
            for (int k = 0; k < 3; ++k) out.push_back(std::string("angle ") + std::to_string(k + 1) + " (about " + o[k] + ")");
            return out;
        }
        case StepKind::AxisAngle: {
            const auto* a = std::get_if<AxisAngleAnswer>(&step.answer);
            if (a && a->rotation_vector) return {"r_x", "r_y", "r_z"};
            return {"axis x", "axis y", "axis z", "angle"};
        }
        case StepKind::Number: return {"angle"};
        default: return {};
    }
}

// ---- 3. Reading cells ----------------------------------------------------------------------------------
namespace {
struct Read {
    std::vector<double> v;
    std::vector<CellError> errors;
};

// One value: a JSON number or arithmetic text ("1/2", "sqrt(2)/2", "cos(45)"); the error names the cell.
void read_one(const json& cell, const std::string& name, int row, int col, Read& out) {
    double v = 0;
    if (cell.is_number()) v = cell.get<double>();
    else if (cell.is_string()) {
        const std::string t = trimmed(cell.get<std::string>());
        if (t.empty()) { out.errors.push_back({row, col, name + " is empty"}); out.v.push_back(0); return; }
        auto n = eval_number(t);
        if (!n) { out.errors.push_back({row, col, name + ": " + n.error()}); out.v.push_back(0); return; }
        v = *n;
    } else {
        out.errors.push_back({row, col, name + " must be a number"});
        out.v.push_back(0);
        return;
    }
    if (!std::isfinite(v)) { out.errors.push_back({row, col, name + " is not a finite number"}); v = 0; }
    out.v.push_back(v);
}

// A size x size grid by rows.
Read read_grid(const json& cells, int size) {
    Read out;
    const std::string n = std::to_string(size);
    if (!cells.is_array() || static_cast<int>(cells.size()) != size) {
        out.errors.push_back({0, 0, "expected " + n + " rows of " + n + " cells"});
        return out;
    }
    for (int r = 0; r < size; ++r) {
        const json& row = cells[r];
        if (!row.is_array() || static_cast<int>(row.size()) != size) {
            out.errors.push_back({r, 0, "row " + std::to_string(r + 1) + " needs " + n + " cells"});
            for (int c = 0; c < size; ++c) out.v.push_back(0);
            continue;
        }
        for (int c = 0; c < size; ++c)
            read_one(row[c], "row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1), r, c, out);
    }
    return out;
}

// A list of labelled values (point, quaternion, angles, axis and angle, one number).
Read read_list(const json& values, const std::vector<std::string>& labels) {
    Read out;
    if (!values.is_array() || values.size() != labels.size()) {
        std::string names;
        for (std::size_t k = 0; k < labels.size(); ++k)
            names += (k == 0 ? "" : k + 1 == labels.size() ? " and " : ", ") + labels[k];
        out.errors.push_back({0, 0, "Give " + names + "."});
        return out;
    }
    for (std::size_t k = 0; k < labels.size(); ++k) read_one(values[k], labels[k], 0, static_cast<int>(k), out);
    return out;
}

Verdict start(const std::string& form, Verdict::Status status = Verdict::Wrong) {
    Verdict v;
    v.form = form;
    v.status = status;
    return v;
}

Verdict input_error(const std::string& form, const std::vector<CellError>& errors) {
    Verdict v = start(form, Verdict::InputError);
    v.detail = errors.size() == 1 ? errors[0].message : std::to_string(errors.size()) + " cells cannot be read: " + errors[0].message;
    v.cell_errors = errors;
    return v;
}

Verdict input_error(const std::string& form, const std::string& message, int column = -1) {
    Verdict v = start(form, Verdict::InputError);
    v.detail = message;
    v.column = column;
    return v;
}

Verdict refused(const std::string& form, Refusal r) {
    Verdict v = start(form, Verdict::Refused);
    v.detail = r.message;
    v.refusal = std::move(r);
    return v;
}

void put(Verdict& v, const std::vector<Diagnosis>& ds) {
    if (ds.empty()) return;
    v.diagnosis = ds[0];
    for (std::size_t k = 1; k < ds.size(); ++k) v.also.push_back(ds[k].id);
}

// Diagnoses in the order the step lists its mistakes, then the other built-in ones; a listed built-in's
// own "message" replaces its headline.
std::vector<Diagnosis> ordered(std::vector<Diagnosis> found, const Step& step, const Params& p) {
    std::vector<Diagnosis> out;
    for (const auto& mk : step.mistakes)
        for (auto& d : found)
            if (d.id == mk.id && !d.id.empty()) {
                if (!mk.message.empty() && !mk.answer) { d.headline = rendered_text(mk.message, p, true); d.detail.clear(); }
                out.push_back(d);
                d.id.clear();
            }
    for (auto& d : found)
        if (!d.id.empty()) {
            bool dup = false;
            for (const auto& o : out) dup = dup || o.id == d.id;
            if (!dup) out.push_back(d);
        }
    return out;
}

// ---- 4. Matrix-like steps --------------------------------------------------------------------------------
// A matrix as size*size values by rows.
std::vector<double> flat(const Mat4& m, int size) {
    std::vector<double> v;
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) v.push_back(at(m, r, c));
    return v;
}

struct Match {
    bool correct = false;
    std::vector<bool> wrong;
    int wrong_count = 0;
    double scale = 1;
};
// Cell by cell; projective: the best k (least squares) with k * given ≈ expected first.
Match compare_flat(const std::vector<double>& given, const std::vector<double>& want, const Tolerance& tol, bool projective) {
    Match m;
    if (projective) {
        double gg = 0, gw = 0;
        for (std::size_t k = 0; k < given.size(); ++k) { gg += given[k] * given[k]; gw += given[k] * want[k]; }
        if (gg > 0 && gw != 0) m.scale = gw / gg;
    }
    m.wrong.assign(given.size(), false);
    for (std::size_t k = 0; k < given.size(); ++k)
        if (!close(m.scale * given[k], want[k], tol)) { m.wrong[k] = true; ++m.wrong_count; }
    m.correct = m.wrong_count == 0;
    return m;
}

bool same_flat(const std::vector<double>& a, const std::vector<double>& b) {
    double scale = 1;
    for (double x : b) scale = std::max(scale, std::fabs(x));
    for (std::size_t k = 0; k < a.size(); ++k)
        if (std::fabs(a[k] - b[k]) > 1e-9 * scale) return false;
    return true;
}

bool is_axis_rotation(const Expr& f) {
    return f.kind == Expr::Call && (f.name == "Rx" || f.name == "Ry" || f.name == "Rz");
}

// Every rotation's angle negated (the "left-handed" matrix): Rx/Ry/Rz(a) and R(a, k…) -> -a, Euler
// angles negated, Q(w, x, y, z) -> Q(w, -x, -y, -z), Rv(r) -> Rv(-r). None when there is no rotation.
NumExpr neg(const NumExpr& a) {
    if (a.op == NumExpr::Lit) return number_literal(-a.value);
    if (a.op == NumExpr::Neg) return a.kids[0];
    NumExpr n;
    n.op = NumExpr::Neg;
    n.col = a.col;
    n.kids.push_back(a);
    return n;
}
bool negate_rotations(Expr& e) {
    bool any = false;
    for (auto& k : e.kids) any = negate_rotations(k) || any;
    if (e.kind != Expr::Call || e.args.empty()) return any;
    if (e.name == "Rx" || e.name == "Ry" || e.name == "Rz" || e.name == "R") {
        e.args[0] = neg(e.args[0]);
        return true;
    }
    if (e.name == "Euler" && e.args.size() >= 3) {
        for (std::size_t k = e.args.size() - 3; k < e.args.size(); ++k) e.args[k] = neg(e.args[k]);
        return true;
    }
    if (e.name == "Q" && e.args.size() == 4) {
        for (std::size_t k = 1; k < 4; ++k) e.args[k] = neg(e.args[k]);
        return true;
    }
    if (e.name == "Rv") {
        for (auto& a : e.args) a = neg(a);
        return true;
    }
    return any;
}

// An Euler(ORDER, a, b, c) factor with its order's case flipped (intrinsic <-> extrinsic), through its
// canonical spelling (the order is the call's first word).
std::optional<Expr> euler_case_flipped(const Expr& f) {
    if (f.kind != Expr::Call || f.name != "Euler") return std::nullopt;
    std::string text = print(f);
    const auto open = text.find('(');
    if (open == std::string::npos) return std::nullopt;
    for (std::size_t k = open + 1; k < text.size() && k < open + 4; ++k) {
        char& c = text[k];
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
        else if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    auto e = parse_transform(text);
    if (!e) return std::nullopt;
    return *e;
}

struct Cand {
    Diagnosis d;
    Mat4 m{1.0};
};

std::vector<Cand> matrix_candidates(const Ref3& ref, const Step& step, const Params& p) {
    std::vector<Cand> out;
    const auto& f = ref.factors;
    if (f.size() >= 2) {
        bool rotations = true;
        for (const auto& x : f) rotations = rotations && is_axis_rotation(x);
        Mat4 rev(1.0);
        for (auto it = ref.factor_matrices.rbegin(); it != ref.factor_matrices.rend(); ++it) rev = rev * *it;
        const std::string asked = print(product_of(f)), yours = print(reversed_factors(f));
        if (rotations)
            out.push_back({{"wrong_axis_order", "The rotations are in the wrong order",
                            "your matrix is " + yours + ". With p' = M p the rotation applied first stands on the right: " +
                                asked + " turns about " + f.back().name.substr(1) + " first."},
                           rev});
        out.push_back({{"reversed_order", "The order is reversed",
                        "your matrix is " + yours + ". With p' = M p the transform applied first stands on the right: " + asked + "."},
                       rev});
    }
    if (ref.expr) {
        Expr lh = *ref.expr;
        if (negate_rotations(lh)) {
            auto m = evaluate3d(lh, Params{});
            if (m)
                out.push_back({{"left_handed", "Every angle turns the wrong way (a left-handed rotation)",
                                "your matrix is " + print(lh) + ". Right-handed: with the axis pointing at you, a positive "
                                "angle turns counter-clockwise; in Rx(a) = [1 0 0; 0 cos a \xE2\x88\x92sin a; 0 sin a cos a] "
                                "the minus sign is above the diagonal."},
                               *m});
        }
        std::vector<Expr> fs = factors(*ref.expr);
        bool flipped = false;
        for (auto& x : fs)
            if (auto g = euler_case_flipped(x)) { x = *g; flipped = true; }
        if (flipped) {
            Expr g = product_of(fs);
            auto m = evaluate3d(g, Params{});
            if (m)
                out.push_back({{"intrinsic_extrinsic", "Intrinsic and extrinsic are swapped",
                                "your matrix is " + print(g) + ". Upper case letters are intrinsic (about the turned body's "
                                "axes: XYZ = Rx Ry Rz), lower case extrinsic (about the fixed axes: xyz = Rz Ry Rx)."},
                               *m});
        }
    }
    Mat4 tr = glm::transpose(ref.matrix);
    out.push_back({{"transpose", "Your matrix is the transpose of the answer",
                    "rows and columns are swapped. With column vectors (p' = M p) the images of the axes are the columns."},
                   tr});
    if (glm::length(translation_part(ref.matrix)) > 0)
        out.push_back({{"row_vector", "The translation is in the bottom row",
                        "that is the row-vector layout (p' = p M). With column vectors the translation is the last column."},
                       tr});
    if (ref.expr) {
        auto inv = inverse(ref.matrix);
        if (inv) out.push_back({{"inverse", "Your matrix is the inverse of the answer", "it undoes the transform."}, *inv});
    }
    if (f.size() >= 2)
        for (std::size_t k = 0; k < f.size(); ++k) {
            Mat4 m(1.0);
            for (std::size_t j = 0; j < f.size(); ++j)
                if (j != k) m = m * ref.factor_matrices[j];
            Diagnosis d{"missing_factor", "A factor is missing", print(f[k]) + " is left out of your product."};
            d.factor = static_cast<int>(k);
            out.push_back({d, m});
        }
    for (const auto& mk : step.mistakes)
        if (mk.answer) {
            auto m = eval3(*mk.answer, p);
            if (m) out.push_back({{mk.id, rendered_text(mk.message, p, true), ""}, *m});
        }
    return out;
}

Verdict check_matrix_value(const Step& step, const Ref3& ref, const Params& p, const std::vector<double>& given,
                           const std::string& form) {
    const int n = step.size;
    Match m = compare_flat(given, flat(ref.matrix, n), step.tol, step.projective);
    Verdict v = start(form, m.correct ? Verdict::Correct : Verdict::Wrong);
    json rows = json::array();
    for (int r = 0; r < n; ++r) rows.push_back(std::vector<double>(given.begin() + r * n, given.begin() + (r + 1) * n));
    v.value = {{"matrix", rows}};
    if (m.correct) {
        v.headline = "Correct";
        if (step.projective && std::fabs(m.scale - 1) > 1e-9)
            v.detail = "your matrix is a multiple of the answer, which is the same projective transform.";
        const std::string explanation = rendered_text(step.other_way, p, true);
        if (form == "matrix" && ref.expr) v.other_way = {{"form", "expression"}, {"text", print(*ref.expr)}, {"explanation", explanation}};
        else if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    for (int k = 0; k < n * n; ++k)
        if (m.wrong[k]) v.wrong_cells.push_back({k / n, k % n});
    std::vector<Diagnosis> found;
    const auto want = flat(ref.matrix, n);
    for (auto& c : matrix_candidates(ref, step, p)) {
        const auto cm = flat(c.m, n);
        if (same_flat(cm, want)) continue;   // this mistake changes nothing here
        if (compare_flat(given, cm, step.tol, step.projective).correct) found.push_back(c.d);
    }
    if (m.wrong_count == 1)
        for (int k = 0; k < n * n; ++k)
            if (m.wrong[k] && std::fabs(want[k]) > 1e-9 && close(-m.scale * given[k], want[k], step.tol))
                found.push_back({"sign_error", "Almost",
                                 "one entry has the wrong sign, row " + std::to_string(k / n + 1) + ", column " +
                                     std::to_string(k % n + 1) + ". Everything else is right."});
    put(v, ordered(found, step, p));
    v.headline = "Not yet";
    v.detail = std::to_string(m.wrong_count) + (m.wrong_count == 1 ? " cell is" : " cells are") + " wrong (marked).";
    return v;
}

Verdict check_matrix(const Step& step, const Ref3& ref, const Params& p, const json& answer) {
    const auto accepts = [&](const char* f) { return std::find(step.accept.begin(), step.accept.end(), f) != step.accept.end(); };
    if (answer.contains("expression")) {
        if (!answer["expression"].is_string()) return input_error("expression", "\"expression\" must be a string");
        if (!accepts("expression")) {
            if (step.policy.mode == AnswerPolicy::Numbers) return refused("expression", *refuse_expression(step, Expr{}));
            return refused("expression", {"form", "matrix", "This step asks for a matrix.", -1});
        }
        const std::string t = trimmed(answer["expression"].get<std::string>());
        if (t.empty()) return input_error("expression", "the expression is empty");
        auto e = parse_transform(t);
        if (!e) return input_error("expression", e.error(), e.column());
        if (auto why = dimension_problem(*e)) return input_error("expression", *why);
        if (auto r = refuse_expression(step, *e)) return refused("expression", *r);
        auto m = evaluate3d(*e, Params{});
        if (!m) return input_error("expression", m.error(), m.column());
        if (!all_finite(*m)) return input_error("expression", "the matrix is not finite");
        return check_matrix_value(step, ref, p, flat(*m, step.size), "expression");
    }
    if (answer.contains("cells") || answer.contains("matrix")) {
        if (!accepts("matrix"))
            return refused("matrix", {"form", "expression", "This step asks for an expression such as Rx(90) T(1, 2, 3).", -1});
        Read rd = read_grid(answer.contains("cells") ? answer["cells"] : answer["matrix"], step.size);
        if (!rd.errors.empty()) return input_error("matrix", rd.errors);
        return check_matrix_value(step, ref, p, rd.v, "matrix");
    }
    return failed_verdict("the answer needs \"cells\", \"matrix\" or \"expression\"");
}

// ---- 5. Points and directions ------------------------------------------------------------------------------
Verdict check_point(const Step& step, const Ref3& ref, const Params& p, const json& answer) {
    if (!answer.contains("point")) return failed_verdict("the answer needs \"point\": [x, y, z]");
    Read rd = read_list(answer["point"], cell_labels(step));
    if (!rd.errors.empty()) {
        Verdict v = input_error("point", rd.errors);
        v.wrong_coords = std::vector<int>{};
        return v;
    }
    const bool proj = step.homogeneous;
    Vec4 want = ref.image;
    if (!proj) {
        if (std::fabs(want.w) < 1e-12) return failed_verdict("the image is a point at infinity: make this step \"homogeneous\"");
        want = Vec4(Vec3(want) / want.w, 1.0);
    }
    std::vector<double> g = rd.v, w = {want.x, want.y, want.z, want.w};
    if (!proj) { g.push_back(1.0); }
    // a direction is the same up to a positive factor, a point up to any non-zero one (homogeneous)
    Match m = compare_flat(g, w, step.tol, proj);
    bool ok = m.correct && (!ref.direction() || !proj || m.scale > 0);
    Verdict v = start("point", ok ? Verdict::Correct : Verdict::Wrong);
    v.value = {{"point", rd.v}};
    v.wrong_coords = std::vector<int>{};
    if (ok) {
        v.headline = "Correct";
        if (proj && std::fabs(m.scale - 1) > 1e-9)
            v.detail = "your coordinates are a multiple of the image: the same " + std::string(ref.direction() ? "direction." : "point.");
        const std::string explanation = rendered_text(step.other_way, p, true);
        if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    for (std::size_t i = 0; i < rd.v.size(); ++i)
        if (m.wrong[i] || (ref.direction() && proj && m.scale <= 0)) v.wrong_coords->push_back(static_cast<int>(i));
    std::vector<Diagnosis> found;
    auto matches = [&](Vec4 h) {
        std::vector<double> hw = {h.x, h.y, h.z, h.w};
        if (!proj) {
            if (std::fabs(h.w) < 1e-12) return false;
            hw = {h.x / h.w, h.y / h.w, h.z / h.w, 1.0};
        }
        if (same_flat(hw, w)) return false;
        return compare_flat(g, hw, step.tol, proj).correct;
    };
    // direction_point: a point moved as a direction (translation dropped) or a direction as a point
    Vec4 swapped = ref.matrix * Vec4(Vec3(ref.from), ref.direction() ? 1.0 : 0.0);
    if (!ref.direction()) swapped.w = ref.image.w;
    if (matches(swapped))
        found.push_back(ref.direction()
                            ? Diagnosis{"direction_point", "A direction does not move with the translation",
                                        "w = 0 says it is a direction: only the 3x3 part acts on it."}
                            : Diagnosis{"direction_point", "The point was moved as a direction",
                                        "with w = 1 the translation applies too: add the last column."});
    // no_divide: (x, y, z) of the image given without dividing by its w
    if (!proj && std::fabs(ref.image.w) > 1e-12 && std::fabs(ref.image.w - 1) > 1e-9 &&
        compare_flat(g, {ref.image.x, ref.image.y, ref.image.z, 1.0}, step.tol, false).correct)
        found.push_back({"no_divide", "Divide by w", "(x, y, z, w) is the point (x/w, y/w, z/w): divide every coordinate by w = " +
                                                         display_number(ref.image.w) + "."});
    if (matches(glm::transpose(ref.matrix) * ref.from))
        found.push_back({"transpose", "That is the image under the transpose", "multiply the matrix by the column (x, y, z, w)."});
    for (const auto& mk : step.mistakes)
        if (mk.answer) {
            auto mm = eval3(*mk.answer, p);
            if (mm && matches(*mm * ref.from)) found.push_back({mk.id, rendered_text(mk.message, p, true), ""});
        }
    put(v, ordered(found, step, p));
    v.headline = "Not yet";
    v.detail = ref.direction() ? "that is not where the direction goes." : "that is not where the point goes.";
    return v;
}

// ---- 6. Rotations in other forms ------------------------------------------------------------------------
bool same_rot(const Mat3& a, const Mat3& b, const Tolerance& tol) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!close(a[c][r], b[c][r], tol)) return false;
    return true;
}

Quat quat_of(const std::vector<double>& v) { return Quat{v[0], v[1], v[2], v[3]}; }
bool quat_close(const Quat& a, const Quat& b, const Tolerance& tol) {
    return close(a.w, b.w, tol) && close(a.x, b.x, tol) && close(a.y, b.y, tol) && close(a.z, b.z, tol);
}
bool quat_same(const Quat& g, const Quat& q, const Tolerance& tol) {   // q or -q
    return quat_close(g, q, tol) || quat_close(g, Quat{-q.w, -q.x, -q.y, -q.z}, tol);
}

// The quaternion with the half angle mistaken: (cos θ, sin θ k) for the rotation of angle θ about k.
Quat half_angle_quat(const Mat3& r) {
    AxisAngle aa = log_map(r);
    const double t = aa.angle_deg * kDeg;
    return Quat{std::cos(t), std::sin(t) * aa.axis.x, std::sin(t) * aa.axis.y, std::sin(t) * aa.axis.z};
}

struct QCand {
    Diagnosis d;
    Quat q;
    bool up_to_sign = true;
    bool scaled_ok = false;    // not_normalized: any non-unit multiple
};

std::vector<QCand> quaternion_candidates(const Ref3& ref, const Step& step, const Params& p) {
    std::vector<QCand> out;
    const Quat& q = ref.q;
    out.push_back({{"xyzw_order", "The scalar part goes first",
                    "this project writes q = (w, x, y, z): the first cell is w = cos(\xCE\xB8/2). Your numbers are (x, y, z, w)."},
                   Quat{q.x, q.y, q.z, q.w}});
    out.push_back({{"conjugate", "That is the inverse rotation (the conjugate)",
                    "your quaternion turns the other way: the vector part has the wrong sign."},
                   conjugate(q)});
    out.push_back({{"half_angle", "Use half the angle",
                    "q = (cos(\xCE\xB8/2), sin(\xCE\xB8/2) k): your numbers use cos \xCE\xB8 and sin \xCE\xB8."},
                   half_angle_quat(ref.rotation)});
    if (ref.slerp)
        out.push_back({{"slerp_long", "That is the long way round",
                        "q and \xE2\x88\x92q are the same rotation: when dot(a, b) < 0, flip b before interpolating so slerp takes "
                        "the shorter arc."},
                       slerp_long(ref.qa, ref.qb, ref.t)});
    if (!ref.slerp && ref.factors.size() >= 2) {
        Mat4 rev(1.0);
        for (auto it = ref.factor_matrices.rbegin(); it != ref.factor_matrices.rend(); ++it) rev = rev * *it;
        auto r = rotation_part(rev);
        if (r)
            out.push_back({{"reversed_order", "The order is reversed",
                            "q\xC2\xB7p rotates by p first, then q: the quaternion applied first stands on the right, as with "
                            "matrices (" + print(product_of(ref.factors)) + ")."},
                           quat_from_matrix(*r)});
    }
    out.push_back({{"not_normalized", "Normalize it",
                    "your quaternion points the right way but its length is not 1: divide each part by its length."},
                   q, true, true});
    (void)step;
    (void)p;
    return out;
}

Verdict check_quaternion(const Step& step, const Ref3& ref, const Params& p, const json& values) {
    Read rd = read_list(values, cell_labels(step));
    if (!rd.errors.empty()) return input_error("quaternion", rd.errors);
    const Quat g = quat_of(rd.v);
    const bool ok = quat_same(g, ref.q, step.tol);
    Verdict v = start("quaternion", ok ? Verdict::Correct : Verdict::Wrong);
    v.value = {{"quaternion", rd.v}};
    if (ok) {
        v.headline = "Correct";
        if (!quat_close(g, ref.q, step.tol)) v.detail = "\xE2\x88\x92q is the same rotation as q.";
        const std::string explanation = rendered_text(step.other_way, p, true);
        if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    // the cells marked against the nearer of q and −q
    const Quat near = dot(g, ref.q) < 0 ? Quat{-ref.q.w, -ref.q.x, -ref.q.y, -ref.q.z} : ref.q;
    const double gv[4] = {g.w, g.x, g.y, g.z}, nv[4] = {near.w, near.x, near.y, near.z};
    v.wrong_values = std::vector<int>{};
    for (int k = 0; k < 4; ++k)
        if (!close(gv[k], nv[k], step.tol)) v.wrong_values->push_back(k);
    std::vector<Diagnosis> found;
    for (const auto& c : quaternion_candidates(ref, step, p)) {
        if (c.scaled_ok) {
            const double n = norm(g);
            if (n > 0 && !close(n, 1.0, step.tol)) {
                const Quat u{g.w / n, g.x / n, g.y / n, g.z / n};
                if (quat_same(u, ref.q, step.tol)) found.push_back(c.d);
            }
            continue;
        }
        if (quat_same(c.q, ref.q, Tolerance{1e-9, 1e-9})) continue;   // the same answer here
        if (c.up_to_sign ? quat_same(g, c.q, step.tol) : quat_close(g, c.q, step.tol)) found.push_back(c.d);
    }
    put(v, ordered(found, step, p));
    v.headline = "Not yet";
    v.detail = "that is not the quaternion of this rotation.";
    return v;
}

std::string flipped_case(const std::string& o) {
    std::string s = o;
    for (char& c : s) c = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : static_cast<char>(c - 'A' + 'a');
    return s;
}

Verdict check_euler(const Step& step, const Ref3& ref, const Params& p, const json& values) {
    Read rd = read_list(values, cell_labels(step));
    if (!rd.errors.empty()) return input_error("euler", rd.errors);
    const EulerAngles g{rd.v[0], rd.v[1], rd.v[2]};
    const bool ok = same_rot(euler_to_matrix(ref.order, g), ref.rotation, step.tol);
    Verdict v = start("euler", ok ? Verdict::Correct : Verdict::Wrong);
    v.value = {{"euler", rd.v}, {"order", ref.order.name()}};
    v.wrong_values = std::vector<int>{};
    if (ok) {
        v.headline = "Correct";
        const std::string explanation = rendered_text(step.other_way, p, true);
        if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    std::vector<Diagnosis> found;
    const std::string o = ref.order.name();
    auto fits = [&](const std::string& order, const EulerAngles& a) {
        auto eo = parse_euler_order(order);
        if (!eo) return false;
        const Mat3 m = euler_to_matrix(*eo, a);
        return same_rot(m, ref.rotation, step.tol);
    };
    const std::string rev{o[2], o[1], o[0]};
    if (fits(flipped_case(o), g))
        found.push_back({"intrinsic_extrinsic", "Intrinsic and extrinsic are swapped",
                         "your angles are those of " + flipped_case(o) + ". " + o +
                             (ref.order.intrinsic ? " is intrinsic: each turn is about the body's turned axes, R = R1(a) R2(b) R3(c)."
                                                  : " is extrinsic: each turn is about the fixed axes, R = R3(c) R2(b) R1(a).")});
    if (rev != o && fits(rev, g))
        found.push_back({"wrong_axis_order", "The axes are in the wrong order",
                         "your angles fit the order " + rev + ", not " + o + "."});
    if (fits(o, EulerAngles{-g[0], -g[1], -g[2]}))
        found.push_back({"left_handed", "Every angle has the wrong sign",
                         "your angles describe the inverse (the transposed matrix). Right-handed: with the axis pointing at "
                         "you, a positive angle turns counter-clockwise."});
    if (fits(o, EulerAngles{g[0] / kDeg, g[1] / kDeg, g[2] / kDeg}))
        found.push_back({"radians", "The angles are in radians", "this step asks for degrees (\xCF\x80 rad = 180\xC2\xB0)."});
    put(v, ordered(found, step, p));
    v.headline = "Not yet";
    v.detail = "these angles do not give the rotation.";
    return v;
}

Verdict check_axis_angle(const Step& step, const Ref3& ref, const Params& p, const json& values) {
    const auto* a = std::get_if<AxisAngleAnswer>(&step.answer);
    const bool rv = a && a->rotation_vector;
    Read rd = read_list(values, cell_labels(step));
    if (!rd.errors.empty()) return input_error(rv ? "rotation_vector" : "axis_angle", rd.errors);
    // the rotation the student's numbers describe, with a change applied to the angle
    auto rotation = [&](double angle_factor) -> Result<Mat3> {
        if (rv) return exp_map(Vec3(rd.v[0], rd.v[1], rd.v[2]) * angle_factor);
        const double ang = rd.v[3] * angle_factor;
        if (std::fabs(std::remainder(ang, 360.0)) < step.tol.abs) return Mat3(1.0);   // a = 0: any axis
        auto k = unit_axis(Vec3(rd.v[0], rd.v[1], rd.v[2]));
        if (!k) return Result<Mat3>::fail(Errc::Invalid, k.error());
        return rodrigues(Angle::deg(ang), *k);
    };
    auto mine = rotation(1);
    if (!mine) {
        std::vector<CellError> e = {{0, 0, "axis: " + mine.error()}};
        return input_error(rv ? "rotation_vector" : "axis_angle", e);
    }
    const bool ok = same_rot(*mine, ref.rotation, step.tol);
    Verdict v = start(rv ? "rotation_vector" : "axis_angle", ok ? Verdict::Correct : Verdict::Wrong);
    v.value = rv ? json{{"rotation_vector", rd.v}} : json{{"axis", {rd.v[0], rd.v[1], rd.v[2]}}, {"angle", rd.v[3]}};
    v.wrong_values = std::vector<int>{};
    if (ok) {
        v.headline = "Correct";
        const std::string explanation = rendered_text(step.other_way, p, true);
        if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    std::vector<Diagnosis> found;
    auto fits = [&](double f) {
        auto m = rotation(f);
        return m && same_rot(*m, ref.rotation, step.tol);
    };
    if (fits(-1))
        found.push_back({"left_handed", "The angle has the wrong sign",
                         "that is the inverse rotation. Right-handed: with the axis pointing at you, a positive angle turns "
                         "counter-clockwise."});
    if (fits(1 / kDeg)) found.push_back({"radians", "The angle is in radians", "this step asks for degrees (\xCF\x80 rad = 180\xC2\xB0)."});
    put(v, ordered(found, step, p));
    v.headline = "Not yet";
    v.detail = rv ? "that rotation vector does not give the rotation." : "that axis and angle do not give the rotation.";
    return v;
}

double full_trace_angle(const Mat3& r, bool* applies) {
    const double tr = r[0][0] + r[1][1] + r[2][2];
    *applies = std::fabs(tr / 2) <= 1;
    return *applies ? std::acos(tr / 2) / kDeg : 0;
}

Verdict check_number(const Step& step, const Ref3& ref, const Params& p, const json& values) {
    Read rd = read_list(values, cell_labels(step));
    if (!rd.errors.empty()) return input_error("number", rd.errors);
    const double g = rd.v[0];
    const bool ok = close(g, ref.angle, step.tol);
    Verdict v = start("number", ok ? Verdict::Correct : Verdict::Wrong);
    v.value = {{"number", g}};
    if (ok) {
        v.headline = "Correct";
        const std::string explanation = rendered_text(step.other_way, p, true);
        if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    v.wrong_values = std::vector<int>{0};
    std::vector<Diagnosis> found;
    if (ref.angle != 0 && close(g, ref.angle * kDeg, step.tol))
        found.push_back({"radians", "That is the angle in radians", "this step asks for degrees (\xCF\x80 rad = 180\xC2\xB0)."});
    bool applies = false;
    const double ft = full_trace_angle(ref.rotation, &applies);
    if (applies && !close(ft, ref.angle, Tolerance{1e-9, 1e-9}) && close(g, ft, step.tol))
        found.push_back({"full_trace", "Subtract 1 from the trace first",
                         "tr R = 1 + 2 cos \xCE\xB8, so cos \xCE\xB8 = (tr R \xE2\x88\x92 1) / 2, not (tr R) / 2."});
    put(v, ordered(found, step, p));
    v.headline = "Not yet";
    v.detail = "that is not the rotation's angle.";
    return v;
}

// The offers follow from the status, as in 2D (check.cpp).
void finish(Verdict& v, const Worksheet& ws, const Step& step, int attempts) {
    v.hint_available = !step.hints.empty();
    v.solution_available = step.kind != StepKind::Explore;
    const int wrong = attempts + (v.counts_as_attempt() ? 1 : 0);
    const bool may_offer = v.status == Verdict::Wrong;
    v.offer_hint = may_offer && !step.hints.empty() && wrong >= ws.hint_after;
    v.offer_solution = may_offer && step.kind != StepKind::Explore && wrong >= ws.solution_after;
    v.hints_unlocked = v.offer_hint ? static_cast<int>(step.hints.size()) : 0;
}

const json& values_of(const json& answer) {
    static const json none;
    for (const char* k : {"values", "cells", "quaternion", "euler", "axis_angle", "rotation_vector", "number"})
        if (answer.contains(k)) return answer[k];
    return none;
}

}  // namespace

// ---- 7. check3d() -------------------------------------------------------------------------------------------
Verdict check3d(const Worksheet& ws, std::uint32_t variant, int step_index, const json& answer, int attempts) {
    if (step_index < 0 || step_index >= static_cast<int>(ws.steps.size()))
        return failed_verdict("no step " + std::to_string(step_index) + " (0-based) in worksheet " + ws.id);
    if (!answer.is_object()) return failed_verdict("the answer must be a JSON object");
    const Step& step = ws.steps[step_index];
    auto params = variant_params(ws, variant);
    if (!params) return failed_verdict(params.error());
    Verdict v;
    if (step.kind == StepKind::Explore) {
        v = start("explore", Verdict::Done);
        v.headline = "Done";
    } else if (step.kind == StepKind::Choice) {
        // a concept question: the 2D checker's rules (no expression is evaluated)
        Worksheet plain = ws;
        plain.space3d = false;
        return check(plain, variant, step_index, answer, attempts);
    } else {
        auto ref = reference3d(step, *params);
        if (!ref) return failed_verdict("this step's answer cannot be computed: " + ref.error());
        const json& vals = values_of(answer);
        const bool has = !vals.is_null();
        switch (step.kind) {
            case StepKind::Matrix:
            case StepKind::Expression:
            case StepKind::Manipulate: v = check_matrix(step, *ref, *params, answer); break;
            case StepKind::Point: v = check_point(step, *ref, *params, answer); break;
            case StepKind::Quaternion:
                v = has ? check_quaternion(step, *ref, *params, vals) : failed_verdict("the answer needs \"values\": [w, x, y, z]");
                break;
            case StepKind::Euler:
                v = has ? check_euler(step, *ref, *params, vals) : failed_verdict("the answer needs \"values\": [a, b, c]");
                break;
            case StepKind::AxisAngle:
                v = has ? check_axis_angle(step, *ref, *params, vals)
                        : failed_verdict("the answer needs \"values\": [x, y, z, angle] (or [r_x, r_y, r_z])");
                break;
            case StepKind::Number:
                v = has ? check_number(step, *ref, *params, vals.is_array() ? vals : json::array({vals}))
                        : failed_verdict("the answer needs \"values\": [angle]");
                break;
            default: return failed_verdict("a 3D worksheet has no " + kind_name(step.kind) + " steps");
        }
    }
    if (v.ok) finish(v, ws, step, attempts);
    return v;
}

// ---- The reference and the mistakes as answers (validator, tests) -----------------------------------------
namespace {
std::string exact(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.17g", v == 0 ? 0.0 : v);
    return buf;
}
json exact_list(const std::vector<double>& v) {
    json out = json::array();
    for (double x : v) out.push_back(exact(x));
    return out;
}
json grid(const Mat4& m, int size) {
    json rows = json::array();
    for (int r = 0; r < size; ++r) {
        std::vector<double> row;
        for (int c = 0; c < size; ++c) row.push_back(at(m, r, c));
        rows.push_back(exact_list(row));
    }
    return rows;
}
std::vector<double> point_cells(const Step& step, Vec4 h) {
    if (step.homogeneous) return {h.x, h.y, h.z, h.w};
    return {h.x / h.w, h.y / h.w, h.z / h.w};
}
json values_answer(const std::vector<double>& v) { return {{"values", exact_list(v)}}; }
std::vector<double> qv(const Quat& q) { return {q.w, q.x, q.y, q.z}; }
}  // namespace

std::vector<json> reference_answers3d(const Step& step, const Ref3& ref) {
    std::vector<json> out;
    switch (step.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate:
            if (std::find(step.accept.begin(), step.accept.end(), "matrix") != step.accept.end())
                out.push_back({{"cells", grid(ref.matrix, step.size)}});
            if (ref.expr && std::find(step.accept.begin(), step.accept.end(), "expression") != step.accept.end())
                out.push_back({{"expression", print(*ref.expr)}});
            break;
        case StepKind::Point: out.push_back({{"point", exact_list(point_cells(step, ref.image))}}); break;
        case StepKind::Quaternion:
            out.push_back(values_answer(qv(ref.q)));
            out.push_back(values_answer(qv(Quat{-ref.q.w, -ref.q.x, -ref.q.y, -ref.q.z})));   // q ≡ −q
            break;
        case StepKind::Euler: {
            out.push_back(values_answer({ref.angles[0], ref.angles[1], ref.angles[2]}));
            EulerSolution s = matrix_to_euler(ref.rotation, ref.order);
            if (s.has_second) out.push_back(values_answer({s.second[0], s.second[1], s.second[2]}));
            if (s.gimbal_lock) {   // another triple of the locked family
                const double a = 30;
                out.push_back(values_answer({a, s.angles[1], (s.lock_sum - a) * s.lock_sign}));
            }
            break;
        }
        case StepKind::AxisAngle: {
            const auto* a = std::get_if<AxisAngleAnswer>(&step.answer);
            if (a && a->rotation_vector) out.push_back(values_answer({ref.axis.x, ref.axis.y, ref.axis.z}));
            else {
                out.push_back(values_answer({ref.axis.x, ref.axis.y, ref.axis.z, ref.angle}));
                out.push_back(values_answer({-ref.axis.x, -ref.axis.y, -ref.axis.z, -ref.angle}));   // (k, a) ≡ (−k, −a)
            }
            break;
        }
        case StepKind::Number: out.push_back(values_answer({ref.angle})); break;
        default: break;
    }
    return out;
}

Result<json> mistaken_answer3d(const std::string& id, const Step& step, const Ref3& ref) {
    using RJ = Result<json>;
    auto na = [&](const std::string& why) { return RJ::fail(Errc::NotFound, id + " does not apply here: " + why); };
    switch (step.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate: {
            for (const auto& c : matrix_candidates(ref, step, Params{}))
                if (c.d.id == id) {
                    if (same_flat(flat(c.m, step.size), flat(ref.matrix, step.size))) return na("it gives the answer itself here");
                    const bool cells = std::find(step.accept.begin(), step.accept.end(), "matrix") != step.accept.end();
                    if (cells) return json{{"cells", grid(c.m, step.size)}};
                    return na("the step takes expressions only");
                }
            return na("the answer has no such rewrite");
        }
        case StepKind::Point: {
            if (id == "direction_point") {
                Vec4 h = ref.matrix * Vec4(Vec3(ref.from), ref.direction() ? 1.0 : 0.0);
                if (!ref.direction()) h.w = ref.image.w;
                if (!step.homogeneous && std::fabs(h.w) < 1e-12) return na("the wrong point is at infinity");
                return json{{"point", exact_list(point_cells(step, h))}};
            }
            if (id == "transpose") return json{{"point", exact_list(point_cells(step, glm::transpose(ref.matrix) * ref.from))}};
            if (id == "no_divide") {
                if (step.homogeneous || std::fabs(ref.image.w) < 1e-12 || std::fabs(ref.image.w - 1) < 1e-9)
                    return na("it needs a step that asks for x, y, z of an image with w other than 0 and 1");
                return json{{"point", exact_list({ref.image.x, ref.image.y, ref.image.z})}};
            }
            return na("not a point mistake");
        }
        case StepKind::Quaternion:
            if (id == "not_normalized") return values_answer(qv(Quat{2 * ref.q.w, 2 * ref.q.x, 2 * ref.q.y, 2 * ref.q.z}));
            for (const auto& c : quaternion_candidates(ref, step, Params{}))
                if (c.d.id == id) return values_answer(qv(c.q));
            return na("not a quaternion mistake for this answer");
        case StepKind::Euler: {
            const std::string o = ref.order.name();
            auto angles_in = [&](const std::string& order) -> RJ {
                auto eo = parse_euler_order(order);
                if (!eo) return RJ(eo.err());
                auto a = matrix_to_euler(ref.rotation, *eo).angles;
                return values_answer({a[0], a[1], a[2]});
            };
            if (id == "intrinsic_extrinsic") return angles_in(flipped_case(o));
            if (id == "wrong_axis_order") return angles_in(std::string{o[2], o[1], o[0]});
            if (id == "left_handed") return values_answer({-ref.angles[0], -ref.angles[1], -ref.angles[2]});
            if (id == "radians") return values_answer({ref.angles[0] * kDeg, ref.angles[1] * kDeg, ref.angles[2] * kDeg});
            return na("not an Euler-angle mistake");
        }
        case StepKind::AxisAngle: {
            const auto* a = std::get_if<AxisAngleAnswer>(&step.answer);
            const double f = id == "left_handed" ? -1 : id == "radians" ? kDeg : 0;
            if (f == 0) return na("not an axis-angle mistake");
            if (a && a->rotation_vector) return values_answer({ref.axis.x * f, ref.axis.y * f, ref.axis.z * f});
            return values_answer({ref.axis.x, ref.axis.y, ref.axis.z, ref.angle * f});
        }
        case StepKind::Number: {
            if (id == "radians") return values_answer({ref.angle * kDeg});
            if (id == "full_trace") {
                bool applies = false;
                const double ft = full_trace_angle(ref.rotation, &applies);
                if (!applies) return na("(tr R) / 2 is outside [-1, 1]");
                return values_answer({ft});
            }
            return na("not a mistake of an angle");
        }
        default: return na("the step has no built-in mistakes");
    }
}

}  // namespace tl::ws::d3
