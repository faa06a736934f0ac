// figures3d.cpp — the numbers of the Rodrigues and interpolation figures (see figures3d.hpp).
#include "figures3d.hpp"

#include <algorithm>
#include <cmath>

#include "report2d.hpp"
#include "rotation/euler.hpp"
#include "rotation/quaternion.hpp"

namespace tl {
namespace {

using json = nlohmann::json;

double clean(double x) { return (x == 0 || std::abs(x) < 1e-15) ? 0.0 : x; }   // no -0, no 1e-17 residue
json vec_json(Vec3 v) { return json::array({clean(v.x), clean(v.y), clean(v.z)}); }
json quat_json(const Quat& q) { return json::array({clean(q.w), clean(q.x), clean(q.y), clean(q.z)}); }
json rows_json(const Mat3& m) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r) rows.push_back({clean(at(m, r, 0)), clean(at(m, r, 1)), clean(at(m, r, 2))});
    return rows;
}
bool finite_within(Vec3 v, double lim) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(v[i]) || std::abs(v[i]) > lim) return false;
    return true;
}
std::string within_text(const char* what, double lim) {
    return std::string(what) + " must be finite numbers between -" + std::to_string(static_cast<int>(lim)) + " and " +
           std::to_string(static_cast<int>(lim));
}

// One end orientation of the slerp request: {"euler": [a, b, c]} or {"quat": [w, x, y, z]}.
struct End {
    Quat q;
    EulerAngles euler{0, 0, 0};
    Mat3 m{1.0};
};
Result<End> read_end(const json& j, const EulerOrder& order) {
    auto numbers = [&](const json& a, size_t n, std::array<double, 4>& out) {
        if (!a.is_array() || a.size() != n) return false;
        for (size_t i = 0; i < n; ++i) {
            if (!a[i].is_number()) return false;
            out[i] = a[i].get<double>();
            if (!std::isfinite(out[i])) return false;
        }
        return true;
    };
    End e;
    std::array<double, 4> v{0, 0, 0, 0};
    if (j.is_object() && j.contains("euler")) {
        if (!numbers(j["euler"], 3, v)) return Result<End>::fail("Euler angles are three numbers (degrees)");
        for (int i = 0; i < 3; ++i)
            if (std::abs(v[i]) > kFigureAngleMaxAbs)
                return Result<End>::fail(Errc::Range, "each Euler angle must be within ±" +
                                                          std::to_string(static_cast<int>(kFigureAngleMaxAbs)) + " degrees");
        e.euler = {v[0], v[1], v[2]};
        e.m = euler_to_matrix(order, e.euler);
        e.q = quat_from_matrix(e.m);
        return e;
    }
    if (j.is_object() && j.contains("quat")) {
        if (!numbers(j["quat"], 4, v)) return Result<End>::fail("a quaternion is four numbers w, x, y, z");
        for (double x : v)
            if (std::abs(x) > kFigureVectorMaxAbs) return Result<End>::fail(Errc::Range, within_text("w, x, y, z", kFigureVectorMaxAbs));
        auto n = normalize(Quat{v[0], v[1], v[2], v[3]});
        if (!n) return Result<End>::fail(n.code(), n.error());
        e.q = *n;
        e.m = to_matrix(e.q);
        e.euler = matrix_to_euler(e.m, order).angles;
        return e;
    }
    return Result<End>::fail("give {\"euler\": [a, b, c]} or {\"quat\": [w, x, y, z]}");
}
json end_json(const End& e) { return {{"quat", quat_json(e.q)}, {"euler", vec_json(Vec3(e.euler[0], e.euler[1], e.euler[2]))}, {"matrix", rows_json(e.m)}}; }

Mat3 euler_lerp(const EulerOrder& order, const End& a, const End& b, double t) {
    EulerAngles g;
    for (int i = 0; i < 3; ++i) g[i] = (1 - t) * a.euler[i] + t * b.euler[i];
    return euler_to_matrix(order, g);
}
Mat3 matrix_lerp(const End& a, const End& b, double t) { return (1 - t) * a.m + t * b.m; }
// The angle (degrees, 0..360) the sign-keeping interpolation from a to b turns through: 2 acos(a.b).
double kept_arc(const Quat& a, const Quat& b) { return 2 * std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * 180 / 3.14159265358979323846; }

}  // namespace

json rodrigues_figure(Vec3 k, double alpha_deg, Vec3 v) {
    if (!finite_within(k, kFigureVectorMaxAbs)) return field_error_json(Errc::Range, "k", within_text("kx, ky, kz", kFigureVectorMaxAbs));
    if (!std::isfinite(alpha_deg) || std::abs(alpha_deg) > kFigureAngleMaxAbs)
        return field_error_json(Errc::Range, "alpha", "α must be a finite number of degrees within ±" +
                                                     std::to_string(static_cast<int>(kFigureAngleMaxAbs)));
    if (!finite_within(v, kFigureVectorMaxAbs)) return field_error_json(Errc::Range, "v", within_text("vx, vy, vz", kFigureVectorMaxAbs));
    auto unit = unit_axis(k);
    if (!unit) return field_error_json(unit.code(), "k", unit.error());
    const Vec3 u = *unit;
    const Angle a = Angle::deg(alpha_deg);
    const RodriguesTerms terms = rodrigues_terms(a, u);
    const Mat3 sum = terms.cos_term + terms.axis_term + terms.cross_term;
    const Mat3 r = rodrigues(a, u);
    const Vec3 cos_v = terms.cos_term * v, axis_v = terms.axis_term * v, cross_v = terms.cross_term * v;
    json j;
    j["k"] = vec_json(u);
    j["k_given"] = vec_json(k);
    j["alpha"] = clean(alpha_deg);
    j["terms"] = {{"cos", rows_json(terms.cos_term)}, {"axis", rows_json(terms.axis_term)}, {"cross", rows_json(terms.cross_term)}};
    j["sum"] = rows_json(sum);
    j["R"] = rows_json(r);
    j["sum_minus_R"] = clean(max_abs(sum - r));
    j["v"] = vec_json(v);
    j["k_dot_v"] = clean(glm::dot(u, v));
    j["cos_v"] = vec_json(cos_v);
    j["axis_v"] = vec_json(axis_v);
    j["cross_v"] = vec_json(cross_v);
    j["vec_sum"] = vec_json(cos_v + axis_v + cross_v);
    j["Rv"] = vec_json(r * v);
    j["det"] = clean(det3(r));
    return j;
}

json slerp_figure(const std::string& request) {
    const json in = json::parse(request, nullptr, false);
    if (in.is_discarded() || !in.is_object()) return field_error_json(Errc::Syntax, "request", "the request is not a JSON object");
    // every key read by type first: json::value() would throw on a wrong type
    const json oj = in.contains("order") ? in["order"] : json("XYZ");
    if (!oj.is_string()) return field_error_json(Errc::Invalid, "order", "the Euler order is text such as XYZ or zyx");
    auto order = parse_euler_order(oj.get<std::string>());
    if (!order) return field_error_json(order.code(), "order", order.error());
    auto a = read_end(in.contains("from") ? in["from"] : json(), *order);
    if (!a) return field_error_json(a.code(), "from", a.error());
    auto b = read_end(in.contains("to") ? in["to"] : json(), *order);
    if (!b) return field_error_json(b.code(), "to", b.error());
    const json tj = in.contains("t") ? in["t"] : json(0.0);
    if (!tj.is_number() || !std::isfinite(tj.get<double>()) || tj.get<double>() < 0 || tj.get<double>() > 1)
        return field_error_json(Errc::Range, "t", "t must be a number from 0 to 1");
    const double t = tj.get<double>();
    const json fj = in.contains("flip") ? in["flip"] : json(false);
    if (!fj.is_boolean()) return field_error_json(Errc::Invalid, "flip", "flip is true or false");
    const bool flip = fj.get<bool>();
    const json aj = in.contains("axis") ? in["axis"] : json(0);
    const long long axis = aj.is_number_integer() ? aj.get<long long>() : -1;
    if (axis < 0 || axis > 2) return field_error_json(Errc::Range, "axis", "the traced body axis is 0 (x), 1 (y) or 2 (z)");
    const Quat qa = a->q;
    const Quat qb = flip ? Quat{-b->q.w, -b->q.x, -b->q.y, -b->q.z} : b->q;

    json j;
    j["order"] = order->name();
    j["from"] = end_json(*a);
    j["to"] = end_json(*b);
    j["to"]["quat_used"] = quat_json(qb);
    j["t"] = t;
    j["flip"] = flip;
    j["dot"] = clean(dot(qa, qb));
    j["angle"] = clean(angle_between(qa, qb));
    j["short_way"] = dot(qa, qb) >= 0;
    j["arc_kept"] = clean(kept_arc(qa, qb));   // the sign-keeping path: angle, or 360 - angle the long way

    const Mat3 me = euler_lerp(*order, *a, *b, t);
    const Mat3 ml = matrix_lerp(*a, *b, t);
    const Quat qs = slerp(qa, qb, t), ql = slerp_long(qa, qb, t);
    j["euler"] = {{"matrix", rows_json(me)}};
    {
        EulerAngles g;
        for (int i = 0; i < 3; ++i) g[i] = (1 - t) * a->euler[i] + t * b->euler[i];
        j["euler"]["angles"] = vec_json(Vec3(g[0], g[1], g[2]));
    }
    const double c0 = glm::length(ml[0]), c1 = glm::length(ml[1]), c2 = glm::length(ml[2]);
    const double dl = det3(ml);
    const Mat3 gram = glm::transpose(ml) * ml;
    j["mlerp"] = {{"matrix", rows_json(ml)}, {"det", clean(dl)}, {"columns", {clean(c0), clean(c1), clean(c2)}},
                  {"rotation", max_abs(gram - Mat3(1.0)) < 1e-9 && std::abs(dl - 1) < 1e-9}};
    j["slerp"] = {{"quat", quat_json(qs)}, {"matrix", rows_json(to_matrix(qs))}};
    j["slerp_long"] = {{"quat", quat_json(ql)}, {"matrix", rows_json(to_matrix(ql))}};

    json pe = json::array(), pl = json::array(), ps = json::array(), pk = json::array();
    for (int i = 0; i <= kPathSamples; ++i) {
        const double s = static_cast<double>(i) / kPathSamples;
        pe.push_back(vec_json(euler_lerp(*order, *a, *b, s)[static_cast<int>(axis)]));
        pl.push_back(vec_json(matrix_lerp(*a, *b, s)[static_cast<int>(axis)]));
        ps.push_back(vec_json(to_matrix(slerp(qa, qb, s))[static_cast<int>(axis)]));
        pk.push_back(vec_json(to_matrix(slerp_long(qa, qb, s))[static_cast<int>(axis)]));
    }
    j["paths"] = {{"euler", pe}, {"mlerp", pl}, {"slerp", ps}, {"slerp_long", pk}};
    return j;
}

}  // namespace tl
