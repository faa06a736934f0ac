// check.cpp — one verdict on one answer (see check.hpp).
//
// Section index
//   1. The verdict's frame: status, offers
//   2. Matrix-like answers (cells, a matrix from a figure, an expression under the step's policy)
//   3. Points and directions
//   4. Choices
//   5. IFS maps (coverage overlap with the target)
//   6. check(): the path of one answer
#include "display.hpp"
#include "worksheet/check.hpp"

#include <algorithm>
#include <cmath>

#include "ifs.hpp"
#include "hutchinson.hpp"
#include "worksheet/mistakes.hpp"
#include "worksheet/reference.hpp"
#include "worksheet/render.hpp"
#include "worksheet/space3d.hpp"

namespace tl::ws {
using nlohmann::json;

namespace {


// ---- 1. The verdict's frame ----------------------------------------------------------------------
// The offers follow from the status: a wrong answer is one more wrong attempt.
void finish(Verdict& v, const Worksheet& ws, const Step& step, int attempts) {
    v.hint_available = !step.hints.empty();
    v.solution_available = step.kind != StepKind::Explore;
    const int wrong = attempts + (v.counts_as_attempt() ? 1 : 0);
    const bool may_offer = v.status == Verdict::Wrong;
    v.offer_hint = may_offer && !step.hints.empty() && wrong >= ws.hint_after;
    v.offer_solution = may_offer && step.kind != StepKind::Explore && wrong >= ws.solution_after;
    v.hints_unlocked = v.offer_hint ? static_cast<int>(step.hints.size()) : 0;
}

Verdict start(const std::string& form, Verdict::Status status = Verdict::Wrong) {
    Verdict v;
    v.form = form;
    v.status = status;
    return v;
}

void put_diagnoses(Verdict& v, const std::vector<Diagnosis>& ds) {
    if (ds.empty()) return;
    v.diagnosis = ds[0];
    for (std::size_t k = 1; k < ds.size(); ++k) v.also.push_back(ds[k].id);
}

Verdict refused(const std::string& form, Refusal r) {
    Verdict v = start(form, Verdict::Refused);
    v.detail = r.message;
    v.refusal = std::move(r);
    return v;
}

Verdict input_error(const std::string& form, const std::string& message, int column = -1) {
    Verdict v = start(form, Verdict::InputError);
    v.detail = message;
    v.column = column;
    return v;
}

// ---- 2. Matrix-like answers ------------------------------------------------------------------------
Verdict check_matrix_value(const Step& step, const Reference& ref, const Params& p, const Mat3& given,
                           const std::string& form) {
    MatrixMatch m = compare_matrix(given, ref.matrix, step.tol, step.projective);
    Verdict v = start(form, m.correct ? Verdict::Correct : Verdict::Wrong);
    v.value = {{"matrix", matrix_rows(given)}};
    if (m.correct) {
        v.headline = "Correct";
        if (step.projective && std::fabs(m.scale - 1) > 1e-9)
            v.detail = "your matrix is a multiple of the answer, which is the same projective transform.";
        // "solve it another way": offer the other form
        const std::string explanation = rendered_text(step.other_way, p);
        // (a numbers-only step still shows, once solved, the expression its matrix is)
        if (step.accept.size() > 1 || !explanation.empty() || (form == "matrix" && ref.expr)) {
            json o;
            if (form == "matrix" && ref.expr) {
                o["form"] = "expression";
                o["text"] = print(*ref.expr);
            } else {
                o["form"] = "matrix";
                o["matrix"] = matrix_rows(ref.matrix);
                o["mathml"] = mathml_matrix(matrix_rows(ref.matrix));
            }
            o["explanation"] = explanation;
            v.other_way = o;
        }
        return v;
    }
    for (int k = 0; k < 9; ++k)
        if (m.wrong[k]) v.wrong_cells.push_back({k / 3, k % 3});
    put_diagnoses(v, diagnose_matrix(given, ref, step, p));
    v.headline = "Not yet";
    v.detail = std::to_string(m.wrong_count) + (m.wrong_count == 1 ? " cell is" : " cells are") + " wrong (marked).";
    return v;
}

Verdict check_matrix(const Step& step, const Reference& ref, const Params& p, const json& answer) {
    if (answer.contains("expression")) {
        if (!answer["expression"].is_string()) return input_error("expression", "\"expression\" must be a string");
        if (std::find(step.accept.begin(), step.accept.end(), "expression") == step.accept.end()) {
            if (step.policy.mode == AnswerPolicy::Numbers) return refused("expression", *refuse_expression(step, Expr{}));
            return refused("expression", {"form", "matrix", "This step asks for a matrix.", -1});
        }
        const std::string t = trimmed(answer["expression"].get<std::string>());
        if (t.empty()) return input_error("expression", "the expression is empty");
        auto e = parse_transform(t);
        if (!e) return input_error("expression", e.error(), e.column());
        if (auto r = refuse_expression(step, *e)) return refused("expression", *r);
        auto m = evaluate(*e);
        if (!m) return input_error("expression", m.error(), m.column());
        return check_matrix_value(step, ref, p, *m, "expression");
    }
    if (answer.contains("cells") || answer.contains("matrix")) {
        if (std::find(step.accept.begin(), step.accept.end(), "matrix") == step.accept.end())
            return refused("matrix", {"form", "expression", "This step asks for an expression such as T(3,1) S(2,2).", -1});
        ReadCells rc = read_cells(answer.contains("cells") ? answer["cells"] : answer["matrix"]);
        if (!rc.ok) {
            Verdict v = input_error("matrix", rc.errors.size() == 1 ? rc.errors[0].message
                                                                    : std::to_string(rc.errors.size()) + " cells cannot be read");
            v.cell_errors = rc.errors;
            return v;
        }
        return check_matrix_value(step, ref, p, rc.m, "matrix");
    }
    return failed_verdict("the answer needs \"cells\", \"matrix\" or \"expression\"");
}

// ---- 3. Points and directions ----------------------------------------------------------------------
Verdict check_point_value(const Step& step, const Reference& ref, const Params& p, const Vec3& given) {
    const bool proj = step.homogeneous;
    Vec3 want = ref.point;
    if (!proj) {
        if (std::fabs(want.z) < 1e-12) return failed_verdict("the image is a point at infinity: make this step \"homogeneous\"");
        want = Vec3(want.x / want.z, want.y / want.z, 1.0);
    }
    // a direction is the same only up to a positive factor; a point up to any non-zero factor
    const bool ok = ref.direction() && proj ? same_direction(given, want, step.tol) : same_point(given, want, step.tol, proj);
    Verdict v = start("point", ok ? Verdict::Correct : Verdict::Wrong);
    v.value = {{"point", proj ? json{given.x, given.y, given.z} : json{given.x, given.y}}};
    v.wrong_coords = std::vector<int>{};
    if (ok) {
        v.headline = "Correct";
        const std::string explanation = rendered_text(step.other_way, p);
        if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    double k = 1;
    if (proj && glm::dot(given, given) > 0) k = glm::dot(given, want) / glm::dot(given, given);
    for (int i = 0; i < (proj ? 3 : 2); ++i)
        if (!close(k * given[i], want[i], step.tol)) v.wrong_coords->push_back(i);
    put_diagnoses(v, diagnose_point(given, ref, step, p));
    v.headline = "Not yet";
    v.detail = "that is not where the point goes.";
    return v;
}

Verdict check_point(const Step& step, const Reference& ref, const Params& p, const json& answer) {
    if (!answer.contains("point") || !answer["point"].is_array()) return failed_verdict("the answer needs \"point\": [x, y]");
    const json& pt = answer["point"];
    const std::size_t dims = step.homogeneous ? 3 : 2;
    if (pt.size() != dims) {
        Verdict v = input_error("point", dims == 3 ? "Give x, y and w." : "Give x and y.");
        v.wrong_coords = std::vector<int>{};
        return v;
    }
    Vec3 g(0.0, 0.0, 1.0);
    static const char* names[] = {"x", "y", "w"};
    std::vector<CellError> errors;
    for (std::size_t i = 0; i < dims; ++i) {
        const int col = static_cast<int>(i);
        if (pt[i].is_number()) g[col] = pt[i].get<double>();
        else if (pt[i].is_string()) {
            auto n = eval_number(trimmed(pt[i].get<std::string>()));
            if (!n) errors.push_back({0, col, std::string(names[i]) + ": " + n.error()});
            else g[col] = *n;
        } else {
            errors.push_back({0, col, std::string(names[i]) + " must be a number"});
        }
    }
    if (!errors.empty()) {
        Verdict v = input_error("point", errors[0].message);
        v.cell_errors = errors;
        v.wrong_coords = std::vector<int>{};
        return v;
    }
    return check_point_value(step, ref, p, g);
}

// ---- 4. Choices ------------------------------------------------------------------------------------
Verdict check_choice(const Step& step, const Reference& ref, const Params& p, const json& answer) {
    if (!answer.contains("choice") || !answer["choice"].is_array()) return failed_verdict("the answer needs \"choice\": [ids]");
    std::vector<std::string> chosen;
    for (const auto& c : answer["choice"])
        if (c.is_string()) chosen.push_back(c.get<std::string>());
    std::sort(chosen.begin(), chosen.end());
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    if (chosen.empty()) {
        Verdict v = input_error("choice", step.multiple ? "Choose one or more options." : "Choose an option.");
        v.value = {{"choice", chosen}};
        v.wrong_options = std::vector<std::string>{};
        return v;
    }
    const bool ok = chosen == ref.choice;
    Verdict v = start("choice", ok ? Verdict::Correct : Verdict::Wrong);
    v.value = {{"choice", chosen}};
    v.wrong_options = std::vector<std::string>{};
    if (ok) {
        v.headline = "Correct";
        const std::string explanation = rendered_text(step.other_way, p);
        if (!explanation.empty()) v.other_way = {{"form", "text"}, {"explanation", explanation}};
        return v;
    }
    int missing = 0;
    for (const auto& id : ref.choice)
        if (!std::binary_search(chosen.begin(), chosen.end(), id)) ++missing;
    std::vector<Diagnosis> ds;
    for (const auto& id : chosen)
        if (!std::binary_search(ref.choice.begin(), ref.choice.end(), id)) {
            v.wrong_options->push_back(id);
            for (const auto& op : step.options)
                if (op.id == id && !op.feedback.empty()) ds.push_back({"option:" + id, rendered_text(op.feedback, p), ""});
        }
    put_diagnoses(v, ds);
    v.headline = "Not yet";
    if (step.multiple) {
        const int wrong = static_cast<int>(v.wrong_options->size());
        std::string msg;
        if (wrong) msg += std::to_string(wrong) + (wrong == 1 ? " choice is" : " choices are") + " wrong (marked)";
        if (wrong && missing) msg += " and ";
        if (missing) msg += std::to_string(missing) + (missing == 1 ? " right option is" : " right options are") + " missing";
        v.detail = msg + ".";
        v.missing = missing;
    } else {
        v.detail = "that is not the right option.";
    }
    return v;
}

// ---- 5. IFS maps -----------------------------------------------------------------------------------
Verdict check_ifs(const Step& step, const Reference& ref, const json& answer) {
    if (!answer.contains("maps") || !answer["maps"].is_array()) return failed_verdict("the answer needs \"maps\": [...]");
    const json& maps = answer["maps"];
    std::vector<Mat3> given;
    json errors = json::array();
    for (std::size_t k = 0; k < maps.size(); ++k) {
        const std::string label = "map " + std::to_string(k + 1) + ": ";
        if (maps[k].is_string()) {
            auto m = eval_transform(maps[k].get<std::string>());
            if (!m) errors.push_back({{"map", k}, {"message", label + m.error()}});
            else given.push_back(*m);
        } else {
            ReadCells rc = read_cells(maps[k]);
            if (!rc.ok) errors.push_back({{"map", k}, {"message", label + rc.errors[0].message}});
            else given.push_back(rc.m);
        }
    }
    Verdict v = start("maps");
    v.map_errors = errors;
    if (!errors.empty()) {
        Verdict e = input_error("maps", errors[0]["message"].get<std::string>());
        e.map_errors = errors;
        return e;
    }
    const int n = static_cast<int>(given.size());
    auto diagnosed = [&](const std::string& id, const std::string& message, int map) {
        v.detail = message;
        v.diagnosis = Diagnosis{id, message, ""};
        if (map >= 0) v.diagnosis_map = map;
        return v;
    };
    if (n < step.min_maps || n > step.max_maps)
        return diagnosed("map_count",
                         "Give " + (step.min_maps == step.max_maps ? std::to_string(step.min_maps)
                                                                   : std::to_string(step.min_maps) + " to " + std::to_string(step.max_maps)) +
                             " maps (you gave " + std::to_string(n) + ").",
                         -1);
    auto make = [](const std::vector<Mat3>& ms) {
        Ifs f;
        f.name = "worksheet";
        f.mode = ProbMode::Det;
        for (const auto& m : ms) f.maps.push_back(map_from_mat3(m, 1));
        return f;
    };
    Ifs target = make(ref.ifs_maps), mine = make(given);
    for (std::size_t k = 0; k < given.size(); ++k) {
        if (!is_affine(given[k]))
            return diagnosed("homogeneous_row", "Map " + std::to_string(k + 1) + " is not affine: its bottom row must be 0 0 1.", -1);
        const double f = contraction_factor(mine.maps[k], 2);
        if (!(f < 1))
            return diagnosed("non_contractive",
                             "Map " + std::to_string(k + 1) + " does not shrink (contraction factor " + display_decimals(f) +
                                 " \xE2\x89\xA5 1): every map of an IFS must be a contraction, or the points run away.",
                             static_cast<int>(k));
    }
    auto bounds = attractor_bounds(target, 60000, 7);
    if (!bounds) return failed_verdict("the target IFS cannot be framed: " + bounds.error());
    Bounds2 view = frame_view(bounds->padded(0.05), 96, 96, 0.05);
    auto a = coverage_mask(target, 96, 96, view, 300000, 11);
    auto b = coverage_mask(mine, 96, 96, view, 300000, 13);
    if (!a || !b) return failed_verdict(!a ? a.error() : b.error());
    const double overlap = iou(dilate(*a, 1), dilate(*b, 1));
    v.overlap = overlap;
    if (overlap >= step.threshold) {
        v.status = Verdict::Correct;
        v.headline = "Correct";
        v.detail = "your attractor covers the target (overlap " + display_decimals(overlap * 100) + "%).";
    } else {
        v.headline = "Not yet";
        v.detail = "your attractor overlaps the target by " + display_decimals(std::round(overlap * 100)) + "%; " +
                   display_decimals(std::round(step.threshold * 100)) + "% is needed.";
        v.diagnosis = Diagnosis{"low_overlap",
                                "Compare the two pictures: each map should carry the whole target onto one of its self-similar "
                                "pieces. Check the scale and where each piece sits (the translation).",
                                ""};
    }
    return v;
}

}  // namespace

// ---- 6. check(): the path of one answer ------------------------------------------------------------
Verdict check(const Worksheet& ws, std::uint32_t variant, int step_index, const json& answer, int attempts) {
    if (step_index < 0 || step_index >= static_cast<int>(ws.steps.size()))
        return failed_verdict("no step " + std::to_string(step_index) + " (0-based) in worksheet " + ws.id);
    if (!answer.is_object()) return failed_verdict("the answer must be a JSON object");
    if (ws.space3d) {
        if (!engine3d()) return failed_verdict(kNot3dMessage);
        return engine3d()->check(ws, variant, step_index, answer, attempts);
    }
    const Step& step = ws.steps[step_index];
    auto params = variant_params(ws, variant);
    if (!params) return failed_verdict(params.error());
    Verdict v;
    if (step.kind == StepKind::Explore) {
        v = start("explore", Verdict::Done);
        v.headline = "Done";
    } else {
        auto ref = reference_answer(step, *params);
        if (!ref) return failed_verdict("this step's answer cannot be computed: " + ref.error());
        switch (step.kind) {
            case StepKind::Matrix:
            case StepKind::Expression:
            case StepKind::Manipulate: v = check_matrix(step, *ref, *params, answer); break;
            case StepKind::Point: v = check_point(step, *ref, *params, answer); break;
            case StepKind::Choice: v = check_choice(step, *ref, *params, answer); break;
            case StepKind::Ifs: v = check_ifs(step, *ref, answer); break;
            case StepKind::Explore:
            case StepKind::Quaternion:
            case StepKind::Euler:
            case StepKind::AxisAngle:
            case StepKind::Number: break;   // 3D sheets only (above)
        }
    }
    if (v.ok) finish(v, ws, step, attempts);
    return v;
}

json check_step(const Worksheet& ws, std::uint32_t variant, int step, const json& answer, int attempts) {
    return to_json(check(ws, variant, step, answer, attempts));
}

}  // namespace tl::ws
