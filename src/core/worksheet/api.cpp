// api.cpp — strings in, JSON strings out (see api.hpp).
#include "worksheet/api.hpp"

#include "worksheet/check.hpp"
#include "worksheet/render.hpp"
#include "worksheet/solution.hpp"

namespace tl::ws {
using nlohmann::json;

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

json problems_json(const std::vector<Problem>& ps) {
    json a = json::array();
    for (const auto& p : ps) {
        json j = {{"line", p.line}, {"message", problem_text(p)}};
        if (!p.variants.empty()) j["variants"] = p.variants;
        a.push_back(j);
    }
    return a;
}

namespace {
json load_failure(const std::vector<Problem>& ps) { return {{"ok", false}, {"errors", problems_json(ps)}}; }
json check_failure(const std::string& msg) { return {{"ok", false}, {"error", msg}}; }
std::string first_problem(const Loaded& l) { return "line " + std::to_string(l.problems[0].line) + ": " + problem_text(l.problems[0]); }
}  // namespace

std::string ws_load(const std::string& json_text) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return dump(load_failure(l.problems));
    return dump({{"ok", true}, {"id", l.ws.id}, {"title", l.ws.title}, {"section", l.ws.section}, {"steps", l.ws.steps.size()}});
}

std::string ws_instantiate(const std::string& json_text, std::uint32_t variant) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return dump(load_failure(l.problems));
    return dump(instantiate(l.ws, variant));
}

std::string ws_hints(const std::string& json_text, std::uint32_t variant, int step) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return dump(load_failure(l.problems));
    return dump(hints(l.ws, variant, step));
}

std::string ws_check(const std::string& json_text, std::uint32_t variant, int step, const std::string& answer_json,
                     int attempts) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return dump(check_failure(first_problem(l)));
    json answer = json::parse(answer_json, nullptr, false);
    if (answer.is_discarded()) return dump(check_failure("the answer is not valid JSON"));
    return dump(check_step(l.ws, variant, step, answer, attempts));
}

std::string ws_solution(const std::string& json_text, std::uint32_t variant, int step) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return dump(check_failure(first_problem(l)));
    return dump(solution(l.ws, variant, step));
}

}  // namespace tl::ws
