// hierarchy_figure.cpp — the #fig=hierarchy figure's answers (see hierarchy_figure.hpp).
#include "hierarchy_figure.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "hierarchy.hpp"
#include "report2d.hpp"
#include "report3d.hpp"

namespace tl {
namespace {

using json = nlohmann::json;
namespace h = tl::hierarchy;

json fail_json(const Error& e, const std::string& field) {
    json j = error_json(e);
    j["field"] = field;
    return j;
}
// {"joint": degrees, …} -> Params; Errc::Invalid naming the joint when a value is not a finite number.
Result<Params> read_pose(const std::string& text) {
    Params p;
    if (text.empty()) return p;
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return Result<Params>::fail("the pose is not a JSON object of joint angles");
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
            return Result<Params>::fail("the joint " + it.key() + " has no angle (a number of degrees)");
        const double v = it.value().get<double>();
        if (std::abs(v) > kHierarchyJointMaxAbs)
            return Result<Params>::fail(Errc::Range, "the joint " + it.key() + " is turned beyond ±" +
                                                         std::to_string(static_cast<int>(kHierarchyJointMaxAbs)) + " degrees");
        p[it.key()] = v;
    }
    return p;
}
double max_diff(const Mat4& a, const Mat4& b) {
    double d = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}
double value_or(const Params& p, const std::string& k) {
    auto it = p.find(k);
    return it == p.end() ? 0.0 : it->second;
}

}  // namespace

json hierarchy_figure(const std::string& program, const std::string& pose, const std::string& base) {
    auto prog = h::parse(program);
    if (!prog) return fail_json(prog.err(), "program");
    auto params = read_pose(pose);
    if (!params) return fail_json(params.err(), "pose");
    auto trace = h::run(*prog, *params);
    if (!trace) return fail_json(trace.err(), "program");
    json j = h::hierarchy_json(*trace);
    j["flat"] = nullptr;
    if (base.empty()) return j;

    auto base_params = read_pose(base);
    if (!base_params) return fail_json(base_params.err(), "base");
    auto base_trace = h::run(*prog, *base_params);
    if (!base_trace) return fail_json(base_trace.err(), "base");
    auto flat = h::flatten(*base_trace);
    if (!flat) return fail_json(flat.err(), "base");
    // each draw's own joints: those named by the statements since the previous draw
    std::vector<std::set<std::string>> own;
    std::set<std::string> pending;
    for (const h::Statement& s : prog->statements) {
        for (const h::Arg& a : s.args)
            if (!a.param.empty()) pending.insert(a.param);
        if (s.op == h::Op::Draw) { own.push_back(pending); pending.clear(); }
    }
    json draws = json::array();
    int moved = 0, moved_hier = 0;
    const size_t n = std::min({trace->draws.size(), base_trace->draws.size(), own.size()});
    for (size_t i = 0; i < n; ++i) {
        bool edited = false;
        for (const std::string& joint : own[i])
            if (value_or(*params, joint) != value_or(*base_params, joint)) edited = true;
        const h::Draw& d = edited ? trace->draws[i] : base_trace->draws[i];
        const bool differs = max_diff(d.matrix, base_trace->draws[i].matrix) > 1e-12;
        moved += differs;
        moved_hier += max_diff(trace->draws[i].matrix, base_trace->draws[i].matrix) > 1e-12;
        draws.push_back({{"part", d.part}, {"matrix", matrix_rows_json(d.matrix)}, {"line", trace->draws[i].line}, {"moved", differs}});
    }
    j["flat"] = {{"draws", draws}, {"program", h::print(*flat)}, {"moved", moved}, {"moved_hierarchy", moved_hier}};
    return j;
}

json hierarchy_presets() {
    json pose = json::object();
    for (const auto& [k, v] : h::skeleton_params()) pose[k] = v;
    json j;
    j["skeleton"] = {{"program", h::skeleton_program()}, {"pose", pose}};
    j["rpi"] = {{"program", h::rpi_program()}, {"pose", json::object()}};
    const Mat4 product = translate3(1, 0.5, 0) * scale3(2);
    json check = {{"product", matrix_rows_json(product)}};
    auto prog = h::parse(h::rpi_program());
    if (prog) {
        auto t = h::run(*prog);
        if (t && !t->draws.empty()) {
            check["draw"] = matrix_rows_json(t->draws[0].matrix);
            check["equal"] = max_diff(t->draws[0].matrix, product) < 1e-12;
        }
    }
    j["rpi_check"] = check;
    j["parts"] = h::part_names();
    return j;
}

}  // namespace tl
