// validate.cpp — deep checks of a worksheet over its variants (see validate.hpp).
#include "worksheet/validate.hpp"
#include "worksheet/space3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "expr.hpp"
#include "worksheet/check.hpp"
#include "worksheet/diagnose.hpp"
#include "worksheet/policy.hpp"
#include "worksheet/reference.hpp"
#include "worksheet/render.hpp"

namespace tl::ws {
using nlohmann::json;

namespace {

// Full precision (machine-made answers).
std::string exact(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

json cells_of(const Mat3& m) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r) {
        json row = json::array();
        for (int c = 0; c < 3; ++c) row.push_back(exact(at(m, r, c)));
        rows.push_back(row);
    }
    return rows;
}

// Property names the core's classify() can report (choice steps on "preserves").
const std::set<std::string>& known_properties() {
    static const std::set<std::string> p = {"every point", "lengths", "angles", "ratios of lengths", "areas",
                                            "parallel lines", "ratios along a line", "ratios of areas",
                                            "straight lines", "orientation", "the origin", "cross-ratios"};
    return p;
}

// The problems found, one per (line, step, message), with the variants it happens in.
class Problems {
public:
    void add(int line, const std::string& where, const std::string& msg, int variant) {
        for (auto& p : out_)
            if (p.line == line && p.where == where && p.message == msg) {
                if (variant > 0 && (p.variants.empty() || p.variants.back() != variant)) p.variants.push_back(variant);
                return;
            }
        Problem p{line, msg, {}, where};
        if (variant > 0) p.variants.push_back(variant);
        out_.push_back(std::move(p));
    }
    std::vector<Problem> take() { return std::move(out_); }

private:
    std::vector<Problem> out_;
};

void check_texts(const Step& st, const Params& p, std::uint32_t v, const std::string& where, Problems& out) {
    std::vector<std::string> texts = {st.title, st.prompt, st.explanation, st.other_way};
    texts.insert(texts.end(), st.hints.begin(), st.hints.end());
    texts.insert(texts.end(), st.tries.begin(), st.tries.end());
    for (const auto& o : st.options) { texts.push_back(o.label); texts.push_back(o.feedback); }
    for (const auto& m : st.mistakes) texts.push_back(m.message);
    for (const auto& t : texts) {
        std::string err;
        render_text(t, p, &err);
        if (!err.empty()) {
            out.add(st.line, where, "text: " + err, static_cast<int>(v));
            return;
        }
    }
}

}  // namespace

std::vector<Problem> validate_worksheet(const Worksheet& ws, const std::string& json_text, int variants) {
    if (ws.space3d) {
        if (engine3d()) return engine3d()->validate(ws, json_text, variants);
        return {Problem{1, kNot3dMessage, {}, ""}};
    }
    Problems out;
    const LineIndex lines(json_text);   // one scan; line_of() per problem would rescan the text each time
    const int params_line = lines.line("/params");
    for (int v = 1; v <= variants; ++v) {
        const auto uv = static_cast<std::uint32_t>(v);
        int failed_constraint = -1;
        auto params = variant_params(ws, uv, &failed_constraint);
        if (!params) {
            int line = params_line > 0 ? params_line : 1;
            if (failed_constraint >= 0 && ws.constraints[static_cast<std::size_t>(failed_constraint)].line > 0)
                line = ws.constraints[static_cast<std::size_t>(failed_constraint)].line;
            out.add(line, "", params.error(), 0);  // the message names the variant
            continue;
        }
        const Params& p = *params;
        {
            std::string err;
            render_text(ws.intro, p, &err);
            if (!err.empty()) out.add(lines.line("/intro"), "", "intro: " + err, v);
        }
        for (std::size_t k = 0; k < ws.steps.size(); ++k) {
            const Step& st = ws.steps[k];
            const std::string where = "step " + std::to_string(k + 1) + " (\"" + st.id + "\"), ";
            const std::string sptr = "/steps/" + std::to_string(k);
            check_texts(st, p, uv, where, out);
            if (!st.figure.is_null()) {
                const std::string name = st.figure.value("figure", std::string());
                ParseOptions slots = param_slots(ws);
                for (auto it = st.figure.begin(); it != st.figure.end(); ++it)
                    if (is_figure_expression(name, it.key()) && it->is_string()) {
                        auto e = parse_transform(it->get<std::string>(), slots);
                        auto m = e ? eval_param_transform(*e, p) : Result<Mat3>(e.err());
                        if (!m) out.add(lines.line(sptr + "/figure/" + it.key()), where, "figure." + it.key() + ": " + m.error(), v);
                    }
            }
            if (st.kind == StepKind::Explore) continue;
            const int aline = st.answer_line > 0 ? st.answer_line : st.line;
            auto ref = reference_answer(st, p);
            if (!ref) { out.add(aline, where, "the answer cannot be computed: " + ref.error(), v); continue; }
            // factors given explicitly must multiply to the answer
            if (!st.factors.empty() && ref->how != Reference::Maps && !ref->factor_matrices.empty()) {
                Mat3 prod(1.0);
                for (const auto& f : ref->factor_matrices) prod = prod * f;
                if (!compare_matrix(prod, ref->matrix, Tolerance{1e-9, 1e-9}, true).correct)
                    out.add(lines.line(sptr + "/answer/factors"), where, "the \"factors\" do not multiply to the answer", v);
            }
            // the reference passes, in every accepted form
            auto expect_correct = [&](const json& answer, const std::string& what) {
                Verdict r = check(ws, uv, static_cast<int>(k), answer, 0);
                if (!r.ok) out.add(aline, where, "checking the reference " + what + " failed: " + r.error, v);
                else if (r.status == Verdict::Refused)
                    out.add(aline, where, "the reference " + what + " breaks the step's own answer policy: " + r.message(), v);
                else if (!r.correct()) out.add(aline, where, "the reference " + what + " does not pass the checker: " + r.message(), v);
            };
            switch (st.kind) {
                case StepKind::Matrix:
                case StepKind::Expression:
                case StepKind::Manipulate:
                    if (!all_finite(ref->matrix)) { out.add(aline, where, "the answer is not finite", v); break; }
                    for (const auto& f : st.accept) {
                        if (f == "matrix") expect_correct({{"cells", cells_of(ref->matrix)}}, "matrix");
                        else if (ref->expr) expect_correct({{"expression", print(*ref->expr)}}, "expression");
                        else if (st.accept.size() == 1 || st.kind == StepKind::Expression)
                            out.add(aline, where, "accepts an expression but its answer (\"solve\") gives none: add \"factors\"", 0);
                    }
                    // the shortcuts the policy forbids are refused
                    for (const auto& sc : shortcut_answers(st, p)) {
                        Verdict r = check(ws, uv, static_cast<int>(k), {{"expression", print(sc)}}, 0);
                        if (r.ok && r.status != Verdict::Refused && r.status != Verdict::InputError)
                            out.add(lines.line(sptr), where,
                                    "the shortcut " + print(sc) + " is not refused (" + (r.correct() ? "it passes" : "it is only marked wrong") +
                                        "): set \"answer_policy\"",
                                    v);
                    }
                    break;
                case StepKind::Point: {
                    Vec3 pt = ref->point;
                    if (!st.homogeneous && std::fabs(pt.z) < 1e-12) { out.add(aline, where, "the image is at infinity: set \"homogeneous\": true", v); break; }
                    json given = st.homogeneous ? json{exact(pt.x), exact(pt.y), exact(pt.z)}
                                                : json{exact(pt.x / pt.z), exact(pt.y / pt.z)};
                    expect_correct({{"point", given}}, "point");
                    break;
                }
                case StepKind::Choice: {
                    for (const auto& id : ref->choice) {
                        bool known = false;
                        for (const auto& op : st.options) known = known || op.id == id;
                        if (!known) out.add(aline, where, "the right answer \"" + id + "\" is not among the options", v);
                    }
                    if (ref->choice.empty()) out.add(aline, where, "no option is right (for \"preserves\", option ids are property names)", v);
                    if (!st.multiple && ref->choice.size() > 1) out.add(aline, where, "several options are right: set \"multiple\": true", 0);
                    const int oline = lines.line(sptr + "/options");
                    if (ref->how == Reference::Preserves)
                        for (const auto& op : st.options)
                            if (!known_properties().count(op.id)) {
                                std::string list;
                                for (const auto& kp : known_properties()) list += (list.empty() ? "" : ", ") + kp;
                                out.add(oline, where, "option \"" + op.id + "\" is not a property the core reports (" + list + ")", 0);
                            }
                    if (ref->how == Reference::Classify)
                        for (const auto& op : st.options) {
                            static const std::set<std::string> kinds = {"identity", "rigid", "similarity", "linear",
                                                                        "affine", "projective", "degenerate"};
                            if (!kinds.count(op.id))
                                out.add(oline, where, "option \"" + op.id + "\" is not a class (identity, rigid, similarity, linear, affine, projective, degenerate)", 0);
                        }
                    if (ref->how == Reference::Invertible)
                        for (const auto& op : st.options)
                            if (op.id != "yes" && op.id != "no")
                                out.add(oline, where, "an \"invertible\" step has the options \"yes\" and \"no\"", 0);
                    if (ref->choice.size() <= 1 || st.multiple) expect_correct({{"choice", ref->choice}}, "choice");
                    break;
                }
                case StepKind::Ifs: {
                    json maps = json::array();
                    for (const auto& e : ref->factors) maps.push_back(print(e));
                    const int n = static_cast<int>(maps.size());
                    if (n < st.min_maps || n > st.max_maps) out.add(aline, where, "the target has " + std::to_string(n) + " maps, outside min_maps..max_maps", 0);
                    else expect_correct({{"maps", maps}}, "maps");
                    break;
                }
                case StepKind::Explore:
                case StepKind::Quaternion:
                case StepKind::Euler:
                case StepKind::AxisAngle:
                case StepKind::Number: break;   // 3D sheets: the 3D engine
            }
            // every listed mistake is diagnosed as itself
            for (const auto& mk : st.mistakes) {
                const std::string mid = "mistake \"" + mk.id + "\": ";
                json answer;
                if (st.kind == StepKind::Point) {
                    Vec3 wrong;
                    if (mk.answer) {
                        auto m = eval_param_transform(*mk.answer, p);
                        if (!m) { out.add(mk.line, where, mid + m.error(), v); continue; }
                        wrong = *m * ref->from;
                    } else {
                        auto w = mistaken_point(mk.id, *ref);
                        if (!w) { out.add(mk.line, where, mid + "does not apply here: " + w.error(), v); continue; }
                        wrong = *w;
                    }
                    if (!st.homogeneous) {
                        if (std::fabs(wrong.z) < 1e-12) { out.add(mk.line, where, mid + "the wrong point is at infinity", v); continue; }
                        answer = {{"point", {exact(wrong.x / wrong.z), exact(wrong.y / wrong.z)}}};
                    } else {
                        answer = {{"point", {exact(wrong.x), exact(wrong.y), exact(wrong.z)}}};
                    }
                } else {
                    Mat3 wrong;
                    if (mk.answer) {
                        auto m = eval_param_transform(*mk.answer, p);
                        if (!m) { out.add(mk.line, where, mid + m.error(), v); continue; }
                        wrong = *m;
                    } else {
                        auto m = mistaken_matrix(mk.id, *ref);
                        if (!m) { out.add(mk.line, where, mid + "does not apply here: " + m.error(), v); continue; }
                        wrong = *m;
                    }
                    // a step that takes expressions only gets the wrong matrix as a literal
                    const bool cells = std::find(st.accept.begin(), st.accept.end(), "matrix") != st.accept.end();
                    answer = cells ? json{{"cells", cells_of(wrong)}} : json{{"expression", print(matrix_literal(wrong))}};
                }
                Verdict r = check(ws, uv, static_cast<int>(k), answer, 0);
                if (!r.ok) { out.add(mk.line, where, mid + r.error, v); continue; }
                if (r.correct()) { out.add(mk.line, where, mid + "the wrong answer passes the checker", v); continue; }
                const std::string got = r.diagnosis ? r.diagnosis->id : "";
                bool listed = got == mk.id;  // shown, or an equivalent mistake (same wrong answer) shown first
                for (const auto& a : r.also) listed = listed || a == mk.id;
                if (!listed)
                    out.add(mk.line, where, mid + "is diagnosed as " + (got.empty() ? "no mistake" : "\"" + got + "\"") +
                                                " (make the variants distinguish them, e.g. with a constraint)", v);
            }
        }
    }
    return out.take();
}

std::vector<Problem> validate_text(const std::string& json_text, int variants) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return l.problems;
    return validate_worksheet(l.ws, json_text, variants);
}

}  // namespace tl::ws
