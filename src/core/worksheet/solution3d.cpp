// solution3d.cpp — the worked solution of a 3D step (see engine3d.hpp).
//
// ---- ws_solution output for 3D steps (the 2D fields, plus) ---------------------------------------
//   matrix-like: "answer": {"matrix": 4 (or 3) rows, "mathml", "expression"}, "products": the 4x4 products
//                entry by entry, right to left ({"left_label", "right_label", "left", "right", "result",
//                "entries": [{"row", "col", "terms": [[a, b], …4], "text": "a·b + … = v", "value"}]})
//   point:       "point": {"matrix", "from": [x, y, z, w], "entries": [{"row", "text", "value"}], "result"}
//   quaternion:  "answer": {"quaternion": [w, x, y, z], "equivalent": [-w, …]}, "quaternion_products":
//                [{"left_label", "right_label", "left", "right", "result", "terms": [{"component": "w",
//                "text": "aw·bw − ax·bx − ay·by − az·bz = …", "value"}]}] (a product, right to left);
//                slerp steps: "slerp": {"a", "b", "t", "dot", "flipped", "angle"}
//   euler:       "answer": {"euler": [a, b, c], "order": "XYZ", "second": […] | null, "gimbal_lock": bool},
//                "formula": ["R = Rx(a) Ry(b) Rz(c)", "b = asin(r13) = …", …]
//   axis_angle:  "answer": {"axis": […], "angle": deg} or {"rotation_vector": […]}, "formula": [the trace
//                and the axis from R − Rᵀ]
//   number:      "answer": {"number": deg}, "formula": ["θ = acos((tr R − 1) / 2) = acos((t − 1) / 2) = θ"]
#include "worksheet/engine3d.hpp"
#include "../numbers.hpp"

#include <cmath>

#include "display.hpp"
#include "rotation/expmap.hpp"
#include "worksheet/render.hpp"

namespace tl::ws::d3 {
using nlohmann::json;

namespace {

json fail(const std::string& msg) { return {{"ok", false}, {"error", msg}}; }
double clean(double v) { return std::fabs(v) < 1e-15 ? 0.0 : v; }
std::string num(double v) { return display_decimals(clean(v)); }
json qjson(const Quat& q) { return json::array({clean(q.w), clean(q.x), clean(q.y), clean(q.z)}); }
}  // namespace

json product_steps4(const Mat4& left, const Mat4& right, const std::string& left_label, const std::string& right_label,
                    int size) {
    json p;
    p["left_label"] = left_label;
    p["right_label"] = right_label;
    const Mat4 res = left * right;
    p["left"] = rows_of(left, size);
    p["right"] = rows_of(right, size);
    p["result"] = rows_of(res, size);
    p["mathml"] = {{"left", mathml_matrix(rows_of(left, size))}, {"right", mathml_matrix(rows_of(right, size))},
                   {"result", mathml_matrix(rows_of(res, size))}};
    p["entries"] = json::array();
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
            json terms = json::array();
            std::string text;
            for (int k = 0; k < 4; ++k) {
                const double a = at(left, r, k), b = at(right, k, c);
                terms.push_back({clean(a), clean(b)});
                text += (k ? " + " : "") + num(a) + "\xC2\xB7" + num(b);
            }
            text += " = " + num(at(res, r, c));
            p["entries"].push_back({{"row", r}, {"col", c}, {"terms", terms}, {"text", text}, {"value", clean(at(res, r, c))}});
        }
    return p;
}

json quaternion_product_steps(const Quat& a, const Quat& b, const std::string& a_label, const std::string& b_label) {
    const Quat r = a * b;
    const std::string m = " \xE2\x88\x92 ";   // −
    auto t = [&](double x, double y) { return num(x) + "\xC2\xB7" + num(y); };
    json terms = json::array();
    terms.push_back({{"component", "w"},
                     {"formula", "aw\xC2\xB7" "bw \xE2\x88\x92 ax\xC2\xB7" "bx \xE2\x88\x92 ay\xC2\xB7" "by \xE2\x88\x92 az\xC2\xB7" "bz"},
                     {"text", t(a.w, b.w) + m + t(a.x, b.x) + m + t(a.y, b.y) + m + t(a.z, b.z) + " = " + num(r.w)},
                     {"value", clean(r.w)}});
    terms.push_back({{"component", "x"},
                     {"formula", "aw\xC2\xB7" "bx + ax\xC2\xB7" "bw + ay\xC2\xB7" "bz \xE2\x88\x92 az\xC2\xB7" "by"},
                     {"text", t(a.w, b.x) + " + " + t(a.x, b.w) + " + " + t(a.y, b.z) + m + t(a.z, b.y) + " = " + num(r.x)},
                     {"value", clean(r.x)}});
    terms.push_back({{"component", "y"},
                     {"formula", "aw\xC2\xB7" "by \xE2\x88\x92 ax\xC2\xB7" "bz + ay\xC2\xB7" "bw + az\xC2\xB7" "bx"},
                     {"text", t(a.w, b.y) + m + t(a.x, b.z) + " + " + t(a.y, b.w) + " + " + t(a.z, b.x) + " = " + num(r.y)},
                     {"value", clean(r.y)}});
    terms.push_back({{"component", "z"},
                     {"formula", "aw\xC2\xB7" "bz + ax\xC2\xB7" "by \xE2\x88\x92 ay\xC2\xB7" "bx + az\xC2\xB7" "bw"},
                     {"text", t(a.w, b.z) + " + " + t(a.x, b.y) + m + t(a.y, b.x) + " + " + t(a.z, b.w) + " = " + num(r.z)},
                     {"value", clean(r.z)}});
    return {{"left_label", a_label}, {"right_label", b_label}, {"left", qjson(a)}, {"right", qjson(b)},
            {"result", qjson(r)}, {"terms", terms}};
}

namespace {
// The composition and, for the six Tait–Bryan orders, the extraction of the angles from R's entries
// (intrinsic ijk: b = asin(s r_ik), a = atan2(−s r_jk, r_kk), c = atan2(−s r_ij, r_ii), s = +1 when ijk is
// cyclic; an extrinsic order is the intrinsic one reversed with the angles reversed).
json euler_formula(const Ref3& ref) {
    static const char* axis = "xyz";
    const EulerOrder& o = ref.order;
    const auto& g = ref.angles;
    auto R = [&](int k, double a) { return std::string("R") + axis[o.axes[k]] + "(" + num(a) + ")"; };
    json lines = json::array();
    if (o.intrinsic)
        lines.push_back("R = " + R(0, g[0]) + " " + R(1, g[1]) + " " + R(2, g[2]) +
                        " (intrinsic " + o.name() + ": each turn about the body's turned axes)");
    else
        lines.push_back("R = " + R(2, g[2]) + " " + R(1, g[1]) + " " + R(0, g[0]) +
                        " (extrinsic " + o.name() + ": each turn about the fixed axes, the first on the right)");
    if (o.proper()) return lines;
    // the intrinsic order whose matrix this is, and its angles in that order
    std::array<int, 3> ax = o.axes;
    std::array<double, 3> an = {g[0], g[1], g[2]};
    std::array<std::string, 3> names = {"a", "b", "c"};
    if (!o.intrinsic) {
        std::swap(ax[0], ax[2]);
        std::swap(an[0], an[2]);
        std::swap(names[0], names[2]);
    }
    const int i = ax[0], j = ax[1], k = ax[2];
    const double s = ((j - i + 3) % 3 == 1) ? 1 : -1;
    auto r = [&](int row, int col) { return ref.rotation[col][row]; };
    auto e = [&](int row, int col) { return "r" + std::to_string(row + 1) + std::to_string(col + 1); };
    const std::string sg = s > 0 ? "" : "\xE2\x88\x92";
    const std::string ng = s > 0 ? "\xE2\x88\x92" : "";
    lines.push_back(names[1] + " = asin(" + sg + e(i, k) + ") = asin(" + num(s * r(i, k)) + ") = " + num(an[1]) + "\xC2\xB0");
    lines.push_back(names[0] + " = atan2(" + ng + e(j, k) + ", " + e(k, k) + ") = atan2(" + num(-s * r(j, k)) + ", " +
                    num(r(k, k)) + ") = " + num(an[0]) + "\xC2\xB0");
    lines.push_back(names[2] + " = atan2(" + ng + e(i, j) + ", " + e(i, i) + ") = atan2(" + num(-s * r(i, j)) + ", " +
                    num(r(i, i)) + ") = " + num(an[2]) + "\xC2\xB0");
    return lines;
}

double trace(const Mat3& m) { return m[0][0] + m[1][1] + m[2][2]; }

json trace_formula(const Ref3& ref) {
    const double t = trace(ref.rotation);
    return json::array({"tr R = " + num(ref.rotation[0][0]) + " + " + num(ref.rotation[1][1]) + " + " +
                            num(ref.rotation[2][2]) + " = " + num(t) + " = 1 + 2 cos \xCE\xB8",
                        "\xCE\xB8 = acos((tr R \xE2\x88\x92 1) / 2) = acos(" + num((t - 1) / 2) + ") = " + num(ref.angle) +
                            "\xC2\xB0"});
}

}  // namespace

json solution3d(const Worksheet& ws, std::uint32_t variant, int step_index) {
    if (step_index < 0 || step_index >= static_cast<int>(ws.steps.size()))
        return fail("no step " + std::to_string(step_index) + " (0-based) in worksheet " + ws.id);
    const Step& step = ws.steps[step_index];
    auto params = variant_params(ws, variant);
    if (!params) return fail(params.error());
    json out;
    out["ok"] = true;
    out["kind"] = kind_name(step.kind);
    out["space"] = "3d";
    out["text"] = render_text(step.explanation, *params, nullptr, true);
    out["products"] = json::array();
    out["point"] = nullptr;
    out["equations"] = json::array();
    if (step.kind == StepKind::Explore || step.kind == StepKind::Choice) {
        if (step.kind == StepKind::Choice)
            if (const auto* c = std::get_if<ChoiceAnswer>(&step.answer)) {
                json labels = json::array();
                for (const auto& id : c->correct)
                    for (const auto& op : step.options)
                        if (op.id == id) labels.push_back(rendered_text(op.label, *params, true));
                out["answer"] = {{"choice", c->correct}, {"labels", labels}};
                return out;
            }
        out["answer"] = nullptr;
        return out;
    }
    auto ref = reference3d(step, *params);
    if (!ref) return fail(ref.error());
    const int size = step.size;
    auto products_of = [&]() {
        if (ref->factor_matrices.size() < 2) return;
        // right to left: the rightmost factor is applied first
        Mat4 acc = ref->factor_matrices.back();
        std::string label = print(ref->factors.back());
        for (int k = static_cast<int>(ref->factors.size()) - 2; k >= 0; --k) {
            const std::string l = print(ref->factors[k]);
            out["products"].push_back(product_steps4(ref->factor_matrices[k], acc, l, label, 4));
            acc = ref->factor_matrices[k] * acc;
            label = l + " " + label;
        }
    };
    switch (step.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate:
            out["answer"] = {{"matrix", rows_of(ref->matrix, size)}, {"mathml", mathml_matrix(rows_of(ref->matrix, size))},
                             {"expression", ref->expr ? json(print(*ref->expr)) : json(nullptr)}};
            products_of();
            break;
        case StepKind::Point: {
            json entries = json::array();
            static const char* names = "xyzw";
            for (int r = 0; r < 4; ++r) {
                std::string text;
                for (int k = 0; k < 4; ++k) text += (k ? " + " : "") + num(at(ref->matrix, r, k)) + "\xC2\xB7" + num(ref->from[k]);
                text += " = " + num(ref->image[r]);
                entries.push_back({{"row", r}, {"name", std::string(1, names[r])}, {"text", text}, {"value", clean(ref->image[r])}});
            }
            out["point"] = {{"matrix", rows_of(ref->matrix, 4)},
                            {"from", {clean(ref->from.x), clean(ref->from.y), clean(ref->from.z), clean(ref->from.w)}},
                            {"entries", entries},
                            {"result", {clean(ref->image.x), clean(ref->image.y), clean(ref->image.z), clean(ref->image.w)}}};
            out["answer"] = {{"point", out["point"]["result"]}, {"expression", ref->expr ? json(print(*ref->expr)) : json(nullptr)}};
            products_of();
            break;
        }
        case StepKind::Quaternion: {
            const Quat& q = ref->q;
            out["answer"] = {{"quaternion", qjson(q)}, {"equivalent", qjson(Quat{-q.w, -q.x, -q.y, -q.z})},
                             {"expression", ref->expr ? json(print(*ref->expr)) : json(nullptr)}};
            out["quaternion_products"] = json::array();
            if (ref->slerp) {
                const double d = dot(ref->qa, ref->qb);
                out["slerp"] = {{"a", qjson(ref->qa)}, {"b", qjson(ref->qb)}, {"t", ref->t}, {"dot", clean(d)},
                                {"flipped", d < 0}, {"angle", clean(angle_between(ref->qa, ref->qb))}};
            } else if (ref->factors.size() >= 2) {
                std::vector<Quat> qs;
                for (const auto& m : ref->factor_matrices) {
                    auto r = rotation_of(m, "a factor");
                    if (!r) { qs.clear(); break; }
                    qs.push_back(quat_from_matrix(*r));
                }
                if (!qs.empty()) {
                    Quat acc = qs.back();
                    std::string label = print(ref->factors.back());
                    for (int k = static_cast<int>(qs.size()) - 2; k >= 0; --k) {
                        const std::string l = print(ref->factors[k]);
                        out["quaternion_products"].push_back(quaternion_product_steps(qs[k], acc, l, label));
                        acc = qs[k] * acc;
                        label = l + " " + label;
                    }
                }
            }
            break;
        }
        case StepKind::Euler: {
            EulerSolution s = matrix_to_euler(ref->rotation, ref->order);
            out["answer"] = {{"euler", {clean(s.angles[0]), clean(s.angles[1]), clean(s.angles[2])}},
                             {"order", ref->order.name()},
                             {"second", s.has_second ? json{clean(s.second[0]), clean(s.second[1]), clean(s.second[2])} : json(nullptr)},
                             {"gimbal_lock", s.gimbal_lock}};
            out["formula"] = euler_formula(*ref);
            if (s.gimbal_lock)
                out["formula"].push_back("gimbal lock: only first " + std::string(s.lock_sign > 0 ? "+" : "\xE2\x88\x92") +
                                         " third = " + num(s.lock_sum) + "\xC2\xB0 is determined; every such triple is right");
            break;
        }
        case StepKind::AxisAngle: {
            const auto* a = std::get_if<AxisAngleAnswer>(&step.answer);
            if (a && a->rotation_vector)
                out["answer"] = {{"rotation_vector", {clean(ref->axis.x), clean(ref->axis.y), clean(ref->axis.z)}}};
            else
                out["answer"] = {{"axis", {clean(ref->axis.x), clean(ref->axis.y), clean(ref->axis.z)}}, {"angle", clean(ref->angle)}};
            out["formula"] = trace_formula(*ref);
            const Mat3& r = ref->rotation;
            out["formula"].push_back("axis \xE2\x88\x9D (r32 \xE2\x88\x92 r23, r13 \xE2\x88\x92 r31, r21 \xE2\x88\x92 r12) = (" +
                                     num(r[1][2] - r[2][1]) + ", " + num(r[2][0] - r[0][2]) + ", " + num(r[0][1] - r[1][0]) +
                                     ")" + (log_map(r).at_pi ? "; at 180\xC2\xB0 it vanishes: the axis is the column of (R + I) / 2 that is not zero" : ""));
            break;
        }
        case StepKind::Number:
            out["answer"] = {{"number", clean(ref->angle)}};
            out["formula"] = trace_formula(*ref);
            break;
        default: break;
    }
    (void)kPi;
    return out;
}

}  // namespace tl::ws::d3
