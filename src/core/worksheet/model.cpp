// model.cpp — loading a worksheet file: the schema checked with every problem and its line, every
// expression parsed once into a tree (see model.hpp).
//
// Section index
//   1. Kinds and tolerances
//   2. line_of: a light structural scan of the JSON text (nlohmann gives no value positions)
//   3. Schema: reading the model with every problem collected; answers typed as they are read
#include "worksheet/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "expr.hpp"
#include "worksheet/mistakes.hpp"
#include "worksheet/policy.hpp"
#include "worksheet/render.hpp"
#include "worksheet/space3d.hpp"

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
        case StepKind::Quaternion: return "quaternion";
        case StepKind::Euler: return "euler";
        case StepKind::AxisAngle: return "axis_angle";
        case StepKind::Number: return "number";
    }
    return "explore";
}

bool parse_kind(const std::string& s, StepKind& out) {
    for (StepKind k : {StepKind::Explore, StepKind::Matrix, StepKind::Expression, StepKind::Point, StepKind::Choice,
                       StepKind::Manipulate, StepKind::Ifs, StepKind::Quaternion, StepKind::Euler,
                       StepKind::AxisAngle, StepKind::Number})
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
    // Index mode (LineIndex): every pointer's first position is recorded and the scan never stops at one.
    std::unordered_map<std::string, std::size_t>* all = nullptr;

    bool hit(const std::string& path, std::size_t at) {  // true: stop here (the target is found)
        if (all) { all->emplace(path, at); return false; }
        if (path != target) return false;
        found = at;
        return true;
    }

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
        if (hit(path, i)) return false;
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
                if (hit(key, key_at)) return false;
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
        // our own words, from the token (the library's message text is not parsed)
        (void)ex;
        if (last_token.empty()) message = "syntax error: the text ended too early";
        else if (last_token.size() < 40) message = "syntax error near '" + last_token + "'";
        else message = "syntax error";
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

LineIndex::LineIndex(const std::string& json_text) {
    std::unordered_map<std::string, std::size_t> pos;
    const std::string none;
    Scanner sc{json_text, none};
    sc.all = &pos;
    sc.value("", 0);
    std::vector<std::size_t> newlines;   // offsets of every '\n': the line of an offset by binary search
    for (std::size_t k = 0; k < json_text.size(); ++k)
        if (json_text[k] == '\n') newlines.push_back(k);
    lines_.reserve(pos.size());
    for (const auto& kv : pos) {
        const auto before = std::lower_bound(newlines.begin(), newlines.end(), kv.second) - newlines.begin();
        lines_.emplace(kv.first, 1 + static_cast<int>(before));
    }
}

int LineIndex::line(const std::string& pointer) const {
    auto it = lines_.find(pointer);
    return it == lines_.end() ? 0 : it->second;
}

// ---- 3. Schema ---------------------------------------------------------------------------------------
namespace {

struct Reader {
    const std::string& text;
    std::vector<Problem>& problems;
    ParseOptions slots;              // the worksheet's parameter names (set once "params" is read)
    bool space3d = false;            // "space": "3d": every expression must be a 3D (or "either") tree
    LineIndex lines{text};           // every pointer's line, scanned once

    int line(const std::string& ptr) const {
        // the nearest existing ancestor's line when the member itself is missing
        std::string p = ptr;
        for (;;) {
            int l = lines.line(p);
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
        problems.push_back({line(ptr), w.empty() ? msg : w + ": " + msg, {}, ""});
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
    // A transform expression, parsed with the parameter slots. True when present and it parses.
    bool get_expr(const json& o, const std::string& key, const std::string& ptr, std::optional<Expr>& out,
                  bool required) {
        std::string text;
        if (!get_string(o, key, ptr, text, required)) return false;
        return parse_expr(text, ptr + "/" + key, out);
    }
    bool parse_expr(const std::string& text, const std::string& ptr, std::optional<Expr>& out) {
        auto e = parse_transform(text, slots);
        if (!e) { fail(ptr, "\"" + text + "\": " + e.error()); return false; }
        if (space3d && engine3d())
            if (auto why = engine3d()->dimension_problem(*e)) { fail(ptr, "\"" + text + "\": " + *why); return false; }
        out = std::move(*e);
        return true;
    }
    // A number: a JSON number or an arithmetic string over the parameters ("tx", "1/2").
    bool get_num(const json& v, const std::string& ptr, NumExpr& out) {
        if (v.is_number()) {
            const double d = v.get<double>();
            if (!std::isfinite(d)) { fail(ptr, "must be finite"); return false; }
            out = number_literal(d);
            return true;
        }
        if (!v.is_string()) { fail(ptr, "must be a number or an arithmetic string"); return false; }
        auto n = parse_number(v.get<std::string>(), slots);
        if (!n) { fail(ptr, "\"" + v.get<std::string>() + "\": " + n.error()); return false; }
        out = std::move(*n);
        return true;
    }
    // A coordinate list of n_lo..n_hi numbers.
    bool get_coords(const json& v, const std::string& ptr, std::vector<NumExpr>& out, std::size_t n_lo,
                    std::size_t n_hi) {
        if (!v.is_array() || v.size() < n_lo || v.size() > n_hi) {
            fail(ptr, n_lo == n_hi ? "must be a list of " + std::to_string(n_lo) + " numbers"
                                   : "must be a list of " + std::to_string(n_lo) + " to " + std::to_string(n_hi) +
                                         " numbers");
            return false;
        }
        for (std::size_t k = 0; k < v.size(); ++k) {
            NumExpr n;
            if (!get_num(v[k], ptr + "/" + std::to_string(k), n)) return false;
            out.push_back(std::move(n));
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

// An Euler order as euler.hpp reads it (three of x/y/z, one case, neighbours different): the schema
// check here needs no rotation code.
bool valid_euler_order(const std::string& o) {
    if (o.size() != 3) return false;
    const bool upper = o[0] >= 'A' && o[0] <= 'Z';
    for (std::size_t k = 0; k < 3; ++k) {
        const char c = upper ? o[k] : static_cast<char>(o[k] - 'a' + 'A');
        if (c != 'X' && c != 'Y' && c != 'Z') return false;
        if (k > 0 && o[k] == o[k - 1]) return false;
    }
    return true;
}

void read_answer(Reader& rd, const json& a, const std::string& ptr, Step& st) {
    st.answer_line = rd.line(ptr);
    if (a.is_string()) {
        std::optional<Expr> e;
        if (rd.parse_expr(a.get<std::string>(), ptr, e)) st.answer = TransformAnswer{std::move(*e)};
        return;
    }
    if (!a.is_object()) { rd.fail(ptr, "\"answer\" must be an object such as {\"expr\": \"T(tx,ty) S(sx,sy)\"}"); return; }
    if (rd.space3d)
        rd.unknown_keys(a, ptr, {"expr", "inverse", "apply", "to", "correct", "factors", "quaternion", "slerp", "t", "euler", "order",
                                 "axis_angle", "rotation_vector", "angle_of"});
    else
        rd.unknown_keys(a, ptr, {"expr", "inverse", "solve", "apply", "to", "classify", "preserves", "invertible", "correct",
                                 "factors", "maps"});
    int forms = 0;
    std::string form;
    for (const char* k : {"expr", "inverse", "solve", "apply", "classify", "preserves", "invertible", "correct", "maps"})
        if (a.contains(k)) { ++forms; form = k; }
    if (rd.space3d) {
        for (const char* k : {"quaternion", "slerp", "euler", "axis_angle", "rotation_vector", "angle_of"})
            if (a.contains(k)) { ++forms; form = k; }
        if (forms == 0) {
            rd.fail(ptr, "\"answer\" needs one of expr, inverse, apply, correct, quaternion, slerp, euler, axis_angle, "
                         "rotation_vector, angle_of");
            return;
        }
        if (forms > 1) {
            rd.fail(ptr, "\"answer\" must have exactly one of expr, inverse, apply, correct, quaternion, slerp, euler, axis_angle, "
                         "rotation_vector, angle_of");
            return;
        }
    }
    if (forms == 0) {
        rd.fail(ptr, "\"answer\" needs one of expr, inverse, solve, apply, classify, preserves, invertible, correct, maps");
        return;
    }
    if (forms > 1) { rd.fail(ptr, "\"answer\" must have exactly one of expr, inverse, solve, apply, classify, preserves, invertible, correct, maps"); return; }
    std::optional<Expr> e;
    if (form == "expr") {
        if (rd.get_expr(a, "expr", ptr, e, true)) st.answer = TransformAnswer{std::move(*e)};
    } else if (form == "inverse") {
        if (rd.get_expr(a, "inverse", ptr, e, true)) st.answer = InverseAnswer{std::move(*e)};
    } else if (form == "classify" || form == "preserves" || form == "invertible") {
        if (rd.get_expr(a, form, ptr, e, true))
            st.answer = ClassAnswer{form == "classify" ? ClassAnswer::Class : form == "preserves" ? ClassAnswer::Preserves
                                                                                                 : ClassAnswer::Invertible,
                                    std::move(*e)};
    } else if (form == "correct") {
        ChoiceAnswer c;
        rd.get_strings(a, "correct", ptr, c.correct);
        if (c.correct.empty() && a["correct"].is_array()) rd.fail(ptr + "/correct", "\"correct\" must list at least one option id");
        st.answer = std::move(c);
    } else if (form == "maps") {
        std::vector<std::string> texts;
        IfsAnswer f;
        if (rd.get_strings(a, "maps", ptr, texts))
            for (std::size_t k = 0; k < texts.size(); ++k)
                if (rd.parse_expr(texts[k], ptr + "/maps/" + std::to_string(k), e)) f.maps.push_back(std::move(*e));
        st.answer = std::move(f);
    } else if (form == "solve") {
        const json& s = a["solve"];
        SolveAnswer sv;
        if (!s.is_object() || !s.contains("from") || !s.contains("to") || !s["from"].is_array() || !s["to"].is_array()) {
            rd.fail(ptr + "/solve", "\"solve\" must be {\"from\": [[x,y], …], \"to\": [[u,v], …]} with 3 or 4 pairs");
        } else if (s["from"].size() != s["to"].size() || (s["from"].size() != 3 && s["from"].size() != 4)) {
            rd.fail(ptr + "/solve", "\"solve\" needs 3 (affine) or 4 (projective) points in both \"from\" and \"to\"");
        } else {
            for (const char* side : {"from", "to"})
                for (std::size_t k = 0; k < s[side].size(); ++k)
                    rd.get_coords(s[side][k], ptr + "/solve/" + side + "/" + std::to_string(k),
                                  std::string(side) == "from" ? sv.from : sv.to, 2, 2);
        }
        st.answer = std::move(sv);
    } else if (form == "apply") {
        ImageAnswer im;
        if (rd.get_expr(a, "apply", ptr, e, true)) im.by = std::move(*e);
        if (!a.contains("to"))
            rd.fail(ptr, rd.space3d ? "\"apply\" needs \"to\": the point [x, y, z] (or [x, y, z, w])"
                                    : "\"apply\" needs \"to\": the point [x, y] (or [x, y, w])");
        else if (rd.space3d) rd.get_coords(a["to"], ptr + "/to", im.to, 3, 4);
        else rd.get_coords(a["to"], ptr + "/to", im.to, 2, 3);
        st.answer = std::move(im);
    } else if (form == "quaternion") {
        if (rd.get_expr(a, "quaternion", ptr, e, true)) st.answer = QuaternionAnswer{std::move(*e), std::nullopt, NumExpr{}};
    } else if (form == "slerp") {
        const json& pair = a["slerp"];
        QuaternionAnswer q;
        std::optional<Expr> b;
        if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string()) {
            rd.fail(ptr + "/slerp", "\"slerp\" must be two rotations [\"A\", \"B\"] (with \"t\")");
        } else if (rd.parse_expr(pair[0].get<std::string>(), ptr + "/slerp/0", e) &&
                   rd.parse_expr(pair[1].get<std::string>(), ptr + "/slerp/1", b)) {
            q.of = std::move(*e);
            q.slerp_to = std::move(*b);
            if (!a.contains("t")) rd.fail(ptr, "\"slerp\" needs \"t\": where between the two rotations (0..1)");
            else rd.get_num(a["t"], ptr + "/t", q.t);
            st.answer = std::move(q);
        }
    } else if (form == "euler") {
        EulerAnswer eu;
        if (rd.get_expr(a, "euler", ptr, e, true)) eu.of = std::move(*e);
        if (!rd.get_string(a, "order", ptr, eu.order, true)) {
        } else if (!valid_euler_order(eu.order)) {
            rd.fail(ptr + "/order", "\"order\" is three axis letters, two neighbours never equal, all upper case "
                                    "(intrinsic, \"XYZ\") or all lower case (extrinsic, \"xyz\"), not \"" + eu.order + "\"");
        }
        st.answer = std::move(eu);
    } else if (form == "axis_angle" || form == "rotation_vector") {
        if (rd.get_expr(a, form, ptr, e, true)) st.answer = AxisAngleAnswer{std::move(*e), form == "rotation_vector"};
    } else if (form == "angle_of") {
        if (rd.get_expr(a, "angle_of", ptr, e, true)) st.answer = AngleOfAnswer{std::move(*e)};
    }
    if (form != "slerp" && a.contains("t")) rd.fail(ptr + "/t", "\"t\" belongs with \"slerp\"");
    if (form != "euler" && a.contains("order")) rd.fail(ptr + "/order", "\"order\" belongs with \"euler\"");
    if (form != "apply" && a.contains("to")) rd.fail(ptr + "/to", "\"to\" belongs with \"apply\"");
    std::vector<std::string> factor_texts;
    if (rd.get_strings(a, "factors", ptr, factor_texts))
        for (std::size_t k = 0; k < factor_texts.size(); ++k)
            if (rd.parse_expr(factor_texts[k], ptr + "/factors/" + std::to_string(k), e)) st.factors.push_back(std::move(*e));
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
        case StepKind::Manipulate:
            if (rd.space3d) need({"expr", "inverse"});
            else need({"expr", "inverse", "solve"});
            break;
        case StepKind::Point: need({"apply"}); break;
        case StepKind::Quaternion: need({"quaternion", "slerp"}); break;
        case StepKind::Euler: need({"euler"}); break;
        case StepKind::AxisAngle: need({"axis_angle", "rotation_vector"}); break;
        case StepKind::Number: need({"angle_of"}); break;
        case StepKind::Choice: need({"classify", "preserves", "invertible", "correct"}); break;
        case StepKind::Ifs: need({"maps"}); break;
        case StepKind::Explore: break;
    }
}

// "answer_policy": "numbers" | "expression" | {"forbid": [...]} | {"allow": [...]}
void read_policy(Reader& rd, const json& s, const std::string& ptr, Step& st) {
    st.policy = default_policy(st);
    auto it = s.find("answer_policy");
    if (it == s.end()) return;
    const std::string pp = ptr + "/answer_policy";
    const bool matrix_like = st.kind == StepKind::Matrix || st.kind == StepKind::Expression;
    if (!matrix_like) { rd.fail(pp, "\"answer_policy\" applies to matrix and expression steps"); return; }
    AnswerPolicy pol;
    pol.from_file = true;
    if (it->is_string()) {
        const std::string m = it->get<std::string>();
        if (m == "numbers") pol.mode = AnswerPolicy::Numbers;
        else if (m == "expression") pol.mode = AnswerPolicy::Expression;
        else { rd.fail(pp, "\"answer_policy\" is \"numbers\", \"expression\", {\"forbid\": […]} or {\"allow\": […]}"); return; }
    } else if (it->is_object()) {
        rd.unknown_keys(*it, pp, {"forbid", "allow"});
        rd.get_strings(*it, "forbid", pp, pol.forbid);
        rd.get_strings(*it, "allow", pp, pol.allow);
        if (!pol.forbid.empty() && !pol.allow.empty()) rd.fail(pp, "give \"forbid\" or \"allow\", not both");
        for (const auto* list : {&pol.forbid, &pol.allow})
            for (const auto& item : *list) {
                bool known = false;
                for (const auto& k : policy_items()) known = known || k == item;
                if (!known) {
                    std::string names;
                    for (const auto& k : policy_items()) names += (names.empty() ? "" : ", ") + k;
                    rd.fail(pp, "unknown item \"" + item + "\" (known: " + names + ")");
                }
            }
    } else {
        rd.fail(pp, "\"answer_policy\" is \"numbers\", \"expression\", {\"forbid\": […]} or {\"allow\": […]}");
        return;
    }
    st.policy = pol;
}

void read_step(Reader& rd, const json& s, std::size_t index, Worksheet& ws) {
    std::string ptr = "/steps/" + std::to_string(index);
    if (!s.is_object()) { rd.fail(ptr, "a step must be an object {\"kind\": …, \"prompt\": …}"); return; }
    Step st;
    st.line = rd.line(ptr);
    rd.unknown_keys(s, ptr, {"id", "kind", "title", "prompt", "hints", "tries", "explanation", "figure", "answer",
                             "accept", "projective", "multiple", "homogeneous", "size", "tolerance", "options",
                             "mistakes", "other_way", "threshold", "min_maps", "max_maps", "answer_policy",
                             "shortcuts"});
    std::string kind;
    if (!rd.get_string(s, "kind", ptr, kind, true)) return;
    const bool kind3d = kind == "quaternion" || kind == "euler" || kind == "axis_angle" || kind == "number";
    if (kind3d && !ws.space3d) {
        rd.fail(ptr + "/kind", "a " + kind + " step belongs to a 3D worksheet (\"space\": \"3d\")");
        return;
    }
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
    if (ws.space3d) {
        st.size = 4;
        if (s.contains("size") && st.kind != StepKind::Matrix && st.kind != StepKind::Expression &&
            st.kind != StepKind::Manipulate)
            rd.fail(ptr + "/size", "\"size\" applies to matrix, expression and manipulate steps");
        rd.get_int(s, "size", ptr, st.size, 3, 4);
    } else if (rd.get_int(s, "size", ptr, st.size, 3, 4) && st.size == 4) {
        rd.fail(ptr + "/size", "4x4 matrix steps belong to a 3D worksheet (\"space\": \"3d\")");
    }
    rd.get_number(s, "threshold", ptr, st.threshold);
    if (st.threshold <= 0 || st.threshold > 1) rd.fail(ptr + "/threshold", "\"threshold\" must be in (0, 1]");
    rd.get_int(s, "min_maps", ptr, st.min_maps, 1, 16);
    rd.get_int(s, "max_maps", ptr, st.max_maps, 1, 16);
    if (st.max_maps < st.min_maps) rd.fail(ptr + "/max_maps", "\"max_maps\" must be >= \"min_maps\"");
    if (s.contains("figure")) {
        const json& f = s["figure"];
        if (!f.is_object() || !f.contains("figure") || !f["figure"].is_string())
            rd.fail(ptr + "/figure", "\"figure\" must be an object naming the figure: {\"figure\": \"compose\", …}");
        else {
            st.figure = f;
            // its expressions parse now (render.cpp substitutes them on the tree)
            for (auto it = f.begin(); it != f.end(); ++it) {
                if (it.key() == "figure") continue;
                const std::string fp = ptr + "/figure/" + it.key();
                if (is_figure_expression(f["figure"].get<std::string>(), it.key())) {
                    std::optional<Expr> e;
                    if (!it->is_string()) rd.fail(fp, "must be a transform expression (a string)");
                    else rd.parse_expr(it->get<std::string>(), fp, e);
                } else if (it.key() == "mark") {
                    std::vector<NumExpr> c;
                    rd.get_coords(*it, fp, c, ws.space3d ? 3 : 2, ws.space3d ? 3 : 2);
                }
            }
        }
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
    read_policy(rd, s, ptr, st);
    // a numbers-only step offers the matrix form only
    if (st.policy.mode == AnswerPolicy::Numbers && st.kind == StepKind::Matrix) {
        if (s.contains("accept") && std::find(st.accept.begin(), st.accept.end(), "expression") != st.accept.end())
            rd.fail(ptr + "/accept", "this step asks for numbers (\"answer_policy\": \"numbers\"), so it cannot accept an expression");
        st.accept = {"matrix"};
    }
    {
        std::vector<std::string> texts;
        if (rd.get_strings(s, "shortcuts", ptr, texts)) {
            if (st.kind != StepKind::Matrix && st.kind != StepKind::Expression)
                rd.fail(ptr + "/shortcuts", "\"shortcuts\" apply to matrix and expression steps");
            for (std::size_t k = 0; k < texts.size(); ++k) {
                std::optional<Expr> e;
                if (rd.parse_expr(texts[k], ptr + "/shortcuts/" + std::to_string(k), e)) st.shortcuts.push_back(std::move(*e));
            }
        }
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
    const auto* choice = std::get_if<ChoiceAnswer>(&st.answer);
    if (st.kind == StepKind::Choice && choice && !choice->correct.empty()) {
        for (std::size_t k = 0; k < choice->correct.size(); ++k) {
            bool known = false;
            for (const auto& op : st.options) known = known || op.id == choice->correct[k];
            if (!known && !st.options.empty())
                rd.fail(ptr + "/answer/correct/" + std::to_string(k),
                        "\"" + choice->correct[k] + "\" is not the id of an option");
        }
        if (!st.multiple && choice->correct.size() > 1)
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
                    rd.get_expr(m[k], "answer", mptr, mk.answer, false);
                    rd.get_string(m[k], "message", mptr, mk.message, false);
                } else {
                    rd.fail(mptr, "a mistake is an id (\"transpose\") or {\"id\": …, \"answer\": …, \"message\": …}");
                    continue;
                }
                bool builtin = false;
                for (const auto& b : mistake_ids()) builtin = builtin || b == mk.id;
                if (ws.space3d)
                    for (const auto& b : mistake_ids_3d()) builtin = builtin || b == mk.id;
                if (!builtin && (!mk.answer || mk.message.empty())) {
                    std::string list;
                    for (const auto& b : mistake_ids()) list += (list.empty() ? "" : ", ") + b;
                    if (ws.space3d)
                        for (const auto& b : mistake_ids_3d()) list += ", " + b;
                    rd.fail(mptr, "unknown mistake \"" + mk.id + "\": use a built-in id (" + list +
                                      ") or give \"answer\" and \"message\" for your own");
                    continue;
                }
                bool matrix_like = st.kind == StepKind::Matrix || st.kind == StepKind::Expression ||
                                   st.kind == StepKind::Manipulate || st.kind == StepKind::Point ||
                                   st.kind == StepKind::Quaternion || st.kind == StepKind::Euler ||
                                   st.kind == StepKind::AxisAngle || st.kind == StepKind::Number;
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

ParseOptions param_slots(const Worksheet& ws) {
    ParseOptions o;
    for (const auto& p : ws.params) o.params.push_back(p.name);
    return o;
}

std::string problem_text(const Problem& p) {
    std::string v;
    for (int n : p.variants) v += (v.empty() ? "" : ", ") + std::to_string(n);
    if (!v.empty()) v = (p.variants.size() == 1 ? "variant " : "variants ") + v + ": ";
    return p.where + v + p.message;
}

Loaded load_worksheet(const std::string& json_text) {
    Loaded out;
    ErrorSax sax;
    json doc = json::parse(json_text, nullptr, false);
    if (doc.is_discarded()) {
        json::sax_parse(json_text, &sax, nlohmann::detail::input_format_t::json, true);
        std::size_t pos = sax.position > 0 ? sax.position - 1 : 0;
        out.problems.push_back({line_at(json_text, pos), "invalid JSON: " + (sax.message.empty() ? "syntax error" : sax.message), {}, ""});
        return out;
    }
    Reader rd{json_text, out.problems, {}};
    if (!doc.is_object()) { rd.fail("", "a worksheet must be a JSON object {\"id\": …, \"steps\": […]}"); return out; }
    Worksheet& ws = out.ws;
    rd.unknown_keys(doc, "", {"schema", "id", "title", "section", "intro", "hint_after", "solution_after", "params",
                              "constraints", "steps", "lecture_numbers", "space"});
    if (doc.contains("space")) {
        std::string space;
        if (rd.get_string(doc, "space", "", space, true)) {
            if (space == "3d") ws.space3d = true;
            else if (space != "2d") rd.fail("/space", "\"space\" is \"2d\" (the default) or \"3d\", not \"" + space + "\"");
        }
    }
    rd.space3d = ws.space3d;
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
    rd.get_bool(doc, "lecture_numbers", "", ws.lecture_numbers);
    read_params(rd, doc, ws);
    rd.slots = param_slots(ws);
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

}  // namespace tl::ws
