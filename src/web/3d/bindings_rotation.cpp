// bindings_rotation.cpp — embind bindings of the 3D rotation core (src/core/rotation/*.hpp,
// src/core/transform3d.hpp) for the 3D figures. The convention of bindings_core.cpp: answers are JSON
// TEXT built from the core's reports (rotation_json for a whole rotation), errors are data
// ({"error", "code", "column"} from error_json), matrices cross as JSON text of 9 numbers rows first,
// plain numbers stay numbers, angles in degrees, quaternions (w, x, y, z). Marshalling only.
//
// API (module functions of transformlab3d; every one returns JSON text)
//   rotationJson(M)                       rotation_json of the 3x3 M, refused (rotation_part) when M is not
//                                         a rotation: {"error": "det = -1: a reflection, …", "code"}
//   eulerToRotationJson(order, a, b, c)   rotation_json of euler_to_matrix(order, (a, b, c)); order 'XYZ'
//                                         (intrinsic) … 'zyx' (extrinsic), refused by parse_euler_order
//   matrixToEulerJson(M, order)           {"order", "angles", "second" (or null), "gimbal_lock", "lock_sign", "lock_sum"}
//   quaternionToRotationJson(w, x, y, z)  rotation_json of the normalized q, plus "was_unit" (false: it was
//                                         scaled to length 1); the zero quaternion is refused
//   quaternionInOrderToRotationJson(order, a, b, c, d)   the same for four numbers typed in `order`:
//                                         "wxyz" (scalar first, the project's order) or "xyzw" (scalar last:
//                                         GLM's storage, Unity, three.js, SciPy's as_quat), read by from_xyzw
//   quaternionOrderJson(order)            {"order", "components": the four letters in the typed order,
//                                         "wxyz_at": where w, x, y and z stand in a list typed in that order}
//                                         (from_xyzw applied to the positions 0 1 2 3): the page's fields and
//                                         the worksheet's cells put typed values into (w, x, y, z) with it
//   axisAngleToRotationJson(x, y, z, deg) rotation_json of the rotation by deg about the axis (made unit;
//                                         the zero axis is refused)
//   rotationVectorToRotationJson(x, y, z) rotation_json of exp_map(r), r in degrees
//   turnRotationJson(M, x, y, z, deg)     rotation_json of R(deg, axis) · M: M turned about a world axis
//                                         (the arcball and the arrow keys)
//   slerpJson(q0json, q1json, t, longWay) {"quaternion", "matrix", "angle_between"}: slerp (or slerp_long)
//                                         of the two normalized quaternions ([w, x, y, z] JSON text), t in [0, 1]
//   rodriguesTermsJson(deg, x, y, z)      {"axis", "cos_term", "axis_term", "cross_term", "matrix"} (3x3 rows)
//   eulerOrdersJson()                     {"orders": ["XYZ", …, "zyz"]} the 24 names, intrinsic first
#include <emscripten/bind.h>

#include <array>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "report2d.hpp"
#include "rotation/euler.hpp"
#include "rotation/expmap.hpp"
#include "rotation/quaternion.hpp"
#include "rotation/rotation_report.hpp"
#include "transform3d.hpp"

namespace {

using nlohmann::json;

std::string fail(tl::Errc code, const std::string& message) { return tl::error_json(tl::Error{code, message, -1}).dump(); }
std::string fail(const tl::Error& e) { return tl::error_json(e).dump(); }

bool finite(std::initializer_list<double> v) {
    for (double x : v) if (!std::isfinite(x)) return false;
    return true;
}

// JSON text of 9 finite numbers (rows first), or of 3 rows of 3 -> Mat3.
bool read_mat3(const std::string& text, tl::Mat3& out) {
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_array()) return false;
    std::array<double, 9> r{};
    size_t n = 0;
    auto take = [&](const json& e) {
        if (!e.is_number() || n >= 9) return false;
        r[n++] = e.get<double>();
        return std::isfinite(r[n - 1]);
    };
    for (const json& e : j) {
        if (e.is_array()) { for (const json& f : e) if (!take(f)) return false; }
        else if (!take(e)) return false;
    }
    if (n != 9) return false;
    out = tl::from_rows(r);
    return true;
}

bool read_quat(const std::string& text, tl::Quat& q) {
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_array() || j.size() != 4) return false;
    for (const json& e : j) if (!e.is_number() || !std::isfinite(e.get<double>())) return false;
    q = tl::Quat{j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()};
    return true;
}

const char* kMatrixArg = "the matrix must be 9 finite numbers (3 rows of 3)";

// The rotation in M, checked by the core (rotation_part).
tl::Result<tl::Mat3> checked_rotation(const std::string& m) {
    tl::Mat3 r;
    if (!read_mat3(m, r)) return tl::Result<tl::Mat3>::fail(kMatrixArg);
    return tl::rotation_part(tl::from_linear(r));
}

std::string rotationJson(const std::string& m) {
    auto r = checked_rotation(m);
    return r ? tl::rotation_json(r.value()) : fail(r.err());
}

std::string eulerToRotationJson(const std::string& order, double a, double b, double c) {
    auto o = tl::parse_euler_order(order);
    if (!o) return fail(o.err());
    if (!finite({a, b, c})) return fail(tl::Errc::Invalid, "the Euler angles must be finite numbers");
    return tl::rotation_json(tl::euler_to_matrix(o.value(), {a, b, c}));
}

std::string matrixToEulerJson(const std::string& m, const std::string& order) {
    auto o = tl::parse_euler_order(order);
    if (!o) return fail(o.err());
    auto r = checked_rotation(m);
    if (!r) return fail(r.err());
    const tl::EulerSolution s = tl::matrix_to_euler(r.value(), o.value());
    auto tri = [](const tl::EulerAngles& e) {
        return json{tl::no_negative_zero(e[0]), tl::no_negative_zero(e[1]), tl::no_negative_zero(e[2])};
    };
    json j = {{"order", o.value().name()}, {"angles", tri(s.angles)}, {"second", s.has_second ? tri(s.second) : json(nullptr)},
              {"gimbal_lock", s.gimbal_lock}, {"lock_sign", s.lock_sign}, {"lock_sum", tl::no_negative_zero(s.lock_sum)}};
    return j.dump();
}

std::string quaternion_rotation_json(const tl::Quat& given) {
    bool was_unit = false;
    auto q = tl::normalize(given, &was_unit);
    if (!q) return fail(q.err());
    json j = json::parse(tl::rotation_json(tl::to_matrix(q.value())), nullptr, false);
    j["was_unit"] = was_unit;
    return j.dump();
}

std::string quaternionToRotationJson(double w, double x, double y, double z) {
    return quaternion_rotation_json(tl::Quat{w, x, y, z});
}

// The two orders a user may type a quaternion in: the project's (w, x, y, z) and the scalar-last one.
// true: scalar last (read by the core's from_xyzw).
tl::Result<bool> scalar_last(const std::string& order) {
    if (order == "wxyz") return false;
    if (order == "xyzw") return true;
    return tl::Result<bool>::fail("the quaternion order must be wxyz (scalar first) or xyzw (scalar last)");
}
tl::Quat in_order(bool last, double a, double b, double c, double d) {
    return last ? tl::from_xyzw({a, b, c, d}) : tl::Quat{a, b, c, d};
}

std::string quaternionInOrderToRotationJson(const std::string& order, double a, double b, double c, double d) {
    auto last = scalar_last(order);
    if (!last) return fail(last.err());
    return quaternion_rotation_json(in_order(last.value(), a, b, c, d));
}

std::string quaternionOrderJson(const std::string& order) {
    auto last = scalar_last(order);
    if (!last) return fail(last.err());
    const tl::Quat at = in_order(last.value(), 0, 1, 2, 3);   // where w, x, y, z stand in the typed list
    const int pos[4] = {static_cast<int>(at.w), static_cast<int>(at.x), static_cast<int>(at.y), static_cast<int>(at.z)};
    std::string components[4];
    for (int k = 0; k < 4; ++k) components[pos[k]] = std::string(1, "wxyz"[k]);
    return json{{"order", order}, {"components", components}, {"wxyz_at", pos}}.dump();
}

std::string axisAngleToRotationJson(double x, double y, double z, double deg) {
    auto k = tl::unit_axis(tl::Vec3(x, y, z));
    if (!k) return fail(k.err());
    if (!finite({deg})) return fail(tl::Errc::Invalid, "the angle must be a finite number");
    return tl::rotation_json(tl::rodrigues(tl::Angle::deg(deg), k.value()));
}

std::string rotationVectorToRotationJson(double x, double y, double z) {
    if (!finite({x, y, z})) return fail(tl::Errc::Invalid, "the rotation vector must be 3 finite numbers");
    return tl::rotation_json(tl::exp_map(tl::Vec3(x, y, z)));
}

std::string turnRotationJson(const std::string& m, double x, double y, double z, double deg) {
    auto r = checked_rotation(m);
    if (!r) return fail(r.err());
    auto k = tl::unit_axis(tl::Vec3(x, y, z));
    if (!k) return fail(k.err());
    if (!finite({deg})) return fail(tl::Errc::Invalid, "the angle must be a finite number");
    return tl::rotation_json(tl::rodrigues(tl::Angle::deg(deg), k.value()) * r.value());
}

std::string slerpJson(const std::string& q0, const std::string& q1, double t, bool long_way) {
    tl::Quat a, b;
    if (!read_quat(q0, a) || !read_quat(q1, b)) return fail(tl::Errc::Invalid, "a quaternion must be 4 finite numbers [w, x, y, z]");
    if (!finite({t}) || t < 0 || t > 1) return fail(tl::Errc::Invalid, "t must be a number from 0 to 1");
    auto na = tl::normalize(a);
    if (!na) return fail(na.err());
    auto nb = tl::normalize(b);
    if (!nb) return fail(nb.err());
    const tl::Quat q = long_way ? tl::slerp_long(na.value(), nb.value(), t) : tl::slerp(na.value(), nb.value(), t);
    json j = {{"quaternion", {tl::no_negative_zero(q.w), tl::no_negative_zero(q.x), tl::no_negative_zero(q.y), tl::no_negative_zero(q.z)}},
              {"matrix", tl::matrix_rows_json(tl::to_matrix(q))},
              {"angle_between", tl::angle_between(na.value(), nb.value())}};
    return j.dump();
}

std::string rodriguesTermsJson(double deg, double x, double y, double z) {
    auto k = tl::unit_axis(tl::Vec3(x, y, z));
    if (!k) return fail(k.err());
    if (!finite({deg})) return fail(tl::Errc::Invalid, "the angle must be a finite number");
    const tl::RodriguesTerms t = tl::rodrigues_terms(tl::Angle::deg(deg), k.value());
    const tl::Vec3 u = k.value();
    json j = {{"axis", {tl::no_negative_zero(u.x), tl::no_negative_zero(u.y), tl::no_negative_zero(u.z)}},
              {"cos_term", tl::matrix_rows_json(t.cos_term)}, {"axis_term", tl::matrix_rows_json(t.axis_term)},
              {"cross_term", tl::matrix_rows_json(t.cross_term)},
              {"matrix", tl::matrix_rows_json(tl::rodrigues(tl::Angle::deg(deg), u))}};
    return j.dump();
}

std::string eulerOrdersJson() {
    json names = json::array();
    for (const tl::EulerOrder& o : tl::all_euler_orders()) names.push_back(o.name());
    return json{{"orders", names}}.dump();
}

}  // namespace

EMSCRIPTEN_BINDINGS(tl_rotation) {
    emscripten::function("rotationJson", &rotationJson);
    emscripten::function("eulerToRotationJson", &eulerToRotationJson);
    emscripten::function("matrixToEulerJson", &matrixToEulerJson);
    emscripten::function("quaternionToRotationJson", &quaternionToRotationJson);
    emscripten::function("quaternionInOrderToRotationJson", &quaternionInOrderToRotationJson);
    emscripten::function("quaternionOrderJson", &quaternionOrderJson);
    emscripten::function("axisAngleToRotationJson", &axisAngleToRotationJson);
    emscripten::function("rotationVectorToRotationJson", &rotationVectorToRotationJson);
    emscripten::function("turnRotationJson", &turnRotationJson);
    emscripten::function("slerpJson", &slerpJson);
    emscripten::function("rodriguesTermsJson", &rodriguesTermsJson);
    emscripten::function("eulerOrdersJson", &eulerOrdersJson);
}
