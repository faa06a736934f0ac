// solution.cpp — worked solutions (see solution.hpp).
#include "worksheet/solution.hpp"

#include <cmath>

#include "display.hpp"

#include "expr.hpp"
#include "worksheet/mistakes.hpp"
#include "worksheet/reference.hpp"
#include "worksheet/render.hpp"
#include "worksheet/space3d.hpp"

namespace tl::ws {
using nlohmann::json;

namespace {
json fail(const std::string& msg) { return {{"ok", false}, {"error", msg}}; }

}  // namespace

json product_steps(const Mat3& left, const Mat3& right, const std::string& left_label, const std::string& right_label) {
    json p;
    p["left_label"] = left_label;
    p["right_label"] = right_label;
    p["left"] = matrix_rows(left);
    p["right"] = matrix_rows(right);
    Mat3 res = left * right;
    p["result"] = matrix_rows(res);
    p["mathml"] = {{"left", mathml_matrix(matrix_rows(left))}, {"right", mathml_matrix(matrix_rows(right))},
                   {"result", mathml_matrix(matrix_rows(res))}};
    p["entries"] = json::array();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            json terms = json::array();
            std::string text;
            for (int k = 0; k < 3; ++k) {
                double a = at(left, r, k), b = at(right, k, c);
                terms.push_back({std::fabs(a) < 1e-15 ? 0.0 : a, std::fabs(b) < 1e-15 ? 0.0 : b});
                text += (k ? " + " : "") + display_decimals(a) + "\xC2\xB7" + display_decimals(b);
            }
            text += " = " + display_decimals(at(res, r, c));
            p["entries"].push_back({{"row", r}, {"col", c}, {"terms", terms}, {"text", text}, {"value", at(res, r, c)}});
        }
    return p;
}

json solution(const Worksheet& ws, std::uint32_t variant, int step_index) {
    if (step_index < 0 || step_index >= static_cast<int>(ws.steps.size()))
        return fail("no step " + std::to_string(step_index) + " (0-based) in worksheet " + ws.id);
    if (ws.space3d) return engine3d() ? engine3d()->solution(ws, variant, step_index) : fail(kNot3dMessage);
    const Step& step = ws.steps[step_index];
    auto params = variant_params(ws, variant);
    if (!params) return fail(params.error());
    json out;
    out["ok"] = true;
    out["kind"] = kind_name(step.kind);
    out["text"] = render_text(step.explanation, *params);
    out["products"] = json::array();
    out["point"] = nullptr;
    out["equations"] = json::array();
    if (step.kind == StepKind::Explore) {
        out["answer"] = nullptr;
        return out;
    }
    auto ref = reference_answer(step, *params);
    if (!ref) return fail(ref.error());
    auto products_of = [&](const Reference& rf) {
        if (rf.factor_matrices.size() < 2) return;
        // right to left: the rightmost factor is applied first
        Mat3 acc = rf.factor_matrices.back();
        std::string label = print(rf.factors.back());
        for (int k = static_cast<int>(rf.factors.size()) - 2; k >= 0; --k) {
            std::string l = print(rf.factors[k]);
            out["products"].push_back(product_steps(rf.factor_matrices[k], acc, l, label));
            acc = rf.factor_matrices[k] * acc;
            label = l + " " + label;
        }
    };
    switch (step.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate: {
            out["answer"] = {{"matrix", matrix_rows(ref->matrix)}, {"mathml", mathml_matrix(matrix_rows(ref->matrix))},
                             {"expression", ref->expr ? json(print(*ref->expr)) : json(nullptr)}};
            products_of(*ref);
            if (ref->how == Reference::Solve) {
                const std::size_t n = ref->solve_from.size();
                // The system the student writes: a … f when the step wants an affine map (3 pairs, or 4 pairs
                // whose map is affine: the fourth pair is then one more check of the same six unknowns),
                // a … h with i = 1 only for a projective step.
                const bool affine_system = n == 3 || (!step.projective && is_affine(ref->matrix));
                for (std::size_t k = 0; k < n; ++k) {
                    const std::string X = display_decimals(ref->solve_from[k].x), Y = display_decimals(ref->solve_from[k].y);
                    const std::string U = display_decimals(ref->solve_to[k].x), V = display_decimals(ref->solve_to[k].y);
                    if (affine_system) {
                        out["equations"].push_back("a\xC2\xB7" + X + " + b\xC2\xB7" + Y + " + c = " + U);
                        out["equations"].push_back("d\xC2\xB7" + X + " + e\xC2\xB7" + Y + " + f = " + V);
                    } else {
                        std::string den = "(g\xC2\xB7" + X + " + h\xC2\xB7" + Y + " + 1)";
                        out["equations"].push_back("a\xC2\xB7" + X + " + b\xC2\xB7" + Y + " + c = " + U + "\xC2\xB7" + den);
                        out["equations"].push_back("d\xC2\xB7" + X + " + e\xC2\xB7" + Y + " + f = " + V + "\xC2\xB7" + den);
                    }
                }
            }
            break;
        }
        case StepKind::Point: {
            Vec3 img = ref->point;
            json pt;
            pt["matrix"] = matrix_rows(ref->matrix);
            pt["from"] = {ref->from.x, ref->from.y, ref->from.z};
            pt["result"] = {img.x, img.y, img.z};
            pt["entries"] = json::array();
            static const char* names[] = {"x'", "y'", "w'"};
            for (int r = 0; r < 3; ++r) {
                std::string text = names[r] + std::string(" = ");
                for (int k = 0; k < 3; ++k) text += (k ? " + " : "") + display_decimals(at(ref->matrix, r, k)) + "\xC2\xB7" + display_decimals(ref->from[k]);
                text += " = " + display_decimals(img[r]);
                pt["entries"].push_back({{"row", r}, {"text", text}, {"value", img[r]}});
            }
            if (std::fabs(img.z) > 1e-12) pt["homogenized"] = {img.x / img.z, img.y / img.z};
            else pt["at_infinity"] = true;
            out["point"] = pt;
            out["answer"] = {{"point", step.homogeneous || std::fabs(img.z) < 1e-12 ? json{img.x, img.y, img.z}
                                                                                     : json{img.x / img.z, img.y / img.z}}};
            products_of(*ref);
            break;
        }
        case StepKind::Choice: {
            json labels = json::array();
            for (const auto& id : ref->choice)
                for (const auto& op : step.options)
                    if (op.id == id) labels.push_back(rendered_text(op.label, *params));
            out["answer"] = {{"choice", ref->choice}, {"labels", labels}};
            if (ref->how == Reference::Classify || ref->how == Reference::Preserves) out["summary"] = classify(ref->matrix).summary;
            break;
        }
        case StepKind::Ifs: {
            json maps = json::array();
            for (std::size_t k = 0; k < ref->ifs_maps.size(); ++k)
                maps.push_back({{"expression", print(ref->factors[k])}, {"matrix", matrix_rows(ref->ifs_maps[k])}});
            out["answer"] = {{"maps", maps}};
            break;
        }
        case StepKind::Explore:
        case StepKind::Quaternion:
        case StepKind::Euler:
        case StepKind::AxisAngle:
        case StepKind::Number: break;   // 3D sheets: the 3D engine (above)
    }
    return out;
}

}  // namespace tl::ws
