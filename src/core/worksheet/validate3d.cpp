// validate3d.cpp — deep checks of a 3D worksheet over variants 1..n (validate.hpp's rules, one size up):
// every text renders, every answer evaluates, the reference passes the checker in every form (cells, the
// expression where accepted, −q for a quaternion, the second Euler triple and one more of a locked family,
// (−k, −a) for an axis and angle), the shortcuts a policy forbids are refused, every listed mistake is
// diagnosed as itself, figure expressions evaluate (a 3D step figure's keys too: figure3d.hpp), and no message
// shows NaN or inf.
#include "worksheet/engine3d.hpp"

#include <algorithm>
#include <cctype>

#include "worksheet/check.hpp"
#include "worksheet/figure3d.hpp"
#include "worksheet/policy.hpp"
#include "worksheet/render.hpp"

namespace tl::ws::d3 {
using nlohmann::json;

namespace {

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

// "nan" / "inf" as a word of a message (what a student must never see).
bool shows_non_finite(const std::string& s) {
    auto word = [&](const std::string& w) {
        for (std::size_t i = s.find(w); i != std::string::npos; i = s.find(w, i + 1)) {
            const bool before = i == 0 || !std::isalpha(static_cast<unsigned char>(s[i - 1]));
            const bool after = i + w.size() >= s.size() || !std::isalpha(static_cast<unsigned char>(s[i + w.size()]));
            if (before && after) return true;
        }
        return false;
    };
    return word("nan") || word("inf") || word("NaN") || word("Inf");
}

}  // namespace

std::vector<Problem> validate3d(const Worksheet& ws, const std::string& json_text, int variants) {
    Problems out;
    const LineIndex lines(json_text);
    const int params_line = lines.line("/params");
    for (int v = 1; v <= variants; ++v) {
        const auto uv = static_cast<std::uint32_t>(v);
        int failed_constraint = -1;
        auto params = variant_params(ws, uv, &failed_constraint);
        if (!params) {
            int line = params_line > 0 ? params_line : 1;
            if (failed_constraint >= 0 && ws.constraints[static_cast<std::size_t>(failed_constraint)].line > 0)
                line = ws.constraints[static_cast<std::size_t>(failed_constraint)].line;
            out.add(line, "", params.error(), 0);
            continue;
        }
        const Params& p = *params;
        {
            std::string err;
            render_text(ws.intro, p, &err, true);
            if (!err.empty()) out.add(lines.line("/intro"), "", "intro: " + err, v);
        }
        for (std::size_t k = 0; k < ws.steps.size(); ++k) {
            const Step& st = ws.steps[k];
            const std::string where = "step " + std::to_string(k + 1) + " (\"" + st.id + "\"), ";
            const std::string sptr = "/steps/" + std::to_string(k);
            {
                std::vector<std::string> texts = {st.title, st.prompt, st.explanation, st.other_way};
                texts.insert(texts.end(), st.hints.begin(), st.hints.end());
                texts.insert(texts.end(), st.tries.begin(), st.tries.end());
                for (const auto& o : st.options) { texts.push_back(o.label); texts.push_back(o.feedback); }
                for (const auto& m : st.mistakes) texts.push_back(m.message);
                for (const auto& t : texts) {
                    std::string err;
                    render_text(t, p, &err, true);
                    if (!err.empty()) { out.add(st.line, where, "text: " + err, v); break; }
                }
            }
            if (!st.figure.is_null()) {
                // the figure's expressions evaluate; a 3D step figure's keys are known and its numbers in range
                std::string field;
                auto fig = figure_data3d(ws, st, p, &field);
                if (!fig) {
                    int line = lines.line(sptr + "/figure/" + field);
                    if (line <= 0) line = lines.line(sptr + "/figure");
                    out.add(line, where, fig.error(), v);
                }
            }
            if (st.kind == StepKind::Explore) continue;
            const int aline = st.answer_line > 0 ? st.answer_line : st.line;
            if (st.kind == StepKind::Choice) {
                const auto* c = std::get_if<ChoiceAnswer>(&st.answer);
                if (c) {
                    Verdict r = check(ws, uv, static_cast<int>(k), json{{"choice", c->correct}}, 0);
                    if (!r.ok || !r.correct()) out.add(aline, where, "the right options do not pass the checker", v);
                }
                continue;
            }
            auto ref = reference3d(st, p);
            if (!ref) { out.add(aline, where, "the answer cannot be computed: " + ref.error(), v); continue; }
            auto verdict_text = [&](const Verdict& r) { return to_json(r).dump(); };
            for (const auto& answer : reference_answers3d(st, *ref)) {
                const std::string what = answer.contains("expression") ? "expression" : "as cells";
                Verdict r = check(ws, uv, static_cast<int>(k), answer, 0);
                if (!r.ok) out.add(aline, where, "checking the reference " + what + " failed: " + r.error, v);
                else if (r.status == Verdict::Refused)
                    out.add(aline, where, "the reference " + what + " breaks the step's own answer policy: " + r.message(), v);
                else if (!r.correct())
                    out.add(aline, where, "the reference " + what + " " + answer.dump() + " does not pass the checker: " + r.message(), v);
                else if (shows_non_finite(verdict_text(r)))
                    out.add(aline, where, "the verdict on the reference shows a non-finite number", v);
            }
            // the shortcuts the policy must refuse
            if (st.kind == StepKind::Matrix || st.kind == StepKind::Expression)
                for (const auto& s : shortcut_answers(st, p)) {
                    Verdict r = check(ws, uv, static_cast<int>(k), json{{"expression", print(s)}}, 0);
                    if (r.ok && r.status != Verdict::Refused)
                        out.add(aline, where, "the shortcut " + print(s) + " is not refused by the step's policy", v);
                }
            // every listed mistake is diagnosed as itself
            for (const auto& mk : st.mistakes) {
                const std::string mid = "mistake \"" + mk.id + "\": ";
                json answer;
                if (mk.answer) {
                    auto m = eval3(*mk.answer, p);
                    if (!m) { out.add(mk.line, where, mid + m.error(), v); continue; }
                    if (st.kind == StepKind::Point) {
                        const Vec4 h = *m * ref->from;
                        std::vector<double> c = st.homogeneous ? std::vector<double>{h.x, h.y, h.z, h.w}
                                                               : std::vector<double>{h.x / h.w, h.y / h.w, h.z / h.w};
                        answer = {{"point", c}};
                    } else if (st.kind == StepKind::Matrix || st.kind == StepKind::Expression || st.kind == StepKind::Manipulate) {
                        const bool cells = std::find(st.accept.begin(), st.accept.end(), "matrix") != st.accept.end();
                        if (!cells) { answer = {{"expression", print(*mk.answer)}}; }
                        else {
                            json rows = json::array();
                            for (const auto& row : rows_of(*m, st.size)) rows.push_back(row);
                            answer = {{"cells", rows}};
                        }
                    } else {
                        out.add(mk.line, where, mid + "a mistake given by an expression applies to matrix and point steps", v);
                        continue;
                    }
                } else {
                    auto a = mistaken_answer3d(mk.id, st, *ref);
                    if (!a) { out.add(mk.line, where, mid + a.error(), v); continue; }
                    answer = *a;
                }
                Verdict r = check(ws, uv, static_cast<int>(k), answer, 0);
                if (!r.ok) { out.add(mk.line, where, mid + r.error, v); continue; }
                if (r.correct()) { out.add(mk.line, where, mid + "the wrong answer passes the checker", v); continue; }
                if (shows_non_finite(verdict_text(r))) out.add(mk.line, where, mid + "its verdict shows a non-finite number", v);
                const std::string got = r.diagnosis ? r.diagnosis->id : "";
                bool listed = got == mk.id;
                for (const auto& a : r.also) listed = listed || a == mk.id;
                if (!listed)
                    out.add(mk.line, where, mid + "is diagnosed as " + (got.empty() ? "no mistake" : "\"" + got + "\"") +
                                                " (make the variants distinguish them, e.g. with a constraint)", v);
            }
        }
    }
    return out.take();
}

}  // namespace tl::ws::d3
