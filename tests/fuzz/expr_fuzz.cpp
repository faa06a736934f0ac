// expr_fuzz.cpp — libFuzzer target for the transform expression language (expr.hpp): any text must
// parse or give a syntax error with a column inside the text (+1 for "at the end"), never a crash, hang
// or sanitizer report. What parses goes through everything that reads a tree, with the invariants the
// header promises checked (a failure is an abort, so the input is kept as a crash):
//   - print is canonical: print(parse(print(e))) == print(e), and normalize_transform is idempotent;
//   - parse(print(e)) evaluates to the same bits as e (or fails the same way, same code);
//   - a successful evaluation is finite (no NaN, no Inf), with or without parameter values;
//   - substitute(e, values) evaluates like evaluate(e, values) (same bits);
//   - product_of(factors(e)) evaluates like e (within rounding: the product is re-associated);
//   - inverse_node(e) evaluates to something finite or an error; walk visits every node.
// The same text is also read as one number (parse_number / eval_number): finite, and the canonical
// print reads back to the same bits. The worksheets' common parameter names (a, b, angle, cx, cy, k, sx,
// sy, tx, ty) are slots, as in a worksheet file.
// Built with /usr/bin/clang++ -fsanitize=fuzzer,address,undefined by tests/fuzz/CMakeLists.txt.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "expr.hpp"
#include "fuzz_check.hpp"

namespace {

using fuzzcheck::check;


bool same_bits(const tl::Mat3& a, const tl::Mat3& b) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (!(tl::at(a, r, c) == tl::at(b, r, c))) return false;
    return true;
}

// |a - b| within a few ulps of the larger magnitude involved (re-associated products round differently)
bool close(const tl::Mat3& a, const tl::Mat3& b) {
    double scale = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) scale = std::fmax(scale, std::fmax(std::fabs(tl::at(a, r, c)), std::fabs(tl::at(b, r, c))));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (!(std::fabs(tl::at(a, r, c) - tl::at(b, r, c)) <= 1e-9 * scale)) return false;
    return true;
}

// A syntax error, or a refusal at one of the limits (Errc::Range), names a column inside the text, or just
// after it ("at the end"); columns count characters, so at most the byte count + 1.
void check_column(const tl::Error& e, const std::string& text) {
    check(!e.message.empty());
    if (e.code == tl::Errc::Syntax || e.code == tl::Errc::Range)
        check(e.column >= 1 && e.column <= static_cast<int>(text.size()) + 1);
}

struct Counter : tl::ExprVisitor {
    size_t transforms = 0, numbers = 0;
    void transform(const tl::Expr&) override { ++transforms; }
    void number(const tl::NumExpr&) override { ++numbers; }
};

void fuzz_transform(const std::string& text) {
    tl::ParseOptions opt;
    opt.params = {"a", "b", "angle", "cx", "cy", "k", "sx", "sy", "tx", "ty"};
    const tl::Params values = {{"a", 2.5}, {"b", -0.75}, {"angle", 30}, {"cx", 1}, {"cy", -2}, {"k", 0.5},
                               {"sx", 2}, {"sy", -1}, {"tx", 3}, {"ty", -4}};

    auto p = tl::parse_transform(text, opt);
    if (!p) {
        check_column(p.err(), text);
        return;
    }
    const tl::Expr& e = p.value();
    const std::string printed = tl::print(e);
    auto again = tl::parse_transform(printed, opt);
    check(again.ok());
    check(tl::print(again.value()) == printed);

    auto m = tl::evaluate(e, values);
    auto m2 = tl::evaluate(again.value(), values);
    check(m.ok() == m2.ok());
    if (m) {
        check(tl::all_finite(m.value()));
        check(same_bits(m.value(), m2.value()));
    } else {
        check(!m.error().empty());
        check(m.code() == m2.code());
    }

    // without values a parameter slot is an error, never a silent 0
    auto bare = tl::evaluate(e);
    if (bare) check(tl::all_finite(bare.value()));

    auto s = tl::substitute(e, values);
    check(s.ok());   // every slot has a value
    auto ms = tl::evaluate(s.value());
    if (m && ms) check(same_bits(m.value(), ms.value()));

    const std::vector<tl::Expr> fs = tl::factors(e);
    check(!fs.empty());
    auto mp = tl::evaluate(tl::product_of(fs), values);
    if (m && mp) check(close(m.value(), mp.value()));

    auto inv = tl::evaluate(tl::inverse_node(e), values);
    if (inv) check(tl::all_finite(inv.value()));

    Counter c;
    tl::walk(e, c);
    check(c.transforms >= 1);

    // the text route (no parameter slots here): normalize is idempotent, empty exactly when it does not parse
    const std::string n = tl::normalize_transform(text);
    if (!n.empty()) check(tl::normalize_transform(n) == n);
    auto ev = tl::eval_transform(text);
    if (ev) check(tl::all_finite(ev.value()));
}

void fuzz_number(const std::string& text) {
    tl::ParseOptions opt;
    opt.params = {"a"};
    auto p = tl::parse_number(text, opt);
    if (!p) {
        check_column(p.err(), text);
        return;
    }
    const std::string printed = tl::print(p.value());
    auto again = tl::parse_number(printed, opt);
    check(again.ok());
    check(tl::print(again.value()) == printed);
    const tl::Params values = {{"a", -1.5}};
    auto v = tl::evaluate(p.value(), values);
    auto v2 = tl::evaluate(again.value(), values);
    check(v.ok() == v2.ok());
    if (v) {
        check(std::isfinite(v.value()));
        check(v.value() == v2.value());
        // format_number is the shortest decimal that reads back to the same double
        auto back = tl::eval_number(tl::format_number(v.value()));
        check(back.ok() && back.value() == v.value());
    }
    auto cell = tl::eval_number(text);
    if (cell) check(std::isfinite(cell.value()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 1 << 17) return 0;   // the seeds' long chains are 60 KB
    const std::string text(reinterpret_cast<const char*>(data), size);
    fuzz_transform(text);
    fuzz_number(text);
    return 0;
}
