// figure3d.cpp — the numbers of a 3D step's figure (figure3d.hpp).
#include "worksheet/figure3d.hpp"

#include <algorithm>
#include <cmath>

#include "display.hpp"
#include "hierarchy.hpp"
#include "variant.hpp"
#include "worksheet/engine3d.hpp"
#include "worksheet/render.hpp"
#include "viewing/viewing.hpp"

namespace tl::ws {
using nlohmann::json;

namespace {

struct FigureSpec {
    std::string name;
    std::vector<std::string> required, optional;
};

// The 3D step figures and their keys (worksheets/README.md, "3D step figures").
const std::vector<FigureSpec>& specs() {
    static const std::vector<FigureSpec> s = {
        {"rotation3d", {"m"}, {"then", "start"}},
        {"point3d", {"m"}, {}},
        {"rodrigues3d", {"m"}, {"target", "mark"}},
        {"slerp3d", {"first", "then"}, {"t"}},
        {"skeleton3d", {"pose", "m"}, {"start"}},
        {"projection3d", {"m", "plane"}, {"eye", "mark"}},
        {"camera3d", {"view", "projection"}, {"m", "mark", "space", "answer", "viewport"}},
    };
    return s;
}

const FigureSpec* spec_of(const std::string& name) {
    for (const auto& s : specs())
        if (s.name == name) return &s;
    return nullptr;
}

std::string joined(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
    return out;
}

// A number of the figure: a JSON number or arithmetic over the parameters.
Result<double> number_over(const json& v, const Params& params) {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) return eval_over(v.get<std::string>(), params);
    return Result<double>::fail("must be a number or arithmetic over the parameters (a string)");
}

const std::vector<std::string> kCameraSpaces = {"world", "camera", "ndc"};
const std::vector<std::string> kCameraAnswers = {"world", "camera", "ndc", "window", "view", "camera_to_world"};

Vec3 column3(const Mat4& m, int c) { return Vec3(m[c]); }
json vec_json(Vec3 v) { return json::array({v.x, v.y, v.z}); }

// camera3d: the camera of V and P in the world — the eye, its axes u, v, w, V⁻¹ (camera -> world), (P V)⁻¹
// (NDC -> world), and the corners of the frustum at near and at far, far pulled in to kFigureFrustumReach
// times the eye's distance to `mark` (or to kFigureFrustumReach when there is none) so a far of 100 stays drawable.
// On failure *field names the figure field at fault: "view" (V has no inverse) or "projection" (P V has none).
Result<json> camera_of(const json& fig, std::optional<Vec3> mark, std::string* field) {
    using R = Result<json>;
    auto mat = [](const json& rows) {
        Mat4 m(1.0);
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c].get<double>();
        return m;
    };
    const Mat4 V = mat(fig["matrices"]["view"]), P = mat(fig["matrices"]["projection"]);
    const double dv = glm::determinant(V), dpv = glm::determinant(P * V);
    *field = "view";
    if (!std::isfinite(dv) || std::fabs(dv) < 1e-12) return R::fail("the view matrix has no inverse: it is not a camera");
    *field = "projection";
    if (!std::isfinite(dpv) || std::fabs(dpv) < 1e-12) return R::fail("P V has no inverse: the projection flattens space");
    const Mat4 to_world = glm::inverse(V), ndc_to_world = glm::inverse(P * V);
    const Vec3 eye = column3(to_world, 3);
    const double reach = mark ? kFigureFrustumReach * std::max(1.0, glm::length(*mark - eye)) : kFigureFrustumReach;
    json near = json::array(), far = json::array();
    for (const auto& xy : {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)}) {
        const Vec4 a = ndc_to_world * Vec4(xy.x, xy.y, -1.0, 1.0), b = ndc_to_world * Vec4(xy.x, xy.y, 1.0, 1.0);
        if (std::fabs(a.w) < 1e-12 || std::fabs(b.w) < 1e-12) return R::fail("P V sends a corner of the frustum to infinity");
        const Vec3 n3 = Vec3(a) / a.w;
        Vec3 f3 = Vec3(b) / b.w;
        const double len = glm::length(f3 - eye);
        if (len > reach) f3 = eye + (f3 - eye) * (reach / len);
        near.push_back(vec_json(n3));
        far.push_back(vec_json(f3));
    }
    return json{{"eye", vec_json(eye)}, {"u", vec_json(column3(to_world, 0))}, {"v", vec_json(column3(to_world, 1))},
                {"w", vec_json(column3(to_world, 2))}, {"to_world", d3::rows_of(to_world, 4)},
                {"ndc_to_world", d3::rows_of(ndc_to_world, 4)}, {"near", near}, {"far", far}};
}

}  // namespace

const std::vector<std::string>& figure3d_names() {
    static const std::vector<std::string> n = [] {
        std::vector<std::string> out;
        for (const auto& s : specs()) out.push_back(s.name);
        return out;
    }();
    return n;
}

bool is_figure3d(const std::string& name) { return spec_of(name) != nullptr; }

Result<json> figure_data3d(const Worksheet& ws, const Step& st, const Params& params, std::string* field) {
    using R = Result<json>;
    auto fail = [&](const std::string& key, const std::string& msg) {
        if (field) *field = key;
        std::string dotted = key;
        std::replace(dotted.begin(), dotted.end(), '/', '.');
        return R::fail("figure." + dotted + ": " + msg);
    };
    if (st.figure.is_null()) return json{{"figure", nullptr}};
    const std::string name = st.figure.value("figure", std::string());
    json out = {{"figure", name}, {"matrices", json::object()}};
    const FigureSpec* spec = spec_of(name);
    if (spec) {
        for (const auto& k : spec->required)
            if (!st.figure.contains(k)) return fail(k, "the figure " + name + " needs \"" + k + "\"");
        for (auto it = st.figure.begin(); it != st.figure.end(); ++it) {
            const std::string& k = it.key();
            if (k == "figure") continue;
            const bool known = std::count(spec->required.begin(), spec->required.end(), k) > 0 ||
                               std::count(spec->optional.begin(), spec->optional.end(), k) > 0;
            if (!known) {
                std::vector<std::string> keys = spec->required;
                keys.insert(keys.end(), spec->optional.begin(), spec->optional.end());
                return fail(k, "not a key of the figure " + name + " (" + joined(keys) + ")");
            }
        }
    }
    for (auto it = st.figure.begin(); it != st.figure.end(); ++it) {
        const std::string& k = it.key();
        if (is_figure_expression(name, k)) {
            if (!it->is_string()) return fail(k, "must be a transform expression (a string)");
            auto e = parse_transform(it->get<std::string>(), param_slots(ws));
            if (!e) return fail(k, e.error());
            auto m = d3::eval3(*e, params);
            if (!m) return fail(k, m.error());
            out["matrices"][k] = d3::rows_of(*m, 4);
        } else if (k == "mark" || k == "eye") {
            if (!it->is_array() || it->size() != 3) return fail(k, "must be three coordinates [x, y, z]");
            json pt = json::array();
            for (std::size_t i = 0; i < 3; ++i) {
                auto v = number_over((*it)[i], params);
                if (!v || !std::isfinite(*v)) return fail(k + "/" + std::to_string(i), v ? "the coordinate is not finite" : v.error());
                pt.push_back(*v);
            }
            out[k] = pt;
        }
    }
    if (!spec) return out;
    if (st.figure.contains("plane")) {
        auto z = number_over(st.figure["plane"], params);
        if (!z) return fail("plane", z.error());
        if (!std::isfinite(*z)) return fail("plane", "the image plane's z is not finite");
        out["plane"] = *z;
    }
    for (const char* key : {"space", "answer"}) {
        if (!st.figure.contains(key)) continue;
        const json& v = st.figure[key];
        const std::vector<std::string>& allowed = std::string(key) == "space" ? kCameraSpaces : kCameraAnswers;
        if (!v.is_string() || !std::count(allowed.begin(), allowed.end(), v.get<std::string>()))
            return fail(key, "must be one of " + joined(allowed));
        out[key] = v;
    }
    if (st.figure.contains("viewport")) {
        const json& v = st.figure["viewport"];
        if (!v.is_array() || v.size() != 2) return fail("viewport", "must be the viewport's [width, height] in pixels");
        json wh = json::array();
        for (std::size_t i = 0; i < 2; ++i) {
            auto x = number_over(v[i], params);
            if (!x) return fail("viewport/" + std::to_string(i), x.error());
            if (!(*x > 0 && *x <= viewing::kMaxViewportSize))
                return fail("viewport/" + std::to_string(i), format_number(*x) + " is outside (0, " + format_number(viewing::kMaxViewportSize) + "]");
            wh.push_back(*x);
        }
        out["viewport"] = wh;
    }
    if (out.value("answer", std::string()) == "window" && !out.contains("viewport"))
        return fail("answer", "an answer in window coordinates needs the figure's \"viewport\": [width, height]");
    if (name == "camera3d") {
        std::string cam_field;
        auto cam = camera_of(out, out.contains("mark") ? std::optional<Vec3>(Vec3(out["mark"][0].get<double>(), out["mark"][1].get<double>(), out["mark"][2].get<double>())) : std::nullopt, &cam_field);
        if (!cam) return fail(cam_field, cam.error());
        out["camera"] = *cam;
    }
    if (st.figure.contains("t")) {
        auto t = number_over(st.figure["t"], params);
        if (!t) return fail("t", t.error());
        if (!(*t >= 0 && *t <= 1)) return fail("t", format_number(*t) + " is outside 0…1");
        out["t"] = *t;
    } else if (name == "slerp3d") {
        out["t"] = 0.5;
    }
    if (st.figure.contains("pose")) {
        const json& pose = st.figure["pose"];
        if (!pose.is_object() || pose.empty())
            return fail("pose", "must be an object of joint angles in degrees, e.g. {\"elbow_r\": \"el\"}");
        const Params joints = hierarchy::skeleton_params();
        std::vector<std::string> names;
        for (const auto& kv : joints) names.push_back(kv.first);
        json o = json::object();
        for (auto it = pose.begin(); it != pose.end(); ++it) {
            const std::string key = "pose/" + it.key();
            if (!joints.count(it.key())) return fail(key, "not a joint of the skeleton (" + joined(names) + ")");
            auto v = number_over(it.value(), params);
            if (!v) return fail(key, v.error());
            if (!std::isfinite(*v) || std::fabs(*v) > kFigurePoseMaxAbs)
                return fail(key, format_number(*v) + "° is outside ±" + format_number(kFigurePoseMaxAbs) + "°");
            o[it.key()] = *v;
        }
        out["pose"] = o;
    }
    return out;
}

std::string ws_figure3d(const std::string& json_text, std::uint32_t variant, int step) {
    auto dump = [](const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); };
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return dump({{"ok", false}, {"error", "the worksheet has problems (line " + std::to_string(l.problems[0].line) + ")"}, {"field", ""}});
    if (step < 0 || static_cast<std::size_t>(step) >= l.ws.steps.size())
        return dump({{"ok", false}, {"error", "there is no step " + std::to_string(step + 1)}, {"field", ""}});
    auto params = variant_params(l.ws, variant);
    if (!params) return dump({{"ok", false}, {"error", params.error()}, {"field", ""}});
    std::string field;
    auto r = figure_data3d(l.ws, l.ws.steps[static_cast<std::size_t>(step)], *params, &field);
    if (!r) return dump({{"ok", false}, {"error", r.error()}, {"field", field}});
    json j = *r;
    j["ok"] = true;
    return dump(j);
}

}  // namespace tl::ws
