// verdict.cpp — a verdict as JSON (see verdict.hpp for the fields).
#include "worksheet/verdict.hpp"

namespace tl::ws {
using nlohmann::json;

std::string Verdict::message() const {
    if (headline.empty()) return detail;
    if (detail.empty()) return headline + ".";
    return headline + " \xE2\x80\x94 " + detail;
}

Verdict failed_verdict(const std::string& error) {
    Verdict v;
    v.ok = false;
    v.error = error;
    return v;
}

namespace {
const char* status_name(Verdict::Status s) {
    switch (s) {
        case Verdict::Correct: return "correct";
        case Verdict::Wrong: return "wrong";
        case Verdict::Refused: return "refused";
        case Verdict::InputError: return "input_error";
        case Verdict::Done: return "done";
    }
    return "wrong";
}
}  // namespace

json to_json(const Verdict& v) {
    if (!v.ok) return {{"ok", false}, {"error", v.error}};
    json r;
    r["ok"] = true;
    r["status"] = status_name(v.status);
    r["correct"] = v.correct();
    r["form"] = v.form;
    r["headline"] = v.headline;
    r["detail"] = v.detail;
    r["message"] = v.message();
    r["cell_errors"] = json::array();
    for (const auto& e : v.cell_errors) r["cell_errors"].push_back({{"row", e.row}, {"col", e.col}, {"message", e.message}});
    r["wrong_cells"] = json::array();
    for (const auto& c : v.wrong_cells) r["wrong_cells"].push_back({c[0], c[1]});
    if (v.wrong_coords) r["wrong_coords"] = *v.wrong_coords;
    if (v.wrong_values) r["wrong_values"] = *v.wrong_values;
    if (v.wrong_options) r["wrong_options"] = *v.wrong_options;
    if (v.missing) r["missing"] = *v.missing;
    r["diagnosis"] = nullptr;
    if (v.diagnosis) {
        r["diagnosis"] = {{"id", v.diagnosis->id}, {"message", v.diagnosis->message()}, {"headline", v.diagnosis->headline},
                          {"detail", v.diagnosis->detail}};
        if (v.diagnosis->factor >= 0) r["diagnosis"]["factor"] = v.diagnosis->factor;
        if (v.diagnosis_map) r["diagnosis"]["map"] = *v.diagnosis_map;
    }
    r["also"] = v.also;
    r["refusal"] = nullptr;
    if (v.refusal) {
        r["refusal"] = {{"rule", v.refusal->rule}, {"message", v.refusal->message}};
        if (!v.refusal->item.empty()) r["refusal"]["item"] = v.refusal->item;
        if (v.refusal->column > 0) r["refusal"]["column"] = v.refusal->column;
    }
    if (v.status == Verdict::InputError) r["input_error"] = true;
    if (v.column > 0) r["column"] = v.column;
    r["counts_as_attempt"] = v.counts_as_attempt();
    r["hint_available"] = v.hint_available;
    r["solution_available"] = v.solution_available;
    r["offer_hint"] = v.offer_hint;
    r["offer_solution"] = v.offer_solution;
    r["hints_unlocked"] = v.hints_unlocked;
    if (!v.value.is_null()) r["value"] = v.value;
    r["other_way"] = v.other_way;
    if (v.map_errors) r["map_errors"] = *v.map_errors;
    if (v.overlap) r["overlap"] = *v.overlap;
    return r;
}

}  // namespace tl::ws
