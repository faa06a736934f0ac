// mistakes_test.cpp — each built-in mistake is a rewrite of the answer's tree or matrix, and the
// rewrite gives exactly the wrong matrix a student with that mistake writes.
#include <gtest/gtest.h>

#include "expr.hpp"
#include "worksheet/mistakes.hpp"

namespace t_mistakes_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::ws;

namespace {
Expr parse(const std::string& s) {
    auto e = parse_transform(s);
    EXPECT_TRUE(e.ok()) << s << ": " << e.error();
    return *e;
}
Mat3 eval(const std::string& s) { return *eval_transform(s); }
Mat3 eval(const Expr& e) {
    auto m = evaluate(e);
    EXPECT_TRUE(m.ok()) << m.error();
    return *m;
}
}  // namespace

TEST(MistakeRewrites, ReversedOrderIsTheFactorsReversed) {
    auto f = factors(parse("T(3,1) S(2,2) R(30)"));
    Expr r = reversed_factors(f);
    EXPECT_EQ(print(r), "R(30) S(2, 2) T(3, 1)");
    EXPECT_EQ(eval(r), eval("R(30) S(2,2) T(3,1)"));
}

TEST(MistakeRewrites, MissingFactorLeavesOneOut) {
    auto f = factors(parse("T(3,1) S(2,2) R(30)"));
    EXPECT_EQ(print(without_factor(f, 1)), "T(3, 1) R(30)");
    EXPECT_EQ(print(without_factor(factors(parse("T(1,0) S(2)")), 0)), "S(2)");
}

TEST(MistakeRewrites, InverseWrapsTheTree) {
    Expr e = parse("T(3,1) R(90)");
    EXPECT_EQ(print(inverted(e)), "inv(T(3, 1) R(90))");
    EXPECT_TRUE(same_matrix(eval(inverted(e)), *inverse(eval("T(3,1) R(90)"))));
}

TEST(MistakeRewrites, WrongDirectionNegatesEveryRotationAngleKeepingItsUnit) {
    auto w = angles_negated(parse("T(1,2) R(30) R(pi/4 rad, 1, 1)"));
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(print(*w), "T(1, 2) R(-30) R(-(pi/4) rad, 1, 1)");
    EXPECT_TRUE(same_matrix(eval(*w), eval("T(1,2) R(-30) R(-45, 1, 1)")));
    EXPECT_FALSE(angles_negated(parse("T(1,2) S(3)")).has_value());   // nothing to turn
    EXPECT_FALSE(angles_negated(parse("Rl(30)")).has_value());        // a reflection has no direction
}

TEST(MistakeRewrites, DegreesAndRadiansSwap) {
    auto w = angle_units_swapped(parse("R(45)"));
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(print(*w), "R(45 rad)");
    EXPECT_TRUE(same_matrix(eval(*w), rotate(Angle::rad(45))));
    auto back = angle_units_swapped(parse("R(pi/6 rad)"));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(print(*back), "R(pi/6)");                             // pi/6 = 0.5236 read as degrees
    EXPECT_TRUE(has_radians(parse("R(pi/6 rad)")));
    EXPECT_FALSE(has_radians(parse("R(30)")));
}

TEST(MistakeRewrites, InversePrimitivesAreWhatAStudentWrites) {
    EXPECT_EQ(print(inverse_primitive(parse("T(3, -1)"))), "T(-3, 1)");
    EXPECT_EQ(print(inverse_primitive(parse("R(30)"))), "R(-30)");
    EXPECT_EQ(print(inverse_primitive(parse("S(2, 0.5)"))), "S(1/2, 2)");
    EXPECT_EQ(print(inverse_primitive(parse("S(-2, 1)"))), "S(-(1/2), 1)");
    EXPECT_EQ(print(inverse_primitive(parse("Rex"))), "Rex");
    EXPECT_EQ(print(inverse_primitive(parse("H(1, 2)"))), "inv(H(1, 2))");  // no primitive spelling
    for (const char* f : {"T(3,-1)", "R(30, 1, 2)", "S(2, 0.5)", "S(-2, 3, 1, 1)", "Hx(2)", "Hy(-1)", "Rl(20)", "H(1,2)"})
        EXPECT_TRUE(same_matrix(eval(inverse_primitive(parse(f))), *inverse(eval(f)))) << f;
}

TEST(MistakeRewrites, MatrixLevelMistakes) {
    const Mat3 ts = eval("T(3,1) S(2,2)");
    EXPECT_EQ(at(transposed(ts), 2, 0), 3);
    auto rv = row_vector_layout(ts);
    ASSERT_TRUE(rv.has_value());
    EXPECT_EQ(at(*rv, 2, 0), 3);
    EXPECT_EQ(at(*rv, 0, 2), 0);
    EXPECT_FALSE(row_vector_layout(eval("S(2)")).has_value());        // no translation to move
    auto b = bottom_row_dropped(ts);
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(at(*b, 2, 2), 0);
    int r = -1, c = -1;
    auto s = sign_flipped(ts, &r, &c);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(r, 0);
    EXPECT_EQ(c, 2);
    EXPECT_EQ(at(*s, 0, 2), -3);
}

TEST(MistakeRewrites, FactorsAreNamedFromTheTree) {
    EXPECT_EQ(describe_factor(parse("T(3, 1)")), "translates by (3, 1)");
    EXPECT_EQ(describe_factor(parse("R(pi/4 rad)")), "rotates by pi/4 rad");
    EXPECT_EQ(describe_factor(parse("R(30, 1, 2)")), "rotates by 30\xC2\xB0 about (1, 2)");
    EXPECT_EQ(noun_factor(parse("S(2,2)")), "the scale S(2, 2)");
    EXPECT_EQ(noun_factor(parse("Rl(10)")), "the reflection Rl(10)");
}
}  // namespace t_mistakes_test
