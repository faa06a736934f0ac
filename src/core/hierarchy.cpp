// hierarchy.cpp — the matrix-stack program language, its run with a trace, the flattened form, the
// lecture's programs and the trace's JSON (hierarchy.hpp).
#include "hierarchy.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <locale>
#include <sstream>

#include "display.hpp"
#include "report3d.hpp"

namespace tl::hierarchy {

namespace {

struct OpInfo {
    Op op;
    const char* name;
    int min_args, max_args;   // numbers (draw: one part name)
    const char* usage;
};
constexpr OpInfo kOps[] = {
    {Op::Push, "push", 0, 0, "push"},
    {Op::Pop, "pop", 0, 0, "pop"},
    {Op::Translate, "translate", 3, 3, "translate x y z"},
    {Op::Rotate, "rotate", 4, 4, "rotate deg ax ay az"},
    {Op::RotX, "rotx", 1, 1, "rotx deg"},
    {Op::RotY, "roty", 1, 1, "roty deg"},
    {Op::RotZ, "rotz", 1, 1, "rotz deg"},
    {Op::Scale, "scale", 1, 3, "scale s or scale sx sy sz"},
    {Op::Load, "load", 12, 12, "load m00 m01 m02 m03 m10 m11 m12 m13 m20 m21 m22 m23"},
    {Op::Draw, "draw", 1, 1, "draw PART"},
};

const OpInfo& info(Op op) {
    for (const OpInfo& o : kOps)
        if (o.op == op) return o;
    return kOps[0];
}

std::string where(int line, int column) { return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": "; }

struct Token {
    std::string text;
    int column;
};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool is_name(const std::string& s) {
    if (s.empty() || !is_name_start(s[0])) return false;
    return std::all_of(s.begin(), s.end(), is_name_char);
}

// A decimal literal: digits [. digits] [e [+-] digits], at least one digit before the exponent.
bool is_decimal(const std::string& s) {
    size_t i = 0, digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++digits; }
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++digits; }
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        size_t ed = 0;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++ed; }
        if (ed == 0) return false;
    }
    return i == s.size();
}

// Locale-independent decimal to double (the '.' whatever the C locale says).
double read_decimal(const std::string& s) {
    std::istringstream in(s);
    in.imbue(std::locale::classic());
    double v = 0;
    in >> v;
    // the literal is well formed (is_decimal), so a failure is out of range: above the largest double
    // (reported by the caller as not finite) or below the smallest (read as 0)
    if (in.fail()) return std::fabs(v) > 1 ? HUGE_VAL : 0.0;
    return v;
}

Result<Arg> parse_arg(const Token& t, int line) {
    Arg a;
    a.column = t.column;
    std::string s = t.text;
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
        a.negate = s[0] == '-';
        s = s.substr(1);
    }
    if (is_name(s)) {
        a.param = s;
        return a;
    }
    if (!is_decimal(s))
        return Result<Arg>::fail(Errc::Syntax, where(line, t.column) + "expected a number or a joint parameter's name, found " +
                                                   display_quoted(t.text), t.column);
    const double v = read_decimal(s);
    if (!std::isfinite(v))
        return Result<Arg>::fail(Errc::Range, where(line, t.column) + "the number " + display_quoted(t.text) +
                                                  " is beyond double precision (above about 1.8e308)", t.column);
    a.value = a.negate ? -v : v;
    a.negate = false;
    return a;
}

std::string joined_names(const std::vector<std::string>& names) {
    std::string s;
    for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
    return s;
}

std::string known_statements() {
    std::string s;
    for (const OpInfo& o : kOps) s += (s.empty() ? "" : ", ") + std::string(o.name);
    return s;
}

}  // namespace

std::string op_name(Op op) { return info(op).name; }

const std::vector<std::string>& part_names() {
    static const std::vector<std::string> names = {"torso", "head", "upper_arm", "lower_arm", "hand",
                                                   "upper_leg", "lower_leg", "leg", "foot", "sphere",
                                                   "box", "cube", "cylinder", "cone"};
    return names;
}

Result<Program> parse(const std::string& text) {
    if (text.size() > kMaxProgramBytes)
        return Result<Program>::fail(Errc::Range, "the program is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                                                      std::to_string(kMaxProgramBytes) + " bytes");
    Program p;
    int line = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string raw = text.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        const size_t hash = raw.find('#');
        if (hash != std::string::npos) raw = raw.substr(0, hash);
        std::vector<Token> toks;
        for (size_t i = 0; i < raw.size();) {
            if (raw[i] == ' ' || raw[i] == '\t') { ++i; continue; }
            size_t j = i;
            while (j < raw.size() && raw[j] != ' ' && raw[j] != '\t') ++j;
            toks.push_back(Token{raw.substr(i, j - i), static_cast<int>(i) + 1});
            i = j;
        }
        if (toks.empty()) continue;
        if (static_cast<int>(p.statements.size()) >= kMaxStatements)
            return Result<Program>::fail(Errc::Range, where(line, toks[0].column) + "more than " + std::to_string(kMaxStatements) +
                                                          " statements (the limit of a program)", toks[0].column);
        const OpInfo* op = nullptr;
        for (const OpInfo& o : kOps)
            if (toks[0].text == o.name) op = &o;
        if (!op)
            return Result<Program>::fail(Errc::Syntax, where(line, toks[0].column) + "unknown statement " + display_quoted(toks[0].text) +
                                                           "; known: " + known_statements(), toks[0].column);
        Statement st;
        st.op = op->op;
        st.line = line;
        st.column = toks[0].column;
        const int n = static_cast<int>(toks.size()) - 1;
        if (n < op->min_args || n > op->max_args || (op->op == Op::Scale && n == 2)) {
            const int col = n > op->max_args ? toks[op->max_args + 1].column : toks[0].column;
            const std::string want = op->op == Op::Draw ? "a part's name" : op->max_args == 0 ? "nothing after it"
                                     : op->op == Op::Scale ? "1 or 3 numbers" : std::to_string(op->min_args) + " numbers";
            return Result<Program>::fail(Errc::Syntax, where(line, col) + std::string(op->name) + " takes " + want + " (" + op->usage +
                                                           "), got " + std::to_string(n) + (n == 1 ? " item" : " items"), col);
        }
        if (op->op == Op::Draw) {
            const auto& parts = part_names();
            if (std::find(parts.begin(), parts.end(), toks[1].text) == parts.end())
                return Result<Program>::fail(Errc::NotFound, where(line, toks[1].column) + "unknown part " + display_quoted(toks[1].text) +
                                                                 "; parts: " + joined_names(parts), toks[1].column);
            st.part = toks[1].text;
        } else {
            for (int k = 1; k <= n; ++k) {
                auto a = parse_arg(toks[k], line);
                if (!a) return Result<Program>(a.err());
                st.args.push_back(*a);
            }
        }
        std::string t;
        for (const Token& tk : toks) t += (t.empty() ? "" : " ") + tk.text;
        st.text = t;
        p.statements.push_back(std::move(st));
    }
    return p;
}

std::string print(const Program& p) {
    std::string out;
    for (const Statement& s : p.statements) {
        std::string l = op_name(s.op);
        if (s.op == Op::Draw) l += " " + s.part;
        for (const Arg& a : s.args) l += " " + (a.param.empty() ? format_number(a.value) : (a.negate ? "-" : "") + a.param);
        out += l + "\n";
    }
    return out;
}

Result<Trace> run(const Program& p, const Params& params) {
    using R = Result<Trace>;
    Trace t;
    Mat4 cur(1.0);
    std::vector<Mat4> stack;
    for (const Statement& s : p.statements) {
        // a program built by hand (an edited flatten()) is checked as parse() would
        const OpInfo& oi = info(s.op);
        const int n = static_cast<int>(s.args.size());
        const bool bad_count = s.op == Op::Draw ? n != 0 : (n < oi.min_args || n > oi.max_args || (s.op == Op::Scale && n == 2));
        const auto& parts = part_names();
        if (bad_count || (s.op == Op::Draw && std::find(parts.begin(), parts.end(), s.part) == parts.end()))
            return R::fail(Errc::Invalid, where(s.line, s.column) + "a malformed " + std::string(oi.name) + " statement (" + oi.usage + ")",
                           s.column);
        std::vector<double> v;
        for (const Arg& a : s.args) {
            if (a.param.empty()) { v.push_back(a.value); continue; }
            const auto it = params.find(a.param);
            if (it == params.end()) {
                std::vector<std::string> known;
                for (const auto& kv : params) known.push_back(kv.first);
                return R::fail(Errc::NotFound, where(s.line, a.column) + "no value for the joint parameter " + display_quoted(a.param) +
                                                   (known.empty() ? "" : "; known: " + joined_names(known)), a.column);
            }
            if (!std::isfinite(it->second))
                return R::fail(Errc::Invalid, where(s.line, a.column) + "the joint parameter " + display_quoted(a.param) +
                                                  " is not a finite number", a.column);
            v.push_back(a.negate ? -it->second : it->second);
        }
        switch (s.op) {
            case Op::Push:
                if (static_cast<int>(stack.size()) >= kMaxStackDepth)
                    return R::fail(Errc::Range, where(s.line, s.column) + "push beyond the stack's limit of " +
                                                    std::to_string(kMaxStackDepth) + " matrices", s.column);
                stack.push_back(cur);
                break;
            case Op::Pop:
                if (stack.empty())
                    return R::fail(Errc::Invalid, where(s.line, s.column) + "pop with an empty stack: every pop needs a push before it", s.column);
                cur = stack.back();
                stack.pop_back();
                break;
            case Op::Translate: cur = cur * translate3(v[0], v[1], v[2]); break;
            case Op::Rotate: {
                auto k = unit_axis(Vec3(v[1], v[2], v[3]));
                if (!k) return R::fail(Errc::Invalid, where(s.line, s.args[1].column) + k.error(), s.args[1].column);
                cur = cur * rotate_axis(Angle::deg(v[0]), *k);
                break;
            }
            case Op::RotX: cur = cur * rotate_x(Angle::deg(v[0])); break;
            case Op::RotY: cur = cur * rotate_y(Angle::deg(v[0])); break;
            case Op::RotZ: cur = cur * rotate_z(Angle::deg(v[0])); break;
            case Op::Scale: cur = cur * (v.size() == 1 ? scale3(v[0]) : scale3(v[0], v[1], v[2])); break;
            case Op::Load: {
                std::array<double, 12> r{};
                std::copy(v.begin(), v.end(), r.begin());
                cur = affine3(r);
                break;
            }
            case Op::Draw: t.draws.push_back(Draw{s.part, cur, s.line}); break;
        }
        if (!all_finite(cur))
            return R::fail(Errc::Range, where(s.line, s.column) + "the current matrix is beyond double precision after " +
                                            op_name(s.op) + " (scale less)", s.column);
        t.steps.push_back(Step{s.line, s.text, cur, stack});
    }
    return t;
}

Result<Program> flatten(const Trace& t) {
    if (2 * t.draws.size() > static_cast<size_t>(kMaxStatements))
        return Result<Program>::fail(Errc::Budget, "the flattened program would have " + std::to_string(2 * t.draws.size()) +
                                                       " statements, more than the limit of " + std::to_string(kMaxStatements));
    Program p;
    int line = 1;
    for (const Draw& d : t.draws) {
        Statement load;
        load.op = Op::Load;
        load.line = line++;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
                Arg a;
                a.value = no_negative_zero(at(d.matrix, r, c));
                load.args.push_back(a);
            }
        Statement draw;
        draw.op = Op::Draw;
        draw.part = d.part;
        draw.line = line++;
        p.statements.push_back(load);
        p.statements.push_back(draw);
    }
    // the text of each statement, as print() writes it (and the columns of the numbers in it)
    for (Statement& s : p.statements) {
        Program one;
        one.statements.push_back(s);
        std::string l = print(one);
        l.pop_back();
        s.text = l;
        int col = static_cast<int>(op_name(s.op).size()) + 2;
        for (Arg& a : s.args) {
            a.column = col;
            col += static_cast<int>(format_number(a.value).size()) + 1;
        }
    }
    return p;
}

std::string skeleton_program() {
    return R"(# CS184 lecture 4, "Skeleton - Hierarchical Representation", in 3D (y up, facing +z).
# Each part is drawn in the frame of its parent: a joint is a translation to where it sits
# on the parent, then its rotation; push/pop keep the parent's frame for the next child.
translate 0 10 0
draw torso
push                      # head
  translate 0 5 0
  roty head
  draw head
pop
push                      # right arm (the figure's right, -x)
  translate -2 3 0
  rotz shoulder_r
  draw upper_arm
  push
    translate 0 -3 0
    rotz elbow_r
    draw lower_arm
    push
      translate 0 -3 0
      rotz wrist_r
      draw hand
    pop
  pop
pop
push                      # left arm (+x)
  translate 2 3 0
  rotz shoulder_l
  draw upper_arm
  push
    translate 0 -3 0
    rotz elbow_l
    draw lower_arm
    push
      translate 0 -3 0
      rotz wrist_l
      draw hand
    pop
  pop
pop
push                      # right leg
  translate -1 -4 0
  rotx hip_r
  draw upper_leg
  push
    translate 0 -4 0
    rotx knee_r
    draw lower_leg
    push
      translate 0 -4 0
      rotx ankle_r
      draw foot
    pop
  pop
pop
push                      # left leg
  translate 1 -4 0
  rotx hip_l
  draw upper_leg
  push
    translate 0 -4 0
    rotx knee_l
    draw lower_leg
    push
      translate 0 -4 0
      rotx ankle_l
      draw foot
    pop
  pop
pop
)";
}

Params skeleton_params() {
    Params p;
    for (const char* j : {"head", "shoulder_l", "elbow_l", "wrist_l", "shoulder_r", "elbow_r", "wrist_r", "hip_l", "knee_l",
                          "ankle_l", "hip_r", "knee_r", "ankle_r"})
        p[j] = 0;
    return p;
}

std::string rpi_program() {
    return R"(# RPI's scene graph: Transform { Translate 1 0.5 0  Scale 2 2 2  Sphere }
translate 1 0.5 0
scale 2 2 2
draw sphere
)";
}

nlohmann::json hierarchy_json(const Trace& t) {
    using nlohmann::json;
    json steps = json::array();
    for (const Step& s : t.steps) {
        json st = json::array();
        for (const Mat4& m : s.stack) st.push_back(matrix_rows_json(m));
        steps.push_back({{"line", s.line}, {"statement", s.text}, {"matrix", matrix_rows_json(s.current)}, {"depth", s.depth()}, {"stack", st}});
    }
    json draws = json::array();
    for (const Draw& d : t.draws) draws.push_back({{"part", d.part}, {"matrix", matrix_rows_json(d.matrix)}, {"line", d.line}});
    return json{{"steps", steps}, {"draws", draws}};
}

}  // namespace tl::hierarchy
