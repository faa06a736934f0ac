// expr.cpp — the transform expression language: lexer, parser (to a small syntax tree), evaluator,
// canonical printer, and the number formatter. See expr.hpp for the grammar and the README for the names.
//
// Section index
//   1. Numbers as text (locale-independent parse, shortest round-trip format)
//   2. Lexer (tokens with 1-based columns counted in characters, not bytes)
//   3. Syntax tree
//   4. Parser (numbers, then transforms) with column-precise error messages
//   5. Evaluator (numbers, transforms) — never NaN or Inf: errors instead
//   6. Printer (canonical spelling; parse(print(x)) gives the same tree)
//   7. Public API
#include "expr.hpp"
#include "numbers.hpp"

#include "rotation/euler.hpp"
#include "rotation/expmap.hpp"
#include "rotation/quaternion.hpp"
#include "viewing/viewing.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace tl {

namespace {


// ---- 1. Numbers as text ----------------------------------------------------------------------------

// Parses a decimal literal that the lexer has already validated ([0-9]*.?[0-9]*([eE][+-]?[0-9]+)?).
// strtod honours the C locale's decimal point; if a non-C locale is active, swap '.' for its point.
double parse_decimal(const std::string& s) {
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() + s.size()) return v;
    std::string t = s;
    const char* dp = std::localeconv()->decimal_point;
    auto pos = t.find('.');
    if (pos != std::string::npos && dp && *dp) t.replace(pos, 1, dp);
    return std::strtod(t.c_str(), nullptr);
}

}  // namespace

// %.*g with '.' whatever the locale, exponent as e5 / e-5 (declared in expr.hpp).
std::string g_format(double v, int prec) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    std::string s(buf);
    for (char& c : s)
        if (c == ',') c = '.';
    auto e = s.find('e');
    if (e != std::string::npos) {
        std::string mant = s.substr(0, e), ex = s.substr(e + 1);
        bool neg = !ex.empty() && ex[0] == '-';
        if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) ex = ex.substr(1);
        while (ex.size() > 1 && ex[0] == '0') ex = ex.substr(1);
        s = mant + "e" + (neg ? "-" : "") + ex;
    }
    return s;
}

namespace {

// ---- 2. Lexer --------------------------------------------------------------------------------------
enum class Tok { Num, Ident, Op, End };

struct Token {
    Tok type = Tok::End;
    std::string text;      // as written (for messages)
    std::string name;      // identifiers: canonical name ("pi" for π, "deg" for °)
    char op = 0;           // operators: one of ( ) [ ] , ; * / + - ^
    double value = 0;      // numbers
    int col = 1;           // 1-based column of the first character
    int width = 1;         // length in characters
    bool space_before = false, space_after = false;
};

struct LexResult { std::vector<Token> tokens; std::string error; int error_col = -1; };

// Length in bytes of the UTF-8 sequence starting with byte c (1 for ASCII or stray bytes).
int utf8_len(unsigned char c) {
    if (c >= 0xF0 && c < 0xF8) return 4;
    if (c >= 0xE0) return 3;
    if (c >= 0xC0) return 2;
    return 1;
}

LexResult lex(const std::string& s) {
    LexResult r;
    size_t i = 0;
    int col = 1;
    bool space = false;
    auto push = [&](Token t) { t.space_before = space; space = false; r.tokens.push_back(std::move(t)); };
    while (i < s.size()) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') { ++i; ++col; space = true; continue; }
        Token t;
        t.col = col;
        if (std::isdigit(c) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            size_t j = i;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
            if (j < s.size() && s[j] == '.') {
                ++j;
                while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
            }
            if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
                size_t k = j + 1;
                if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
                if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
                    while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
                    j = k;
                }
            }
            t.type = Tok::Num;
            t.text = s.substr(i, j - i);
            t.width = static_cast<int>(j - i);
            t.value = parse_decimal(t.text);
            if (!std::isfinite(t.value)) {
                r.error = "column " + std::to_string(col) + ": the number " + t.text + " is too large";
                r.error_col = col;
                return r;
            }
            col += static_cast<int>(j - i);
            i = j;
            push(t);
            continue;
        }
        if (std::isalpha(c) || c == '_') {
            size_t j = i;
            while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
            t.type = Tok::Ident;
            t.text = t.name = s.substr(i, j - i);
            t.width = static_cast<int>(j - i);
            col += static_cast<int>(j - i);
            i = j;
            push(t);
            continue;
        }
        if (std::strchr("()[],;*/+-^", c) && c != 0) {
            t.type = Tok::Op;
            t.op = static_cast<char>(c);
            t.text = std::string(1, static_cast<char>(c));
            ++i;
            ++col;
            push(t);
            continue;
        }
        // A few characters that arrive by copy-paste from slides: − · × π °
        const int n = utf8_len(c);
        const std::string ch = s.substr(i, static_cast<size_t>(n));
        t.text = ch;
        if (ch == "\xE2\x88\x92") { t.type = Tok::Op; t.op = '-'; }
        else if (ch == "\xC2\xB7" || ch == "\xC3\x97" || ch == "\xE2\x8B\x85") { t.type = Tok::Op; t.op = '*'; }
        else if (ch == "\xCF\x80") { t.type = Tok::Ident; t.name = "pi"; }
        else if (ch == "\xC2\xB0") { t.type = Tok::Ident; t.name = "deg"; }
        else if (ch == "\xC2\xA0") { i += static_cast<size_t>(n); ++col; space = true; continue; }  // no-break space
        else {
            r.error = "column " + std::to_string(col) + ": unexpected character '" + ch + "'";
            r.error_col = col;
            return r;
        }
        i += static_cast<size_t>(n);
        ++col;
        push(t);
    }
    // space_after flags, then the End token
    for (size_t k = 0; k + 1 < r.tokens.size(); ++k) r.tokens[k].space_after = r.tokens[k + 1].space_before;
    if (!r.tokens.empty()) r.tokens.back().space_after = true;
    Token end;
    end.type = Tok::End;
    end.col = col;
    end.space_before = true;
    r.tokens.push_back(end);
    return r;
}

// ---- 3. Syntax tree (the types are public: expr.hpp) -------------------------------------------
// `out` becomes the binary node (out op rhs), placed at the operator's column `col`.
void make_binary(NumExpr& out, NumExpr::Op op, int col, NumExpr rhs) {
    NumExpr n;
    n.op = op;
    n.col = col;
    n.kids.push_back(std::move(out));
    n.kids.push_back(std::move(rhs));
    out = std::move(n);
}

// The transform names: accepted argument counts, the dimension of each count (0: either, 2, 3), how to
// write them, and which arguments are angles (a 'rad' suffix is allowed there).
struct NameInfo {
    const char* name;
    std::vector<int> counts;
    std::vector<int> dims;
    const char* forms;
    const char* meaning;
    std::vector<bool> angle;
};
const std::vector<NameInfo>& names() {
    static const std::vector<NameInfo> n = {
        {"T", {2, 3}, {2, 3}, "T(tx, ty) or T(x, y, z)", "translation", {false, false, false}},
        {"R", {1, 3, 4, 7}, {2, 2, 3, 3}, "R(deg), R(deg, cx, cy), R(deg, kx, ky, kz) or R(deg, kx, ky, kz, px, py, pz)",
         "rotation", {true}},
        {"S", {1, 2, 3, 4}, {0, 2, 3, 2}, "S(s), S(sx, sy), S(sx, sy, sz) or S(sx, sy, cx, cy)", "scale", {}},
        {"H", {2}, {2}, "H(shx, shy)", "shear", {}},
        {"Hx", {1}, {2}, "Hx(k)", "shear in x", {}},
        {"Hy", {1}, {2}, "Hy(k)", "shear in y", {}},
        {"Rex", {0}, {2}, "Rex", "reflection across the x axis", {}},
        {"Rey", {0}, {2}, "Rey", "reflection across the y axis", {}},
        {"Rl", {1}, {2}, "Rl(deg)", "reflection across the line at deg", {true}},
        {"M", {6, 9}, {2, 2}, "M(a, b, c, d, e, f) or M(a, b, c, d, e, f, g, h, i)", "matrix by rows", {}},
        {"I", {0}, {0}, "I", "identity", {}},
        {"Rx", {1}, {3}, "Rx(deg)", "rotation about the x axis (3D)", {true}},
        {"Ry", {1}, {3}, "Ry(deg)", "rotation about the y axis (3D)", {true}},
        {"Rz", {1}, {3}, "Rz(deg)", "rotation about the z axis (3D)", {true}},
        {"Q", {4}, {3}, "Q(w, x, y, z)", "rotation by a quaternion, scalar first (3D)", {}},
        {"Euler", {4}, {3}, "Euler(XYZ, a, b, c)", "rotation by Euler angles (3D)", {false, true, true, true}},
        {"Rv", {3}, {3}, "Rv(rx, ry, rz)", "rotation by a rotation vector in degrees (3D)", {true, true, true}},
        {"lookat", {9}, {3}, "lookat(ex, ey, ez, tx, ty, tz, ux, uy, uz)", "gluLookAt (3D)", {}},
        {"ortho", {6}, {3}, "ortho(l, r, b, t, n, f)", "glOrtho (3D)", {}},
        {"frustum", {6}, {3}, "frustum(l, r, b, t, n, f)", "glFrustum (3D)", {}},
        {"perspective", {4}, {3}, "perspective(fovy_deg, aspect, n, f)", "gluPerspective (3D)", {true}},
        {"Po", {0}, {3}, "Po", "orthographic onto z = 0 (3D)", {}},
        {"P", {1}, {3}, "P(d)", "perspective onto z = d (3D)", {}},
        {"Pa", {1}, {3}, "Pa(d)", "perspective, eye at (0, 0, -d) (3D)", {}},
    };
    return n;
}
const NameInfo* find_name(const std::string& s) {
    for (const auto& n : names())
        if (s == n.name) return &n;
    return nullptr;
}
// The dimension (0 either, 2, 3) of a call of `info` with `count` arguments (a count it accepts).
int name_dim(const NameInfo& info, size_t count) {
    for (size_t k = 0; k < info.counts.size(); ++k)
        if (static_cast<size_t>(info.counts[k]) == count) return info.dims[k];
    return 0;
}
const char* kKnownTransforms = "T, R, S, H, Hx, Hy, Rex, Rey, Rl, M, I (2D); T, S, Rx, Ry, Rz, R, Q, Euler, Rv, lookat, "
                               "ortho, frustum, perspective, Po, P, Pa (3D); inv(...), [a b c; d e f; g h i], [4x4]";
const char* kKnownNumbers = "pi, sqrt, sin, cos, tan, asin, acos, atan, atan2, abs (angles in degrees; write 'rad' after radians, e.g. pi/4 rad)";

int fn_arity(const std::string& f) {
    if (f == "sqrt" || f == "sin" || f == "cos" || f == "tan" || f == "asin" || f == "acos" || f == "atan" || f == "abs") return 1;
    if (f == "atan2") return 2;
    return -1;
}
bool fn_takes_angle(const std::string& f) { return f == "sin" || f == "cos" || f == "tan"; }

// A hint for a name that is not known: a different case, or a long spelling.
std::string suggestion(const std::string& s) {
    std::string low;
    for (char c : s) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    struct Alias { const char* word; const char* name; };
    static const Alias aliases[] = {{"rotate", "R"}, {"rot", "R"}, {"rotation", "R"}, {"translate", "T"},
                                    {"trans", "T"}, {"translation", "T"}, {"scale", "S"}, {"scaling", "S"},
                                    {"shear", "H"}, {"identity", "I"}, {"inverse", "inv"}, {"invert", "inv"},
                                    {"matrix", "M"}, {"reflect", "Rex, Rey or Rl"},
                                    {"quaternion", "Q"}, {"quat", "Q"}, {"euler", "Euler"}};
    for (const auto& a : aliases)
        if (low == a.word) return std::string("; did you mean ") + a.name + "?";
    for (const auto& n : names()) {
        std::string ln;
        for (const char* p = n.name; *p; ++p) ln += static_cast<char>(std::tolower(static_cast<unsigned char>(*p)));
        if (ln == low && s != n.name) return std::string("; did you mean ") + n.name + "? (names are case-sensitive)";
    }
    if (s == "Inv" || s == "INV") return "; did you mean inv? (names are case-sensitive)";
    return "";
}

// ---- 4. Parser -------------------------------------------------------------------------------------
class Parser {
public:
    Parser(std::vector<Token> toks, const ParseOptions& opt) : t_(std::move(toks)), opt_(opt) {}

    std::string error;
    int error_col = -1;
    Errc error_code = Errc::Syntax;

    bool failed() const { return !error.empty(); }

    bool at_end() const { return cur().type == Tok::End; }
    const Token& cur() const { return t_[pos_]; }

    // Records the first error only.
    bool fail(int col, const std::string& msg) {
        if (error.empty()) {
            error = "column " + std::to_string(col) + ": " + msg;
            error_col = col;
        }
        return false;
    }

    static std::string too_nested() {
        return "nested too deeply (more than " + std::to_string(kMaxExprNesting) + " levels)";
    }

    // Counts one more tree node (at column `col`); past kMaxExprNodes the parse stops with the error, so
    // no tree larger than that is ever built.
    bool node(int col) { return ++nodes_ <= kMaxExprNodes || too_many(col); }
    [[gnu::noinline]] bool too_many(int col) {   // out of line: node() is inlined at every node the parser makes
        if (error.empty()) error_code = Errc::Range;
        return fail(col, "the expression is too large: more than " + std::to_string(kMaxExprNodes) +
                             " parts (numbers, operators, functions, transforms); write it shorter");
    }

    std::string describe(const Token& t) const {
        if (t.type == Tok::End) return "the end of the text";
        if (t.type == Tok::Num) return "the number " + t.text;
        return "'" + t.text + "'";
    }

    // ---- numbers ----
    // numexpr := sum [unit]; `angle`: a 'rad' suffix is allowed; `matrix`: whitespace separates entries.
    bool numexpr(NumExpr& out, bool angle, bool matrix, const std::string& where) {
        if (!sum(out, angle, matrix, where)) return false;
        const Token& u = cur();
        if (u.type == Tok::Ident && (u.name == "rad" || u.name == "deg")) {
            if (u.name == "rad" && !angle)
                return fail(u.col, "'rad' only goes after an angle (the angle of R or Rl, or inside sin, cos, tan)" + where);
            if (!node(u.col)) return false;
            NumExpr n;
            n.op = u.name == "rad" ? NumExpr::Rad : NumExpr::Deg;
            n.col = u.col;
            n.kids.push_back(std::move(out));
            out = std::move(n);
            ++pos_;
        }
        return true;
    }

    bool sum(NumExpr& out, bool angle, bool matrix, const std::string& where) {
        if (!term(out, angle, where)) return false;
        for (;;) {
            const Token& o = cur();
            if (o.type != Tok::Op || (o.op != '+' && o.op != '-')) return true;
            if (matrix && o.space_before && !o.space_after) return true;  // "[1 -2]": a new entry
            if (!node(o.col)) return false;
            ++pos_;
            NumExpr rhs;
            if (!term(rhs, angle, where)) return false;
            make_binary(out, o.op == '+' ? NumExpr::Add : NumExpr::Sub, o.col, std::move(rhs));
        }
    }

    bool term(NumExpr& out, bool angle, const std::string& where) {
        if (!unary(out, angle, where)) return false;
        for (;;) {
            const Token& o = cur();
            if (o.type != Tok::Op || (o.op != '*' && o.op != '/')) return true;
            if (!node(o.col)) return false;
            ++pos_;
            NumExpr rhs;
            if (!unary(rhs, angle, where)) return false;
            make_binary(out, o.op == '*' ? NumExpr::Mul : NumExpr::Div, o.col, std::move(rhs));
        }
    }

    bool unary(NumExpr& out, bool angle, const std::string& where) {
        const Token& o = cur();
        if (o.type == Tok::Op && (o.op == '-' || o.op == '+')) {
            if (++depth_ > kMaxExprNesting) return fail(o.col, too_nested());
            ++pos_;
            NumExpr inner;
            bool ok = unary(inner, angle, where);
            --depth_;
            if (!ok) return false;
            if (o.op == '+') { out = std::move(inner); return true; }
            if (!node(o.col)) return false;
            NumExpr n;
            n.op = NumExpr::Neg;
            n.col = o.col;
            n.kids.push_back(std::move(inner));
            out = std::move(n);
            return true;
        }
        return power(out, angle, where);
    }

    bool power(NumExpr& out, bool angle, const std::string& where) {
        if (!atom(out, angle, where)) return false;
        const Token& o = cur();
        if (o.type == Tok::Op && o.op == '^') {
            if (++depth_ > kMaxExprNesting) return fail(o.col, too_nested());
            if (!node(o.col)) return false;
            ++pos_;
            NumExpr rhs;
            bool ok = unary(rhs, angle, where);
            --depth_;
            if (!ok) return false;
            make_binary(out, NumExpr::Pow, o.col, std::move(rhs));
        }
        return true;
    }

    bool atom(NumExpr& out, bool angle, const std::string& where) {
        const Token& t = cur();
        if (t.type == Tok::Num) {
            if (!node(t.col)) return false;
            out = NumExpr{};
            out.op = NumExpr::Lit;
            out.value = t.value;
            out.col = t.col;
            ++pos_;
            return true;
        }
        if (t.type == Tok::Op && t.op == '(') return parenthesized(t, [&] { return numexpr(out, angle, false, where); });
        if (t.type == Tok::Ident) {
            if (t.name == "pi") {
                if (!node(t.col)) return false;
                out = NumExpr{};
                out.op = NumExpr::Pi;
                out.col = t.col;
                ++pos_;
                return true;
            }
            if (t.name == "rad" || t.name == "deg")
                return fail(t.col, "'" + t.text + "' must follow a number, as in pi/4 rad" + where);
            if (is_param(t.name)) {
                if (!node(t.col)) return false;
                out = NumExpr{};
                out.op = NumExpr::Param;
                out.fn = t.name;
                out.col = t.col;
                ++pos_;
                return true;
            }
            const int ar = fn_arity(t.name);
            if (ar < 0) {
                if (find_name(t.name) || t.name == "inv")
                    return fail(t.col, "expected a number" + where + ", but '" + t.text + "' is a transform");
                return fail(t.col, "unknown name '" + t.text + "' in a number; known: " + kKnownNumbers);
            }
            ++pos_;
            if (!(cur().type == Tok::Op && cur().op == '('))
                return fail(cur().col, "expected '(' after " + t.name + ", as in " + t.name + (ar == 2 ? "(y, x)" : "(x)"));
            if (++depth_ > kMaxExprNesting) return fail(cur().col, too_nested());
            if (!node(t.col)) return false;
            ++pos_;
            out = NumExpr{};
            out.op = NumExpr::Call;
            out.fn = t.name;
            out.col = t.col;
            const std::string w2 = " in the argument of " + t.name + (ar == 2 ? "(y, x)" : "(x)");
            for (int k = 0; k < ar; ++k) {
                NumExpr a;
                if (!numexpr(a, fn_takes_angle(t.name), false, w2)) return false;
                out.kids.push_back(std::move(a));
                const bool last = k + 1 == ar;
                const Token& sep = cur();
                if (sep.type == Tok::Op && sep.op == (last ? ')' : ',')) { ++pos_; continue; }
                if (last && sep.type == Tok::Op && sep.op == ',')
                    return fail(sep.col, t.name + " takes " + std::to_string(ar) + (ar == 1 ? " argument" : " arguments") +
                                             ": " + t.name + (ar == 2 ? "(y, x)" : "(x)"));
                return fail(sep.col, std::string("expected ") + (last ? "')'" : "','") + w2 + ", found " + describe(sep) +
                                         implicit_hint(sep));
            }
            --depth_;
            return true;
        }
        if (t.type == Tok::End) return fail(t.col, "expected a number" + where + ", but the text ended");
        return fail(t.col, "expected a number" + where + ", found " + describe(t));
    }

    // "2pi" and "2 sqrt(2)": say how to multiply.
    std::string implicit_hint(const Token& t) const {
        if (t.type == Tok::Num || t.type == Tok::Ident || (t.type == Tok::Op && t.op == '('))
            return " (to multiply, write '*', as in 2*pi)";
        return "";
    }

    // ---- transforms ----
    bool starts_factor(const Token& t) const {
        return t.type == Tok::Ident || (t.type == Tok::Op && (t.op == '(' || t.op == '['));
    }

    bool product(Expr& out) { return spanned(out, [&] { return product_inner(out); }); }
    bool product_inner(Expr& out) {
        Expr first;
        if (!postfix(first)) return false;
        std::vector<Expr> kids;
        kids.push_back(std::move(first));
        for (;;) {
            const Token& t = cur();
            if (t.type == Tok::Op && t.op == '*') {
                ++pos_;
                if (!starts_factor(cur()))
                    return fail(cur().col, "expected a transform after '*', found " + describe(cur()));
            } else if (!starts_factor(t)) {
                break;
            }
            Expr n;
            if (!postfix(n)) return false;
            kids.push_back(std::move(n));
        }
        if (kids.size() == 1) { out = std::move(kids[0]); return true; }
        if (!node(kids[0].col)) return false;
        out = Expr{};
        out.kind = Expr::Product;
        out.col = kids[0].col;
        out.kids = std::move(kids);
        return true;
    }

    bool postfix(Expr& out) { return spanned(out, [&] { return postfix_inner(out); }); }
    bool postfix_inner(Expr& out) {
        if (!factor(out)) return false;
        const Token& c = cur();
        if (!(c.type == Tok::Op && c.op == '^')) return true;
        ++pos_;
        bool neg = false;
        if (cur().type == Tok::Op && (cur().op == '-' || cur().op == '+')) { neg = cur().op == '-'; ++pos_; }
        const Token& n = cur();
        if (n.type != Tok::Num || n.value != std::floor(n.value) || n.value > 1e6)
            return fail(n.col, "a transform can only be raised to a whole power up to 1000000, as in R(30)^3 or T(1, 2)^-1; found " +
                                   describe(n));
        if (!node(c.col)) return false;
        Expr p;
        p.kind = Expr::Power;
        p.col = c.col;
        p.power = static_cast<long>(n.value) * (neg ? -1 : 1);
        p.kids.push_back(std::move(out));
        out = std::move(p);
        ++pos_;
        if (cur().type == Tok::Op && cur().op == '^')
            return fail(cur().col, "a power of a power needs parentheses, as in (R(30)^2)^3");
        return true;
    }

    bool factor(Expr& out) { return spanned(out, [&] { return factor_inner(out); }); }
    bool factor_inner(Expr& out) {
        const Token& t = cur();
        if (t.type == Tok::Op && t.op == '(') return parenthesized(t, [&] { return product(out); });
        if (t.type == Tok::Op && t.op == '[') return matrix(out);
        if (t.type == Tok::Ident) {
            if (t.name == "inv") {
                ++pos_;
                if (!(cur().type == Tok::Op && cur().op == '('))
                    return fail(cur().col, "expected '(' after inv, as in inv(T(3, 1))");
                if (++depth_ > kMaxExprNesting) return fail(cur().col, too_nested());
                const int open = cur().col;
                ++pos_;
                Expr inner;
                bool ok = product(inner);
                --depth_;
                if (!ok) return false;
                if (!(cur().type == Tok::Op && cur().op == ')'))
                    return fail(cur().col, "expected ')' to close inv( at column " + std::to_string(open) + ", found " +
                                               describe(cur()));
                ++pos_;
                if (!node(t.col)) return false;
                out = Expr{};
                out.kind = Expr::Inv;
                out.col = t.col;
                out.kids.push_back(std::move(inner));
                return true;
            }
            const NameInfo* info = find_name(t.name);
            if (!info) {
                if (is_param(t.name))
                    return fail(t.col, "expected a transform, but '" + t.text + "' is a parameter (a number); numbers go "
                                       "inside the parentheses, as in S(" + t.text + ")");
                if (t.name == "pi" || fn_arity(t.name) >= 0)
                    return fail(t.col, "expected a transform, but '" + t.text + "' is a number; numbers go inside the "
                                       "parentheses, as in R(" + t.text + (t.name == "pi" ? "/4 rad)" : "(...))"));
                return fail(t.col, "unknown transform '" + t.text + "'; known: " + kKnownTransforms + suggestion(t.name));
            }
            if (!node(t.col)) return false;
            ++pos_;
            out = Expr{};
            out.kind = Expr::Call;
            out.name = info->name;
            out.col = t.col;
            bool has_parens = cur().type == Tok::Op && cur().op == '(';
            if (has_parens && info->counts[0] == 0) {
                // Rx, Ry, I: "Rx()" is the empty argument list, "Rx (R(30))" a product, "Rx(1)" an arity error.
                const Token& next = t_[pos_ + 1];
                const bool empty_list = next.type == Tok::Op && next.op == ')';
                const bool number_next = next.type == Tok::Num || (next.type == Tok::Op && (next.op == '-' || next.op == '+')) ||
                                         (next.type == Tok::Ident && (next.name == "pi" || fn_arity(next.name) >= 0));
                has_parens = empty_list || (number_next && !cur().space_before);
            }
            if (!has_parens) {
                if (info->counts[0] == 0) return true;  // Rex, Rey, I
                if (out.name == "Rx" || out.name == "Ry")  // the 2D reflections' names before 3D
                    return fail(cur().col, std::string("expected '(' after ") + info->name + ": write " + info->forms +
                                               " (the 3D rotation); the reflection across the " +
                                               (out.name == "Rx" ? "x axis is Rex" : "y axis is Rey"));
                return fail(cur().col, std::string("expected '(' after ") + info->name + ": write " + info->forms);
            }
            const int open = cur().col;
            ++pos_;
            const std::string where = std::string(" in the arguments of ") + info->forms;
            if (out.name == "Euler" && !euler_order(out)) return false;
            if (cur().type == Tok::Op && cur().op == ')') {
                ++pos_;
            } else {
                for (;;) {
                    const size_t k = out.args.size() + (out.name == "Euler" ? 1 : 0);
                    const bool angle = k < info->angle.size() && info->angle[k];
                    NumExpr a;
                    if (!numexpr(a, angle, false, where)) return false;
                    out.args.push_back(std::move(a));
                    const Token& sep = cur();
                    if (sep.type == Tok::Op && sep.op == ',') { ++pos_; continue; }
                    if (sep.type == Tok::Op && sep.op == ')') { ++pos_; break; }
                    return fail(sep.col, "expected ',' or ')'" + where + ", found " + describe(sep) + implicit_hint(sep));
                }
            }
            const int n = static_cast<int>(out.args.size()) + (out.name == "Euler" ? 1 : 0);
            bool okc = false;
            for (int c : info->counts) okc = okc || c == n;
            if (!okc)
                return fail(t.col, std::string(info->name) + " (" + info->meaning + ") takes " + arity_text(*info) +
                                       ": write " + info->forms + "; got " + std::to_string(n) +
                                       (n == 1 ? " argument" : " arguments"));
            (void)open;
            return true;
        }
        if (t.type == Tok::End)
            return fail(t.col, pos_ == 0 ? "empty expression: expected a transform such as T(3, 1), R(45) or S(2)"
                                         : "expected a transform, but the text ended");
        if (t.type == Tok::Num)
            return fail(t.col, "expected a transform (" + std::string(kKnownTransforms) + "), found " + describe(t) +
                                   "; numbers go inside the parentheses, as in S(" + t.text + ")");
        return fail(t.col, "expected a transform (" + std::string(kKnownTransforms) + "), found " + describe(t));
    }

    // Euler's first argument: the axis order, a word of three letters (XYZ intrinsic, xyz extrinsic), then ','.
    bool euler_order(Expr& out) {
        const Token& o = cur();
        if (o.type != Tok::Ident)
            return fail(o.col, "expected the axis order first in Euler(XYZ, a, b, c) (upper case: intrinsic, lower case: "
                               "extrinsic), found " + describe(o));
        auto order = parse_euler_order(o.text);
        if (!order) return fail(o.col, order.error());
        out.tag = o.text;
        ++pos_;
        if (!(cur().type == Tok::Op && cur().op == ','))
            return fail(cur().col, "expected ',' after the order in Euler(" + o.text + ", a, b, c), found " + describe(cur()));
        ++pos_;
        return true;
    }

    static std::string arity_text(const NameInfo& info) {
        std::string s;
        for (size_t k = 0; k < info.counts.size(); ++k) {
            if (k) s += k + 1 == info.counts.size() ? " or " : ", ";
            s += std::to_string(info.counts[k]);
        }
        s += info.counts.size() == 1 && info.counts[0] == 1 ? " argument" : " arguments";
        if (info.counts.size() == 1 && info.counts[0] == 0) s = "no arguments";
        return s;
    }

    bool matrix(Expr& out) {
        const Token& open = cur();
        if (!node(open.col)) return false;
        ++pos_;
        out = Expr{};
        out.kind = Expr::Matrix;
        out.col = open.col;
        const std::string where = " in the matrix [a b c; d e f; g h i]";
        std::vector<int> row_len{0};
        int row_start_col = cur().col;
        for (;;) {
            NumExpr a;
            if (cur().type == Tok::Op && (cur().op == ']' || cur().op == ';') && row_len.back() == 0)
                return fail(cur().col, "expected a number" + where + ", found " + describe(cur()));
            if (!numexpr(a, false, true, where)) return false;
            out.args.push_back(std::move(a));
            ++row_len.back();
            const Token& sep = cur();
            if (sep.type == Tok::Op && sep.op == ',') { ++pos_; continue; }
            const bool starts_entry = sep.type == Tok::Num || sep.type == Tok::Ident ||
                                      (sep.type == Tok::Op && (sep.op == '(' || sep.op == '-' || sep.op == '+'));
            if (starts_entry && sep.space_before) continue;  // whitespace separates entries
            if (sep.type == Tok::Op && (sep.op == ';' || sep.op == ']')) {
                if (row_len.size() > 1 && row_len.back() != row_len[0])
                    return fail(row_start_col, "row " + std::to_string(row_len.size()) + " of the matrix has " +
                                                   std::to_string(row_len.back()) + " entries, but row 1 has " +
                                                   std::to_string(row_len[0]));
                ++pos_;
                if (sep.op == ']') break;
                row_len.push_back(0);
                row_start_col = cur().col;
                continue;
            }
            return fail(sep.col, "expected ',', ';' or ']'" + where + ", found " + describe(sep) + implicit_hint(sep));
        }
        out.rows = static_cast<int>(row_len.size());
        out.cols = row_len[0];
        const bool shape_ok = (out.rows == 3 && out.cols == 3) || (out.rows == 2 && (out.cols == 2 || out.cols == 3)) ||
                              (out.cols == 4 && (out.rows == 3 || out.rows == 4));
        if (!shape_ok)
            return fail(open.col, "a matrix must be 3x3 [a b c; d e f; g h i], 2x3 [a b c; d e f] (affine) or 2x2 [a b; c d] "
                                  "(linear) in 2D, 4x4 or 3x4 (affine) in 3D, rows separated by ';'; this one is " +
                                  std::to_string(out.rows) + "x" + std::to_string(out.cols));
        return true;
    }

    // "(" inner ")" where `open` is the '(' token: nesting counted, the ')' required. A bracket that opens
    // with a sign, "(-", is one level with its sign (which counts itself): so the printer's a - (-(-x)) for
    // a---x stays within the limit the input met (fuzz.expr_fuzz found 99 signs printed as 101 levels).
    template <class F>
    bool parenthesized(const Token& open, F&& inner) {
        const Token& next = t_[pos_ + 1];
        const int level = (next.type == Tok::Op && (next.op == '-' || next.op == '+')) ? 0 : 1;
        depth_ += level;
        if (depth_ > kMaxExprNesting) return fail(open.col, too_nested());
        ++pos_;
        const bool ok = inner();
        depth_ -= level;
        if (!ok) return false;
        if (!(cur().type == Tok::Op && cur().op == ')'))
            return fail(cur().col, "expected ')' to close the '(' at column " + std::to_string(open.col) + ", found " +
                                       describe(cur()));
        ++pos_;
        return true;
    }
    // Parses with `inner` and records the source span of what it read.
    template <class F>
    bool spanned(Expr& out, F&& inner) {
        const int begin = cur().col;
        if (!inner()) return false;
        out.span = {begin, end_col()};
        return true;
    }
    // The column just after the last token consumed (the end of a node's span).
    int end_col() const { return pos_ == 0 ? 1 : t_[pos_ - 1].col + t_[pos_ - 1].width; }
    bool is_param(const std::string& name) const {
        return std::find(opt_.params.begin(), opt_.params.end(), name) != opt_.params.end();
    }

private:
    std::vector<Token> t_;
    const ParseOptions& opt_;
    size_t pos_ = 0;
    int depth_ = 0;
    int nodes_ = 0;
};

// ---- 5. Evaluator ----------------------------------------------------------------------------------
// The evaluation context: where the first error goes, and the parameters' values.
struct EvalError {
    std::string msg;
    int col = -1;
    Errc code = Errc::Domain;
    const Params* values = nullptr;
};

std::string colmsg(int col, const std::string& m) { return "column " + std::to_string(col) + ": " + m; }

std::string num_text(double v) {
    std::string s = g_format(v + 0.0, 6);
    return s == "-0" ? "0" : s;
}

// Integer power by repeated squaring (only multiplications: same bits natively and in wasm).
double ipow(double b, long n) {
    bool inv = n < 0;
    unsigned long e = static_cast<unsigned long>(inv ? -n : n);
    double r = 1;
    while (e) {
        if (e & 1) r *= b;
        b *= b;
        e >>= 1;
    }
    return inv ? 1.0 / r : r;
}

bool eval_num(const NumExpr& n, double& out, EvalError& err) {
    auto bad = [&](int col, const std::string& m) { err.msg = colmsg(col, m); err.col = col; return false; };
    std::vector<double> k(n.kids.size());
    for (size_t i = 0; i < n.kids.size(); ++i)
        if (!eval_num(n.kids[i], k[i], err)) return false;
    double v = 0;
    switch (n.op) {
        case NumExpr::Lit: v = n.value; break;
        case NumExpr::Pi: v = kPi; break;
        case NumExpr::Param: {
            auto it = err.values ? err.values->find(n.fn) : Params::const_iterator{};
            if (!err.values || it == err.values->end()) {
                err.code = Errc::NotFound;
                return bad(n.col, "the parameter '" + n.fn + "' has no value");
            }
            v = it->second;
            break;
        }
        case NumExpr::Neg: v = -k[0]; break;
        case NumExpr::Add: v = k[0] + k[1]; break;
        case NumExpr::Sub: v = k[0] - k[1]; break;
        case NumExpr::Mul: v = k[0] * k[1]; break;
        case NumExpr::Div:
            if (k[1] == 0) return bad(n.col, "division by zero");
            v = k[0] / k[1];
            break;
        case NumExpr::Pow: {
            const double b = k[0], e = k[1];
            if (b == 0 && e < 0) return bad(n.col, "0 to a negative power (that is a division by zero)");
            if (e == std::floor(e) && std::fabs(e) <= 1024) v = ipow(b, static_cast<long>(e));
            else if (b < 0) return bad(n.col, "a negative number (" + num_text(b) + ") to a fractional power is not a real number");
            else v = std::pow(b, e);
            break;
        }
        case NumExpr::Rad: v = k[0] * (180.0 / kPi); break;
        case NumExpr::Deg: v = k[0]; break;
        case NumExpr::Call: {
            const std::string& f = n.fn;
            const double x = k[0];
            if (f == "sqrt") {
                if (x < 0) return bad(n.col, "sqrt of a negative number (" + num_text(x) + ")");
                v = std::sqrt(x);
            } else if (f == "sin") v = sin_deg(x);
            else if (f == "cos") v = cos_deg(x);
            else if (f == "tan") {
                const double c = cos_deg(x);
                if (std::fabs(c) < 1e-15) return bad(n.col, "tan(" + num_text(x) + ") is undefined (cos = 0 there)");
                v = sin_deg(x) / c;
            } else if (f == "asin" || f == "acos") {
                if (x < -1 || x > 1) return bad(n.col, f + " needs a value between -1 and 1, got " + num_text(x));
                v = (f == "asin" ? std::asin(x) : std::acos(x)) * (180.0 / kPi);
            } else if (f == "atan") v = std::atan(x) * (180.0 / kPi);
            else if (f == "atan2") {
                if (k[0] == 0 && k[1] == 0) return bad(n.col, "atan2(0, 0) has no angle");
                v = std::atan2(k[0], k[1]) * (180.0 / kPi);
            } else if (f == "abs") v = std::fabs(x);
            break;
        }
    }
    if (!std::isfinite(v)) return bad(n.col, "the number is too large (overflow)");
    out = v;
    return true;
}

template <class M>
bool finite_or(const M& m, int col, EvalError& err) {
    if (all_finite(m)) return true;
    err.msg = colmsg(col, "the result is too large for double precision (overflow)");
    err.col = col;
    return false;
}

// The arguments of a call or the entries of a matrix, evaluated.
bool eval_args(const Expr& n, std::vector<double>& a, EvalError& err) {
    a.assign(n.args.size(), 0.0);
    for (size_t i = 0; i < a.size(); ++i)
        if (!eval_num(n.args[i], a[i], err)) return false;
    return true;
}

// A 2D call (or an "either" one, S(s), I) with its evaluated arguments.
bool call_node(const Expr& n, const std::vector<double>& a, Mat3& out, EvalError&) {
    const std::string& f = n.name;
    const size_t c = a.size();
    if (f == "T") out = translate(a[0], a[1]);
    else if (f == "R") out = c == 1 ? rotate(Angle::deg(a[0])) : rotate_about(Angle::deg(a[0]), Vec2(a[1], a[2]));
    else if (f == "S") out = c == 1 ? scale(a[0]) : c == 2 ? scale(a[0], a[1]) : scale_about(a[0], a[1], Vec2(a[2], a[3]));
    else if (f == "H") out = shear(a[0], a[1]);
    else if (f == "Hx") out = shear_x(a[0]);
    else if (f == "Hy") out = shear_y(a[0]);
    else if (f == "Rex") out = reflect_x();
    else if (f == "Rey") out = reflect_y();
    else if (f == "Rl") out = reflect_line(Angle::deg(a[0]));
    else if (f == "M") out = c == 6 ? affine(a[0], a[1], a[2], a[3], a[4], a[5])
                                    : projective({a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]});
    else out = identity();
    return true;
}

// A 3D call (or an "either" one) with its evaluated arguments.
bool call_node(const Expr& n, const std::vector<double>& a, Mat4& out, EvalError& err) {
    const std::string& f = n.name;
    const size_t c = a.size();
    auto fail = [&](Errc code, const std::string& m) {
        err.msg = colmsg(n.col, m);
        err.col = n.col;
        err.code = code;
        return false;
    };
    if (f == "T") out = translate3(a[0], a[1], a[2]);
    else if (f == "S") out = c == 1 ? scale3(a[0]) : scale3(a[0], a[1], a[2]);
    else if (f == "Rx") out = rotate_x(Angle::deg(a[0]));
    else if (f == "Ry") out = rotate_y(Angle::deg(a[0]));
    else if (f == "Rz") out = rotate_z(Angle::deg(a[0]));
    else if (f == "R") {
        auto k = unit_axis(Vec3(a[1], a[2], a[3]));
        if (!k) return fail(Errc::Domain, "R(deg, kx, ky, kz): " + k.error());
        out = c == 4 ? rotate_axis(Angle::deg(a[0]), *k) : rotate_axis_about(Angle::deg(a[0]), *k, Vec3(a[4], a[5], a[6]));
    } else if (f == "Q") {
        auto q = normalize(Quat{a[0], a[1], a[2], a[3]});
        if (!q) return fail(Errc::Domain, "Q(w, x, y, z): " + q.error());
        out = from_linear(to_matrix(*q));
    } else if (f == "Euler") {
        auto order = parse_euler_order(n.tag);
        if (!order) return fail(Errc::Syntax, order.error());
        out = from_linear(euler_to_matrix(*order, {a[0], a[1], a[2]}));
    } else if (f == "Rv") out = from_linear(exp_map(Vec3(a[0], a[1], a[2])));
    else if (f == "Po") out = viewing::rpi_ortho();
    else if (f == "lookat" || f == "ortho" || f == "frustum" || f == "perspective" || f == "P" || f == "Pa") {
        // The viewing matrices (viewing/viewing.hpp): a bad argument is named there; its column is found here.
        int arg = -1;
        Result<Mat4> r = f == "lookat"   ? viewing::look_at({a[0], a[1], a[2]}, {a[3], a[4], a[5]}, {a[6], a[7], a[8]}, &arg)
                         : f == "ortho"   ? viewing::ortho(a[0], a[1], a[2], a[3], a[4], a[5], &arg)
                         : f == "frustum" ? viewing::frustum(a[0], a[1], a[2], a[3], a[4], a[5], &arg)
                         : f == "P"       ? viewing::rpi_perspective(a[0], &arg)
                         : f == "Pa"      ? viewing::rpi_alternate(a[0], &arg)
                                          : viewing::perspective(a[0], a[1], a[2], a[3], &arg);
        if (!r) {
            const int col = arg >= 0 && static_cast<size_t>(arg) < n.args.size() ? n.args[static_cast<size_t>(arg)].col : n.col;
            err.msg = colmsg(col, r.error());
            err.col = col;
            err.code = r.code();
            return false;
        }
        out = *r;
    } else out = identity4();
    return true;
}

bool matrix_node(const Expr& n, const std::vector<double>& a, Mat3& out) {
    if (n.rows == 3) out = from_rows({a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]});
    else if (n.cols == 3) out = affine(a[0], a[1], a[2], a[3], a[4], a[5]);
    else out = affine(a[0], a[1], 0, a[2], a[3], 0);
    return true;
}
bool matrix_node(const Expr& n, const std::vector<double>& a, Mat4& out) {
    std::array<double, 16> r{};
    for (size_t i = 0; i < a.size(); ++i) r[i] = a[i];
    if (n.rows == 3) r[15] = 1;   // 3x4 affine: the bottom row 0 0 0 1
    out = from_rows4(r);
    return true;
}

Mat3 unit_of(const Mat3&) { return identity(); }
Mat4 unit_of(const Mat4&) { return identity4(); }

// One evaluator for both dimensions (M = Mat3 or Mat4): the tree's dimension was checked by the caller,
// so every call and matrix in it belongs to M's dimension or to both.
template <class M>
bool eval_node(const Expr& n, M& out, EvalError& err) {
    switch (n.kind) {
        case Expr::Call: {
            std::vector<double> a;
            if (!eval_args(n, a, err)) return false;
            if (!call_node(n, a, out, err)) return false;
            return finite_or(out, n.col, err);
        }
        case Expr::Matrix: {
            std::vector<double> a;
            if (!eval_args(n, a, err)) return false;
            return matrix_node(n, a, out);
        }
        case Expr::Inv: {
            M m;
            if (!eval_node(n.kids[0], m, err)) return false;
            auto r = inverse(m);
            if (!r) {
                err.msg = colmsg(n.col, "inv(...): " + r.error());
                err.col = n.col;
                err.code = Errc::Singular;
                return false;
            }
            out = r.value();
            return true;
        }
        case Expr::Product: {
            M acc;
            if (!eval_node(n.kids[0], acc, err)) return false;
            for (size_t i = 1; i < n.kids.size(); ++i) {
                M m;
                if (!eval_node(n.kids[i], m, err)) return false;
                acc = acc * m;  // A B: B is applied first, then A
                if (!finite_or(acc, n.kids[i].col, err)) return false;
            }
            out = acc;
            return true;
        }
        case Expr::Power: {
            M b;
            if (!eval_node(n.kids[0], b, err)) return false;
            long e = n.power;
            if (e < 0) {
                auto r = inverse(b);
                if (!r) {
                    err.msg = colmsg(n.col, "^" + std::to_string(e) + ": " + r.error());
                    err.col = n.col;
                    err.code = Errc::Singular;
                    return false;
                }
                b = r.value();
                e = -e;
            }
            M r = unit_of(b);
            while (e) {
                if (e & 1) r = r * b;
                b = b * b;
                e >>= 1;
                if (!all_finite(r) || (e && !all_finite(b))) return finite_or(M(NAN), n.col, err);
            }
            out = r;
            return true;
        }
    }
    return false;
}

// ---- 6. Printer ------------------------------------------------------------------------------------
int prec(const NumExpr& n) {
    switch (n.op) {
        case NumExpr::Rad: case NumExpr::Deg: return 0;
        case NumExpr::Add: case NumExpr::Sub: return 1;
        case NumExpr::Mul: case NumExpr::Div: return 2;
        case NumExpr::Neg: return 3;
        case NumExpr::Pow: return 4;
        default: return 5;
    }
}

std::string print_num(const NumExpr& n) {
    auto wrap = [](const NumExpr& k, bool paren) { return paren ? "(" + print_num(k) + ")" : print_num(k); };
    switch (n.op) {
        case NumExpr::Lit: return format_number(n.value);
        case NumExpr::Pi: return "pi";
        case NumExpr::Param: return n.fn;
        case NumExpr::Neg: return "-" + wrap(n.kids[0], prec(n.kids[0]) <= 3);  // -(-3), not --3
        // a negative right operand is parenthesized for the reader: a - (-2), 1/(-2)
        case NumExpr::Add: case NumExpr::Sub:
            return wrap(n.kids[0], prec(n.kids[0]) < 1) + (n.op == NumExpr::Add ? " + " : " - ") +
                   wrap(n.kids[1], prec(n.kids[1]) <= 1 || n.kids[1].op == NumExpr::Neg);
        case NumExpr::Mul: case NumExpr::Div:
            return wrap(n.kids[0], prec(n.kids[0]) < 2) + (n.op == NumExpr::Mul ? "*" : "/") +
                   wrap(n.kids[1], prec(n.kids[1]) <= 2 || n.kids[1].op == NumExpr::Neg);
        case NumExpr::Pow:
            return wrap(n.kids[0], prec(n.kids[0]) <= 4) + "^" + wrap(n.kids[1], prec(n.kids[1]) < 3);
        case NumExpr::Rad: case NumExpr::Deg:
            return wrap(n.kids[0], prec(n.kids[0]) < 1) + (n.op == NumExpr::Rad ? " rad" : " deg");
        case NumExpr::Call: {
            std::string s = n.fn + "(";
            for (size_t i = 0; i < n.kids.size(); ++i) s += (i ? ", " : "") + print_num(n.kids[i]);
            return s + ")";
        }
    }
    return "";
}

std::string print_node(const Expr& n) {
    switch (n.kind) {
        case Expr::Call: {
            if (n.args.empty() && n.tag.empty()) return n.name;
            std::string s = n.name + "(" + (n.tag.empty() ? "" : n.tag + (n.args.empty() ? "" : ", "));
            for (size_t i = 0; i < n.args.size(); ++i) s += (i ? ", " : "") + print_num(n.args[i]);
            return s + ")";
        }
        case Expr::Inv: return "inv(" + print_node(n.kids[0]) + ")";
        case Expr::Product: {
            std::string s;
            for (size_t i = 0; i < n.kids.size(); ++i) {
                const Expr& k = n.kids[i];
                s += (i ? " " : "") + (k.kind == Expr::Product ? "(" + print_node(k) + ")" : print_node(k));
            }
            return s;
        }
        case Expr::Matrix: {
            std::vector<std::string> e;
            bool spaced = false;
            for (const auto& a : n.args) {
                e.push_back(print_num(a));
                spaced = spaced || e.back().find(' ') != std::string::npos;
            }
            std::string s = "[";
            for (int r = 0; r < n.rows; ++r) {
                if (r) s += "; ";
                for (int c = 0; c < n.cols; ++c) s += (c ? (spaced ? ", " : " ") : "") + e[static_cast<size_t>(r * n.cols + c)];
            }
            return s + "]";
        }
        case Expr::Power: {
            const Expr& k = n.kids[0];
            const bool paren = k.kind == Expr::Product || k.kind == Expr::Power;
            return (paren ? "(" + print_node(k) + ")" : print_node(k)) + "^" + std::to_string(n.power);
        }
    }
    return "";
}

std::string part_text(const Expr& n) { return print_node(n); }

// ---- Dimension: 2D, 3D or either, from the names and matrix shapes --------------------------------
// The first part of each dimension met in a left-to-right walk, to name both in the error of a mix.
struct DimWalk {
    const Expr* two = nullptr;
    const Expr* three = nullptr;
};
int node_dim(const Expr& n) {
    if (n.kind == Expr::Matrix) return n.cols == 4 ? 3 : 2;
    if (n.kind != Expr::Call) return 0;
    const NameInfo* info = find_name(n.name);
    return info ? name_dim(*info, n.args.size() + (n.name == "Euler" ? 1 : 0)) : 0;
}
void walk_dims(const Expr& n, DimWalk& w) {
    const int d = node_dim(n);
    if (d == 2 && !w.two) w.two = &n;
    if (d == 3 && !w.three) w.three = &n;
    for (const auto& k : n.kids) walk_dims(k, w);
}
// "T(1, 2)" as the reader wrote it (the canonical spelling of the node).
std::string part_text(const Expr& n);
bool check_dims(const Expr& e, Dim& out, std::string& msg, int& col) {
    DimWalk w;
    walk_dims(e, w);
    if (w.two && w.three) {
        const Expr* later = w.two->col > w.three->col ? w.two : w.three;
        col = later->col;
        msg = "column " + std::to_string(col) + ": this mixes 2D and 3D transforms: " + part_text(*w.two) + " (column " +
              std::to_string(w.two->col) + ") is 2D and " + part_text(*w.three) + " (column " + std::to_string(w.three->col) +
              ") is 3D; in 3D write T(x, y, z), S(sx, sy, sz), R(deg, kx, ky, kz)";
        return false;
    }
    out = w.three ? Dim::Three : w.two ? Dim::Two : Dim::Either;
    return true;
}

// ---- Limits: the length before lexing, the depth after parsing (the node count is the parser's) -----
// A text longer than kMaxExprChars characters: the message, with the column of the first one too many.
bool too_long(const std::string& text, std::string& msg, int& col) {
    long chars = 0;
    for (unsigned char c : text) chars += (c & 0xC0) != 0x80;  // UTF-8 continuation bytes are no characters
    if (chars <= kMaxExprChars) return false;
    col = kMaxExprChars + 1;
    msg = "column " + std::to_string(col) + ": the expression is too long: " + std::to_string(chars) +
          " characters, more than the " + std::to_string(kMaxExprChars) + " allowed";
    return true;
}

// The depth of a tree without recursion (a transform's numbers are one level below it); when `limit` is
// reached, `over_col` gets the column of the first node past it in a left-to-right depth-first walk.
int tree_depth(const Expr* e, const NumExpr* n, int limit = -1, int* over_col = nullptr) {
    struct Item { const Expr* e; const NumExpr* n; int d; };
    std::vector<Item> stack{{e, n, 1}};
    int deepest = 0;
    while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        deepest = std::max(deepest, it.d);
        if (over_col && it.d == limit + 1 && *over_col < 0) *over_col = it.e ? it.e->col : it.n->col;
        if (it.e) {  // kids pushed right to left: visited left to right
            for (auto k = it.e->kids.rbegin(); k != it.e->kids.rend(); ++k) stack.push_back({&*k, nullptr, it.d + 1});
            for (auto a = it.e->args.rbegin(); a != it.e->args.rend(); ++a) stack.push_back({nullptr, &*a, it.d + 1});
        } else {
            for (auto k = it.n->kids.rbegin(); k != it.n->kids.rend(); ++k) stack.push_back({nullptr, &*k, it.d + 1});
        }
    }
    return deepest;
}

// A parsed tree deeper than kMaxExprDepth: the message naming the limit and where it is crossed.
bool too_deep(const Expr* e, const NumExpr* n, std::string& msg, int& col) {
    int over = -1;
    if (tree_depth(e, n, kMaxExprDepth, &over) <= kMaxExprDepth) return false;
    col = over;
    msg = "column " + std::to_string(col) + ": the expression is nested or chained too deeply: more than " +
          std::to_string(kMaxExprDepth) + " levels (each operator of a chain such as 1+1+1 is one level); write it shorter";
    return true;
}

// The tokens of a text within kMaxExprChars: the step both parses start with; on failure fills msg/col/code.
bool lex_bounded(const std::string& text, std::vector<Token>& tokens, std::string& msg, int& col, Errc& code) {
    code = Errc::Range;
    if (too_long(text, msg, col)) return false;
    code = Errc::Syntax;
    LexResult lx = lex(text);
    if (!lx.error.empty()) { msg = lx.error; col = lx.error_col; return false; }
    tokens = std::move(lx.tokens);
    return true;
}

// Parses a whole transform expression into `out`; on failure fills msg/col/code.
bool parse_transform_tree(const std::string& text, const ParseOptions& opt, Expr& out, std::string& msg, int& col,
                          Errc& code) {
    std::vector<Token> tokens;
    if (!lex_bounded(text, tokens, msg, col, code)) return false;
    Parser p(std::move(tokens), opt);
    if (!p.product(out)) { msg = p.error; col = p.error_col; code = p.error_code; return false; }
    if (!p.at_end()) {
        const Token& t = p.cur();
        if (t.type == Tok::Op && t.op == ')') p.fail(t.col, "unexpected ')': there is no '(' for it to close");
        else if (t.type == Tok::Op && t.op == ',') p.fail(t.col, "unexpected ',' outside the parentheses of a transform");
        else p.fail(t.col, "unexpected " + p.describe(t) + " after the transform");
        msg = p.error;
        col = p.error_col;
        return false;
    }
    if (too_deep(&out, nullptr, msg, col)) { code = Errc::Range; return false; }
    Dim d;
    if (!check_dims(out, d, msg, col)) { code = Errc::Syntax; return false; }
    return true;
}

bool parse_number_tree(const std::string& text, const ParseOptions& opt, NumExpr& n, std::string& msg, int& col,
                       Errc& code) {
    std::vector<Token> tokens;
    if (!lex_bounded(text, tokens, msg, col, code)) return false;
    Parser p(std::move(tokens), opt);
    if (p.at_end()) { msg = "column 1: empty: expected a number such as 2, 1/2, sqrt(2)/2 or cos(45)"; col = 1; return false; }
    if (!p.numexpr(n, false, false, "")) { msg = p.error; col = p.error_col; code = p.error_code; return false; }
    if (!p.at_end()) {
        const Token& t = p.cur();
        p.fail(t.col, "unexpected " + p.describe(t) + " after the number" + p.implicit_hint(t));
        msg = p.error;
        col = p.error_col;
        return false;
    }
    if (too_deep(nullptr, &n, msg, col)) { code = Errc::Range; return false; }
    return true;
}

// Substitution: the first missing parameter's name goes to `missing`.
void subst_num(NumExpr& n, const Params& values, std::string& missing) {
    if (n.op == NumExpr::Param) {
        auto it = values.find(n.fn);
        if (it == values.end()) { if (missing.empty()) missing = n.fn; return; }
        const int col = n.col;
        n = number_literal(it->second);
        n.col = col;
        return;
    }
    for (auto& k : n.kids) subst_num(k, values, missing);
}
void subst_expr(Expr& e, const Params& values, std::string& missing) {
    for (auto& a : e.args) subst_num(a, values, missing);
    for (auto& k : e.kids) subst_expr(k, values, missing);
}

}  // namespace

// ---- 7. Public API ---------------------------------------------------------------------------------
std::string format_number(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (v == 0) return "0";
    int p = 1;
    while (p < 17 && parse_decimal(g_format(v, p)) != v) ++p;
    // Plain notation for decimal exponents -5..15 (30, not 3e1); scientific outside (1e-7, 1e20).
    const int x = static_cast<int>(std::floor(std::log10(std::fabs(v))));
    if (x >= -5 && x <= 15) {
        std::string s = g_format(v, std::max(p, x + 1));
        if (s.find('e') == std::string::npos && parse_decimal(s) == v) return s;
    }
    return g_format(v, p);
}

namespace {
template <class Tree, class Parse>
Result<Tree> parsed(const std::string& text, const ParseOptions& opt, Parse&& parse) {
    Tree n;
    std::string msg;
    int col = -1;
    Errc code = Errc::Syntax;
    if (!parse(text, opt, n, msg, col, code)) return Result<Tree>::fail(code, msg, col);
    return n;
}
}  // namespace

Result<Expr> parse_transform(const std::string& text, const ParseOptions& opt) {
    return parsed<Expr>(text, opt, parse_transform_tree);
}
Result<NumExpr> parse_number(const std::string& text, const ParseOptions& opt) {
    return parsed<NumExpr>(text, opt, parse_number_tree);
}

namespace {
// The tree with its parameter slots replaced (the first missing one is the error).
template <class Tree, class Subst>
Result<Tree> substituted(const Tree& t, const Params& values, Subst&& subst) {
    Tree out = t;
    std::string missing;
    subst(out, values, missing);
    if (!missing.empty()) return Result<Tree>::fail(Errc::NotFound, "the parameter '" + missing + "' has no value");
    return out;
}
}  // namespace

Result<Expr> substitute(const Expr& e, const Params& values) { return substituted(e, values, subst_expr); }
Result<NumExpr> substitute(const NumExpr& n, const Params& values) { return substituted(n, values, subst_num); }

namespace {
// A hand-built tree too deep to walk (parsed trees, and the checker's rewrites of them, never are).
std::string too_deep_to_walk(int d) {
    return "the expression is " + std::to_string(d) + " levels deep, more than the " + std::to_string(kMaxExprWalkDepth) +
           " that can be evaluated";
}
}  // namespace

int depth(const Expr& e) { return tree_depth(&e, nullptr); }
int depth(const NumExpr& n) { return tree_depth(nullptr, &n); }

namespace {
// The tree's dimension, or the error evaluating it in `want` gives (a 3D tree in 2D and the other way).
Result<Dim> dimension_for(const Expr& e, Dim want) {
    Dim d;
    std::string msg;
    int col = -1;
    if (!check_dims(e, d, msg, col)) return Result<Dim>::fail(Errc::Syntax, msg, col);
    if (d == Dim::Either || d == want) return d;
    DimWalk w;
    walk_dims(e, w);
    const Expr* part = want == Dim::Two ? w.three : w.two;
    col = part->col;
    if (want == Dim::Two)
        return Result<Dim>::fail(Errc::Invalid, "column " + std::to_string(col) + ": " + part_text(*part) +
                                                    " is a 3D transform; this is a 2D view (open a 3D view for it)", col);
    return Result<Dim>::fail(Errc::Invalid, "column " + std::to_string(col) + ": " + part_text(*part) +
                                                " is a 2D transform; in 3D write T(x, y, z), S(sx, sy, sz), Rx/Ry/Rz(deg) or "
                                                "R(deg, kx, ky, kz)", col);
}

template <class M, int N>
Result<M> evaluate_as(const Expr& e, const Params& values, Dim want) {
    if (const int d = depth(e); d > kMaxExprWalkDepth) return Result<M>::fail(Errc::Range, too_deep_to_walk(d));
    if (auto d = dimension_for(e, want); !d) return Result<M>(d.err());
    M m;
    EvalError err;
    err.values = &values;
    if (!eval_node(e, m, err)) return Result<M>::fail(err.code, err.msg, err.col);
    for (int c = 0; c < N; ++c)
        for (int r = 0; r < N; ++r)
            if (m[c][r] == 0) m[c][r] = 0.0;  // never -0
    return m;
}
}  // namespace

Result<Mat3> evaluate(const Expr& e, const Params& values) { return evaluate_as<Mat3, 3>(e, values, Dim::Two); }
Result<Mat4> evaluate3d(const Expr& e, const Params& values) { return evaluate_as<Mat4, 4>(e, values, Dim::Three); }

Result<Dim> dimension(const Expr& e) {
    Dim d;
    std::string msg;
    int col = -1;
    if (!check_dims(e, d, msg, col)) return Result<Dim>::fail(Errc::Syntax, msg, col);
    return d;
}

std::vector<std::string> evaluation_notes(const Expr& e, const Params& values) {
    struct Notes : ExprVisitor {
        const Params* values = nullptr;
        std::vector<std::string> out;
        void transform(const Expr& n) override {
            const bool q = n.kind == Expr::Call && n.name == "Q";
            const bool axis = n.kind == Expr::Call && n.name == "R" && n.args.size() >= 4;
            if (!q && !axis) return;
            std::vector<double> a;
            EvalError err;
            err.values = values;
            if (!eval_args(n, a, err)) return;
            if (q) {
                bool unit = true;
                auto u = normalize(Quat{a[0], a[1], a[2], a[3]}, &unit);
                if (u && !unit)
                    out.push_back("column " + std::to_string(n.col) + ": " + print_node(n) + " is not a unit quaternion (|q| = " +
                                  num_text(norm(Quat{a[0], a[1], a[2], a[3]})) + "): normalized to (" + num_text(u->w) + ", " +
                                  num_text(u->x) + ", " + num_text(u->y) + ", " + num_text(u->z) + ")");
            } else {
                const Vec3 k(a[1], a[2], a[3]);
                auto u = unit_axis(k);
                if (u && std::fabs(glm::length(k) - 1) > 1e-12)
                    out.push_back("column " + std::to_string(n.col) + ": the axis (" + num_text(k.x) + ", " + num_text(k.y) + ", " +
                                  num_text(k.z) + ") of " + print_node(n) + " is normalized to (" + num_text(u->x) + ", " +
                                  num_text(u->y) + ", " + num_text(u->z) + ")");
            }
        }
    } v;
    v.values = &values;
    walk(e, v);
    return v.out;
}

Result<double> evaluate(const NumExpr& n, const Params& values) {
    if (const int d = depth(n); d > kMaxExprWalkDepth) return Result<double>::fail(Errc::Range, too_deep_to_walk(d));
    double v = 0;
    EvalError err;
    err.values = &values;
    if (!eval_num(n, v, err)) return Result<double>::fail(err.code, err.msg, err.col);
    return v + 0.0;
}

std::string print(const Expr& e) { return print_node(e); }
std::string print(const NumExpr& n) { return print_num(n); }

std::vector<Expr> factors(const Expr& e) {
    if (e.kind == Expr::Product) return e.kids;
    return {e};
}

Expr product_of(std::vector<Expr> fs) {
    if (fs.empty()) {
        Expr i;
        i.kind = Expr::Call;
        i.name = "I";
        return i;
    }
    if (fs.size() == 1) return std::move(fs[0]);
    Expr p;
    p.kind = Expr::Product;
    p.kids = std::move(fs);
    return p;
}

Expr inverse_node(Expr e) {
    Expr n;
    n.kind = Expr::Inv;
    n.kids.push_back(std::move(e));
    return n;
}

NumExpr number_literal(double v) {
    NumExpr lit;
    lit.op = NumExpr::Lit;
    lit.value = std::fabs(v);
    if (!(v < 0)) { lit.value = v + 0.0; return lit; }
    NumExpr neg;
    neg.op = NumExpr::Neg;
    neg.kids.push_back(lit);
    return neg;
}

Expr matrix_literal(const Mat3& m) {
    Expr e;
    e.kind = Expr::Matrix;
    e.rows = e.cols = 3;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) e.args.push_back(number_literal(at(m, r, c)));
    return e;
}

Expr matrix_literal(const Mat4& m) {
    Expr e;
    e.kind = Expr::Matrix;
    e.rows = e.cols = 4;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) e.args.push_back(number_literal(at(m, r, c)));
    return e;
}

void walk(const NumExpr& n, ExprVisitor& v) {
    v.number(n);
    for (const auto& k : n.kids) walk(k, v);
}

void walk(const Expr& e, ExprVisitor& v) {
    v.transform(e);
    for (const auto& a : e.args) walk(a, v);
    for (const auto& k : e.kids) walk(k, v);
}

Result<Mat3> eval_transform(const std::string& text) {
    auto e = parse_transform(text);
    if (!e) return Result<Mat3>(e.err());
    return evaluate(*e);
}

Result<Mat4> eval_transform3d(const std::string& text) {
    auto e = parse_transform(text);
    if (!e) return Result<Mat4>(e.err());
    return evaluate3d(*e);
}

Result<double> eval_number(const std::string& text) {
    auto n = parse_number(text);
    if (!n) return Result<double>(n.err());
    return evaluate(*n);
}

std::string normalize_transform(const std::string& text) {
    auto e = parse_transform(text);
    return e ? print(*e) : "";
}

}  // namespace tl
