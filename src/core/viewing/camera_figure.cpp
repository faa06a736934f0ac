// camera_figure.cpp — the numbers of #fig=camera; see camera_figure.hpp.
//
// Section index
//   1. JSON helpers
//   2. The scene (objects, their wires, their pick shapes)
//   3. The request and the matrices
//   4. The morph (cut, clip, divide, lerp)
//   5. camera_figure
//   6. camera_pick
#include "camera_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "../display.hpp"
#include "../report2d.hpp"
#include "picking.hpp"
#include "projection_figure.hpp"
#include "viewing.hpp"
#include "viewing_report.hpp"

namespace tl::viewing {

using nlohmann::json;

// ---- 1. JSON helpers ------------------------------------------------------------------------------------
namespace {

json flat_rows(const Mat4& m) {
    json r = json::array();
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) r.push_back(no_negative_zero(at(m, i, k)));
    return r;
}
template <class T>
Result<T> fail_field(std::string* field, const std::string& name, Errc code, const std::string& message) {
    if (field) *field = name;
    return Result<T>::fail(code, message);
}

// ---- 2. The scene -----------------------------------------------------------------------------------
// An object: its Plot3D mesh placed by T(centre) S(scale), a point of it to aim at, its pick shapes.
struct Object {
    const char* name;
    const char* mesh;
    const char* colour;
    Vec3 at;        // the model's translation
    double scale;   // uniform
    Vec3 aim;       // a point on the object (world) whose pixel picks it
};
// The letter F's three blocks and the paper plane's four triangles in model coordinates (as the Plot3D
// meshes letterF and plane, src/web/3d/meshes3d.cpp, draw them).
constexpr double kF[3][6] = {{-0.3, -0.5, -0.1, -0.1, 0.5, 0.1},
                             {-0.1, 0.3, -0.1, 0.35, 0.5, 0.1},
                             {-0.1, -0.05, -0.1, 0.2, 0.13, 0.1}};
const Vec3 kNose{0.6, 0, 0}, kTail{-0.4, 0, 0}, kLw{-0.45, 0.06, -0.5}, kRw{-0.45, 0.06, 0.5}, kKeel{-0.4, -0.14, 0},
    kFinTop{-0.45, 0.32, 0}, kFinFront{-0.1, 0, 0};
const std::array<std::array<Vec3, 3>, 4> kPlaneTris{{{kNose, kRw, kTail}, {kNose, kTail, kLw}, {kNose, kKeel, kTail},
                                                     {kFinFront, kTail, kFinTop}}};

const std::array<Object, 4>& objects() {
    static const std::array<Object, 4> o{{
        {"red box", "box", "#c0392b", {-1.6, 0.6, -0.8}, 1.2, {-1.6, 0.6, -0.8}},
        {"blue sphere", "sphere", "#2e6fd8", {1.3, 0.7, -0.4}, 0.7, {1.3, 0.7, -0.4}},
        {"letter F", "letterF", "#d08a1a", {-0.6, 0.9, 1.6}, 1.8, {-0.6, 0.9, 1.6}},
        {"paper plane", "plane", "#2a9d5b", {0.6, 2.4, -1.6}, 1.5,
         Vec3(0.6, 2.4, -1.6) + 1.5 * (kNose + kRw + kTail) / 3.0},
    }};
    return o;
}
Vec3 place(const Object& o, Vec3 p) { return o.at + o.scale * p; }
Mat4 model_of(const Object& o) { return translate3(o.at.x, o.at.y, o.at.z) * scale3(o.scale); }

// The pick scene and, for each of its shapes, the object it belongs to.
struct PickScene { Scene scene; std::vector<int> sphere_obj, box_obj, tri_obj; };
PickScene pick_scene() {
    PickScene s;
    const auto& o = objects();
    s.scene.boxes.push_back({o[0].at - Vec3(o[0].scale / 2), o[0].at + Vec3(o[0].scale / 2)});
    s.box_obj.push_back(0);
    s.scene.spheres.push_back({o[1].at, o[1].scale});
    s.sphere_obj.push_back(1);
    for (const auto& b : kF) {
        s.scene.boxes.push_back({place(o[2], {b[0], b[1], b[2]}), place(o[2], {b[3], b[4], b[5]})});
        s.box_obj.push_back(2);
    }
    for (const auto& t : kPlaneTris) {
        s.scene.triangles.push_back({place(o[3], t[0]), place(o[3], t[1]), place(o[3], t[2])});
        s.tri_obj.push_back(3);
    }
    return s;
}

// A wire: straight segments (a, b) to be cut into kCameraPieces, or a polyline already fine (the rings).
struct Wires { std::vector<std::pair<Vec3, Vec3>> straight, fine; };
void box_edges(Wires& w, Vec3 lo, Vec3 hi) {
    auto c = [&](int i) { return Vec3((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z); };
    for (int i = 0; i < 8; ++i)
        for (int b = 1; b < 8; b <<= 1)
            if (!(i & b)) w.straight.push_back({c(i), c(i | b)});
}
Wires object_wires(int k) {
    Wires w;
    const Object& o = objects()[k];
    if (k == 0) box_edges(w, o.at - Vec3(o.scale / 2), o.at + Vec3(o.scale / 2));
    if (k == 1) {
        for (int axis = 0; axis < 3; ++axis)
            for (int i = 0; i < kCameraRingPieces; ++i) {
                auto p = [&](int j) {
                    const double a = 2 * 3.14159265358979323846 * j / kCameraRingPieces;
                    Vec3 q(0.0);
                    q[(axis + 1) % 3] = std::cos(a);
                    q[(axis + 2) % 3] = std::sin(a);
                    return place(o, q);
                };
                w.fine.push_back({p(i), p(i + 1)});
            }
    }
    if (k == 2)
        for (const auto& b : kF) box_edges(w, place(o, {b[0], b[1], b[2]}), place(o, {b[3], b[4], b[5]}));
    if (k == 3)
        for (const auto& t : kPlaneTris)
            for (int e = 0; e < 3; ++e) w.straight.push_back({place(o, t[e]), place(o, t[(e + 1) % 3])});
    return w;
}
constexpr int kGridHalf = 4;   // the ground grid: y = 0, x and z from -4 to 4, one line per unit
Wires grid_wires() {
    Wires w;
    for (int i = -kGridHalf; i <= kGridHalf; ++i) {
        w.straight.push_back({Vec3(i, 0, -kGridHalf), Vec3(i, 0, kGridHalf)});
        w.straight.push_back({Vec3(-kGridHalf, 0, i), Vec3(kGridHalf, 0, i)});
    }
    return w;
}

// ---- 3. The request and the matrices -------------------------------------------------------------------
bool small_vec(Vec3 v) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(v[i]) || std::fabs(v[i]) > kCameraMaxCoord) return false;
    return true;
}

}  // namespace

const char* camera_kind_name(CameraKind k) {
    switch (k) {
        case CameraKind::Perspective: return "perspective";
        case CameraKind::Frustum: return "frustum";
        case CameraKind::Orthographic: return "orthographic";
    }
    return "perspective";
}

Result<CameraFigure> parse_camera_figure(const json& in, std::string* field) {
    CameraFigure c;
    if (!in.is_object()) return fail_field<CameraFigure>(field, "kind", Errc::Invalid, "the request must be a JSON object");
    if (in.contains("kind")) {
        const json& k = in["kind"];
        const std::string s = k.is_string() ? k.get<std::string>() : std::string();
        if (s == "perspective") c.kind = CameraKind::Perspective;
        else if (s == "frustum") c.kind = CameraKind::Frustum;
        else if (s == "orthographic" || s == "ortho") c.kind = CameraKind::Orthographic;
        else return fail_field<CameraFigure>(field, "kind", Errc::Invalid,
                                             "kind must be perspective, frustum or orthographic");
    }
    const std::pair<const char*, Vec3*> vecs[3] = {{"eye", &c.eye}, {"target", &c.target}, {"up", &c.up}};
    for (const auto& [name, v] : vecs) {
        if (!in.contains(name)) continue;
        const json& a = in[name];
        if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
            return fail_field<CameraFigure>(field, name, Errc::Invalid, std::string(name) + " must be three numbers x, y, z");
        *v = Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
    }
    const std::pair<const char*, double*> nums[9] = {{"fovy", &c.fovy},     {"aspect", &c.aspect}, {"left", &c.left},
                                                     {"right", &c.right},   {"bottom", &c.bottom}, {"top", &c.top},
                                                     {"near", &c.near},     {"far", &c.far},       {"t", &c.t}};
    for (const auto& [name, v] : nums) {
        if (!in.contains(name)) continue;
        if (!in[name].is_number()) return fail_field<CameraFigure>(field, name, Errc::Invalid, std::string(name) + " must be a number");
        *v = in[name].get<double>();
    }
    return c;
}

Result<CameraMatrices> camera_matrices(const CameraFigure& c, std::string* field) {
    const std::pair<const char*, Vec3> vecs[3] = {{"eye", c.eye}, {"target", c.target}, {"up", c.up}};
    for (const auto& [name, v] : vecs)
        if (!small_vec(v))
            return fail_field<CameraMatrices>(field, name, Errc::Range, std::string(name) + " must be three finite numbers, each at most " +
                                                                            display_number(kCameraMaxCoord) + " in size");
    CameraMatrices m;
    int arg = -1;
    auto view = look_at(c.eye, c.target, c.up, &arg);
    if (!view) return fail_field<CameraMatrices>(field, arg < 3 ? "eye" : arg < 6 ? "target" : "up", view.code(), view.error());
    m.view = *view;
    for (const auto& [name, v] : {std::pair<const char*, double>{"near", c.near}, {"far", c.far}})
        if (!std::isfinite(v) || std::fabs(v) > kCameraMaxDepth)
            return fail_field<CameraMatrices>(field, name, Errc::Range, std::string(name) + " must be a finite number, at most " +
                                                                            display_number(kCameraMaxDepth) + " in size");
    arg = -1;
    Result<Mat4> p = Result<Mat4>::fail("unset");
    static const char* box_names[6] = {"left", "right", "bottom", "top", "near", "far"};
    static const char* persp_names[4] = {"fovy", "aspect", "near", "far"};
    if (c.kind == CameraKind::Perspective) {
        p = perspective(c.fovy, c.aspect, c.near, c.far, &arg);
        if (!p) return fail_field<CameraMatrices>(field, persp_names[std::clamp(arg, 0, 3)], p.code(), p.error());
    } else {
        const double box[4] = {c.left, c.right, c.bottom, c.top};
        for (int k = 0; k < 4; ++k) {
            const double v = box[k];
            if (!std::isfinite(v) || std::fabs(v) > kCameraMaxCoord)
                return fail_field<CameraMatrices>(field, box_names[k], Errc::Range, std::string(box_names[k]) + " must be a finite number, at most " +
                                                                                        display_number(kCameraMaxCoord) + " in size");
        }
        p = c.kind == CameraKind::Frustum ? frustum(c.left, c.right, c.bottom, c.top, c.near, c.far, &arg)
                                          : ortho(c.left, c.right, c.bottom, c.top, c.near, c.far, &arg);
        if (!p) return fail_field<CameraMatrices>(field, box_names[std::clamp(arg, 0, 5)], p.code(), p.error());
    }
    if (!(c.far > c.near))
        return fail_field<CameraMatrices>(field, "far", Errc::Invalid, "far (" + display_number(c.far) + ") must be beyond near (" +
                                                                           display_number(c.near) + "): the view volume runs from near to far");
    m.projection = *p;
    return m;
}

// ---- 4. The morph ---------------------------------------------------------------------------------------
namespace {

struct Morpher {
    Mat4 pv;
    double t;
    std::vector<double>* out;
    Vec3 lo{1e300}, hi{-1e300};
    void put(Vec3 world, Vec4 clip) {
        const Vec3 ndc = Vec3(clip) / clip.w;
        const Vec3 p = (1 - t) * world + t * ndc;
        for (int i = 0; i < 3; ++i) {
            out->push_back(no_negative_zero(p[i]));
            lo[i] = std::min(lo[i], p[i]);
            hi[i] = std::max(hi[i], p[i]);
        }
    }
    // One piece a -> b, clipped to -w <= x, y, z <= w (Liang-Barsky in clip space) unless `whole`.
    void piece(Vec3 a, Vec3 b, bool whole) {
        const Vec4 ca = pv * Vec4(a, 1.0), cb = pv * Vec4(b, 1.0);
        double t0 = 0, t1 = 1;
        if (!whole) {
            for (int axis = 0; axis < 3; ++axis)
                for (int sign = -1; sign <= 1; sign += 2) {
                    const double da = ca.w + sign * ca[axis], db = cb.w + sign * cb[axis];
                    if (da < 0 && db < 0) return;
                    if (da < 0) t0 = std::max(t0, da / (da - db));
                    else if (db < 0) t1 = std::min(t1, da / (da - db));
                }
            if (t0 > t1) return;
        }
        const Vec4 c0 = ca + t0 * (cb - ca), c1 = ca + t1 * (cb - ca);
        if (!(c0.w > 1e-12) || !(c1.w > 1e-12)) return;   // the eye itself (a degenerate piece): nothing to draw
        put(a + t0 * (b - a), c0);
        put(a + t1 * (b - a), c1);
    }
    void wires(const Wires& w, bool whole) {
        for (const auto& [a, b] : w.straight)
            for (int i = 0; i < kCameraPieces; ++i)
                piece(a + (b - a) * (double(i) / kCameraPieces), a + (b - a) * (double(i + 1) / kCameraPieces), whole);
        for (const auto& [a, b] : w.fine) piece(a, b, whole);
    }
};

// The 8 corners of the view volume in world space: eye-space corners through the inverse of V.
std::array<Vec3, 8> volume_corners(const CameraFigure& c, const Mat4& view) {
    const Mat4 inv = glm::inverse(view);
    std::array<Vec3, 8> out;
    for (int i = 0; i < 8; ++i) {
        const bool far = i & 4;
        const double d = far ? c.far : c.near;
        double l = c.left, r = c.right, b = c.bottom, t = c.top;
        if (c.kind == CameraKind::Perspective) {
            const NearRect nr = perspective_near_rect(c.fovy, c.aspect, c.near);
            l = nr.left, r = nr.right, b = nr.bottom, t = nr.top;
        }
        const double s = c.kind == CameraKind::Orthographic ? 1.0 : d / c.near;   // similar triangles
        const Vec4 e((i & 1 ? r : l) * s, (i & 2 ? t : b) * s, -d, 1.0);
        out[i] = Vec3(inv * e);
    }
    return out;
}

}  // namespace

// ---- 5. camera_figure -----------------------------------------------------------------------------------
json camera_figure(const CameraFigure& c) {
    std::string field;
    const auto m = camera_matrices(c, &field);
    if (!m) return field_error_json(m.code(), field, m.error());
    if (!std::isfinite(c.t) || c.t < 0 || c.t > 1) return field_error_json(Errc::Range, "t", "t (the morph) must be between 0 and 1");
    const Mat4 pv = m->projection * m->view;
    json j;
    j["kind"] = camera_kind_name(c.kind);
    j["view"] = matrix_rows_json(m->view);
    j["projection"] = matrix_rows_json(m->projection);
    j["product"] = matrix_rows_json(pv);
    const Vec3 u(at(m->view, 0, 0), at(m->view, 0, 1), at(m->view, 0, 2)), v(at(m->view, 1, 0), at(m->view, 1, 1), at(m->view, 1, 2)),
        w(at(m->view, 2, 0), at(m->view, 2, 1), at(m->view, 2, 2));
    j["camera"] = {{"eye", vec_json(c.eye)}, {"target", vec_json(c.target)}, {"up", vec_json(c.up)},  {"right", vec_json(u)},
                   {"true_up", vec_json(v)}, {"back", vec_json(w)},           {"forward", vec_json(-w)}};
    // The near rectangle, and the rectangle at the target's distance (what an orthographic view would take).
    double l = c.left, r = c.right, b = c.bottom, t = c.top;
    if (c.kind == CameraKind::Perspective) {
        const NearRect nr = perspective_near_rect(c.fovy, c.aspect, c.near);
        l = nr.left, r = nr.right, b = nr.bottom, t = nr.top;
    }
    const double dist = glm::length(c.eye - c.target);
    const double s = c.kind == CameraKind::Orthographic ? 1.0 : dist / c.near;
    auto rect = [](double a, double bb, double cc, double d) {
        return json{{"left", no_negative_zero(a)}, {"right", no_negative_zero(bb)}, {"bottom", no_negative_zero(cc)}, {"top", no_negative_zero(d)}};
    };
    j["near_rect"] = rect(l, r, b, t);
    j["target_rect"] = rect(l * s, r * s, b * s, t * s);
    j["aspect"] = std::fabs((r - l) / (t - b));
    const auto corners = volume_corners(c, m->view);
    json cj = json::array(), ej = json::array();
    for (const Vec3& p : corners) cj.push_back(vec_json(p));
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit)) ej.push_back({i, i | bit});
    j["corners"] = cj;
    j["edges"] = ej;
    json objs = json::array();
    for (const Object& o : objects())
        objs.push_back({{"name", o.name}, {"mesh", o.mesh}, {"colour", o.colour}, {"model", flat_rows(model_of(o))}, {"centre", vec_json(o.aim)}});
    j["objects"] = objs;
    json grid = json::array();
    for (const auto& [a, bb] : grid_wires().straight)
        for (const Vec3& p : {a, bb})
            for (int i = 0; i < 3; ++i) grid.push_back(no_negative_zero(p[i]));
    j["grid"] = grid;

    j["t"] = c.t;
    json morph = json::array();
    std::vector<double> buf;
    Morpher mo{pv, c.t, &buf};
    auto group = [&](const char* name, const char* colour, const Wires& w, bool whole) {
        buf.clear();
        mo.wires(w, whole);
        morph.push_back({{"name", name}, {"colour", colour}, {"segments", buf}});
    };
    for (int k = 0; k < 4; ++k) group(objects()[k].name, objects()[k].colour, object_wires(k), false);
    group("grid", "#8a8f98", grid_wires(), false);
    Wires vol;
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit)) vol.straight.push_back({corners[i], corners[i | bit]});
    group("view volume", "#6b4fa0", vol, true);
    j["morph"] = morph;
    const Vec3 centre = (mo.lo + mo.hi) / 2.0;
    j["morph_bounds"] = {{"centre", vec_json(centre)}, {"radius", no_negative_zero(glm::length(mo.hi - mo.lo) / 2)}};

    // The depth panel: the box's and the sphere's eye distances, kept inside [near, far].
    if (c.near > 0) {
        auto eye_dist = [&](Vec3 p) { return std::clamp(-(m->view * Vec4(p, 1.0)).z, c.near, c.far); };
        j["depth"] = depth_figure(c.near, std::min(c.far, kDepthFigureMaxFar), eye_dist(objects()[0].aim), eye_dist(objects()[1].aim));
        if (j["depth"].contains("error")) j["depth"] = nullptr;
    } else {
        j["depth"] = nullptr;
    }
    return j;
}

json camera_figure(const json& request) {
    std::string field;
    const auto c = parse_camera_figure(request, &field);
    if (!c) return field_error_json(c.code(), field, c.error());
    return camera_figure(*c);
}

// ---- 6. camera_pick -------------------------------------------------------------------------------------
json camera_pick(const CameraFigure& c, double px, double py, double width, double height) {
    std::string field;
    const auto m = camera_matrices(c, &field);
    if (!m) return field_error_json(m.code(), field, m.error());
    int arg = -1;
    const auto vp = make_viewport(0, 0, width, height, &arg);
    if (!vp) return field_error_json(vp.code(), arg == 3 ? "height" : "width", vp.error());
    if (!std::isfinite(px) || px < 0 || px > width) return field_error_json(Errc::Range, "px", "the pixel's x must lie in the picture (0 to its width)");
    if (!std::isfinite(py) || py < 0 || py > height) return field_error_json(Errc::Range, "py", "the pixel's y must lie in the picture (0 to its height)");
    const double wy = canvas_y(py, height);   // window y, up
    const auto near_p = unproject(Vec3(px, wy, 0), m->projection, m->view, *vp);
    const auto far_p = unproject(Vec3(px, wy, 1), m->projection, m->view, *vp);
    const auto ray = pixel_ray(px, wy, m->projection, m->view, *vp);
    if (!near_p || !far_p || !ray) return field_error_json(Errc::Degenerate, "px", "this pixel has no ray (the projection is singular)");
    const PickScene ps = pick_scene();
    const auto hit = pick(*ray, ps.scene);
    if (!hit) return field_error_json(hit.code(), "px", hit.error());
    json j;
    j["pixel"] = {no_negative_zero(px), no_negative_zero(py)};
    j["size"] = {width, height};
    const Vec3 ndc = window_to_ndc(Vec3(px, wy, 0), *vp);
    j["ndc"] = {no_negative_zero(ndc.x), no_negative_zero(ndc.y)};
    j["near_point"] = vec_json(*near_p);
    j["far_point"] = vec_json(*far_p);
    j["ray"] = ray_json(*ray);
    if (!hit->has_value()) {
        j["hit"] = nullptr;
    } else {
        const Hit& h = **hit;
        const int obj = h.shape == Shape::Sphere ? ps.sphere_obj[h.index] : h.shape == Shape::Box ? ps.box_obj[h.index] : ps.tri_obj[h.index];
        j["hit"] = {{"name", objects()[obj].name}, {"object", obj}, {"shape", shape_name(h.shape)},
                    {"t", no_negative_zero(h.t)}, {"point", vec_json(h.point)}};
    }
    return j;
}

json camera_pick(const json& request, double px, double py, double width, double height) {
    std::string field;
    const auto c = parse_camera_figure(request, &field);
    if (!c) return field_error_json(c.code(), field, c.error());
    return camera_pick(*c, px, py, width, height);
}

}  // namespace tl::viewing
