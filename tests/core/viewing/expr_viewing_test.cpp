// expr_viewing_test.cpp — the viewing names of the transform language (lookat, ortho, frustum, perspective,
// Po, P, Pa): each equals its function in viewing.hpp, is 3D only, prints and parses back, and a bad argument
// is an error at that argument's column with the viewing code's Errc.
#include <gtest/gtest.h>

#include <cmath>

#include "expr.hpp"
#include "viewing/viewing.hpp"
#include "viewing_test_util.hpp"

namespace t_expr_viewing_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using tl::viewing::vtest::max_diff;

namespace {

Mat4 ev3(const std::string& s) {
    auto r = eval_transform3d(s);
    EXPECT_TRUE(r.ok()) << s << ": " << r.error();
    return r.ok() ? r.value() : Mat4(0.0);
}

// The error of a text: its code and column.
void expect_error(const std::string& text, Errc code, int col) {
    auto r = eval_transform3d(text);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.code(), code) << text << ": " << r.error();
    EXPECT_EQ(r.column(), col) << text << ": " << r.error();
    EXPECT_EQ(r.error().rfind("column " + std::to_string(col) + ": ", 0), 0u) << r.error();
}

}  // namespace

TEST(ExprViewing, EachNameIsItsViewingFunction) {
    EXPECT_EQ(max_diff(ev3("lookat(1, 2, 3, 0, 0, 0, 0, 1, 0)"), *viewing::look_at({1, 2, 3}, {0, 0, 0}, {0, 1, 0})), 0);
    EXPECT_EQ(max_diff(ev3("ortho(-2, 2, -1, 1, 0.5, 20)"), *viewing::ortho(-2, 2, -1, 1, 0.5, 20)), 0);
    EXPECT_EQ(max_diff(ev3("frustum(-1, 1, -1, 1, 1, 10)"), *viewing::frustum(-1, 1, -1, 1, 1, 10)), 0);
    EXPECT_EQ(max_diff(ev3("perspective(60, 4/3, 0.1, 100)"), *viewing::perspective(60, 4.0 / 3, 0.1, 100)), 0);
    EXPECT_EQ(max_diff(ev3("perspective(pi/3 rad, 1, 1, 10)"), *viewing::perspective(60, 1, 1, 10)), 0) << "rad allowed";
    EXPECT_EQ(max_diff(ev3("Po"), viewing::rpi_ortho()), 0);
    EXPECT_EQ(max_diff(ev3("P(2)"), *viewing::rpi_perspective(2)), 0);
    EXPECT_EQ(max_diff(ev3("Pa(-3)"), *viewing::rpi_alternate(-3)), 0);
    // the pipeline as one product: P V M
    EXPECT_LT(max_diff(ev3("perspective(90, 1, 1, 10) lookat(0, 0, 5, 0, 0, 0, 0, 1, 0) T(1, 0, 0)"),
                       *viewing::perspective(90, 1, 1, 10) * *viewing::look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}) *
                           translate3(1, 0, 0)),
              1e-15);
}

TEST(ExprViewing, TheNamesAre3DAndPrintBack) {
    for (const char* s : {"lookat(1, 2, 3, 0, 0, 0, 0, 1, 0)", "ortho(-2, 2, -1, 1, 0.5, 20)", "frustum(-1, 1, -1, 1, 1, 10)",
                          "perspective(60, 1.5, 0.1, 100)", "Po", "P(2)", "Pa(2)", "Po T(1, 2, 3)"}) {
        auto e = parse_transform(s);
        ASSERT_TRUE(e.ok()) << s << ": " << e.error();
        EXPECT_EQ(*dimension(*e), Dim::Three) << s;
        EXPECT_EQ(print(*e), s);
        auto two = evaluate(*e);
        EXPECT_FALSE(two.ok()) << s;
        EXPECT_EQ(two.code(), Errc::Invalid) << s;
    }
    // a mix with a 2D transform is a parse error naming both
    auto mix = parse_transform("P(2) T(1, 2)");
    ASSERT_FALSE(mix.ok());
    EXPECT_EQ(mix.code(), Errc::Syntax);
    // arity: the forms are named
    auto ar = parse_transform("perspective(60, 1, 1)");
    ASSERT_FALSE(ar.ok());
    EXPECT_NE(ar.error().find("perspective(fovy_deg, aspect, n, f)"), std::string::npos) << ar.error();
    EXPECT_FALSE(parse_transform("lookat(1, 2, 3)").ok());
    EXPECT_FALSE(parse_transform("P").ok());
    EXPECT_FALSE(parse_transform("Po(1)").ok());
    // an unknown name lists them
    auto un = parse_transform("gluLookAt(1)");
    ASSERT_FALSE(un.ok());
    EXPECT_NE(un.error().find("lookat"), std::string::npos);
}

TEST(ExprViewing, ABadArgumentIsAnErrorAtItsColumn) {
    //                         123456789012345678901234567890
    expect_error("ortho(1, 1, 0, 1, 1, 2)", Errc::Invalid, 10);            // l = r: at r
    expect_error("ortho(0, 1, 2, 2, 1, 2)", Errc::Invalid, 16);            // b = t: at t
    expect_error("ortho(0, 1, 0, 1, 3, 3)", Errc::Invalid, 22);            // n = f: at f
    expect_error("frustum(-1, 1, -1, 1, 0, 10)", Errc::Invalid, 23);       // n = 0
    expect_error("frustum(-1, 1, -1, 1, 1, -10)", Errc::Invalid, 26);      // f < 0 (the '-' of -10)
    expect_error("perspective(0, 1, 1, 10)", Errc::Invalid, 13);           // fovy
    expect_error("perspective(180, 1, 1, 10)", Errc::Invalid, 13);
    expect_error("perspective(60, 0, 1, 10)", Errc::Invalid, 17);          // aspect
    expect_error("perspective(60, 1, 0, 10)", Errc::Invalid, 20);          // near
    expect_error("perspective(60, 1, 5, 5)", Errc::Invalid, 23);           // near = far: at far
    expect_error("lookat(0, 0, 5, 0, 0, 0, 0, 0, 1)", Errc::Degenerate, 26);   // up along the view: at ux
    expect_error("lookat(1, 2, 3, 1, 2, 3, 0, 1, 0)", Errc::Degenerate, 17);   // eye = target: at tx
    expect_error("lookat(1, 2, 3, 0, 0, 0, 0, 0, 0)", Errc::Invalid, 26);      // zero up
    expect_error("P(0)", Errc::Invalid, 3);
    expect_error("Pa(1 - 1)", Errc::Invalid, 6);                           // the column of the '-' operator
    expect_error("T(1, 2, 3) P(0)", Errc::Invalid, 14);
    // the messages name the parameter
    EXPECT_NE(eval_transform3d("perspective(0, 1, 1, 10)").error().find("fovy_deg"), std::string::npos);
    EXPECT_NE(eval_transform3d("lookat(0, 0, 5, 0, 0, 0, 0, 0, 1)").error().find("up"), std::string::npos);
}
}  // namespace t_expr_viewing_test
