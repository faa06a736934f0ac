// expr3d_test.cpp — the 3D half of the transform language: every 3D name against the engine's
// constructors, the dimension of a tree (2D, 3D, either, and the error of a mix), the Euler order token,
// 4x4 and 3x4 literals, notes for a non-unit quaternion or axis, and the bad 3D inputs with their columns.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "expr.hpp"
#include "rotation/euler.hpp"
#include "rotation/expmap.hpp"
#include "rotation/quaternion.hpp"
#include "mat_test_util.hpp"

namespace t_expr3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {

Mat4 ev3(const std::string& s) {
    auto r = eval_transform3d(s);
    EXPECT_TRUE(r.ok()) << s << ": " << r.error();
    return r.ok() ? r.value() : Mat4(0.0);
}

bool same_bits(const Mat4& a, const Mat4& b) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (at(a, r, c) != at(b, r, c)) return false;
    return true;
}

using tl::test::max_diff;

Dim dim_of(const std::string& s) {
    auto e = parse_transform(s);
    EXPECT_TRUE(e.ok()) << s << ": " << e.error();
    auto d = dimension(*e);
    EXPECT_TRUE(d.ok()) << s;
    return d.ok() ? *d : Dim::Either;
}

void expect_error3(const std::string& text, int col, const std::string& part) {
    auto r = eval_transform3d(text);
    ASSERT_FALSE(r.ok()) << "'" << text << "' should be an error";
    EXPECT_EQ(r.column(), col) << text << ": " << r.error();
    EXPECT_NE(r.error().find(part), std::string::npos) << "'" << text << "' -> " << r.error();
}

}  // namespace

TEST(Expr3d, EveryNameIsTheEnginesTransform) {
    EXPECT_TRUE(same_bits(ev3("T(1, -2, 3)"), translate3(1, -2, 3)));
    EXPECT_TRUE(same_bits(ev3("S(2)"), scale3(2)));
    EXPECT_TRUE(same_bits(ev3("S(1, 2, 3)"), scale3(1, 2, 3)));
    EXPECT_TRUE(same_bits(ev3("I"), identity4()));
    EXPECT_TRUE(same_bits(ev3("Rx(30)"), rotate_x(Angle::deg(30))));
    EXPECT_TRUE(same_bits(ev3("Ry(pi/4 rad)"), rotate_y(Angle::deg(45))));
    EXPECT_TRUE(same_bits(ev3("Rz(90)"), rotate_z(Angle::deg(90))));
    EXPECT_TRUE(same_bits(ev3("R(60, 0, 0, 2)"), rotate_axis(Angle::deg(60), Vec3(0, 0, 1))));
    EXPECT_TRUE(same_bits(ev3("R(90, 0, 0, 1, 1, 0, 0)"), rotate_axis_about(Angle::deg(90), Vec3(0, 0, 1), Vec3(1, 0, 0))));
    EXPECT_TRUE(same_bits(ev3("Q(1, 0, 0, 0)"), identity4()));
    EXPECT_LT(max_diff(ev3("Q(cos(45), 0, 0, sin(45))"), rotate_z(Angle::deg(90))), 1e-15);
    EXPECT_LT(max_diff(ev3("Euler(XYZ, 10, 20, 30)"), ev3("Rx(10) Ry(20) Rz(30)")), 1e-15);
    EXPECT_LT(max_diff(ev3("Euler(xyz, 10, 20, 30)"), ev3("Rz(30) Ry(20) Rx(10)")), 1e-15);
    EXPECT_LT(max_diff(ev3("Euler(ZXZ, 10, 20, 30)"), ev3("Rz(10) Rx(20) Rz(30)")), 1e-15);
    EXPECT_LT(max_diff(ev3("Rv(0, 0, 90)"), rotate_z(Angle::deg(90))), 1e-15);
    EXPECT_TRUE(same_bits(ev3("Rv(0, 0, 0)"), identity4()));
    EXPECT_TRUE(same_bits(ev3("[1 2 3 4; 5 6 7 8; 9 10 11 12; 13 14 15 16]"),
                          from_rows4({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16})));
    EXPECT_TRUE(same_bits(ev3("[1 0 0 4; 0 1 0 5; 0 0 1 6]"), translate3(4, 5, 6)));
}

TEST(Expr3d, CompositionInverseAndPowerInThreeD) {
    // column vectors: the rightmost acts first, as in 2D
    const Mat4 m = ev3("T(1, 0, 0) Rz(90)");
    const Image3 im = apply_point(m, Vec3(1, 0, 0));
    EXPECT_NEAR(im.point.x, 1, 1e-15);
    EXPECT_NEAR(im.point.y, 1, 1e-15);
    EXPECT_LT(max_diff(ev3("Rz(30)^3"), rotate_z(Angle::deg(90))), 1e-15);
    EXPECT_TRUE(same_bits(ev3("inv(T(1, 2, 3))"), translate3(-1, -2, -3)));
    EXPECT_LT(max_diff(ev3("inv(Rx(30)) Rx(30)"), identity4()), 1e-15);
    EXPECT_LT(max_diff(ev3("Rx(30)^-1"), rotate_x(Angle::deg(-30))), 1e-15);
    // CS184: Rx(90) Ry(90) and Ry(90) Rx(90) differ
    EXPECT_GT(max_diff(ev3("Rx(90) Ry(90)"), ev3("Ry(90) Rx(90)")), 0.5);
    expect_error3("inv(S(1, 1, 0))", 1, "inv(...): not invertible");
}

TEST(Expr3d, DimensionIsInferredAndAMixIsAnError) {
    EXPECT_EQ(dim_of("S(2)"), Dim::Either);
    EXPECT_EQ(dim_of("I inv(S(3))^2"), Dim::Either);
    EXPECT_EQ(dim_of("T(1, 2) S(2)"), Dim::Two);
    EXPECT_EQ(dim_of("Rex"), Dim::Two);
    EXPECT_EQ(dim_of("[1 2; 3 4]"), Dim::Two);
    EXPECT_EQ(dim_of("S(2) Rz(30)"), Dim::Three);
    EXPECT_EQ(dim_of("T(1, 2, 3)"), Dim::Three);
    EXPECT_EQ(dim_of("R(30, 1, 0, 0)"), Dim::Three);
    EXPECT_EQ(dim_of("inv([1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1])"), Dim::Three);
    auto mix = parse_transform("T(1, 2) Rz(30)");
    ASSERT_FALSE(mix.ok());
    EXPECT_EQ(mix.code(), Errc::Syntax);
    EXPECT_EQ(mix.column(), 9);
    EXPECT_NE(mix.error().find("mixes 2D and 3D transforms: T(1, 2) (column 1) is 2D and Rz(30) (column 9) is 3D"),
              std::string::npos) << mix.error();
    // a 3D tree in a 2D evaluation, a 2D tree in a 3D one: refused with the part named
    auto in2d = eval_transform("S(2) Rz(30)");
    ASSERT_FALSE(in2d.ok());
    EXPECT_EQ(in2d.column(), 6);
    EXPECT_NE(in2d.error().find("Rz(30) is a 3D transform"), std::string::npos) << in2d.error();
    auto in3d = eval_transform3d("R(30)");
    ASSERT_FALSE(in3d.ok());
    EXPECT_NE(in3d.error().find("R(30) is a 2D transform; in 3D write"), std::string::npos) << in3d.error();
    // either-trees evaluate in both
    EXPECT_TRUE(eval_transform("S(2)").ok());
    EXPECT_TRUE(eval_transform3d("S(2)").ok());
}

TEST(Expr3d, EulerOrderTokenAndPrinting) {
    EXPECT_EQ(normalize_transform("Euler( zyx ,1,2,3)"), "Euler(zyx, 1, 2, 3)");
    EXPECT_EQ(normalize_transform("Rx(30)Ry(-45 )  Q(1,0,0,0) Rv(1,2,3) R(5, 0,0,1)"),
              "Rx(30) Ry(-45) Q(1, 0, 0, 0) Rv(1, 2, 3) R(5, 0, 0, 1)");
    EXPECT_EQ(normalize_transform("[1,2,3,4;5,6,7,8;9,10,11,12]"), "[1 2 3 4; 5 6 7 8; 9 10 11 12]");
    expect_error3("Euler(XyZ, 1, 2, 3)", 7, "XyZ");
    expect_error3("Euler(XXY, 1, 2, 3)", 7, "XXY");
    expect_error3("Euler(1, 2, 3, 4)", 7, "expected the axis order first in Euler(XYZ, a, b, c)");
    expect_error3("Euler(XYZ 1, 2, 3)", 11, "expected ',' after the order in Euler(XYZ, a, b, c)");
    expect_error3("Euler(XYZ, 1, 2)", 1, "Euler (rotation by Euler angles (3D)) takes 4 arguments");
    // parse(print(x)) is the same tree: the same bits
    for (const char* t : {"Euler(ZXZ, 10, 20, 30) T(1, 2, 3)", "Q(1, 2, 3, 4)^2", "inv(R(33, 1, 2, 3, 4, 5, 6))"}) {
        const std::string n = normalize_transform(t);
        ASSERT_FALSE(n.empty()) << t;
        EXPECT_TRUE(same_bits(ev3(t), ev3(n))) << t;
    }
}

TEST(Expr3d, BadAxesAndQuaternionsAreErrorsAndNonUnitOnesAreNoted) {
    expect_error3("T(1, 0, 0) R(30, 0, 0, 0)", 12, "R(deg, kx, ky, kz): the axis (0, 0, 0) has no direction");
    expect_error3("Q(0, 0, 0, 0)", 1, "Q(w, x, y, z): the quaternion (0, 0, 0, 0) is not a rotation");
    expect_error3("Rx(1/0)", 5, "division by zero");
    expect_error3("Rx", 3, "the reflection across the x axis is Rex");
    auto e = parse_transform("Q(1, 1, 0, 0) R(90, 0, 0, 2)");
    ASSERT_TRUE(e.ok());
    const auto notes = evaluation_notes(*e);
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_NE(notes[0].find("Q(1, 1, 0, 0) is not a unit quaternion (|q| = 1.41421): normalized to (0.707107, 0.707107, 0, 0)"),
              std::string::npos) << notes[0];
    EXPECT_NE(notes[1].find("the axis (0, 0, 2) of R(90, 0, 0, 2) is normalized to (0, 0, 1)"), std::string::npos) << notes[1];
    EXPECT_TRUE(evaluation_notes(*parse_transform("Q(1, 0, 0, 0) R(90, 0, 0, 1)")).empty());
    // a non-unit quaternion is the same rotation as its unit one
    EXPECT_LT(max_diff(ev3("Q(2, 0, 0, 2)"), rotate_z(Angle::deg(90))), 1e-15);
}

TEST(Expr3d, PropertyEveryRotationSpellingAgrees) {
    std::mt19937 rng(20261216);
    std::uniform_real_distribution<double> ang(-179, 179), ax(-1, 1);
    for (int i = 0; i < 500; ++i) {
        const double a = ang(rng);
        Vec3 k(ax(rng), ax(rng), ax(rng));
        if (glm::length(k) < 0.1) continue;
        k = glm::normalize(k);
        const auto f = [](double v) { return format_number(v); };
        const std::string axis = f(k.x) + ", " + f(k.y) + ", " + f(k.z);
        const Mat4 r = ev3("R(" + f(a) + ", " + axis + ")");
        const Vec3 rv = k * a;
        EXPECT_LT(max_diff(r, ev3("Rv(" + f(rv.x) + ", " + f(rv.y) + ", " + f(rv.z) + ")")), 1e-12);
        const Quat q = quat_axis_angle(k, Angle::deg(a));
        EXPECT_LT(max_diff(r, ev3("Q(" + f(q.w) + ", " + f(q.x) + ", " + f(q.y) + ", " + f(q.z) + ")")), 1e-12);
        EXPECT_LT(max_diff(r, ev3("Q(" + f(-q.w) + ", " + f(-q.x) + ", " + f(-q.y) + ", " + f(-q.z) + ")")), 1e-12);
    }
}
}  // namespace t_expr3d_test
