// rotation_cli_test.cpp — `transformlab rotation EXPR [--json]` of the real binary: every representation of
// Rz(90) in JSON and as text, and the transforms that are not rotations about the origin refused (exit 2,
// the reason on stderr).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace t_rotation_cli_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using nlohmann::json;
using tl::test::expect_bad;
using tl::test::parse_ok;
using tl::test::run_cli;

TEST(RotationCli, RzNinetyJson) {
    const json j = parse_ok(run_cli({"rotation", "Rz(90)", "--json"}));
    ASSERT_TRUE(j.is_object());
    const double h = std::sqrt(0.5);
    const double rows[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
    ASSERT_EQ(j["matrix"].size(), 3u);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["matrix"][r][c].get<double>(), rows[r][c], 1e-15);
    EXPECT_EQ(j["quaternion_order"], "wxyz");
    ASSERT_EQ(j["quaternion"].size(), 4u);
    EXPECT_NEAR(j["quaternion"][0].get<double>(), h, 1e-15);
    EXPECT_NEAR(j["quaternion"][3].get<double>(), h, 1e-15);
    EXPECT_NEAR(j["axis"][2].get<double>(), 1, 1e-15);
    EXPECT_NEAR(j["angle"].get<double>(), 90, 1e-12);
    EXPECT_NEAR(j["rotation_vector"][2].get<double>(), 90, 1e-12);
    EXPECT_EQ(j["euler"].size(), 24u);
    EXPECT_NEAR(j["euler"]["XYZ"][2].get<double>(), 90, 1e-12);
    EXPECT_NEAR(j["euler"]["xyz"][2].get<double>(), 90, 1e-12);
    EXPECT_EQ(j["gimbal_lock"].size(), 24u);
    EXPECT_EQ(j["gimbal_lock"]["ZXZ"]["locked"], true);
    EXPECT_NEAR(j["gimbal_lock"]["ZXZ"]["sum"].get<double>(), 90, 1e-12);
    EXPECT_EQ(j["gimbal_lock"]["XYZ"]["locked"], false);
    EXPECT_TRUE(j["second"].contains("XYZ"));
    EXPECT_EQ(j.dump().find("null"), std::string::npos) << j.dump();
}

TEST(RotationCli, TextBlock) {
    const auto r = run_cli({"rotation", "Rz(90)"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("quaternion (w, x, y, z): (0.707106781187, 0, 0, 0.707106781187)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("axis and angle: (0, 0, 1), 90 degrees"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rotation vector (degrees): (0, 0, 90)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  XYZ  (0, 0, 90)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("lower case orders are extrinsic"), std::string::npos) << r.out;
    // Rz(90) is at the lock of the orders whose middle axis is z (b = 90) and of ZXZ, ZYZ (b = 0)
    EXPECT_NE(r.out.find("gimbal lock: XZY ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ZXZ (a + c = 90), ZYZ (a + c = 90)\n"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
}

TEST(RotationCli, GimbalLockOfAProduct) {
    // Rx(30) Ry(90) Rz(10): intrinsic XYZ at its lock, only a + c = 40 is determined
    const json j = parse_ok(run_cli({"rotation", "Rx(30) Ry(90) Rz(10)", "--json"}));
    EXPECT_EQ(j["gimbal_lock"]["XYZ"]["locked"], true);
    EXPECT_EQ(j["gimbal_lock"]["XYZ"]["sign"], 1);
    EXPECT_NEAR(j["gimbal_lock"]["XYZ"]["sum"].get<double>(), 40, 1e-9);
    EXPECT_NEAR(j["euler"]["XYZ"][1].get<double>(), 90, 1e-9);
    EXPECT_FALSE(j["second"].contains("XYZ"));
    const auto r = run_cli({"rotation", "Rx(30) Ry(90) Rz(10)"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("gimbal lock: XYZ (a + c = 40)"), std::string::npos) << r.out;
}

TEST(RotationCli, NotARotation) {
    expect_bad(run_cli({"rotation", "S(-1)"}), "det = -1: a reflection");
    expect_bad(run_cli({"rotation", "S(2)"}), "\"S(2)\" is not a rotation: it is not orthonormal: it scales by 2");
    expect_bad(run_cli({"rotation", "T(1,0,0)"}), "not a rotation about the origin: it has a translation (1, 0, 0)");
    expect_bad(run_cli({"rotation", "T(1,0,0)", "--json"}), "it has a translation (1, 0, 0)");
    expect_bad(run_cli({"rotation", "Rz(90", "--json"}), "bad expression");
    expect_bad(run_cli({"rotation", "Rz(90)", "--tol", "2"}), "--tol must be between 0 and 1");
}
}  // namespace t_rotation_cli_test
