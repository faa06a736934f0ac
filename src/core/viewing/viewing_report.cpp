// viewing_report.cpp — the JSON shapes of the viewing core; see viewing_report.hpp.
#include "viewing_report.hpp"

#include "../report2d.hpp"

namespace tl::viewing {

using nlohmann::json;

namespace {
json arr(const double* v, int n) {
    json a = json::array();
    for (int k = 0; k < n; ++k) a.push_back(no_negative_zero(v[k]));
    return a;
}
json line_json(const Line2& l) {
    return {{"a", no_negative_zero(l.a)}, {"b", no_negative_zero(l.b)}, {"c", no_negative_zero(l.c)},
            {"point", vec_json(l.point)}, {"direction", vec_json(l.direction)}};
}
}  // namespace

json vec_json(Vec2 v) { const double a[2] = {v.x, v.y}; return arr(a, 2); }
json vec_json(Vec3 v) { const double a[3] = {v.x, v.y, v.z}; return arr(a, 3); }
json vec_json(Vec4 v) { const double a[4] = {v.x, v.y, v.z, v.w}; return arr(a, 4); }

json matrix_rows_json(const Mat4& m) {
    json r = json::array();
    for (int i = 0; i < 4; ++i)
        r.push_back({no_negative_zero(at(m, i, 0)), no_negative_zero(at(m, i, 1)), no_negative_zero(at(m, i, 2)),
                     no_negative_zero(at(m, i, 3))});
    return r;
}

json trace_json(const Trace& t) {
    json j;
    json stages = json::array();
    const std::pair<const char*, Vec4> st[4] = {{"object", t.object}, {"world", t.world}, {"eye", t.eye}, {"clip", t.clip}};
    for (const auto& s : st) stages.push_back({{"name", s.first}, {"vector", vec_json(s.second)}});
    j["stages"] = stages;
    const Divided& d = t.divide;
    const bool has_ndc = !d.vanishes && d.side != Side::EyePlane;
    json dv;
    dv["w"] = no_negative_zero(d.clip.w);
    dv["side"] = side_name(d.side);
    dv["vanishes"] = d.vanishes;
    dv["ndc"] = has_ndc ? vec_json(d.ndc) : json(nullptr);
    dv["direction"] = !d.vanishes && d.side == Side::EyePlane ? vec_json(d.direction) : json(nullptr);
    dv["inside"] = d.inside;
    j["divide"] = dv;
    j["ndc"] = has_ndc ? vec_json(d.ndc) : json(nullptr);
    j["window"] = t.has_window ? vec_json(t.window) : json(nullptr);
    j["notes"] = t.notes;
    return j;
}

json viewport_json(const Viewport& vp) {
    return {{"x", no_negative_zero(vp.x)}, {"y", no_negative_zero(vp.y)}, {"width", vp.width}, {"height", vp.height},
            {"y_axis", "up"}};
}

json ray_json(const Ray& r) { return {{"origin", vec_json(r.origin)}, {"direction", vec_json(r.direction)}}; }

json hit_json(const std::optional<Hit>& h) {
    if (!h) return {{"hit", false}};
    return {{"hit", true}, {"shape", shape_name(h->shape)}, {"index", h->index}, {"t", no_negative_zero(h->t)},
            {"point", vec_json(h->point)}};
}

json vanishing_json(const VanishingPoint& v) {
    json j;
    j["at_infinity"] = v.at_infinity;
    j["behind"] = v.behind;
    j["homogeneous"] = vec_json(v.homogeneous);
    j["ndc"] = v.at_infinity ? json(nullptr) : vec_json(v.ndc);
    j["pixel"] = v.at_infinity ? json(nullptr) : vec_json(v.pixel);
    j["ndc_direction"] = v.at_infinity ? vec_json(v.ndc_direction) : json(nullptr);
    j["pixel_direction"] = v.at_infinity ? vec_json(v.pixel_direction) : json(nullptr);
    return j;
}

json horizon_json(const Horizon& h) {
    json j;
    j["at_infinity"] = h.at_infinity;
    j["ndc"] = h.at_infinity ? json(nullptr) : line_json(h.ndc);
    j["pixel"] = h.at_infinity ? json(nullptr) : line_json(h.pixel);
    return j;
}

Result<json> depth_json(double z_eye, double n, double f, Projection kind) {
    auto z = ndc_depth(z_eye, n, f, kind);
    if (!z) return Result<json>(z.err());
    auto s = ndc_depth_slope(z_eye, n, f, kind);
    if (!s) return Result<json>(s.err());
    auto step = depth_step_eye(z_eye, n, f, kDepthBits, kind);
    if (!step) return Result<json>(step.err());
    json j;
    j["projection"] = kind == Projection::Perspective ? "perspective" : "orthographic";
    j["z_eye"] = no_negative_zero(z_eye);
    j["z_ndc"] = no_negative_zero(*z);
    j["window_depth"] = no_negative_zero((*z + 1) / 2);
    j["slope"] = no_negative_zero(*s);
    j["eye_step_24bit"] = *step;
    return j;
}

}  // namespace tl::viewing
