// worksheet.cpp — loading, schema validation with line numbers, instantiation (see worksheet.hpp).
//
// Section index
//   1. Kinds and tolerances
//   2. line_of: a light structural scan of the JSON text (nlohmann gives no value positions)
//   3. Schema: reading the model with every problem collected
//   4. Rendering texts (params, {{= …}}, {{matrix: …}}, {{expr: …}}), MathML
//   5. Instantiation and hints
//   6. String API
#include "worksheet.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "checker.hpp"
#include "expr.hpp"

namespace tl::ws {
using nlohmann::json;

// ---- 1. Kinds and tolerances --------------------------------------------------------------------
std::string kind_name(StepKind k) {
    switch (k) {
        case StepKind::Explore: return "explore";
        case StepKind::Matrix: return "matrix";
        case StepKind::Expression: return "expression";
        case StepKind::Point: return "point";
        case StepKind::Choice: return "choice";
        case StepKind::Manipulate: return "manipulate";
        case StepKind::Ifs: return "ifs";
    }
    return "explore";
}

bool parse_kind(const std::string& s, StepKind& out) {
    for (StepKind k : {StepKind::Explore, StepKind::Matrix, StepKind::Expression, StepKind::Point, StepKind::Choice,
                       StepKind::Manipulate, StepKind::Ifs})
        if (kind_name(k) == s) { out = k; return true; }
    return false;
}

Tolerance default_tolerance(StepKind k) {
    if (k == StepKind::Manipulate) return Tolerance{0.05, 0.02};
    return Tolerance{};
}

// ---- 2. line_of ------------------------------------------------------------------------------------
namespace {

struct Scanner {
    const std::string& s;
    const std::string& target;
    std::size_t i = 0;
    std::size_t found = std::string::npos;

    void ws() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    }
    std::string str() {  // at '"': the decoded-enough key (escapes kept as the escaped char)
        std::string out;
        ++i;
        while (i < s.size() && s[i] != '"') {
            if (s[i] == '\\' && i + 1 < s.size()) { out += s[i + 1]; i += 2; continue; }
            out += s[i++];
        }
        ++i;
        return out;
    }
    static std::string escape_token(const std::string& k) {
        std::string r;
        for (char c : k) {
            if (c == '~') r += "~0";
            else if (c == '/') r += "~1";
            else r += c;
        }
        return r;
    }
    bool value(const std::string& path, int depth) {  // false: stop (found or broken)
        ws();
        if (i >= s.size() || depth > 200) return false;
        if (path == target) { found = i; return false; }
        char c = s[i];
        if (c == '{') {
            ++i;
            for (;;) {
                ws();
                if (i >= s.size()) return false;
                if (s[i] == '}') { ++i; return true; }
                if (s[i] == ',') { ++i; continue; }
                if (s[i] != '"') return false;
                std::size_t key_at = i;
                std::string key = path + "/" + escape_token(str());
                if (key == target) { found = key_at; return false; }
                ws();
                if (i < s.size() && s[i] == ':') ++i;
                if (!value(key, depth + 1)) return false;
            }
        }
        if (c == '[') {
            ++i;
            int k = 0;
            for (;;) {
                ws();
                if (i >= s.size()) return false;
                if (s[i] == ']') { ++i; return true; }
                if (s[i] == ',') { ++i; continue; }
                if (!value(path + "/" + std::to_string(k++), depth + 1)) return false;
            }
        }
        if (c == '"') { str(); return true; }
        while (i < s.size() && s[i] != ',' && s[i] != ']' && s[i] != '}' && s[i] != ' ' && s[i] != '\n' &&
               s[i] != '\r' && s[i] != '\t')
            ++i;
        return true;
    }
};

int line_at(const std::string& s, std::size_t pos) {
    int line = 1;
    for (std::size_t k = 0; k < pos && k < s.size(); ++k)
        if (s[k] == '\n') ++line;
    return line;
}

// SAX handler that only records where a syntax error happened (no exceptions are thrown).
struct ErrorSax : nlohmann::json_sax<json> {
    std::size_t position = 0;
    std::string message;
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(string_t&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t pos, const std::string& last_token, const nlohmann::detail::exception& ex) override {
        position = pos;
        std::string what = ex.what();
        // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while parsing …"
        auto colon = what.find(": ");
        message = colon == std::string::npos ? what : what.substr(colon + 2);
        if (!last_token.empty() && last_token.size() < 40 && message.find(last_token) == std::string::npos)
            message += " (near '" + last_token + "')";
        return false;
    }
};

}  // namespace

int line_of(const std::string& json_text, const std::string& pointer) {
    Scanner sc{json_text, pointer};
    sc.value("", 0);
    if (sc.found == std::string::npos) return 0;
    return line_at(json_text, sc.found);
}

// ---- 3. Schema ---------------------------------------------------------------------------------------
// Declared in checker.hpp; defined here beside the schema that checks mistake ids.
const std::vector<std::string>& mistake_ids() {
    static const std::vector<std::string> ids = {"transpose",      "reversed_order", "inverse",        "degrees_radians",
                                                 "wrong_direction", "row_vector",     "homogeneous_row", "sign_error",
                                                 "missing_factor",  "scaled",         "direction_point", "no_divide"};
    return ids;
}
bool is_builtin_mistake(const std::string& id) {
    for (const auto& m : mistake_ids())
        if (m == id) return true;
    return false;
}

namespace {

struct Reader {
    const std::string& text;
    std::vector<Problem>& problems;

    int line(const std::string& ptr) const {
        // the nearest existing ancestor's line when the member itself is missing
        std::string p = ptr;
        for (;;) {
            int l = line_of(text, p);
            if (l > 0 || p.empty()) return l > 0 ? l : 1;
            auto slash = p.rfind('/');
            p = slash == std::string::npos ? "" : p.substr(0, slash);
        }
    }
    static std::string where(const std::string& ptr) {  // "/steps/2/answer" -> "steps[2].answer"
        std::string out;
        std::size_t i = 1;
        while (i <= ptr.size() && !ptr.empty()) {
            auto j = ptr.find('/', i);
            std::string tok = ptr.substr(i, j == std::string::npos ? std::string::npos : j - i);
            bool num = !tok.empty() && tok.find_first_not_of("0123456789") == std::string::npos;
            if (num) out += "[" + tok + "]";
            else out += (out.empty() ? "" : ".") + tok;
            if (j == std::string::npos) break;
            i = j + 1;
        }
        return out;
    }
    void fail(const std::string& ptr, const std::string& msg) {
        std::string w = where(ptr);
        problems.push_back({line(ptr), w.empty() ? msg : w + ": " + msg});
    }

    // Optional typed members; a wrong type is reported. Return true when present and well typed.
    bool get_string(const json& o, const std::string& key, const std::string& ptr, std::string& out, bool required) {
        auto it = o.find(key);
        if (it == o.end()) {
            if (required) fail(ptr, "missing \"" + key + "\" (a string)");
            return false;
        }
        if (!it->is_string()) { fail(ptr + "/" + key, "\"" + key + "\" must be a string"); return false; }
        out = it->get<std::string>();
        if (required && out.empty()) { fail(ptr + "/" + key, "\"" + key + "\" must not be empty"); return false; }
        return true;
    }
    bool get_number(const json& o, const std::string& key, const std::string& ptr, double& out) {
        auto it = o.find(key);
        if (it == o.end()) return false;
        if (!it->is_number()) { fail(ptr + "/" + key, "\"" + key + "\" must be a number"); return false; }
        out = it->get<double>();
        if (!std::isfinite(out)) { fail(ptr + "/" + key, "\"" + key + "\" must be finite"); return false; }
        return true;
    }
    bool get_int(const json& o, const std::string& key, const std::string& ptr, int& out, int lo, int hi) {
        double v = 0;
        if (!get_number(o, key, ptr, v)) return false;
        if (v != std::floor(v) || v < lo || v > hi) {
            fail(ptr + "/" + key, "\"" + key + "\" must be a whole number from " + std::to_string(lo) + " to " +
                                      std::to_string(hi));
            return false;
        }
        out = static_cast<int>(v);
        return true;
    }
    bool get_bool(const json& o, const std::string& key, const std::string& ptr, bool& out) {
        auto it = o.find(key);
        if (it == o.end()) return false;
        if (!it->is_boolean()) { fail(ptr + "/" + key, "\"" + key + "\" must be true or false"); return false; }
        out = it->get<bool>();
        return true;
    }
    bool get_strings(const json& o, const std::string& key, const std::string& ptr, std::vector<std::string>& out) {
        auto it = o.find(key);
        if (it == o.end()) return false;
        if (!it->is_array()) { fail(ptr + "/" + key, "\"" + key + "\" must be an array of strings"); return false; }
        out.clear();
        for (std::size_t k = 0; k < it->size(); ++k) {
            const json& v = (*it)[k];
            if (!v.is_string()) { fail(ptr + "/" + key + "/" + std::to_string(k), "must be a string"); continue; }
            out.push_back(v.get<std::string>());
        }
        return true;
    }
    // A coordinate list: numbers or arithmetic strings ("tx", "1/2").
    bool get_coords(const json& v, const std::string& ptr, std::vector<std::string>& out, std::size_t n_lo,
                    std::size_t n_hi) {
        if (!v.is_array() || v.size() < n_lo || v.size() > n_hi) {
            fail(ptr, n_lo == n_hi ? "must be a list of " + std::to_string(n_lo) + " numbers"
                                   : "must be a list of " + std::to_string(n_lo) + " to " + std::to_string(n_hi) +
                                         " numbers");
            return false;
        }
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (v[k].is_number()) {
                char buf[40];
                std::snprintf(buf, sizeof buf, "%.17g", v[k].get<double>());
                out.push_back(buf);
            } else if (v[k].is_string()) {
                out.push_back(v[k].get<std::string>());
            } else {
                fail(ptr + "/" + std::to_string(k), "must be a number or an arithmetic string");
                return false;
            }
        }
        return true;
    }
    void unknown_keys(const json& o, const std::string& ptr, const std::set<std::string>& known) {
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!known.count(it.key())) {
                std::string list;
                for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
                fail(ptr + "/" + it.key(), "unknown key \"" + it.key() + "\" (known: " + list + ")");
            }
    }
};

bool valid_id(const std::string& id) {
    if (id.empty()) return false;
    for (char c : id)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
    return true;
}

const std::vector<std::string>& builtin_ids() { return mistake_ids(); }

void read_params(Reader& rd, const json& doc, Worksheet& ws) {
    auto it = doc.find("params");
    if (it == doc.end()) return;
    if (!it->is_array()) { rd.fail("/params", "\"params\" must be an array of parameter objects"); return; }
    Params earlier;
    for (std::size_t k = 0; k < it->size(); ++k) {
        const json& p = (*it)[k];
        std::string ptr = "/params/" + std::to_string(k);
        if (!p.is_object()) { rd.fail(ptr, "a parameter must be an object {\"name\": …}"); continue; }
        rd.unknown_keys(p, ptr, {"name", "lecture", "min", "max", "step", "choices", "expr", "nonzero", "positive",
                                 "exclude", "about"});
        ParamSpec s;
        s.line = rd.line(ptr);
        if (!rd.get_string(p, "name", ptr, s.name, true)) continue;
        s.has_lecture = rd.get_number(p, "lecture", ptr, s.lecture);
        bool has_min = rd.get_number(p, "min", ptr, s.min);
        bool has_max = rd.get_number(p, "max", ptr, s.max);
        bool has_step = rd.get_number(p, "step", ptr, s.step);
        if (has_min || has_max || has_step) {
            if (!(has_min && has_max)) rd.fail(ptr, "parameter '" + s.name + "': a range needs both \"min\" and \"max\"");
            s.is_range = true;
        }
        if (p.contains("choices")) {
            const json& c = p["choices"];
            if (!c.is_array() || c.empty()) rd.fail(ptr + "/choices", "\"choices\" must be a non-empty array of numbers");
            else
                for (std::size_t j = 0; j < c.size(); ++j) {
                    if (!c[j].is_number()) { rd.fail(ptr + "/choices/" + std::to_string(j), "must be a number"); continue; }
                    s.choices.push_back(c[j].get<double>());
                }
            if (s.is_range) rd.fail(ptr + "/choices", "parameter '" + s.name + "': give a range or \"choices\", not both");
        }
        rd.get_string(p, "expr", ptr, s.expr, false);
        rd.get_bool(p, "nonzero", ptr, s.nonzero);
        rd.get_bool(p, "positive", ptr, s.positive);
        if (p.contains("exclude")) {
            const json& e = p["exclude"];
            if (!e.is_array()) rd.fail(ptr + "/exclude", "\"exclude\" must be an array of numbers");
            else
                for (const auto& v : e)
                    if (v.is_number()) s.exclude.push_back(v.get<double>());
                    else rd.fail(ptr + "/exclude", "\"exclude\" must be an array of numbers");
        }
        std::string why = check_spec(s, earlier);
        if (!why.empty()) { rd.fail(ptr, why); continue; }
        if (s.has_lecture && s.expr.empty() && (s.is_range || !s.choices.empty())) {
            // The lecture's value need not be in the random set, but it must respect the rules.
            for (double e : s.exclude)
                if (std::fabs(e - s.lecture) < 1e-12) rd.fail(ptr + "/lecture", "the lecture value is excluded");
        }
        earlier[s.name] = s.has_lecture ? s.lecture : 1.0;
        ws.params.push_back(s);
    }
}

void read_answer(Reader& rd, const json& a, const std::string& ptr, Step& st) {
    AnswerSpec& an = st.answer;
    an.line = rd.line(ptr);
    if (a.is_string()) { an.expr = a.get<std::string>(); return; }
    if (!a.is_object()) { rd.fail(ptr, "\"answer\" must be an object such as {\"expr\": \"T(tx,ty) S(sx,sy)\"}"); return; }
    rd.unknown_keys(a, ptr, {"expr", "inverse", "solve", "apply", "to", "classify", "preserves", "invertible", "correct",
                             "factors", "maps"});
    int forms = 0;
    std::string form;
    for (const char* k : {"expr", "inverse", "solve", "apply", "classify", "preserves", "invertible", "correct", "maps"})
        if (a.contains(k)) { ++forms; form = k; }
    if (forms == 0) {
        rd.fail(ptr, "\"answer\" needs one of expr, inverse, solve, apply, classify, preserves, invertible, correct, maps");
        return;
    }
    if (forms > 1) { rd.fail(ptr, "\"answer\" must have exactly one of expr, inverse, solve, apply, classify, preserves, invertible, correct, maps"); return; }
    rd.get_string(a, "expr", ptr, an.expr, false);
    rd.get_string(a, "inverse", ptr, an.inverse_of, false);
    rd.get_string(a, "apply", ptr, an.apply, false);
    rd.get_string(a, "classify", ptr, an.classify, false);
    rd.get_string(a, "preserves", ptr, an.preserves, false);
    rd.get_string(a, "invertible", ptr, an.invertible, false);
    rd.get_strings(a, "correct", ptr, an.correct);
    rd.get_strings(a, "factors", ptr, an.factors);
    rd.get_strings(a, "maps", ptr, an.ifs_maps);
    if (a.contains("solve")) {
        const json& s = a["solve"];
        if (!s.is_object() || !s.contains("from") || !s.contains("to") || !s["from"].is_array() || !s["to"].is_array()) {
            rd.fail(ptr + "/solve", "\"solve\" must be {\"from\": [[x,y], …], \"to\": [[u,v], …]} with 3 or 4 pairs");
        } else if (s["from"].size() != s["to"].size() || (s["from"].size() != 3 && s["from"].size() != 4)) {
            rd.fail(ptr + "/solve", "\"solve\" needs 3 (affine) or 4 (projective) points in both \"from\" and \"to\"");
        } else {
            for (const char* side : {"from", "to"})
                for (std::size_t k = 0; k < s[side].size(); ++k) {
                    std::vector<std::string> c;
                    if (!rd.get_coords(s[side][k], ptr + "/solve/" + side + "/" + std::to_string(k), c, 2, 2)) continue;
                    auto& dst = std::string(side) == "from" ? an.solve_from : an.solve_to;
                    dst.insert(dst.end(), c.begin(), c.end());
                }
        }
    }
    if (a.contains("apply")) {
        if (!a.contains("to")) rd.fail(ptr, "\"apply\" needs \"to\": the point [x, y] (or [x, y, w])");
        else rd.get_coords(a["to"], ptr + "/to", an.apply_to, 2, 3);
    } else if (a.contains("to")) {
        rd.fail(ptr + "/to", "\"to\" belongs with \"apply\"");
    }
    if (a.contains("correct") && an.correct.empty() && a["correct"].is_array())
        rd.fail(ptr + "/correct", "\"correct\" must list at least one option id");
    // which forms fit which kind
    auto need = [&](std::initializer_list<const char*> ok) {
        for (const char* k : ok)
            if (form == k) return;
        std::string list;
        for (const char* k : ok) list += (list.empty() ? "" : ", ") + std::string(k);
        rd.fail(ptr, "a " + kind_name(st.kind) + " step states its answer with " + list + " (not \"" + form + "\")");
    };
    switch (st.kind) {
        case StepKind::Matrix:
        case StepKind::Expression:
        case StepKind::Manipulate: need({"expr", "inverse", "solve"}); break;
        case StepKind::Point: need({"apply"}); break;
        case StepKind::Choice: need({"classify", "preserves", "invertible", "correct"}); break;
        case StepKind::Ifs: need({"maps"}); break;
        case StepKind::Explore: break;
    }
}

void read_step(Reader& rd, const json& s, std::size_t index, Worksheet& ws) {
    std::string ptr = "/steps/" + std::to_string(index);
    if (!s.is_object()) { rd.fail(ptr, "a step must be an object {\"kind\": …, \"prompt\": …}"); return; }
    Step st;
    st.line = rd.line(ptr);
    rd.unknown_keys(s, ptr, {"id", "kind", "title", "prompt", "hints", "tries", "explanation", "figure", "answer",
                             "accept", "projective", "multiple", "homogeneous", "size", "tolerance", "options",
                             "mistakes", "other_way", "threshold", "min_maps", "max_maps"});
    std::string kind;
    if (!rd.get_string(s, "kind", ptr, kind, true)) return;
    if (!parse_kind(kind, st.kind)) {
        rd.fail(ptr + "/kind", "unknown step kind \"" + kind +
                                   "\" (explore, matrix, expression, point, choice, manipulate, ifs)");
        return;
    }
    st.tol = default_tolerance(st.kind);
    st.id = "step-" + std::to_string(index + 1);
    rd.get_string(s, "id", ptr, st.id, false);
    rd.get_string(s, "title", ptr, st.title, true);
    rd.get_string(s, "prompt", ptr, st.prompt, true);
    rd.get_strings(s, "hints", ptr, st.hints);
    rd.get_strings(s, "tries", ptr, st.tries);
    rd.get_string(s, "explanation", ptr, st.explanation, false);
    rd.get_string(s, "other_way", ptr, st.other_way, false);
    rd.get_bool(s, "projective", ptr, st.projective);
    rd.get_bool(s, "multiple", ptr, st.multiple);
    rd.get_bool(s, "homogeneous", ptr, st.homogeneous);
    if (rd.get_int(s, "size", ptr, st.size, 3, 4) && st.size == 4)
        rd.fail(ptr + "/size", "4x4 matrix steps are reserved for the 3D worksheets and not supported yet");
    rd.get_number(s, "threshold", ptr, st.threshold);
    if (st.threshold <= 0 || st.threshold > 1) rd.fail(ptr + "/threshold", "\"threshold\" must be in (0, 1]");
    rd.get_int(s, "min_maps", ptr, st.min_maps, 1, 16);
    rd.get_int(s, "max_maps", ptr, st.max_maps, 1, 16);
    if (st.max_maps < st.min_maps) rd.fail(ptr + "/max_maps", "\"max_maps\" must be >= \"min_maps\"");
    if (s.contains("figure")) {
        const json& f = s["figure"];
        if (!f.is_object() || !f.contains("figure") || !f["figure"].is_string())
            rd.fail(ptr + "/figure", "\"figure\" must be an object naming the figure: {\"figure\": \"compose\", …}");
        else
            st.figure = f;
    } else if (st.kind == StepKind::Explore || st.kind == StepKind::Manipulate) {
        rd.fail(ptr, "an " + kind + " step needs a \"figure\": {\"figure\": \"…\", …}");
    }
    if (s.contains("tolerance")) {
        const json& t = s["tolerance"];
        if (!t.is_object()) rd.fail(ptr + "/tolerance", "\"tolerance\" must be {\"abs\": …, \"rel\": …}");
        else {
            rd.unknown_keys(t, ptr + "/tolerance", {"abs", "rel"});
            if (rd.get_number(t, "abs", ptr + "/tolerance", st.tol.abs) && st.tol.abs < 0)
                rd.fail(ptr + "/tolerance/abs", "\"abs\" must be >= 0");
            if (rd.get_number(t, "rel", ptr + "/tolerance", st.tol.rel) && st.tol.rel < 0)
                rd.fail(ptr + "/tolerance/rel", "\"rel\" must be >= 0");
        }
    }
    // accepted answer forms
    if (st.kind == StepKind::Matrix) st.accept = {"matrix", "expression"};
    if (st.kind == StepKind::Expression) st.accept = {"expression"};
    if (st.kind == StepKind::Manipulate) st.accept = {"matrix"};
    if (rd.get_strings(s, "accept", ptr, st.accept)) {
        bool matrix_like = st.kind == StepKind::Matrix || st.kind == StepKind::Expression || st.kind == StepKind::Manipulate;
        if (!matrix_like) rd.fail(ptr + "/accept", "\"accept\" applies to matrix, expression and manipulate steps");
        if (st.accept.empty()) rd.fail(ptr + "/accept", "\"accept\" must list \"matrix\" and/or \"expression\"");
        for (const auto& f : st.accept)
            if (f != "matrix" && f != "expression")
                rd.fail(ptr + "/accept", "unknown answer form \"" + f + "\" (matrix, expression)");
    }
    // answer
    if (s.contains("answer")) {
        if (st.kind == StepKind::Explore) rd.fail(ptr + "/answer", "an explore step has no answer");
        else read_answer(rd, s["answer"], ptr + "/answer", st);
    } else if (st.kind != StepKind::Explore) {
        rd.fail(ptr, "missing \"answer\" (how the core computes it, e.g. {\"expr\": \"T(tx,ty) S(sx,sy)\"})");
    }
    // choice options
    if (s.contains("options")) {
        const json& o = s["options"];
        if (st.kind != StepKind::Choice) rd.fail(ptr + "/options", "\"options\" belong to choice steps");
        else if (!o.is_array() || o.size() < 2) rd.fail(ptr + "/options", "\"options\" must be an array of at least 2 options");
        else {
            std::set<std::string> ids;
            for (std::size_t k = 0; k < o.size(); ++k) {
                std::string optr = ptr + "/options/" + std::to_string(k);
                if (!o[k].is_object()) { rd.fail(optr, "an option must be {\"id\": …, \"label\": …}"); continue; }
                rd.unknown_keys(o[k], optr, {"id", "label", "feedback"});
                ChoiceOption op;
                if (!rd.get_string(o[k], "id", optr, op.id, true)) continue;
                rd.get_string(o[k], "label", optr, op.label, true);
                rd.get_string(o[k], "feedback", optr, op.feedback, false);
                if (!ids.insert(op.id).second) rd.fail(optr + "/id", "option id \"" + op.id + "\" is used twice");
                st.options.push_back(op);
            }
        }
    } else if (st.kind == StepKind::Choice) {
        rd.fail(ptr, "a choice step needs \"options\": [{\"id\": …, \"label\": …}, …]");
    }
    if (st.kind == StepKind::Choice && !st.answer.correct.empty()) {
        for (std::size_t k = 0; k < st.answer.correct.size(); ++k) {
            bool known = false;
            for (const auto& op : st.options) known = known || op.id == st.answer.correct[k];
            if (!known && !st.options.empty())
                rd.fail(ptr + "/answer/correct/" + std::to_string(k),
                        "\"" + st.answer.correct[k] + "\" is not the id of an option");
        }
        if (!st.multiple && st.answer.correct.size() > 1)
            rd.fail(ptr + "/answer/correct", "a single-choice step has one right option (set \"multiple\": true)");
    }
    // mistakes
    if (s.contains("mistakes")) {
        const json& m = s["mistakes"];
        if (!m.is_array()) rd.fail(ptr + "/mistakes", "\"mistakes\" must be an array of mistake ids or objects");
        else
            for (std::size_t k = 0; k < m.size(); ++k) {
                std::string mptr = ptr + "/mistakes/" + std::to_string(k);
                Mistake mk;
                mk.line = rd.line(mptr);
                if (m[k].is_string()) mk.id = m[k].get<std::string>();
                else if (m[k].is_object()) {
                    rd.unknown_keys(m[k], mptr, {"id", "answer", "message"});
                    if (!rd.get_string(m[k], "id", mptr, mk.id, true)) continue;
                    rd.get_string(m[k], "answer", mptr, mk.answer, false);
                    rd.get_string(m[k], "message", mptr, mk.message, false);
                } else {
                    rd.fail(mptr, "a mistake is an id (\"transpose\") or {\"id\": …, \"answer\": …, \"message\": …}");
                    continue;
                }
                bool builtin = false;
                for (const auto& b : builtin_ids()) builtin = builtin || b == mk.id;
                if (!builtin && (mk.answer.empty() || mk.message.empty())) {
                    std::string list;
                    for (const auto& b : builtin_ids()) list += (list.empty() ? "" : ", ") + b;
                    rd.fail(mptr, "unknown mistake \"" + mk.id + "\": use a built-in id (" + list +
                                      ") or give \"answer\" and \"message\" for your own");
                    continue;
                }
                bool matrix_like = st.kind == StepKind::Matrix || st.kind == StepKind::Expression ||
                                   st.kind == StepKind::Manipulate || st.kind == StepKind::Point;
                if (!matrix_like) {
                    rd.fail(mptr, "\"mistakes\" apply to matrix, expression, manipulate and point steps "
                                  "(choice steps use an option's \"feedback\")");
                    continue;
                }
                st.mistakes.push_back(mk);
            }
    }
    if (st.kind == StepKind::Explore && st.tries.empty())
        rd.fail(ptr, "an explore step needs \"tries\": the \"try this\" prompts");
    ws.steps.push_back(std::move(st));
}

}  // namespace

Loaded load_worksheet(const std::string& json_text) {
    Loaded out;
    ErrorSax sax;
    json doc = json::parse(json_text, nullptr, false);
    if (doc.is_discarded()) {
        json::sax_parse(json_text, &sax, nlohmann::detail::input_format_t::json, true);
        std::size_t pos = sax.position > 0 ? sax.position - 1 : 0;
        out.problems.push_back({line_at(json_text, pos), "invalid JSON: " + (sax.message.empty() ? "syntax error" : sax.message)});
        return out;
    }
    Reader rd{json_text, out.problems};
    if (!doc.is_object()) { rd.fail("", "a worksheet must be a JSON object {\"id\": …, \"steps\": […]}"); return out; }
    Worksheet& ws = out.ws;
    rd.unknown_keys(doc, "", {"schema", "id", "title", "section", "intro", "hint_after", "solution_after", "params",
                              "constraints", "steps"});
    if (doc.contains("schema")) {
        if (!doc["schema"].is_number_integer() || doc["schema"].get<long long>() != 1)
            rd.fail("/schema", "\"schema\" must be 1 (the only version so far)");
    }
    if (rd.get_string(doc, "id", "", ws.id, true) && !valid_id(ws.id))
        rd.fail("/id", "\"id\" must use only a-z, 0-9 and '-' (it appears in links: #ws=<id>)");
    rd.get_string(doc, "title", "", ws.title, true);
    rd.get_string(doc, "section", "", ws.section, true);
    rd.get_string(doc, "intro", "", ws.intro, false);
    rd.get_int(doc, "hint_after", "", ws.hint_after, 0, 100);
    rd.get_int(doc, "solution_after", "", ws.solution_after, 0, 100);
    read_params(rd, doc, ws);
    if (doc.contains("constraints")) {
        const json& c = doc["constraints"];
        if (!c.is_array()) rd.fail("/constraints", "\"constraints\" must be an array of strings like \"sx != sy\"");
        else
            for (std::size_t k = 0; k < c.size(); ++k) {
                std::string cptr = "/constraints/" + std::to_string(k);
                if (!c[k].is_string()) { rd.fail(cptr, "a constraint must be a string like \"sx != sy\""); continue; }
                ws.constraints.push_back({c[k].get<std::string>(), rd.line(cptr)});
            }
    }
    auto st = doc.find("steps");
    if (st == doc.end()) rd.fail("", "missing \"steps\" (an array of steps)");
    else if (!st->is_array() || st->empty()) rd.fail("/steps", "\"steps\" must be a non-empty array");
    else {
        std::set<std::string> ids;
        for (std::size_t k = 0; k < st->size(); ++k) {
            std::size_t before = ws.steps.size();
            read_step(rd, (*st)[k], k, ws);
            if (ws.steps.size() > before && !ids.insert(ws.steps.back().id).second)
                rd.fail("/steps/" + std::to_string(k) + "/id", "step id \"" + ws.steps.back().id + "\" is used twice");
        }
    }
    return out;
}

// ---- 4. Rendering texts -----------------------------------------------------------------------------
namespace {

std::string fmt_display(double v) {
    if (std::fabs(v) < 5e-13) return "0";
    double r = std::round(v);
    char buf[40];
    if (std::fabs(v - r) < 1e-9 * (1 + std::fabs(v))) std::snprintf(buf, sizeof buf, "%.0f", r);
    else {
        std::snprintf(buf, sizeof buf, "%.4f", v);
        std::string s = buf;
        while (!s.empty() && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    }
    return buf;
}

}  // namespace

// "T((-3),1)" -> "T(-3, 1)": tidy a substituted expression for display (declared in worksheet.hpp).
std::string tidy_expr(const std::string& e) {
    std::string out;
    for (std::size_t i = 0; i < e.size(); ++i) {
        char c = e[i];
        if (c == '(' && i + 1 < e.size() && e[i + 1] == '-') {
            // a parenthesized negative number right after '(' or ',' is shown bare
            std::size_t j = i + 2;
            while (j < e.size() && (std::isdigit(static_cast<unsigned char>(e[j])) || e[j] == '.' || e[j] == 'e')) ++j;
            char prev = out.empty() ? '(' : out.back();
            if (j < e.size() && e[j] == ')' && j > i + 2 && (prev == '(' || prev == ',' || prev == ' ')) {
                out += e.substr(i + 1, j - i - 1);
                i = j;
                continue;
            }
        }
        out += c;
        if (c == ',' && i + 1 < e.size() && e[i + 1] != ' ') out += ' ';
    }
    return out;
}

namespace {

std::string plain_matrix(const std::vector<std::vector<double>>& rows) {
    std::string s = "[";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        if (r) s += "; ";
        for (std::size_t c = 0; c < rows[r].size(); ++c) s += (c ? " " : "") + fmt_display(rows[r][c]);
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
            std::string t = fmt_display(v);
            if (!t.empty() && t[0] == '-') s += "<mtd><mrow><mo>\xE2\x88\x92</mo><mn>" + t.substr(1) + "</mn></mrow></mtd>";
            else s += "<mtd><mn>" + t + "</mn></mtd>";
        }
        s += "</mtr>";
    }
    return s + "</mtable><mo>]</mo></mrow></math>";
}

json render_text(const std::string& text, const Params& params, std::string* error) {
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
        auto sub = substitute_expr(body, params);
        if (!sub) {
            if (error && error->empty()) *error = sub.error();
            segs.push_back({{"text", body}});
        } else if (is_expr) {
            std::string e = *sub;
            std::size_t a = e.find_first_not_of(' '), b = e.find_last_not_of(' ');
            e = a == std::string::npos ? "" : e.substr(a, b - a + 1);
            segs.push_back({{"text", tidy_expr(e)}, {"code", true}});
        } else {
            auto m = eval_transform(*sub);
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

namespace {
std::string plain_of(const json& segs) {
    std::string s;
    for (const auto& g : segs) s += g.value("text", "");
    return s;
}
}  // namespace

// ---- 5. Instantiation and hints ------------------------------------------------------------------------
Result<Params> variant_params(const Worksheet& ws, std::uint32_t variant) {
    return generate_params(ws.params, ws.constraints, variant, ws.id);
}

namespace {

json substitute_figure(const json& fig, const Params& params, std::string* error) {
    if (fig.is_string()) {
        auto s = substitute_expr(fig.get<std::string>(), params);
        if (!s) { if (error && error->empty()) *error = s.error(); return fig; }
        return tidy_expr(*s);
    }
    if (fig.is_array()) {
        json out = json::array();
        for (const auto& v : fig) out.push_back(substitute_figure(v, params, error));
        return out;
    }
    if (fig.is_object()) {
        json out = json::object();
        for (auto it = fig.begin(); it != fig.end(); ++it)
            out[it.key()] = it.key() == "figure" ? it.value() : substitute_figure(it.value(), params, error);
        return out;
    }
    return fig;
}

json error_json(const std::string& msg) { return {{"ok", false}, {"errors", json::array({{{"line", 0}, {"message", msg}}})}}; }

}  // namespace

json instantiate(const Worksheet& ws, std::uint32_t variant) {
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
    out["intro"] = render_text(ws.intro, p, &err);
    out["hint_after"] = ws.hint_after;
    out["solution_after"] = ws.solution_after;
    out["steps"] = json::array();
    for (std::size_t k = 0; k < ws.steps.size(); ++k) {
        const Step& s = ws.steps[k];
        json j;
        j["index"] = k;
        j["id"] = s.id;
        j["kind"] = kind_name(s.kind);
        j["title"] = plain_of(render_text(s.title, p, &err));
        j["prompt"] = render_text(s.prompt, p, &err);
        j["prompt_text"] = plain_of(j["prompt"]);
        j["hints"] = s.hints.size();
        if (!s.figure.is_null()) j["figure"] = substitute_figure(s.figure, p, &err);
        if (!s.tries.empty()) {
            j["tries"] = json::array();
            for (const auto& t : s.tries) j["tries"].push_back(plain_of(render_text(t, p, &err)));
        }
        switch (s.kind) {
            case StepKind::Matrix:
            case StepKind::Expression:
            case StepKind::Manipulate:
                j["size"] = s.size;
                j["accept"] = s.accept;
                j["projective"] = s.projective;
                if (s.kind == StepKind::Manipulate && !s.answer.expr.empty()) {
                    auto e = substitute_expr(s.answer.expr, p);
                    auto m = e ? eval_transform(*e) : Result<Mat3>::fail(e.error());
                    if (m) j["target_matrix"] = matrix_rows(*m);
                    else if (err.empty()) err = m.error();
                }
                break;
            case StepKind::Point: {
                j["homogeneous"] = s.homogeneous;
                j["dims"] = s.homogeneous ? 3 : 2;
                json from = json::array();
                for (const auto& c : s.answer.apply_to) {
                    auto e = substitute_expr(c, p);
                    auto v = e ? eval_number(*e) : Result<double>::fail(e.error());
                    from.push_back(v ? *v : 0.0);
                }
                j["from"] = from;
                break;
            }
            case StepKind::Choice: {
                j["multiple"] = s.multiple;
                j["options"] = json::array();
                for (const auto& op : s.options) {
                    json seg = render_text(op.label, p, &err);
                    j["options"].push_back({{"id", op.id}, {"label", seg}, {"label_text", plain_of(seg)}});
                }
                break;
            }
            case StepKind::Ifs: {
                j["min_maps"] = s.min_maps;
                j["max_maps"] = s.max_maps;
                j["threshold"] = s.threshold;
                j["target_maps"] = json::array();
                for (const auto& m : s.answer.ifs_maps) {
                    auto e = substitute_expr(m, p);
                    auto mm = e ? eval_transform(*e) : Result<Mat3>::fail(e.error());
                    if (mm) j["target_maps"].push_back(matrix_rows(*mm));
                    else if (err.empty()) err = mm.error();
                }
                break;
            }
            case StepKind::Explore: break;
        }
        out["steps"].push_back(j);
    }
    if (!err.empty()) return error_json(err);
    return out;
}

json hints(const Worksheet& ws, std::uint32_t variant, int step) {
    if (step < 0 || step >= static_cast<int>(ws.steps.size()))
        return {{"ok", false}, {"error", "no step " + std::to_string(step) + " (0-based) in " + ws.id}};
    auto params = variant_params(ws, variant);
    if (!params) return {{"ok", false}, {"error", params.error()}};
    json h = json::array(), segs = json::array();
    std::string err;
    for (const auto& t : ws.steps[step].hints) {
        json s = render_text(t, *params, &err);
        segs.push_back(s);
        h.push_back(plain_of(s));
    }
    if (!err.empty()) return {{"ok", false}, {"error", err}};
    return {{"ok", true}, {"hints", h}, {"hint_segments", segs}};
}

// ---- 6. String API -------------------------------------------------------------------------------------
namespace {
json problems_json(const std::vector<Problem>& ps) {
    json a = json::array();
    for (const auto& p : ps) a.push_back({{"line", p.line}, {"message", p.message}});
    return a;
}
}  // namespace

std::string ws_load(const std::string& json_text) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return json{{"ok", false}, {"errors", problems_json(l.problems)}}.dump(-1, ' ', false, json::error_handler_t::replace);
    return json{{"ok", true}, {"id", l.ws.id}, {"title", l.ws.title}, {"section", l.ws.section},
                {"steps", l.ws.steps.size()}}
        .dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string ws_instantiate(const std::string& json_text, std::uint32_t variant) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return json{{"ok", false}, {"errors", problems_json(l.problems)}}.dump(-1, ' ', false, json::error_handler_t::replace);
    return instantiate(l.ws, variant).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string ws_hints(const std::string& json_text, std::uint32_t variant, int step) {
    Loaded l = load_worksheet(json_text);
    if (!l.ok()) return json{{"ok", false}, {"errors", problems_json(l.problems)}}.dump(-1, ' ', false, json::error_handler_t::replace);
    return hints(l.ws, variant, step).dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace tl::ws
