// pipeline_figure.cpp — the numbers of #fig=pipeline; see pipeline_figure.hpp.
// Sections: 1. the object and JSON helpers; 2. reading the inputs; 3. checking them; 4. the figure.
#include "pipeline_figure.hpp"

#include <cmath>
#include <string>

#include "../display.hpp"
#include "../report2d.hpp"
#include "viewing_report.hpp"

namespace tl::viewing {

using nlohmann::json;

// ---- 1. The object and JSON helpers -----------------------------------------------------------------------
const std::array<Vec3, kPipelineVertices>& pipeline_object() {
    static const std::array<Vec3, kPipelineVertices> pts = [] {
        const double xy[10][2] = {{0, 0}, {0.4, 0}, {0.4, 0.6}, {0.8, 0.6}, {0.8, 0.9},
                                  {0.4, 0.9}, {0.4, 1.2}, {1, 1.2}, {1, 1.5}, {0, 1.5}};
        std::array<Vec3, kPipelineVertices> p{};
        for (int i = 0; i < 10; ++i) {
            p[i] = Vec3(xy[i][0], xy[i][1], 0);
            p[i + 10] = Vec3(xy[i][0], xy[i][1], -0.25);
        }
        return p;
    }();
    return pts;
}

namespace {
json object_edges() {
    json e = json::array();
    for (int i = 0; i < 10; ++i) {
        e.push_back({i, (i + 1) % 10});
        e.push_back({i + 10, (i + 1) % 10 + 10});
        e.push_back({i, i + 10});
    }
    return e;
}
// Corner i of a box: bit 0 x, bit 1 y, bit 2 z (0 = low, 1 = high); its 12 edges.
json box_edges() {
    json e = json::array();
    for (int i = 0; i < 8; ++i)
        for (int b = 1; b < 8; b <<= 1)
            if (!(i & b)) e.push_back({i, i | b});
    return e;
}
const char* const kStageNames[kPipelineStages] = {"object", "world", "eye", "clip", "ndc", "window"};
const char* const kVecNames[3] = {"eye", "target", "up"};
}  // namespace

// ---- 2. Reading the inputs ----------------------------------------------------------------------------------
bool pipeline_input_from_json(const json& j, PipelineInput& out, json& error) {
    if (!j.is_object()) { error = field_error_json(Errc::Invalid, "input", "the inputs must be a JSON object"); return false; }
    auto number = [&](const char* key, double& v) {
        if (!j.contains(key)) return true;
        if (!j[key].is_number()) { error = field_error_json(Errc::Invalid, key, std::string(key) + " must be a number"); return false; }
        v = j[key].get<double>();
        return true;
    };
    auto integer = [&](const char* key, int& v) {
        if (!j.contains(key)) return true;
        if (!j[key].is_number_integer()) { error = field_error_json(Errc::Invalid, key, std::string(key) + " must be a whole number"); return false; }
        const auto x = j[key].get<long long>();
        v = x < -1000000 ? -1000000 : x > 1000000 ? 1000000 : static_cast<int>(x);
        return true;
    };
    auto numbers = [&](const char* key, double* v, std::size_t n) {
        if (!j.contains(key)) return true;
        const json& a = j[key];
        if (!a.is_array() || a.size() != n) {
            error = field_error_json(Errc::Invalid, key, std::string(key) + " must be " + std::to_string(n) + " numbers");
            return false;
        }
        for (std::size_t k = 0; k < n; ++k) {
            if (!a[k].is_number()) {
                error = field_error_json(Errc::Invalid, key, std::string(key) + " must be " + std::to_string(n) + " numbers", int(k));
                return false;
            }
            v[k] = a[k].get<double>();
        }
        return true;
    };
    double e[3] = {out.eye.x, out.eye.y, out.eye.z}, t[3] = {out.target.x, out.target.y, out.target.z},
           u[3] = {out.up.x, out.up.y, out.up.z};
    if (!numbers("m", out.model.data(), 16) || !numbers("eye", e, 3) || !numbers("target", t, 3) || !numbers("up", u, 3) ||
        !number("fovy", out.fovy) || !number("near", out.near) || !number("far", out.far) || !number("width", out.width) ||
        !number("height", out.height) || !integer("stage", out.stage) || !integer("vertex", out.vertex))
        return false;
    out.eye = Vec3(e[0], e[1], e[2]);
    out.target = Vec3(t[0], t[1], t[2]);
    out.up = Vec3(u[0], u[1], u[2]);
    return true;
}

// ---- 3. Checking the inputs (the first problem, named) ------------------------------------------------------
namespace {
struct Checked { Mat4 model, view, projection; Viewport viewport; };
std::optional<json> check(const PipelineInput& in, Checked& c) {
    const std::string lim = display_number(kPipelineMaxAbs);
    if (in.stage < 0 || in.stage >= kPipelineStages)
        return field_error_json(Errc::Range, "stage", "the stage must be 0 (object) to 5 (window)");
    if (in.vertex < 0 || in.vertex >= kPipelineVertices)
        return field_error_json(Errc::Range, "vertex", "the vertex must be one of the F's 20 (0 to 19)");
    for (int k = 0; k < 16; ++k)
        if (!std::isfinite(in.model[k]) || std::fabs(in.model[k]) > kPipelineMaxAbs)
            return field_error_json(Errc::Range, "m",
                               "M's entry in row " + std::to_string(k / 4 + 1) + ", column " + std::to_string(k % 4 + 1) +
                                   " must be a number between −" + lim + " and " + lim, k);
    if (in.model[12] != 0 || in.model[13] != 0 || in.model[14] != 0 || in.model[15] != 1)
        return field_error_json(Errc::Invalid, "m", "M's last row must be 0 0 0 1 (an affine model matrix)", 12);
    c.model = from_rows4(in.model);
    const Vec3 vs[3] = {in.eye, in.target, in.up};
    for (int v = 0; v < 3; ++v)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(vs[v][k]) || std::fabs(vs[v][k]) > kPipelineMaxAbs)
                return field_error_json(Errc::Range, kVecNames[v],
                                   std::string("the ") + kVecNames[v] + "'s coordinates must be numbers between −" + lim +
                                       " and " + lim, k);
    int arg = -1;
    const auto view = look_at(in.eye, in.target, in.up, &arg);
    if (!view) return field_error_json(view.code(), kVecNames[arg >= 0 ? std::min(arg / 3, 2) : 0], view.error());
    c.view = *view;
    if (!std::isfinite(in.near) || in.near <= 0)
        return field_error_json(Errc::Range, "near", "near must be a distance above 0 (in front of the eye)");
    if (!std::isfinite(in.far) || in.far <= in.near || in.far > kPipelineMaxAbs)
        return field_error_json(Errc::Range, "far", "far must be above near (" + display_number(in.near) + ") and at most " + lim);
    for (const auto& [name, v] : {std::pair<const char*, double>{"width", in.width}, {"height", in.height}})
        if (!std::isfinite(v) || v != std::floor(v) || v < kPipelineMinViewport || v > kPipelineMaxViewport)
            return field_error_json(Errc::Range, name,
                               std::string("the viewport ") + name + " must be a whole number of pixels from " +
                                   display_number(kPipelineMinViewport) + " to " + display_number(kPipelineMaxViewport));
    arg = -1;
    const auto proj = perspective(in.fovy, in.width / in.height, in.near, in.far, &arg);
    if (!proj) {
        const char* f = arg == 0 ? "fovy" : arg == 2 ? "near" : arg == 3 ? "far" : "width";
        return field_error_json(proj.code(), f, proj.error());
    }
    c.projection = *proj;
    c.viewport = *make_viewport(0, 0, in.width, in.height);
    return std::nullopt;
}
}  // namespace

// ---- 4. The figure -----------------------------------------------------------------------------------------
json pipeline_figure(const PipelineInput& in) {
    Checked c;
    if (auto e = check(in, c)) return *e;
    const Pipeline pl{c.model, c.view, c.projection, c.viewport};
    const auto& obj = pipeline_object();
    const double w = in.width, h = in.height;
    const Mat4 W = from_rows4({w / 2, 0, 0, w / 2, 0, h / 2, 0, h / 2, 0, 0, 0.5, 0.5, 0, 0, 0, 1});

    json pts[kPipelineStages];
    for (auto& p : pts) p = json::array();
    bool all_front = true, all_inside = true;
    for (const Vec3& p : obj) {
        const auto t = trace_point(pl, Vec4(p, 1.0));
        if (!t) return field_error_json(t.code(), "m", t.error());
        pts[0].push_back(vec_json(Vec3(t->object)));
        pts[1].push_back(vec_json(Vec3(t->world)));
        pts[2].push_back(vec_json(Vec3(t->eye)));
        pts[3].push_back(vec_json(t->clip));
        const bool front = t->divide.side == Side::Front && !t->divide.vanishes;
        all_front = all_front && front;
        all_inside = all_inside && t->divide.inside;
        pts[4].push_back(front ? vec_json(t->divide.ndc) : json(nullptr));
        pts[5].push_back(front && t->has_window ? vec_json(t->window) : json(nullptr));
    }

    // The view volume: the frustum's corners in eye space (near rectangle at z = -n, far at z = -f).
    const NearRect nr = perspective_near_rect(in.fovy, in.width / in.height, in.near);
    const double k = in.far / in.near;
    json vol_eye = json::array(), vol_world = json::array(), vol_clip = json::array(), cube = json::array(), box = json::array();
    const Mat4 Vinv = glm::inverse(c.view);
    for (int i = 0; i < 8; ++i) {
        const double s = (i & 4) ? k : 1.0;
        const Vec4 e((i & 1 ? nr.right : nr.left) * s, (i & 2 ? nr.top : nr.bottom) * s, (i & 4) ? -in.far : -in.near, 1.0);
        vol_eye.push_back(vec_json(Vec3(e)));
        vol_world.push_back(vec_json(Vec3(Vinv * e)));
        vol_clip.push_back(vec_json(c.projection * e));
        cube.push_back(vec_json(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1)));
        box.push_back(vec_json(Vec3(i & 1 ? w : 0, i & 2 ? h : 0, i & 4 ? 1 : 0)));
    }
    const json edges = box_edges();
    const json volumes[kPipelineStages] = {json(nullptr),
                                           {{"points", vol_world}, {"edges", edges}},
                                           {{"points", vol_eye}, {"edges", edges}},
                                           {{"points", vol_clip}, {"edges", edges}},
                                           {{"points", cube}, {"edges", edges}},
                                           {{"points", box}, {"edges", edges}}};
    const json matrices[kPipelineStages] = {json(nullptr), matrix_rows_json(c.model), matrix_rows_json(c.view), matrix_rows_json(c.projection), json(nullptr), matrix_rows_json(W)};
    const json products[kPipelineStages] = {matrix_rows_json(Mat4(1.0)), matrix_rows_json(c.model), matrix_rows_json(c.view * c.model),
                                            matrix_rows_json(c.projection * c.view * c.model), json(nullptr), json(nullptr)};
    json spaces = json::array();
    for (int s = 0; s < kPipelineStages; ++s)
        spaces.push_back({{"name", kStageNames[s]}, {"points", pts[s]}, {"matrix", matrices[s]}, {"product", products[s]},
                          {"volume", volumes[s]}});

    json j;
    j["stage"] = in.stage;
    j["vertex"] = in.vertex;
    j["aspect"] = in.width / in.height;
    json op = json::array();
    for (const Vec3& p : obj) op.push_back(vec_json(p));
    j["object"] = {{"points", op}, {"edges", object_edges()}};
    j["spaces"] = spaces;
    j["viewport_matrix"] = matrix_rows_json(W);
    const auto t = trace_point(pl, Vec4(obj[in.vertex], 1.0));   // finite: checked in the loop above
    json tj = trace_json(*t);
    tj["canvas_row"] = t->has_window ? json(no_negative_zero(canvas_y(t->window.y, h))) : json(nullptr);
    j["trace"] = tj;
    j["all_in_front"] = all_front;
    j["all_inside"] = all_inside;
    return j;
}

}  // namespace tl::viewing
