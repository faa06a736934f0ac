// variant.cpp — seeded parameter generator and parameter substitution (see variant.hpp).
#include "variant.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "display.hpp"
#include "expr.hpp"

namespace tl::ws {
namespace {

// A parameter or {{= …}} value in a text a student reads (prompts, hints, mistake messages): a worksheet
// number as feedback and worked solutions print it (display_decimals: whole numbers plain, at most 4
// decimals, so cos(45°) reads 0.7071, not 0.7071067811865476); the check's tolerance (1e-3) accepts an
// answer worked from the printed digits.
std::string fmt(double v) { return display_decimals(v); }

// {{linear: A, B, C}}: A·x + B·y + C as a person writes it — a zero term left out, a coefficient 1 or −1
// not printed ("x", "−y"), a negative term joined with " − " (U+2212), the constant last, "0" when all
// three are zero: "2x + y + 1", "x − y − 3". The numbers are display_decimals() (display.hpp).
Result<std::string> linear_form(const std::string& body, const Params& params) {
    std::vector<std::string> parts;
    std::string cur;
    int depth = 0;
    for (char ch : body) {
        if (ch == '(') ++depth;
        if (ch == ')') --depth;
        if (ch == ',' && depth == 0) { parts.push_back(cur); cur.clear(); }
        else cur += ch;
    }
    parts.push_back(cur);
    if (parts.size() != 3)
        return Result<std::string>::fail("{{linear: …}} takes three numbers, the coefficients of x and y and the constant (got " +
                                         std::to_string(parts.size()) + ")");
    static const char* const kVar[] = {"x", "y", ""};
    static const char* const kNames[] = {"x coefficient", "y coefficient", "constant"};
    std::string out;
    for (int k = 0; k < 3; ++k) {
        auto v = eval_over(parts[k], params);
        if (!v) return Result<std::string>::fail("{{linear: …}}: the " + std::string(kNames[k]) + ": " + v.error());
        std::string t = display_decimals(*v);
        if (t == "0") continue;
        const bool negative = t[0] == '-';
        if (negative) t.erase(0, 1);
        if (*kVar[k] && t == "1") t.clear();
        t += kVar[k];
        if (out.empty()) out = negative ? "\xE2\x88\x92" + t : t;
        else out += (negative ? " \xE2\x88\x92 " : " + ") + t;
    }
    return out.empty() ? std::string("0") : out;
}

}  // namespace

Result<double> eval_over(const std::string& text, const Params& values) {
    ParseOptions slots;
    for (const auto& kv : values) slots.params.push_back(kv.first);
    auto n = parse_number(text, slots);
    if (!n) return Result<double>(n.err());
    return evaluate(*n, values);
}

namespace {

std::uint64_t hash_string(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    for (unsigned char c : s) { h ^= c; h *= 1099511628211ull; }
    return h;
}

// The allowed values of a free parameter in order (range or choices, minus exclusions).
std::vector<double> allowed_values(const ParamSpec& s) {
    std::vector<double> vals;
    auto keep = [&](double v) {
        if (s.nonzero && v == 0) return;
        if (s.positive && v <= 0) return;
        for (double e : s.exclude)
            if (std::fabs(e - v) < 1e-12) return;
        vals.push_back(v);
    };
    if (s.is_range) {
        if (!(s.step > 0) || !(s.max >= s.min)) return vals;
        double n = std::floor((s.max - s.min) / s.step + 1e-9);
        if (n > 100000) n = 100000;
        for (long k = 0; k <= static_cast<long>(n); ++k) {
            double v = s.min + static_cast<double>(k) * s.step;
            v = std::round(v * 1e9) / 1e9;  // 0.1 steps give 0.3, not 0.30000000000000004
            if (v == 0) v = 0;               // no -0
            keep(v);
        }
    } else if (!s.choices.empty()) {
        for (double v : s.choices) keep(v);
    } else if (s.has_lecture) {
        keep(s.lecture);
    }
    return vals;
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

bool is_reserved_name(const std::string& n) {
    static const std::set<std::string> reserved = {
        "inv", "pi", "sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "rad", "deg", "abs",
        "exp", "log", "ln", "pow", "min", "max", "mod", "matrix", "expr", "t", "r", "s", "h", "m", "i"};
    return reserved.count(n) > 0;
}

std::size_t value_count(const ParamSpec& spec) {
    if (!spec.expr.empty()) return 1;
    return allowed_values(spec).size();
}

std::string check_spec(const ParamSpec& s, const Params& earlier) {
    if (s.name.empty() || !(s.name[0] >= 'a' && s.name[0] <= 'z'))
        return "parameter name '" + s.name + "' must start with a lower-case letter";
    for (char c : s.name)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
            return "parameter name '" + s.name + "' may only use a-z, 0-9 and _";
    if (is_reserved_name(s.name))
        return "parameter name '" + s.name + "' is a reserved word of the expression language";
    if (earlier.count(s.name)) return "parameter '" + s.name + "' is declared twice";
    if (!s.expr.empty()) {
        if (s.is_range || !s.choices.empty())
            return "parameter '" + s.name + "': a derived parameter (\"expr\") cannot also have a range or choices";
        auto n = eval_over(s.expr, earlier);
        if (!n) return "parameter '" + s.name + "': cannot evaluate " + display_quoted(s.expr) + ": " + n.error();
        return "";
    }
    if (s.is_range) {
        if (!(s.step > 0)) return "parameter '" + s.name + "': \"step\" must be > 0";
        if (!(s.max >= s.min)) return "parameter '" + s.name + "': \"max\" must be >= \"min\"";
    } else if (s.choices.empty() && !s.has_lecture) {
        return "parameter '" + s.name + "' needs a range (min, max, step), a choice list, an \"expr\" or a \"lecture\" value";
    }
    if (allowed_values(s).empty()) return "parameter '" + s.name + "' has no allowed value (check nonzero/positive/exclude)";
    if (s.has_lecture) {
        if (s.nonzero && s.lecture == 0) return "parameter '" + s.name + "': the lecture value 0 breaks \"nonzero\"";
        if (s.positive && s.lecture <= 0) return "parameter '" + s.name + "': the lecture value breaks \"positive\"";
    }
    return "";
}

Result<bool> eval_constraint(const std::string& text, const Params& params) {
    static const char* ops[] = {"==", "!=", "<=", ">=", "<", ">"};
    for (const char* op : ops) {
        auto pos = text.find(op);
        if (pos == std::string::npos) continue;
        std::string l = text.substr(0, pos), r = text.substr(pos + std::string(op).size());
        auto lv = eval_over(l, params), rv = eval_over(r, params);
        if (!lv) return Result<bool>::fail("constraint " + display_quoted(text) + ": left side: " + lv.error());
        if (!rv) return Result<bool>::fail("constraint " + display_quoted(text) + ": right side: " + rv.error());
        double a = *lv, b = *rv, eps = 1e-9 * (1 + std::fabs(a) + std::fabs(b));
        std::string o = op;
        if (o == "==") return std::fabs(a - b) <= eps;
        if (o == "!=") return std::fabs(a - b) > eps;
        if (o == "<=") return a <= b + eps;
        if (o == ">=") return a >= b - eps;
        if (o == "<") return a < b - eps;
        return a > b + eps;
    }
    return Result<bool>::fail("constraint " + display_quoted(text) + " needs one of == != < <= > >=");
}

Result<Params> generate_params(const std::vector<ParamSpec>& specs, const std::vector<Constraint>& constraints,
                               std::uint32_t variant, const std::string& salt, int* failed_constraint) {
    if (variant < 1) return Result<Params>::fail("variant numbers start at 1");
    // Variant 1: the lecture's numbers.
    auto lecture_values = [&]() -> Result<Params> {
        Params p;
        for (const auto& s : specs) {
            if (!s.expr.empty()) {
                auto v = eval_over(s.expr, p);
                if (!v) return Result<Params>::fail("parameter '" + s.name + "': " + v.error());
                p[s.name] = *v;
            } else if (s.has_lecture) {
                p[s.name] = s.lecture;
            } else {
                auto vals = allowed_values(s);
                if (vals.empty()) return Result<Params>::fail("parameter '" + s.name + "' has no allowed value");
                p[s.name] = vals.front();
            }
        }
        return p;
    };
    auto meets = [&](const Params& p, std::string* why) {
        for (std::size_t k = 0; k < constraints.size(); ++k) {
            const auto& c = constraints[k];
            auto ok = eval_constraint(c.text, p);
            if (failed_constraint && (!ok || !*ok)) *failed_constraint = static_cast<int>(k);
            if (!ok) { if (why) *why = ok.error(); return false; }
            if (!*ok) { if (why) *why = "constraint \"" + c.text + "\" does not hold"; return false; }
        }
        return true;
    };
    auto first = lecture_values();
    if (!first) return first;
    if (variant == 1) {
        std::string why;
        if (!meets(*first, &why)) return Result<Params>::fail("variant 1 (the lecture's numbers): " + why);
        return first;
    }
    std::vector<std::vector<double>> allowed;
    double combos = 1;
    for (const auto& s : specs) {
        allowed.push_back(s.expr.empty() ? allowed_values(s) : std::vector<double>{});
        if (s.expr.empty()) {
            if (allowed.back().empty()) return Result<Params>::fail("parameter '" + s.name + "' has no allowed value");
            combos *= static_cast<double>(allowed.back().size());
        }
    }
    std::uint64_t state = hash_string(salt) ^ (static_cast<std::uint64_t>(variant) * 0xD1B54A32D192ED03ull);
    std::string why = "no draw met the constraints";
    for (int attempt = 0; attempt < 200; ++attempt) {
        Params p;
        bool bad = false;
        for (std::size_t i = 0; i < specs.size() && !bad; ++i) {
            const auto& s = specs[i];
            if (!s.expr.empty()) {
                auto v = eval_over(s.expr, p);
                if (!v || !std::isfinite(*v)) { bad = true; why = "parameter '" + s.name + "' cannot be evaluated"; break; }
                p[s.name] = *v;
            } else {
                const auto& vals = allowed[i];
                p[s.name] = vals[splitmix64(state) % vals.size()];
            }
        }
        if (bad) continue;
        if (combos > 1 && p == *first) continue;  // a randomized variant differs from the lecture's
        if (!meets(p, &why)) continue;
        return p;
    }
    return Result<Params>::fail("variant " + std::to_string(variant) + ": " + why + " after 200 draws");
}

Result<std::string> substitute_text(const std::string& text, const Params& params) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        auto open = text.find("{{", i);
        if (open == std::string::npos) { out += text.substr(i); break; }
        out += text.substr(i, open - i);
        auto close = text.find("}}", open + 2);
        if (close == std::string::npos) return Result<std::string>::fail("\"{{\" without a closing \"}}\"");
        std::string inner = text.substr(open + 2, close - open - 2);
        while (!inner.empty() && inner.front() == ' ') inner.erase(inner.begin());
        while (!inner.empty() && inner.back() == ' ') inner.pop_back();
        if (!inner.empty() && inner[0] == '=') {
            auto v = eval_over(inner.substr(1), params);
            if (!v) return Result<std::string>::fail("{{" + (inner.size() <= kQuotedBytes ? inner : display_quoted(inner)) + "}}: " + v.error());
            out += fmt(*v);
        } else if (inner.rfind("linear:", 0) == 0) {
            auto t = linear_form(inner.substr(7), params);
            if (!t) return t;
            out += *t;
        } else if (inner.rfind("matrix:", 0) == 0 || inner.rfind("expr:", 0) == 0) {
            // left for the worksheet layer: keep verbatim
            out += text.substr(open, close + 2 - open);
        } else {
            auto it = params.find(inner);
            if (it == params.end()) return Result<std::string>::fail("unknown parameter {{" + inner + "}}");
            out += fmt(it->second);
        }
        i = close + 2;
    }
    return out;
}

}  // namespace tl::ws
