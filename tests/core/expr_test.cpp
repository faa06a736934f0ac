// expr_test.cpp — the transform expression language: every name, the number sub-language, composition
// order, canonical printing (random round-trip property test, fixed seed), format_number, and every
// kind of bad input with its column and wording.
#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <random>

#include "expr.hpp"
#include "mat_test_util.hpp"

namespace t_expr_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {

Mat3 ev(const std::string& s) {
    auto r = eval_transform(s);
    EXPECT_TRUE(r.ok()) << s << ": " << r.error();
    return r.ok() ? r.value() : Mat3(0.0);
}

using tl::test::max_diff;

bool same_bits(const Mat3& a, const Mat3& b) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (at(a, r, c) != at(b, r, c)) return false;
    return true;
}

// Expects an error at `col` whose message contains `part`; a syntax error (parse) also has no normal form,
// an evaluation error (division by zero, ...) still has one.
void expect_error(const std::string& text, int col, const std::string& part, bool syntax = true) {
    auto r = eval_transform(text);
    ASSERT_FALSE(r.ok()) << "'" << text << "' should be an error";
    EXPECT_EQ(r.column(), col) << text << ": " << r.error();
    EXPECT_EQ(r.error().rfind("column " + std::to_string(col) + ": ", 0), 0u) << r.error();
    EXPECT_NE(r.error().find(part), std::string::npos) << "'" << text << "' -> " << r.error();
    if (syntax) EXPECT_EQ(normalize_transform(text), "") << text;
    else EXPECT_NE(normalize_transform(text), "") << text;
}
void expect_eval_error(const std::string& text, int col, const std::string& part) { expect_error(text, col, part, false); }

void expect_num_error(const std::string& text, int col, const std::string& part) {
    auto r = eval_number(text);
    ASSERT_FALSE(r.ok()) << "'" << text << "' should be an error";
    EXPECT_EQ(r.column(), col) << text << ": " << r.error();
    EXPECT_NE(r.error().find(part), std::string::npos) << "'" << text << "' -> " << r.error();
}

}  // namespace

TEST(Expr, LectureCompositionOrder) {
    // "T(3,1) S(2,2)": scale first, then translate
    EXPECT_TRUE(same_bits(ev("T(3,1) S(2,2)"), from_rows({2, 0, 3, 0, 2, 1, 0, 0, 1})));
    EXPECT_TRUE(same_bits(ev("S(2,2) T(3,1)"), from_rows({2, 0, 6, 0, 2, 2, 0, 0, 1})));
    EXPECT_TRUE(same_bits(ev("T(3,1)*S(2,2)"), ev("T(3,1) S(2,2)")));
    EXPECT_EQ(apply_point(ev("T(3,1) S(2)"), Vec2(1, 1)).point, Vec2(5, 3));
    EXPECT_EQ(apply_point(ev("S(2) T(3,1)"), Vec2(1, 1)).point, Vec2(8, 4));
    EXPECT_LT(max_diff(ev("R(45) S(1,2) R(-45)"), from_rows({1.5, -0.5, 0, -0.5, 1.5, 0, 0, 0, 1})), 1e-12);
}

TEST(Expr, EveryName) {
    EXPECT_TRUE(same_bits(ev("I"), identity()));
    EXPECT_TRUE(same_bits(ev("I()"), identity()));
    EXPECT_TRUE(same_bits(ev("T(1, -2)"), translate(1, -2)));
    EXPECT_TRUE(same_bits(ev("R(30)"), rotate(Angle::deg(30))));
    EXPECT_TRUE(same_bits(ev("R(90, 1, 1)"), rotate_about(Angle::deg(90), Vec2(1, 1))));
    EXPECT_TRUE(same_bits(ev("S(3)"), scale(3)));
    EXPECT_TRUE(same_bits(ev("S(2, 3)"), scale(2, 3)));
    EXPECT_TRUE(same_bits(ev("S(2, 3, 1, 1)"), scale_about(2, 3, Vec2(1, 1))));
    EXPECT_TRUE(same_bits(ev("H(1, 2)"), shear(1, 2)));
    EXPECT_TRUE(same_bits(ev("Hx(2)"), shear_x(2)));
    EXPECT_TRUE(same_bits(ev("Hy(2)"), shear_y(2)));
    EXPECT_TRUE(same_bits(ev("Rex"), reflect_x()));
    EXPECT_TRUE(same_bits(ev("Rey()"), reflect_y()));
    EXPECT_TRUE(same_bits(ev("Rl(45)"), reflect_line(Angle::deg(45))));
    EXPECT_TRUE(same_bits(ev("M(1,2,3,4,5,6)"), affine(1, 2, 3, 4, 5, 6)));
    EXPECT_TRUE(same_bits(ev("M(1,2,3,4,5,6,7,8,9)"), from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9})));
    EXPECT_TRUE(same_bits(ev("[1 2 3; 4 5 6; 7 8 9]"), from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9})));
    EXPECT_TRUE(same_bits(ev("[1, 2, 3; 4, 5, 6; 7, 8, 9]"), from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9})));
    EXPECT_TRUE(same_bits(ev("[1 2 3; 4 5 6]"), affine(1, 2, 3, 4, 5, 6)));
    EXPECT_TRUE(same_bits(ev("[1 2; 3 4]"), affine(1, 2, 0, 3, 4, 0)));
    EXPECT_TRUE(same_bits(ev("inv(T(3, 1))"), translate(-3, -1)));
    EXPECT_TRUE(same_bits(ev("(T(1,0) R(90)) S(2)"), translate(1, 0) * rotate(Angle::deg(90)) * scale(2)));
    EXPECT_TRUE(same_bits(ev("R(30)^3"), rotate(Angle::deg(30)) * rotate(Angle::deg(30)) * rotate(Angle::deg(30))));
    EXPECT_TRUE(same_bits(ev("T(1,2)^-1"), translate(-1, -2)));
    EXPECT_TRUE(same_bits(ev("T(1,2)^0"), identity()));
    EXPECT_TRUE(same_bits(ev("Rex (R(90))"), reflect_x() * rotate(Angle::deg(90))));
    EXPECT_TRUE(same_bits(ev("I(T(1,2))"), translate(1, 2)));
}

TEST(Expr, MatrixEntriesAndSigns) {
    // MATLAB rule: "1 -2" is two entries, "1 - 2" and "1-2" are one
    EXPECT_TRUE(same_bits(ev("[1 -2 3; 4 5 6; 0 0 1]"), from_rows({1, -2, 3, 4, 5, 6, 0, 0, 1})));
    expect_error("[1 - 2 3; 4 5 6; 0 0 1]", 11, "row 2 of the matrix has 3 entries, but row 1 has 2");
    EXPECT_TRUE(same_bits(ev("[1-2 3 0; 4 5 6; 0 0 1]"), from_rows({-1, 3, 0, 4, 5, 6, 0, 0, 1})));
    EXPECT_TRUE(same_bits(ev("[1 - 2, 3, 0; 4 5 6; 0 0 1]"), from_rows({-1, 3, 0, 4, 5, 6, 0, 0, 1})));
    EXPECT_TRUE(same_bits(ev("[cos(30) -sin(30) 0; sin(30) cos(30) 0; 0 0 1]"), rotate(Angle::deg(30))));
    EXPECT_TRUE(same_bits(ev("[(1 -2) 0 0; 0 1 0; 0 0 1]"), from_rows({-1, 0, 0, 0, 1, 0, 0, 0, 1})));
}

TEST(Expr, Numbers) {
    auto n = [](const std::string& s) {
        auto r = eval_number(s);
        EXPECT_TRUE(r.ok()) << s << ": " << r.error();
        return r.ok() ? r.value() : NAN;
    };
    EXPECT_EQ(n("1/2"), 0.5);
    EXPECT_EQ(n("2+3*4"), 14);
    EXPECT_EQ(n("(2+3)*4"), 20);
    EXPECT_EQ(n("2^3^2"), 512);  // right associative
    EXPECT_EQ(n("-2^2"), -4);    // unary minus below ^
    EXPECT_EQ(n("2^-1"), 0.5);
    EXPECT_EQ(n("--3"), 3);
    EXPECT_EQ(n("+3"), 3);
    EXPECT_EQ(n("1e3"), 1000);
    EXPECT_EQ(n("2.5E-1"), 0.25);
    EXPECT_EQ(n(".5"), 0.5);
    EXPECT_EQ(n("5."), 5);
    EXPECT_EQ(n("pi"), M_PI);
    EXPECT_EQ(n("sqrt(2)/2"), std::sqrt(2.0) / 2);
    EXPECT_EQ(n("cos(45)"), std::sqrt(0.5));
    EXPECT_EQ(n("sin(30)"), 0.5);
    EXPECT_EQ(n("cos(pi/3 rad)"), 0.5);
    EXPECT_EQ(n("tan(45)"), 1);
    EXPECT_NEAR(n("asin(0.5)"), 30, 1e-12);
    EXPECT_NEAR(n("acos(0)"), 90, 1e-12);
    EXPECT_NEAR(n("atan(1)"), 45, 1e-12);
    EXPECT_NEAR(n("atan2(1, -1)"), 135, 1e-12);
    EXPECT_EQ(n("abs(-3)"), 3);
    EXPECT_EQ(n("2^0.5"), std::pow(2.0, 0.5));
    EXPECT_EQ(n("-0"), 0.0);
    EXPECT_FALSE(std::signbit(n("-0")));
    // copy-pasted symbols
    EXPECT_EQ(n("\xE2\x88\x92" "2"), -2);            // − (minus sign)
    EXPECT_EQ(n("2\xC3\x97" "3"), 6);                // ×
    EXPECT_EQ(n("\xCF\x80"), M_PI);                  // π
    EXPECT_EQ(n("cos(60\xC2\xB0)"), 0.5);            // °
}

TEST(Expr, RadiansAreExplicit) {
    EXPECT_TRUE(same_bits(ev("R(pi/4 rad)"), rotate(Angle::deg(45))));
    EXPECT_TRUE(same_bits(ev("R(pi/2 rad)"), from_rows({0, -1, 0, 1, 0, 0, 0, 0, 1})));
    EXPECT_TRUE(same_bits(ev("R(2*(pi/8 rad))"), rotate(Angle::deg(45))));
    EXPECT_TRUE(same_bits(ev("R(45 deg)"), rotate(Angle::deg(45))));
    EXPECT_TRUE(same_bits(ev("Rl(pi/4 rad)"), reflect_line(Angle::deg(45))));
    expect_error("T(pi rad, 0)", 6, "'rad' only goes after an angle");
    expect_error("R(30, 1 rad, 0)", 9, "'rad' only goes after an angle");
    expect_num_error("pi rad", 4, "'rad' only goes after an angle");
}

TEST(Expr, FormatNumber) {
    EXPECT_EQ(format_number(0.0), "0");
    EXPECT_EQ(format_number(-0.0), "0");
    EXPECT_EQ(format_number(30), "30");
    EXPECT_EQ(format_number(-2.5), "-2.5");
    EXPECT_EQ(format_number(0.1), "0.1");
    EXPECT_EQ(format_number(1.0 / 3), "0.3333333333333333");
    EXPECT_EQ(format_number(1e20), "1e20");
    EXPECT_EQ(format_number(1e-7), "1e-7");
    EXPECT_EQ(format_number(123456.75), "123456.75");
    EXPECT_EQ(format_number(M_PI), "3.141592653589793");
    EXPECT_EQ(format_number(std::sqrt(0.5)), "0.7071067811865476");
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> ex(-30, 30);
    for (int i = 0; i < 5000; ++i) {
        const double v = u(rng) * std::pow(10.0, ex(rng));
        auto back = eval_number(format_number(v));
        ASSERT_TRUE(back.ok()) << format_number(v);
        EXPECT_EQ(back.value(), v) << format_number(v);
    }
}

TEST(Expr, LocaleIndependent) {
    const char* old = std::setlocale(LC_NUMERIC, nullptr);
    const std::string saved = old ? old : "C";
    // German-style decimal comma, if installed on this machine; the result must not change either way.
    const bool switched = std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr;
    auto r = eval_number("2.5");
    const std::string f = format_number(0.25);
    std::setlocale(LC_NUMERIC, saved.c_str());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.value(), 2.5) << (switched ? "under de_DE" : "under C");
    EXPECT_EQ(f, "0.25");
}

TEST(Expr, NormalizeCanonicalSpelling) {
    EXPECT_EQ(normalize_transform("T(3,1)S(2,2)"), "T(3, 1) S(2, 2)");
    EXPECT_EQ(normalize_transform("  T( 3 , 1 ) * S( 2.0 ) "), "T(3, 1) S(2)");
    EXPECT_EQ(normalize_transform("R(pi/4   rad)"), "R(pi/4 rad)");
    EXPECT_EQ(normalize_transform("((T(1,2)))"), "T(1, 2)");
    EXPECT_EQ(normalize_transform("(T(1,2) R(3)) S(2)"), "(T(1, 2) R(3)) S(2)");
    EXPECT_EQ(normalize_transform("T(1,2) (R(3) S(2))"), "T(1, 2) (R(3) S(2))");
    EXPECT_EQ(normalize_transform("[1,2,3;4,5,6;7,8,9]"), "[1 2 3; 4 5 6; 7 8 9]");
    EXPECT_EQ(normalize_transform("[1-2 3; 4 5]"), "[1 - 2, 3; 4, 5]");
    EXPECT_EQ(normalize_transform("S((1+2)*3, 2^(1/2))"), "S((1 + 2)*3, 2^(1/2))");
    EXPECT_EQ(normalize_transform("R(-(30))"), "R(-30)");
    EXPECT_EQ(normalize_transform("R(1-(2-3))"), "R(1 - (2 - 3))");
    EXPECT_EQ(normalize_transform("R(60\xC2\xB0)"), "R(60 deg)");
    EXPECT_EQ(normalize_transform("inv( Rex() )^2"), "inv(Rex)^2");
    EXPECT_EQ(normalize_transform("(R(1)^2)^3"), "(R(1)^2)^3");
    EXPECT_EQ(normalize_transform("T(1"), "");
}

namespace {
// Random expression generator for the round-trip property test.
struct Gen {
    std::mt19937_64 rng;
    explicit Gen(uint64_t seed) : rng(seed) {}
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
    std::string lit() {
        switch (pick(5)) {
            case 0: return std::to_string(pick(10));
            case 1: return format_number(std::uniform_real_distribution<double>(-5, 5)(rng));
            case 2: return "0." + std::to_string(pick(1000));
            case 3: return "pi";
            default: return std::to_string(pick(5) + 1) + "e" + std::to_string(pick(3) - 1);
        }
    }
    std::string num(int depth, bool angle) {
        if (depth <= 0) return lit();
        switch (pick(9)) {
            case 0: return num(depth - 1, angle) + " + " + num(depth - 1, angle);
            case 1: return num(depth - 1, angle) + "-" + num(depth - 1, angle);
            case 2: return num(depth - 1, angle) + " * " + num(depth - 1, angle);
            case 3: return "(" + num(depth - 1, angle) + ")/(" + num(depth - 1, angle) + " + 7)";
            case 4: return "-" + num(depth - 1, angle);
            case 5: return "(" + num(depth - 1, angle) + (angle && pick(2) ? " rad)" : ")");
            case 6: return "sqrt(abs(" + num(depth - 1, false) + "))";
            case 7: return std::string(pick(2) ? "cos(" : "sin(") + num(depth - 1, true) + ")";
            default: return "(" + lit() + ")^" + std::to_string(pick(3));
        }
    }
    std::string factor(int depth) {
        const int d = std::max(0, depth - 1);
        switch (pick(depth > 0 ? 14 : 11)) {
            case 0: return "T(" + num(d, false) + "," + num(d, false) + ")";
            case 1: return "R(" + num(d, true) + ")";
            case 2: return "R(" + num(d, true) + ", " + num(d, false) + ", " + num(d, false) + ")";
            case 3: return "S(" + num(d, false) + ")";
            case 4: return "S(" + num(d, false) + ", " + num(d, false) + ")";
            case 5: return "H(" + num(d, false) + ", " + num(d, false) + ")";
            case 6: return pick(2) ? "Hx(" + num(d, false) + ")" : "Hy(" + num(d, false) + ")";
            case 7: return pick(2) ? "Rex" : "Rey()";
            case 8: return "Rl(" + num(d, true) + ")";
            case 9: return "M(" + num(d, false) + ",1,2,3," + num(d, false) + ",5)";
            case 10: return "[" + num(d, false) + " 0 1; 0, " + num(d, false) + ", 2; 0 0 1]";
            case 11: return "(" + product(depth - 1) + ")";
            case 12: return "inv(T(1,2) " + factor(depth - 1) + ")";
            default: return "(" + factor(depth - 1) + ")^" + std::to_string(pick(4));
        }
    }
    std::string product(int depth) {
        std::string s = factor(depth);
        const int n = pick(3);
        for (int i = 0; i < n; ++i) s += (pick(2) ? " * " : " ") + factor(depth);
        return s;
    }
};
}  // namespace

TEST(Expr, PropertyNormalizeRoundTrip) {
    Gen g(20261214);
    int ok = 0;
    for (int i = 0; i < 3000; ++i) {
        const std::string x = g.product(3);
        auto a = eval_transform(x);
        const std::string n1 = normalize_transform(x);
        ASSERT_FALSE(n1.empty()) << x;  // every generated expression parses
        EXPECT_EQ(normalize_transform(n1), n1) << x;
        auto b = eval_transform(n1);
        EXPECT_EQ(a.ok(), b.ok()) << x << " -> " << n1;
        if (a.ok() && b.ok()) {
            EXPECT_TRUE(same_bits(*a, *b)) << x << " -> " << n1;
            ++ok;
        } else if (!a.ok()) {
            // an evaluation error (e.g. inv of a singular matrix) stays the same error
            EXPECT_EQ(a.error().substr(a.error().find(':')), b.error().substr(b.error().find(':'))) << x;
        }
    }
    EXPECT_GT(ok, 2000);
}

TEST(Expr, ErrorsNameTheColumnAndWhatWasExpected) {
    expect_error("T(1 2)", 5, "expected ',' or ')' in the arguments of T(tx, ty) or T(x, y, z)");
    expect_error("T(1,", 5, "expected a number in the arguments of T(tx, ty) or T(x, y, z), but the text ended");
    expect_error("T(3,1) S(2,2", 13, "expected ',' or ')' in the arguments of S(s), S(sx, sy), S(sx, sy, sz) or S(sx, sy, cx, cy)");
    expect_error("Z(1)", 1, "unknown transform 'Z'; known: T, R, S, H, Hx, Hy, Rex, Rey, Rl, M, I (2D); T, S, Rx, Ry, Rz, R, Q, Euler, Rv, lookat, ortho, frustum, perspective, Po, P, Pa (3D); inv");
    expect_error("T(1,1) rot(30)", 8, "did you mean R?");
    expect_error("r(30)", 1, "did you mean R? (names are case-sensitive)");
    expect_error("T(1)", 1, "T (translation) takes 2 or 3 arguments: write T(tx, ty) or T(x, y, z); got 1 argument");
    expect_error("R(1, 2)", 1, "R (rotation) takes 1, 3, 4 or 7 arguments: write R(deg), R(deg, cx, cy), R(deg, kx, ky, kz) or R(deg, kx, ky, kz, px, py, pz); got 2 arguments");
    expect_error("S()", 1, "S (scale) takes 1, 2, 3 or 4 arguments");
    expect_error("M(1,2,3)", 1, "takes 6 or 9 arguments");
    expect_error("Rex(1)", 1, "Rex (reflection across the x axis) takes no arguments: write Rex; got 1 argument");
    expect_error("Rx", 3, "expected '(' after Rx: write Rx(deg) (the 3D rotation); the reflection across the x axis is Rex");
    expect_error("T", 2, "expected '(' after T: write T(tx, ty)");
    expect_error("", 1, "empty expression");
    expect_error("   ", 4, "empty expression");
    expect_error("T(1,2))", 7, "unexpected ')': there is no '(' for it to close");
    expect_error("(T(1,2)", 8, "expected ')' to close the '(' at column 1");
    expect_error("inv(T(1,2)", 11, "expected ')' to close inv( at column 4");
    expect_error("inv T(1,2)", 5, "expected '(' after inv");
    expect_error("T(1,2) *", 9, "expected a transform after '*'");
    expect_error("2 T(1,2)", 1, "found the number 2; numbers go inside the parentheses");
    expect_error("T(1,2) $", 8, "unexpected character '$'");
    expect_error("R(2pi)", 4, "(to multiply, write '*', as in 2*pi)");
    expect_error("T(1,x)", 5, "unknown name 'x' in a number; known: pi, sqrt");
    expect_error("T(1,T)", 5, "expected a number in the arguments of T(tx, ty) or T(x, y, z), but 'T' is a transform");
    expect_error("T(1, sqrt 2)", 11, "expected '(' after sqrt");
    expect_error("T(1, sin(1, 2))", 11, "sin takes 1 argument");
    expect_error("T(1, atan2(1))", 13, "expected ',' in the argument of atan2(y, x)");
    expect_error("T(1, rad)", 6, "'rad' must follow a number");
    expect_error("pi", 1, "'pi' is a number");
    expect_error("[1 2 3; 4 5]", 9, "row 2 of the matrix has 2 entries, but row 1 has 3");
    expect_error("[1 2 3]", 1, "a matrix must be 3x3");
    expect_error("[1 2 3; 4 5 6; 7 8 9; 1 2 3]", 1, "this one is 4x3");
    expect_error("[1 2; 3 4", 10, "expected ',', ';' or ']' in the matrix");
    expect_error("[]", 2, "expected a number in the matrix");
    expect_error("R(30)^1.5", 7, "a transform can only be raised to a whole power");
    expect_error("R(30)^2^3", 8, "a power of a power needs parentheses");
    expect_error("R(30)^x", 7, "a transform can only be raised to a whole power");
    expect_error("T(1, 1e999)", 6, "the number 1e999 is too large");
    std::string deep(300, '(');
    expect_error(deep + "T(1,2)" + std::string(300, ')'), 101, "nested too deeply");
    expect_error("T(1, " + std::string(300, '-') + "1)", 106, "nested too deeply");
}

TEST(Expr, EvaluationErrorsNeverNaN) {
    expect_eval_error("T(1, 1/0)", 7, "division by zero");
    expect_eval_error("T(1, 1/(2-2))", 7, "division by zero");
    expect_eval_error("S(sqrt(-2))", 3, "sqrt of a negative number (-2)");
    expect_eval_error("R(asin(2))", 3, "asin needs a value between -1 and 1, got 2");
    expect_eval_error("R(tan(90))", 3, "tan(90) is undefined");
    expect_eval_error("S((-8)^(1/3))", 7, "fractional power is not a real number");
    expect_eval_error("S(0^-1)", 4, "0 to a negative power");
    expect_eval_error("S(10^400)", 5, "too large");
    expect_eval_error("S(1e200) S(1e200)", 10, "too large for double precision");
    expect_eval_error("R(atan2(0, 0))", 3, "atan2(0, 0) has no angle");
    expect_eval_error("T(1,2) inv(S(0))", 8, "inv(...): not invertible: det = 0");
    expect_eval_error("S(0)^-1", 5, "not invertible");
    expect_eval_error("inv([1 2; 2 4])", 1, "onto a line");
    // normalize still prints these (they parse); only evaluation fails
    EXPECT_EQ(normalize_transform("S(sqrt(-2))"), "S(sqrt(-2))");
}

TEST(Expr, NumberCellErrors) {
    expect_num_error("", 1, "empty");
    expect_num_error("1/", 3, "expected a number, but the text ended");
    expect_num_error("2 3", 3, "unexpected the number 3 after the number");
    expect_num_error("R(30)", 1, "'R' is a transform");
    expect_num_error("foo", 1, "unknown name 'foo'");
    expect_num_error("1/0", 2, "division by zero");
    expect_num_error("(1+2", 5, "expected ')' to close the '(' at column 1");
    expect_num_error("sqrt(-1)", 1, "sqrt of a negative number (-1)");
}

// ---- the public syntax tree ------------------------------------------------------------------------
TEST(ExprTree, FactorsCarryNamesArgumentsAndSpans) {
    auto e = tl::parse_transform("T(3,1)  S(2, 2)^2");
    ASSERT_TRUE(e.ok()) << e.error();
    auto fs = tl::factors(*e);
    ASSERT_EQ(fs.size(), 2u);
    EXPECT_EQ(fs[0].kind, tl::Expr::Call);
    EXPECT_EQ(fs[0].name, "T");
    ASSERT_EQ(fs[0].args.size(), 2u);
    EXPECT_EQ(fs[0].args[0].value, 3);
    EXPECT_EQ(fs[0].span.begin, 1);
    EXPECT_EQ(fs[0].span.end, 7);     // "T(3,1)" is columns 1..6
    EXPECT_EQ(fs[1].kind, tl::Expr::Power);
    EXPECT_EQ(fs[1].span.begin, 9);
    EXPECT_EQ(fs[1].span.end, 18);    // "S(2, 2)^2"
    EXPECT_EQ(e->span.end, 18);
}

TEST(ExprTree, ParameterSlotsAreSubstitutedOnTheTreeNotTheText) {
    tl::ParseOptions opt{{"tx", "a"}};
    auto e = tl::parse_transform("T(tx, a^2) R(-a)", opt);
    ASSERT_TRUE(e.ok()) << e.error();
    EXPECT_EQ(tl::print(*e), "T(tx, a^2) R(-a)");
    auto s = tl::substitute(*e, {{"tx", 3}, {"a", -3}});
    ASSERT_TRUE(s.ok());
    // a negative value keeps its sign under ^ and after a unary minus
    EXPECT_EQ(tl::print(*s), "T(3, (-3)^2) R(-(-3))");
    auto m = tl::evaluate(*s);
    ASSERT_TRUE(m.ok()) << m.error();
    EXPECT_DOUBLE_EQ(tl::at(*m, 1, 2), 9);
    // evaluating with the values directly gives the same bits
    auto m2 = tl::evaluate(*e, {{"tx", 3}, {"a", -3}});
    ASSERT_TRUE(m2.ok());
    EXPECT_EQ(*m, *m2);
    // a missing value is an error naming the parameter, with its own code
    auto bad = tl::evaluate(*e, {{"tx", 3}});
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.code(), tl::Errc::NotFound);
    EXPECT_NE(bad.error().find("'a'"), std::string::npos);
    EXPECT_FALSE(tl::substitute(*e, {{"tx", 1}}).ok());
}

TEST(ExprTree, ParametersAreNotNamesElsewhereAndNotTransforms) {
    EXPECT_FALSE(tl::parse_transform("T(tx, 1)").ok());                    // no params declared
    auto e = tl::parse_transform("tx T(1, 1)", tl::ParseOptions{{"tx"}});
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.code(), tl::Errc::Syntax);
    EXPECT_EQ(e.column(), 1);
    EXPECT_NE(e.error().find("is a parameter"), std::string::npos);
}

TEST(ExprTree, VisitorSeesEveryNodeAndBuildersRoundTrip) {
    auto e = tl::parse_transform("inv(T(1,2)) [1 0 0; 0 1 0; 0 0 1] R(30)^-1");
    ASSERT_TRUE(e.ok());
    struct Count : tl::ExprVisitor {
        int calls = 0, inv = 0, pow = 0, lits = 0;
        void transform(const tl::Expr& x) override {
            calls += x.kind == tl::Expr::Call;
            inv += x.kind == tl::Expr::Inv;
            pow += x.kind == tl::Expr::Power;
        }
        void number(const tl::NumExpr& n) override { lits += n.op == tl::NumExpr::Lit; }
    } c;
    tl::walk(*e, c);
    EXPECT_EQ(c.calls, 2);
    EXPECT_EQ(c.inv, 1);
    EXPECT_EQ(c.pow, 1);
    EXPECT_EQ(c.lits, 12);
    const tl::Mat3 m = tl::rotate(tl::Angle::deg(-30)) * tl::translate(2, -1);
    auto back = tl::evaluate(tl::matrix_literal(m));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, m);
    auto prod = tl::product_of({tl::inverse_node(*tl::parse_transform("T(1,0)")), *tl::parse_transform("S(2)")});
    EXPECT_EQ(tl::print(prod), "inv(T(1, 0)) S(2)");
}

// ---- Limits: hostile inputs (long flat chains, many parts, deep trees) never exhaust the stack ---------
namespace {
// "1<op>1<op>…" with `terms` terms.
std::string chain(int terms, const std::string& op) {
    std::string s = "1";
    for (int i = 1; i < terms; ++i) s += op + "1";
    return s;
}
void expect_limit(const Result<Mat3>& r, int col, const std::string& part) {
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.code(), Errc::Range) << r.error();
    EXPECT_EQ(r.err().column, col) << r.error();
    EXPECT_NE(r.error().find(part), std::string::npos) << r.error();
    EXPECT_EQ(r.error().find("nan"), std::string::npos) << r.error();
}
}  // namespace

TEST(ExprLimits, ThirtyThousandTermChainsAreRefusedByLength) {
    for (const std::string op : {"+", "*", "-", " - ", "/"}) {
        const std::string c = chain(30000, op);
        expect_limit(eval_transform("T(" + c + ",0)"), kMaxExprChars + 1, "too long");
        expect_limit(eval_transform("T(" + c + ",0)"), kMaxExprChars + 1, std::to_string(kMaxExprChars));
        auto n = eval_number(c);
        ASSERT_FALSE(n.ok());
        EXPECT_EQ(n.code(), Errc::Range);
        EXPECT_EQ(n.err().column, kMaxExprChars + 1);
        EXPECT_EQ(normalize_transform("T(" + c + ",0)"), "");
        EXPECT_FALSE(parse_number(c).ok());
    }
    // transforms: a 30,000-factor product, and the same inside inv(...)
    std::string p;
    for (int i = 0; i < 30000; ++i) p += "R(1)";
    expect_limit(eval_transform(p), kMaxExprChars + 1, "too long");
    expect_limit(eval_transform("inv(" + p + ")"), kMaxExprChars + 1, "too long");
    // characters, not bytes: 4096 × "π" (2 bytes each) is exactly at the limit, one more is over
    std::string pis = "T(";
    for (int i = 0; i < 2046; ++i) pis += i ? "+π" : "π";
    pis += ",0)";   // 2 + 4091 + 3 = 4096 characters
    EXPECT_NE(eval_transform(pis).error().find("too large: more than"), std::string::npos) << eval_transform(pis).error();
    expect_limit(eval_transform(pis + " "), kMaxExprChars + 1, "4097 characters");
}

TEST(ExprLimits, ManyPartsAreRefusedAtThePartPastTheLimit) {
    // 1+1+…: node k sits at column k + 1 after "T(" (the T itself is node 1)
    const std::string c = chain(600, "+");  // 1199 nodes, 1199 characters: under the length limit
    expect_limit(eval_transform("T(" + c + ",0)"), kMaxExprNodes + 1 + 1, "more than " + std::to_string(kMaxExprNodes) + " parts");
    std::string p;
    for (int i = 0; i < 600; ++i) p += "S(1)";  // 1200 nodes: factor 501's S is node 1001
    expect_limit(eval_transform(p), 2001, "too large");
    EXPECT_EQ(eval_number(chain(600, "*")).code(), Errc::Range);
    // a matrix whose entries together are too many
    const std::string e = "(" + chain(180, "+") + ")";  // 359 nodes each
    auto m = eval_transform("[" + e + " 0 0; 0 " + e + " 0; 0 0 " + e + "]");
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.code(), Errc::Range);
    EXPECT_GT(m.err().column, static_cast<int>(2 * e.size()));   // in the third long entry
    EXPECT_NE(m.error().find("parts"), std::string::npos) << m.error();
}

TEST(ExprLimits, DeepChainsAreRefusedAndTheDeepestAllowedWorks) {
    // a number cell: a chain of n terms is n levels deep
    auto ok = eval_number(chain(kMaxExprDepth, "+"));
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_EQ(ok.value(), kMaxExprDepth);
    auto over = eval_number(chain(kMaxExprDepth + 1, "+"));
    ASSERT_FALSE(over.ok());
    EXPECT_EQ(over.code(), Errc::Range);
    EXPECT_NE(over.error().find("more than " + std::to_string(kMaxExprDepth) + " levels"), std::string::npos) << over.error();
    EXPECT_EQ(over.err().column, 1);   // the first 1: the deepest node of the left-deep chain
    for (const std::string op : {"*", "-", "/"}) {
        EXPECT_TRUE(eval_number(chain(kMaxExprDepth, op)).ok()) << op;
        EXPECT_EQ(eval_number(chain(kMaxExprDepth + 1, op)).code(), Errc::Range) << op;
    }
    // inside a transform the T is one more level
    EXPECT_TRUE(eval_transform("T(" + chain(kMaxExprDepth - 1, "-") + ",0)").ok());
    expect_limit(eval_transform("T(" + chain(kMaxExprDepth, "-") + ",0)"), 3, "too deeply");
    // the deepest allowed tree parses, evaluates, prints, normalizes, substitutes, copies and is walked
    auto t = parse_transform("T(" + chain(kMaxExprDepth - 1, "-") + ",0)");
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(depth(*t), kMaxExprDepth);
    EXPECT_EQ(at(evaluate(*t).value(), 0, 2), 2.0 - (kMaxExprDepth - 1));
    EXPECT_EQ(print(*t), "T(" + chain(kMaxExprDepth - 1, " - ") + ", 0)");
    EXPECT_TRUE(substitute(*t, {}).ok());
    Expr copy = *t;
    EXPECT_EQ(factors(copy).size(), 1u);
}

TEST(ExprLimits, NestedChainsCountTheirLevelsTogether) {
    // ((1)+1+1+1)+1+1+1…: each of 70 parentheses adds the 3 levels of its chain: 211 levels, while the
    // parts (421) and the nesting (70) are within their limits
    std::string s = std::string(70, '(') + "1";
    for (int i = 0; i < 70; ++i) s += ")+1+1+1";
    ASSERT_LT(static_cast<int>(s.size()), kMaxExprChars);
    auto r = eval_number(s);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.code(), Errc::Range);
    EXPECT_NE(r.error().find("too deeply"), std::string::npos) << r.error();
    // 40 of them (121 levels) are fine
    std::string f = std::string(40, '(') + "1";
    for (int i = 0; i < 40; ++i) f += ")+1+1+1";
    EXPECT_EQ(eval_number(f).value(), 121);
    // nesting alone keeps its own limit and message
    EXPECT_NE(eval_number(std::string(150, '-') + "1").error().find("nested too deeply (more than 100 levels)"), std::string::npos);
    EXPECT_NE(eval_number("2^" + chain(150, "^")).error().find("nested too deeply"), std::string::npos);
    std::string invs;
    for (int i = 0; i < 150; ++i) invs += "inv(";
    EXPECT_NE(eval_transform(invs + "I" + std::string(150, ')')).error().find("nested too deeply"), std::string::npos);
}

TEST(ExprLimits, SignsWithinTheNestingLimitPrintToATextThatParsesAgain) {
    // the printer writes a---x as a - (-(-x)); a bracket opening with a sign counts one level with it, so the
    // printed text of any accepted input stays within the limit (found by fuzz.expr_fuzz: 61 signs printed
    // as 122 levels, then 99 signs as 101)
    for (int n : {61, 100, 101}) {   // "a - " and then up to 100 signs
        const std::string text = "S(10^-4 " + std::string(n, '-') + "1)";
        auto e = parse_transform(text);
        ASSERT_TRUE(e.ok()) << n << ": " << e.error();
        const std::string printed = print(e.value());
        EXPECT_NE(printed.find("-(-(-"), std::string::npos) << printed;
        auto again = parse_transform(printed);
        ASSERT_TRUE(again.ok()) << n << ": " << again.error();
        EXPECT_EQ(print(again.value()), printed);
        EXPECT_EQ(eval_transform(printed).value(), eval_transform(text).value());
    }
    // the limit itself still holds for signs, with or without brackets
    EXPECT_NE(eval_number(std::string(101, '-') + "1").error().find("nested too deeply"), std::string::npos);
    std::string bracketed;
    for (int i = 0; i < 101; ++i) bracketed += "-(";
    EXPECT_NE(eval_number(bracketed + "1" + std::string(101, ')')).error().find("nested too deeply"), std::string::npos);
    // and brackets alone
    EXPECT_NE(eval_number(std::string(101, '(') + "1" + std::string(101, ')')).error().find("nested too deeply"), std::string::npos);
    EXPECT_TRUE(eval_number(std::string(100, '(') + "1" + std::string(100, ')')).ok());
}

TEST(ExprLimits, HandBuiltTreesTooDeepToWalkAreRefusedByEvaluate) {
    NumExpr n = number_literal(1);
    for (int i = 0; i < kMaxExprWalkDepth; ++i) {
        NumExpr neg;
        neg.op = NumExpr::Neg;
        neg.kids.push_back(std::move(n));
        n = std::move(neg);
    }
    EXPECT_EQ(depth(n), kMaxExprWalkDepth + 1);
    auto r = evaluate(n);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.code(), Errc::Range);
    EXPECT_NE(r.error().find(std::to_string(kMaxExprWalkDepth)), std::string::npos) << r.error();
    Expr e;
    e.kind = Expr::Call;
    e.name = "S";
    e.args.push_back(std::move(n));
    EXPECT_EQ(evaluate(e).code(), Errc::Range);
    e.args[0] = number_literal(2);
    EXPECT_TRUE(evaluate(e).ok());
}
}  // namespace t_expr_test
