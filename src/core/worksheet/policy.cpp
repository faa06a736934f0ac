// policy.cpp — answer policies: defaults by verb, refusing answers that do the work (see policy.hpp).
#include "worksheet/policy.hpp"

#include <algorithm>

#include "worksheet/reference.hpp"

namespace tl::ws {

const std::vector<std::string>& policy_items() {
    static const std::vector<std::string> items = {"T", "R",  "S", "H",   "Hx",    "Hy",    "Rex",
                                                   "Rey", "Rl", "M", "I",  "inv",   "power", "negative_power",
                                                   "centre", "matrix", "Rx", "Ry", "Rz", "Q", "Euler", "Rv"};
    return items;
}

AnswerPolicy default_policy(const Step& step) {
    AnswerPolicy p;
    if (std::holds_alternative<InverseAnswer>(step.answer)) {
        p.forbid = {"inv", "negative_power"};
    } else if (step.kind == StepKind::Matrix && std::holds_alternative<TransformAnswer>(step.answer)) {
        p.mode = AnswerPolicy::Numbers;
    }
    return p;
}

nlohmann::json policy_json(const AnswerPolicy& p) {
    if (p.mode == AnswerPolicy::Numbers) return "numbers";
    nlohmann::json j = {{"mode", "expression"}};
    if (!p.forbid.empty()) j["forbid"] = p.forbid;
    if (!p.allow.empty()) j["allow"] = p.allow;
    return j;
}

namespace {

// The items an expression uses, each with the column of its first use.
struct Uses : ExprVisitor {
    std::vector<std::pair<std::string, int>> items;
    void add(const std::string& item, int col) {
        for (const auto& u : items)
            if (u.first == item) return;
        items.push_back({item, col});
    }
    void transform(const Expr& e) override {
        switch (e.kind) {
            case Expr::Call:
                add(e.name, e.span.begin);
                if ((e.name == "R" && e.args.size() == 3) || (e.name == "S" && e.args.size() == 4)) add("centre", e.span.begin);
                break;
            case Expr::Inv: add("inv", e.span.begin); break;
            case Expr::Power:
                add("power", e.span.begin);
                if (e.power < 0) add("negative_power", e.span.begin);
                break;
            case Expr::Matrix: add("matrix", e.span.begin); break;
            case Expr::Product: break;
        }
    }
};

// Why an item would do the work, in the words of the step.
std::string forbidden_message(const Step& step, const std::string& item) {
    const bool inverse = std::holds_alternative<InverseAnswer>(step.answer);
    if (item == "inv") return "This step asks you to compute the inverse yourself: inv(\xE2\x80\xA6) would do it for you. "
                              "Write the inverse with T, R, S, \xE2\x80\xA6 or as numbers.";
    if (item == "negative_power")
        return inverse ? "This step asks you to compute the inverse yourself: a power ^-1 would do it for you. "
                         "Write the inverse with T, R, S, \xE2\x80\xA6 or as numbers."
                       : "This step does not take negative powers: write the inverse of each factor out.";
    if (item == "power") return "This step asks you to multiply the factors out: write each one instead of a power ^n.";
    if (item == "centre")
        return "This step asks you to build the transform about the point yourself: R(angle, cx, cy) and S(sx, sy, cx, cy) "
               "would do it for you. Write it with T and a transform about the origin.";
    if (item == "matrix") return "This step asks for an expression of named transforms (T, R, S, \xE2\x80\xA6), not a matrix [\xE2\x80\xA6].";
    return "This step does not take " + item + " here: write the answer without it.";
}

std::string numbers_message(const Step& step) {
    return std::visit(
        [&](const auto& a) -> std::string {
            using A = std::decay_t<decltype(a)>;
            if constexpr (std::is_same_v<A, InverseAnswer>)
                return "This step asks you to compute the inverse yourself: write the entries as numbers.";
            else if constexpr (std::is_same_v<A, SolveAnswer>)
                return "This step asks you to find the matrix yourself: write its entries as numbers.";
            else if constexpr (std::is_same_v<A, TransformAnswer>)
                return factors(a.expr).size() > 1
                           ? "This step asks you to multiply it out yourself: write the entries of the single matrix as numbers."
                           : "This step asks for the matrix itself: write its entries as numbers.";
            else
                return "This step asks for numbers: write the entries of the matrix.";
        },
        step.answer);
}

}  // namespace

std::optional<Refusal> refuse_expression(const Step& step, const Expr& answer) {
    const AnswerPolicy& p = step.policy;
    if (p.mode == AnswerPolicy::Numbers) return Refusal{"numbers", "", numbers_message(step), -1};
    Uses u;
    walk(answer, u);
    for (const auto& [item, col] : u.items) {
        if (std::find(p.forbid.begin(), p.forbid.end(), item) != p.forbid.end())
            return Refusal{"forbid", item, forbidden_message(step, item), col};
        const bool is_name = item != "inv" && item != "power" && item != "negative_power" && item != "centre" && item != "matrix";
        if (!p.allow.empty() && (is_name || item == "inv" || item == "matrix") &&
            std::find(p.allow.begin(), p.allow.end(), item) == p.allow.end()) {
            std::string list;
            for (const auto& a : p.allow) list += (list.empty() ? "" : ", ") + a;
            return Refusal{"allow", item, "This step takes only " + list + ": " + item + " is not one of them.", col};
        }
    }
    return std::nullopt;
}

std::vector<Expr> shortcut_answers(const Step& step, const Params& params) {
    std::vector<Expr> out;
    auto add = [&](const Expr& e) {
        auto s = substitute(e, params);
        if (s) out.push_back(*s);
    };
    for (const auto& s : step.shortcuts) add(s);
    if (const auto* t = std::get_if<TransformAnswer>(&step.answer); t && step.policy.mode == AnswerPolicy::Numbers)
        add(t->expr);
    if (const auto* inv = std::get_if<InverseAnswer>(&step.answer)) {
        add(inverse_node(inv->of));
        Expr pw;
        pw.kind = Expr::Power;
        pw.power = -1;
        pw.kids.push_back(inv->of);
        add(pw);
    }
    return out;
}

}  // namespace tl::ws
