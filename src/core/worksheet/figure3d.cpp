// figure3d.cpp — the numbers of a 3D step's figure (figure3d.hpp).
#include "worksheet/figure3d.hpp"

#include <algorithm>
#include <cmath>

#include "display.hpp"
#include "hierarchy.hpp"
#include "variant.hpp"
#include "worksheet/engine3d.hpp"
#include "worksheet/render.hpp"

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
        } else if (k == "mark") {
            if (!it->is_array() || it->size() != 3) return fail(k, "must be three coordinates [x, y, z]");
            json pt = json::array();
            for (std::size_t i = 0; i < 3; ++i) {
                auto v = number_over((*it)[i], params);
                if (!v || !std::isfinite(*v)) return fail(k + "/" + std::to_string(i), v ? "the coordinate is not finite" : v.error());
                pt.push_back(*v);
            }
            out["mark"] = pt;
        }
    }
    if (!spec) return out;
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
