// render.cpp — texts and variants for the player: parameters, {{= …}}, {{matrix: …}}, {{expr: …}}
// rendered to segments (expressions substituted on the tree), MathML matrices, one variant as JSON.
//
// Section index
//   1. Rendering texts
//   2. Instantiation and hints
#include "display.hpp"
#include "worksheet/render.hpp"

#include <cmath>
#include <cstdio>

#include "expr.hpp"
#include "worksheet/policy.hpp"
#include "worksheet/reference.hpp"
#include "worksheet/space3d.hpp"

namespace tl::ws {
using nlohmann::json;

bool is_figure_expression(const std::string& figure, const std::string& key) {
    if (key == "target") return figure != "ifs-target";   // the IFS target is a library entry's name
    return key == "m" || key == "first" || key == "then" || key == "start" || key == "view" || key == "projection";
}

// ---- 1. Rendering texts -----------------------------------------------------------------------------
namespace {

}  // namespace

namespace {

std::string plain_matrix(const std::vector<std::vector<double>>& rows) {
    std::string s = "[";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        if (r) s += "; ";
        for (std::size_t c = 0; c < rows[r].size(); ++c) s += (c ? " " : "") + display_decimals(rows[r][c]);
    }
    return s + "]";
}

}  // namespace

std::vector<std::vector<double>> matrix_rows(const Mat3& m) {
    std::vector<std::vector<double>> rows(3, std::vector<double>(3));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            double v = at(m, r, c);
            rows[r][c] = (std::fabs(v) < 1e-15) ? 0.0 : v;  // no -0 or 1e-17 noise in the UI
        }
    return rows;
}

std::string mathml_matrix(const std::vector<std::vector<double>>& rows) {
    std::string s = "<math display=\"inline\"><mrow><mo>[</mo><mtable>";
    for (const auto& row : rows) {
        s += "<mtr>";
        for (double v : row) {
            std::string t = display_decimals(v);
            if (!t.empty() && t[0] == '-') s += "<mtd><mrow><mo>\xE2\x88\x92</mo><mn>" + t.substr(1) + "</mn></mrow></mtd>";
            else s += "<mtd><mn>" + t + "</mn></mtd>";
        }
        s += "</mtr>";
    }
    return s + "</mtable><mo>]</mo></mrow></math>";
}

json render_text(const std::string& text, const Params& params, std::string* error, bool space3d) {
    ParseOptions slots;
    for (const auto& kv : params) slots.params.push_back(kv.first);
    json segs = json::array();
    std::string pending;
    auto flush = [&]() {
        if (pending.empty()) return;
        auto t = substitute_text(pending, params);
        if (!t) { if (error && error->empty()) *error = t.error(); segs.push_back({{"text", pending}}); }
        else segs.push_back({{"text", *t}});
        pending.clear();
    };
    std::size_t i = 0;
    while (i < text.size()) {
        auto open = text.find("{{", i);
        if (open == std::string::npos) { pending += text.substr(i); break; }
        auto close = text.find("}}", open + 2);
        if (close == std::string::npos) { pending += text.substr(i); break; }
        std::string inner = text.substr(open + 2, close - open - 2);
        std::size_t lead = inner.find_first_not_of(' ');
        inner = lead == std::string::npos ? "" : inner.substr(lead);
        bool is_matrix = inner.rfind("matrix:", 0) == 0, is_expr = inner.rfind("expr:", 0) == 0;
        if (!is_matrix && !is_expr) {
            pending += text.substr(i, close + 2 - i);
            i = close + 2;
            continue;
        }
        pending += text.substr(i, open - i);
        flush();
        std::string body = inner.substr(is_matrix ? 7 : 5);
        auto e = parse_transform(body, slots);
        auto sub = e ? substitute(*e, params) : Result<Expr>(e.err());
        if (!sub) {
            if (error && error->empty()) *error = "{{" + inner + "}}: " + sub.error();
            segs.push_back({{"text", body}});
        } else if (is_expr) {
            segs.push_back({{"text", print(*sub)}, {"code", true}});
        } else if (space3d) {
            auto rows = engine3d() ? engine3d()->matrix_rows(*sub)
                                   : Result<std::vector<std::vector<double>>>::fail(Errc::Invalid, kNot3dMessage);
            if (!rows) {
                if (error && error->empty()) *error = "{{matrix:" + body + "}}: " + rows.error();
                segs.push_back({{"text", body}});
            } else {
                segs.push_back({{"matrix", *rows}, {"mathml", mathml_matrix(*rows)}, {"text", plain_matrix(*rows)}});
            }
        } else {
            auto m = evaluate(*sub);
            if (!m) {
                if (error && error->empty()) *error = "{{matrix:" + body + "}}: " + m.error();
                segs.push_back({{"text", body}});
            } else {
                auto rows = matrix_rows(*m);
                segs.push_back({{"matrix", rows}, {"mathml", mathml_matrix(rows)}, {"text", plain_matrix(rows)}});
            }
        }
        i = close + 2;
    }
    flush();
    return segs;
}

std::string rendered_text(const std::string& text, const Params& params, bool space3d) {
    if (text.empty()) return "";
    std::string s;
    for (const auto& g : render_text(text, params, nullptr, space3d)) s += g.value("text", "");
    return s;
}

namespace {
std::string plain_of(const json& segs) {
    std::string s;
    for (const auto& g : segs) s += g.value("text", "");
    return s;
}
}  // namespace

// ---- 2. Instantiation and hints ------------------------------------------------------------------------
Result<Params> variant_params(const Worksheet& ws, std::uint32_t variant, int* failed_constraint) {
    return generate_params(ws.params, ws.constraints, variant, ws.id, failed_constraint);
}

namespace {

// A figure's setup with its expressions substituted on the tree (printed canonically) and its marked
// point evaluated; names (a library entry) and flags pass through.
json substitute_figure(const json& fig, const Params& params, std::string* error) {
    ParseOptions slots;
    for (const auto& kv : params) slots.params.push_back(kv.first);
    const std::string name = fig.value("figure", std::string());
    json out = json::object();
    for (auto it = fig.begin(); it != fig.end(); ++it) {
        out[it.key()] = it.value();
        if (is_figure_expression(name, it.key()) && it->is_string()) {
            auto e = parse_transform(it->get<std::string>(), slots);
            auto sub = e ? substitute(*e, params) : Result<Expr>(e.err());
            if (sub) out[it.key()] = print(*sub);
            else if (error && error->empty()) *error = "figure." + it.key() + ": " + sub.error();
        } else if (it.key() == "mark" && it->is_array()) {
            json pt = json::array();
            for (const auto& c : *it) {
                auto v = c.is_number() ? Result<double>(c.get<double>())
                                       : c.is_string() ? eval_over(c.get<std::string>(), params)
                                                       : Result<double>::fail("figure.mark: a coordinate must be a number");
                if (v) pt.push_back(format_number(*v));
                else if (error && error->empty()) *error = "figure.mark: " + v.error();
            }
            out[it.key()] = pt;
        }
    }
    return out;
}

json error_json(const std::string& msg) { return {{"ok", false}, {"errors", json::array({{{"line", 0}, {"message", msg}}})}}; }

}  // namespace

json instantiate(const Worksheet& ws, std::uint32_t variant) {
    if (ws.space3d && !engine3d()) return error_json(kNot3dMessage);
    const bool s3 = ws.space3d;
    auto params = variant_params(ws, variant);
    if (!params) return error_json(params.error());
    const Params& p = *params;
    json out;
    out["ok"] = true;
    out["id"] = ws.id;
    out["title"] = ws.title;
    out["section"] = ws.section;
    out["variant"] = variant;
    out["params"] = json::object();
    for (const auto& kv : p) out["params"][kv.first] = kv.second;
    std::string err;
    out["intro"] = render_text(ws.intro, p, &err, s3);
    if (s3) out["space"] = "3d";
    out["hint_after"] = ws.hint_after;
    out["solution_after"] = ws.solution_after;
    out["lecture_numbers"] = ws.lecture_numbers;
    out["steps"] = json::array();
    for (std::size_t k = 0; k < ws.steps.size(); ++k) {
        const Step& s = ws.steps[k];
        json j;
        j["index"] = k;
        j["id"] = s.id;
        j["kind"] = kind_name(s.kind);
        j["title"] = plain_of(render_text(s.title, p, &err, s3));
        j["prompt"] = render_text(s.prompt, p, &err, s3);
        j["prompt_text"] = plain_of(j["prompt"]);
        j["hints"] = s.hints.size();
        if (!s.figure.is_null()) j["figure"] = substitute_figure(s.figure, p, &err);
        if (!s.tries.empty()) {
            j["tries"] = json::array();
            for (const auto& t : s.tries) j["tries"].push_back(plain_of(render_text(t, p, &err, s3)));
        }
        if (s3 && s.kind != StepKind::Choice && s.kind != StepKind::Explore) {
            engine3d()->step_fields(s, p, j, err);
            out["steps"].push_back(j);
            continue;
        }
        switch (s.kind) {
            case StepKind::Matrix:
            case StepKind::Expression:
            case StepKind::Manipulate:
                j["size"] = s.size;
                j["accept"] = s.accept;
                j["policy"] = policy_json(s.policy);
                j["projective"] = s.projective;
                if (const auto* t = std::get_if<TransformAnswer>(&s.answer); t && s.kind == StepKind::Manipulate) {
                    auto m = eval_param_transform(t->expr, p);
                    if (m) j["target_matrix"] = matrix_rows(*m);
                    else if (err.empty()) err = m.error();
                }
                break;
            case StepKind::Point: {
                j["homogeneous"] = s.homogeneous;
                j["dims"] = s.homogeneous ? 3 : 2;
                json from = json::array();
                if (const auto* im = std::get_if<ImageAnswer>(&s.answer))
                    for (const auto& c : im->to) {
                        auto v = eval_param_number(c, p);
                        from.push_back(v ? *v : 0.0);
                    }
                j["from"] = from;
                break;
            }
            case StepKind::Choice: {
                j["multiple"] = s.multiple;
                j["options"] = json::array();
                for (const auto& op : s.options) {
                    json seg = render_text(op.label, p, &err, s3);
                    j["options"].push_back({{"id", op.id}, {"label", seg}, {"label_text", plain_of(seg)}});
                }
                break;
            }
            case StepKind::Ifs: {
                j["min_maps"] = s.min_maps;
                j["max_maps"] = s.max_maps;
                j["threshold"] = s.threshold;
                j["target_maps"] = json::array();
                if (const auto* f = std::get_if<IfsAnswer>(&s.answer))
                    for (const auto& m : f->maps) {
                        auto mm = eval_param_transform(m, p);
                        if (mm) j["target_maps"].push_back(matrix_rows(*mm));
                        else if (err.empty()) err = mm.error();
                    }
                break;
            }
            case StepKind::Explore:
            case StepKind::Quaternion:
            case StepKind::Euler:
            case StepKind::AxisAngle:
            case StepKind::Number: break;
        }
        out["steps"].push_back(j);
    }
    if (!err.empty()) return error_json(err);
    return out;
}

json hints(const Worksheet& ws, std::uint32_t variant, int step) {
    if (step < 0 || step >= static_cast<int>(ws.steps.size()))
        return {{"ok", false}, {"error", "no step " + std::to_string(step) + " (0-based) in " + ws.id}};
    if (ws.space3d && !engine3d()) return {{"ok", false}, {"error", kNot3dMessage}};
    auto params = variant_params(ws, variant);
    if (!params) return {{"ok", false}, {"error", params.error()}};
    json h = json::array(), segs = json::array();
    std::string err;
    for (const auto& t : ws.steps[step].hints) {
        json s = render_text(t, *params, &err, ws.space3d);
        segs.push_back(s);
        h.push_back(plain_of(s));
    }
    if (!err.empty()) return {{"ok", false}, {"error", err}};
    return {{"ok", true}, {"hints", h}, {"hint_segments", segs}};
}

}  // namespace tl::ws
