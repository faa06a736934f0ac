// variant_test.cpp — the seeded variant generator: the lecture's numbers as variant 1, same variant
// for the same number, different variants differ, ranges/steps/choices/constraints respected, substitution.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "variant.hpp"

namespace t_variant_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl::ws;

namespace {

ParamSpec range(const std::string& name, double lecture, double lo, double hi, double step, bool nonzero = false) {
    ParamSpec p;
    p.name = name;
    p.has_lecture = true;
    p.lecture = lecture;
    p.is_range = true;
    p.min = lo;
    p.max = hi;
    p.step = step;
    p.nonzero = nonzero;
    return p;
}

ParamSpec choice(const std::string& name, double lecture, std::vector<double> cs) {
    ParamSpec p;
    p.name = name;
    p.has_lecture = true;
    p.lecture = lecture;
    p.choices = std::move(cs);
    return p;
}

// The composition worksheet's parameters.
std::vector<ParamSpec> composition() {
    return {choice("sx", 2, {2, 3, 0.5, -1, 4}), choice("sy", 2, {2, 3, 0.5, -2, 1}), range("tx", 3, -4, 5, 1, true),
            range("ty", 1, -3, 4, 1, true)};
}

}  // namespace

TEST(Variant, OneIsTheLecturesNumbers) {
    auto p = generate_params(composition(), {}, 1, "composition");
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_EQ(p->at("sx"), 2);
    EXPECT_EQ(p->at("sy"), 2);
    EXPECT_EQ(p->at("tx"), 3);
    EXPECT_EQ(p->at("ty"), 1);
}

TEST(Variant, SameNumberSameVariant) {
    for (std::uint32_t v = 1; v < 50; ++v) {
        auto a = generate_params(composition(), {}, v, "composition");
        auto b = generate_params(composition(), {}, v, "composition");
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_EQ(*a, *b) << "variant " << v;
    }
}

TEST(Variant, DifferentNumbersDiffer) {
    auto first = generate_params(composition(), {}, 1, "composition");
    std::set<Params> seen;
    for (std::uint32_t v = 2; v <= 41; ++v) {
        auto p = generate_params(composition(), {}, v, "composition");
        ASSERT_TRUE(p.ok());
        EXPECT_NE(*p, *first) << "variant " << v << " repeats the lecture's numbers";
        seen.insert(*p);
    }
    EXPECT_GE(seen.size(), 35u);  // 40 draws from 5*5*9*7 = 1575 combinations: nearly all distinct
    // the worksheet id salts the stream: another worksheet's variant 2 differs
    EXPECT_NE(*generate_params(composition(), {}, 2, "composition"), *generate_params(composition(), {}, 2, "inverses"));
}

TEST(Variant, RangesStepsChoicesAndNonzero) {
    std::vector<ParamSpec> specs = {range("a", 0.5, -1, 1, 0.1, true), choice("b", 30, {30, 45, 60})};
    for (std::uint32_t v = 2; v < 300; ++v) {
        auto p = generate_params(specs, {}, v, "x");
        ASSERT_TRUE(p.ok());
        double a = p->at("a");
        EXPECT_GE(a, -1);
        EXPECT_LE(a, 1);
        EXPECT_NE(a, 0);
        double k = (a + 1) / 0.1;
        EXPECT_NEAR(k, std::round(k), 1e-9) << a;  // on the grid
        EXPECT_EQ(a, std::round(a * 10) / 10);     // printed cleanly: 0.3, not 0.30000000000000004
        double b = p->at("b");
        EXPECT_TRUE(b == 30 || b == 45 || b == 60);
    }
}

TEST(Variant, ConstraintsHold) {
    std::vector<Constraint> cs = {{"sx != sy", 1}, {"tx * (sx - 1) != 0", 2}};
    for (std::uint32_t v = 2; v < 300; ++v) {  // (variant 1, the lecture's sx = sy = 2, breaks the first: next test)
        auto p = generate_params(composition(), cs, v, "composition");
        ASSERT_TRUE(p.ok()) << p.error();
        EXPECT_NE(p->at("sx"), p->at("sy"));
        EXPECT_NE(p->at("tx") * (p->at("sx") - 1), 0);
    }
}

TEST(Variant, LectureNumbersBreakingAConstraintAreReported) {
    auto p = generate_params(composition(), {{"sx != sy", 1}}, 1, "composition");
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error().find("sx != sy"), std::string::npos) << p.error();
}

TEST(Variant, ImpossibleConstraintIsAnErrorNotAHang) {
    auto p = generate_params(composition(), {{"tx > 100", 1}}, 5, "composition");
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error().find("tx > 100"), std::string::npos);
}

TEST(Variant, DerivedParameters) {
    ParamSpec d;
    d.name = "mtx";
    d.expr = "-tx";
    auto specs = composition();
    specs.push_back(d);
    for (std::uint32_t v = 1; v < 20; ++v) {
        auto p = generate_params(specs, {}, v, "c");
        ASSERT_TRUE(p.ok());
        EXPECT_EQ(p->at("mtx"), -p->at("tx"));
    }
}

TEST(Variant, SpecChecks) {
    EXPECT_NE(check_spec(range("pi", 1, 0, 1, 1), {}).find("reserved"), std::string::npos);
    EXPECT_NE(check_spec(range("Tx", 1, 0, 1, 1), {}).find("lower-case"), std::string::npos);
    EXPECT_NE(check_spec(range("a", 1, 0, 1, 0), {}).find("step"), std::string::npos);
    EXPECT_NE(check_spec(range("a", 1, 2, 1, 1), {}).find("max"), std::string::npos);
    EXPECT_NE(check_spec(range("a", 0, -1, 1, 1, true), {}).find("nonzero"), std::string::npos);
    EXPECT_NE(check_spec(range("a", 1, 0, 1, 1), {{"a", 1}}).find("twice"), std::string::npos);
    EXPECT_EQ(check_spec(range("a", 1, 0, 3, 1), {}), "");
}

TEST(Variant, Constraints) {
    Params p = {{"a", 2}, {"b", 3}};
    EXPECT_TRUE(*eval_constraint("a < b", p));
    EXPECT_FALSE(*eval_constraint("a*b == 5", p));
    EXPECT_TRUE(*eval_constraint("a + 1 == b", p));
    EXPECT_TRUE(*eval_constraint("sqrt(a*a) >= 2", p));
    EXPECT_FALSE(eval_constraint("a ~ b", p).ok());
    EXPECT_FALSE(eval_constraint("a < zz(", p).ok());
}

TEST(Variant, Substitution) {
    Params p = {{"tx", -3}, {"ty", 1}, {"s", 0.5}};
    EXPECT_EQ(*substitute_text("move by ({{tx}}, {{ ty }}) and {{= 2*tx}}", p), "move by (-3, 1) and -6");
    // expressions: parameters are slots of the tree, substituted there (never into the text)
    auto sub = [&](const std::string& text) {
        auto e = tl::parse_transform(text, tl::ParseOptions{{"tx", "ty", "s"}});
        EXPECT_TRUE(e.ok()) << e.error();
        return tl::print(*tl::substitute(*e, p));
    };
    EXPECT_EQ(sub("T(tx,ty) S(s)"), "T(-3, 1) S(0.5)");
    EXPECT_EQ(sub("T(-tx, ty)"), "T(-(-3), 1)");
    EXPECT_FALSE(tl::parse_transform("T(txx, 1e5)", tl::ParseOptions{{"tx"}}).ok());  // whole names only
    EXPECT_DOUBLE_EQ(*eval_over("2*tx + s", p), -5.5);
    // a derived value is printed for people: 4 decimals at most, as in feedback
    EXPECT_EQ(*substitute_text("q = ({{= cos(45)}}, 0, 0, {{= sin(45)}}), {{= 1/3}}, {{= 2.5}}", p),
              "q = (0.7071, 0, 0, 0.7071), 0.3333, 2.5");
    EXPECT_FALSE(substitute_text("{{tz}}", p).ok());
    EXPECT_FALSE(substitute_text("{{tx", p).ok());
    EXPECT_EQ(*substitute_text("{{matrix: T(tx,ty)}}", p), "{{matrix: T(tx,ty)}}");  // left to the worksheet layer
}

TEST(Variant, SubstitutedNumbersReadAsStudentsWriteThem) {
    // Whole angles print as "90", never in exponent form ("9e+01").
    Params p = {{"a", 90}, {"b", 120}, {"c", 30}, {"d", -0.0}, {"e", 0.125}};
    EXPECT_EQ(*substitute_text("R({{a}}) R({{b}}) R({{c}}) {{d}} {{e}}", p), "R(90) R(120) R(30) 0 0.125");
    EXPECT_EQ(tl::print(*tl::substitute(*tl::parse_transform("R(a)", tl::ParseOptions{{"a"}}), p)), "R(90)");
}

TEST(Variant, Splitmix64IsStable) {
    std::uint64_t s = 0;
    EXPECT_EQ(splitmix64(s), 0xE220A8397B1DCDAFull);  // the reference first output for state 0
}

// A 30,000-term chain in a derived parameter, a constraint or a prompt's {{=…}}: a clean error naming the
// limit (never a crash), and the message quotes only the start of the text.
TEST(Variant, HugeChainsAreRefusedWithShortMessages) {
    std::string c = "tx";
    for (int i = 1; i < 30000; ++i) c += "+tx";
    Params p = {{"tx", 1}};
    auto v = eval_over(c, p);
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.code(), tl::Errc::Range);
    EXPECT_NE(v.error().find("too long"), std::string::npos) << v.error();
    ParamSpec d;
    d.name = "big";
    d.expr = c;
    const std::string why = check_spec(d, p);
    EXPECT_NE(why.find("too long"), std::string::npos) << why.substr(0, 300);
    EXPECT_LT(why.size(), 400u) << why.substr(0, 300);
    auto k = eval_constraint(c + " > 0", p);
    ASSERT_FALSE(k.ok());
    EXPECT_NE(k.error().find("left side"), std::string::npos);
    EXPECT_NE(k.error().find("4096"), std::string::npos) << k.error().substr(0, 300);
    EXPECT_LT(k.error().size(), 400u);
    auto t = substitute_text("move by {{=" + c + "}}", p);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.error().find("too long"), std::string::npos);
    EXPECT_LT(t.error().size(), 400u);
    // a chain under the length limit but over the depth limit
    std::string d2 = "tx";
    for (int i = 1; i < 300; ++i) d2 += "*tx";
    auto deep = eval_over(d2, p);
    ASSERT_FALSE(deep.ok());
    EXPECT_NE(deep.error().find("more than 200 levels"), std::string::npos) << deep.error();
}
}  // namespace t_variant_test
