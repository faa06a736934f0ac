// rotation_report_test.cpp — the rotation part of a 4x4 transform (each refusal named), the JSON of every
// representation, and the property that Rodrigues, the rotation vector, the quaternion and all 24 Euler
// orders give back the same matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "rotation/euler.hpp"
#include "rotation/expmap.hpp"
#include "rotation/quaternion.hpp"
#include "rotation/rotation_report.hpp"
#include "rotation_test_util.hpp"

namespace t_rotation_report_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using nlohmann::json;
using tl::test::kSamples;
using tl::test::max_diff;
using tl::test::RandomRotations;

namespace {

Mat4 rows4(const std::array<double, 16>& v) {
    Mat4 m(1.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) set(m, r, c, v[static_cast<size_t>(r * 4 + c)]);
    return m;
}
Mat4 embed(const Mat3& l, Vec3 t = Vec3(0.0), double w = 1) {
    Mat4 m(1.0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) set(m, r, c, at(l, r, c));
    set(m, 0, 3, t.x);
    set(m, 1, 3, t.y);
    set(m, 2, 3, t.z);
    set(m, 3, 3, w);
    return m;
}
Mat3 rows3(const json& j) {
    Mat3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) set(m, r, c, j.at(r).at(c).get<double>());
    return m;
}
// every number in a JSON value is finite (nlohmann writes NaN and inf as null)
bool all_numbers(const json& j) {
    if (j.is_null()) return false;
    if (j.is_number()) return std::isfinite(j.get<double>());
    if (j.is_array() || j.is_object())
        for (const auto& v : j)
            if (!all_numbers(v)) return false;
    return true;
}
const Mat3 kRz90 = from_rows({0, -1, 0, 1, 0, 0, 0, 0, 1});

}  // namespace

TEST(RotationPart, AcceptsRotationsUpToAPositiveFactor) {
    RandomRotations rr;
    for (int n = 0; n < 200; ++n) {
        const Mat3 r = rr.matrix();
        auto p = rotation_part(embed(r));
        ASSERT_TRUE(p.ok()) << p.error();
        ASSERT_EQ(max_diff(*p, r), 0.0);
        // w = 2 with R scaled by 2 is the rotation R
        auto q = rotation_part(embed(2.0 * r, Vec3(0.0), 2.0));
        ASSERT_TRUE(q.ok()) << q.error();
        ASSERT_LT(max_diff(*q, r), 2e-16);
        // and so is -R with w = -1
        auto s = rotation_part(embed(-1.0 * r, Vec3(0.0), -1.0));
        ASSERT_TRUE(s.ok()) << s.error();
        ASSERT_LT(max_diff(*s, r), 2e-16);
    }
}

TEST(RotationPart, NamesWhyItIsNotARotation) {
    struct Case { Mat4 m; const char* part; };
    const Mat3 I(1.0);
    for (const Case& c : {Case{embed(I, Vec3(1, 0, 0)), "it has a translation (1, 0, 0)"},
                          Case{embed(kRz90, Vec3(0, -2.5, 3)), "it has a translation (0, -2.5, 3)"},
                          Case{embed(2.0 * I), "it is not orthonormal: it scales by 2"},
                          Case{embed(0.5 * kRz90), "it is not orthonormal: it scales by 0.5"},
                          Case{embed(from_rows({2, 0, 0, 0, 1, 0, 0, 0, 1})), "its columns have lengths 2, 1, 1"},
                          Case{embed(from_rows({1, 1, 0, 0, 1, 0, 0, 0, 1})), "are not perpendicular"},
                          Case{embed(from_rows({1, 0, 0, 0, 1, 0, 0, 0, 0})), "det = 0"},
                          Case{embed(Mat3(0.0)), "det = 0"},
                          Case{embed(1e200 * I), "it scales by 1e200"},
                          Case{embed(from_rows({1e5, 0, 0, 0, 1, 0, 0, 0, 1})), "its columns have lengths 100000, 1, 1 ("},
                          Case{embed(from_rows({1e200, 0, 0, 0, 1, 0, 0, 0, 1})), "its columns have lengths 1e200, 1, 1 ("},
                          Case{embed(from_rows({1, 2, 0, 2, 4, 0, 0, 0, 1})), "det = 0: it collapses space"},
                          Case{embed(I, Vec3(0.0), 1e-300), "it scales by 1e300"},
                          Case{rows4({1e308, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1e-10}), "beyond double precision"},
                          Case{embed(from_rows({-1, 0, 0, 0, 1, 0, 0, 0, 1})), "det = -1: a reflection"},
                          Case{embed(-1.0 * I), "det = -1: a reflection"},
                          Case{rows4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1}), "it is projective (bottom row 0 0 1 1)"},
                          Case{embed(I, Vec3(0.0), 0.0), "it is projective (bottom row 0 0 0 0)"},
                          Case{rows4({1, 0, 0, 0, 0, NAN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), "not a finite number"}}) {
        auto r = rotation_part(c.m);
        ASSERT_FALSE(r.ok()) << c.part;
        EXPECT_EQ(r.code(), Errc::Invalid);
        EXPECT_NE(r.error().find(c.part), std::string::npos) << "want \"" << c.part << "\" in: " << r.error();
        EXPECT_EQ(r.error().find("nan"), std::string::npos) << r.error();
    }
}

TEST(RotationPart, ToleranceDecides) {
    // entries 1e-12 off orthonormal pass the default 1e-9, entries 1e-6 off do not unless tol allows it
    const Mat3 near = kRz90 * (1 + 1e-12);
    EXPECT_TRUE(rotation_part(embed(near)).ok());
    const Mat3 coarse = from_rows({0.707107, -0.707107, 0, 0.707107, 0.707107, 0, 0, 0, 1});
    EXPECT_FALSE(rotation_part(embed(coarse)).ok());
    EXPECT_TRUE(rotation_part(embed(coarse), 1e-5).ok());
    EXPECT_FALSE(rotation_part(embed(Mat3(1.0), Vec3(1e-6, 0, 0))).ok());
    EXPECT_TRUE(rotation_part(embed(Mat3(1.0), Vec3(1e-12, 0, 0))).ok());
}

TEST(RotationJson, RzNinetyInEveryRepresentation) {
    const json j = json::parse(rotation_json(kRz90));
    std::set<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
    EXPECT_EQ(keys, (std::set<std::string>{"matrix", "quaternion", "quaternion_order", "axis", "angle", "rotation_vector",
                                           "euler", "gimbal_lock", "second"}));
    EXPECT_EQ(max_diff(rows3(j["matrix"]), kRz90), 0.0);
    const double h = std::sqrt(0.5);
    ASSERT_EQ(j["quaternion"].size(), 4u);
    EXPECT_NEAR(j["quaternion"][0].get<double>(), h, 2e-16);
    EXPECT_EQ(j["quaternion"][1].get<double>(), 0.0);
    EXPECT_EQ(j["quaternion"][2].get<double>(), 0.0);
    EXPECT_NEAR(j["quaternion"][3].get<double>(), h, 2e-16);
    EXPECT_EQ(j["quaternion_order"], "wxyz");
    EXPECT_EQ(j["axis"], json({0.0, 0.0, 1.0}));
    EXPECT_NEAR(j["angle"].get<double>(), 90, 1e-13);
    EXPECT_NEAR(j["rotation_vector"][2].get<double>(), 90, 1e-13);
    ASSERT_EQ(j["euler"].size(), 24u);
    ASSERT_EQ(j["gimbal_lock"].size(), 24u);
    EXPECT_NEAR(j["euler"]["XYZ"][2].get<double>(), 90, 1e-13);
    EXPECT_EQ(j["euler"]["XYZ"][0].get<double>(), 0.0);
    EXPECT_NEAR(j["euler"]["zyx"][0].get<double>(), 90, 1e-13);
    // about z, the proper orders Z?Z are at their lock b = 0: only a + c = 90 is determined
    for (const char* name : {"ZXZ", "ZYZ", "zxz", "zyz"}) {
        const json& g = j["gimbal_lock"][name];
        EXPECT_EQ(g["locked"], true) << name;
        EXPECT_EQ(g["sign"], 1) << name;
        EXPECT_NEAR(g["sum"].get<double>(), 90, 1e-13) << name;
        EXPECT_EQ(j["euler"][name][2].get<double>(), 0.0) << name;
        EXPECT_FALSE(j["second"].contains(name)) << name;
    }
    // and so are the Tait–Bryan orders with z in the middle (b = 90)
    for (const char* name : {"XZY", "YZX", "xzy", "yzx"}) {
        EXPECT_EQ(j["gimbal_lock"][name]["locked"], true) << name;
        EXPECT_EQ(j["euler"][name][1].get<double>(), 90.0) << name;
    }
    EXPECT_EQ(j["gimbal_lock"]["XYZ"]["locked"], false);
    EXPECT_EQ(j["gimbal_lock"]["XYZ"]["sign"], 1);
    EXPECT_TRUE(j["second"].contains("XYZ"));
    EXPECT_EQ(j["second"].size(), 16u);
    EXPECT_TRUE(all_numbers(j));
}

TEST(RotationJson, HalfTurnAndIdentity) {
    const json id = json::parse(rotation_json(Mat3(1.0)));
    EXPECT_EQ(id["angle"].get<double>(), 0.0);
    EXPECT_EQ(id["axis"], json({1.0, 0.0, 0.0}));
    EXPECT_EQ(id["quaternion"], json({1.0, 0.0, 0.0, 0.0}));
    const json half = json::parse(rotation_json(from_rows({-1, 0, 0, 0, 1, 0, 0, 0, -1})));   // Ry(180)
    EXPECT_EQ(half["angle"].get<double>(), 180.0);
    EXPECT_EQ(half["axis"], json({0.0, 1.0, 0.0}));
    EXPECT_EQ(half["quaternion"], json({0.0, 0.0, 1.0, 0.0}));
    EXPECT_TRUE(all_numbers(id));
    EXPECT_TRUE(all_numbers(half));
    // XYZ (10, 90, 20): locked, sum 30
    const json lock = json::parse(rotation_json(euler_to_matrix(*parse_euler_order("XYZ"), {10, 90, 20})));
    EXPECT_EQ(lock["gimbal_lock"]["XYZ"]["locked"], true);
    EXPECT_NEAR(lock["gimbal_lock"]["XYZ"]["sum"].get<double>(), 30, 1e-12);
    EXPECT_EQ(lock["euler"]["XYZ"][1].get<double>(), 90.0);
}

TEST(RotationJson, EveryRepresentationGivesTheSameMatrix) {
    RandomRotations rr;
    for (int n = 0; n < kSamples / 4; ++n) {   // 24 orders each: 500 x 24 Euler round trips
        const Mat3 m = rr.matrix();
        const json j = json::parse(rotation_json(m));
        ASSERT_TRUE(all_numbers(j));
        const Quat q{j["quaternion"][0].get<double>(), j["quaternion"][1].get<double>(), j["quaternion"][2].get<double>(),
                     j["quaternion"][3].get<double>()};
        ASSERT_GE(q.w, 0.0);
        ASSERT_LT(max_diff(to_matrix(q), m), 1e-14);
        const Vec3 axis(j["axis"][0].get<double>(), j["axis"][1].get<double>(), j["axis"][2].get<double>());
        const double angle = j["angle"].get<double>();
        ASSERT_LT(max_diff(to_matrix(quat_axis_angle(axis, Angle::deg(angle))), m), 1e-14);
        const Vec3 rv(j["rotation_vector"][0].get<double>(), j["rotation_vector"][1].get<double>(),
                      j["rotation_vector"][2].get<double>());
        ASSERT_LT(max_diff(exp_map(rv), m), 1e-14);
        for (const EulerOrder& o : all_euler_orders()) {
            const json& e = j["euler"][o.name()];
            ASSERT_LT(max_diff(euler_to_matrix(o, {e[0].get<double>(), e[1].get<double>(), e[2].get<double>()}), m), 1e-13)
                << o.name();
            const json& s = j["second"][o.name()];
            ASSERT_LT(max_diff(euler_to_matrix(o, {s[0].get<double>(), s[1].get<double>(), s[2].get<double>()}), m), 1e-13)
                << o.name();
        }
    }
}

TEST(RotationJson, NoNullFromAMatrixALittleOffARotation) {
    RandomRotations rr(31);
    for (int n = 0; n < 200; ++n) {
        Mat3 m = n % 2 ? rr.matrix() : euler_to_matrix(*parse_euler_order("ZYX"), {rr.uniform(-180, 180), 90, 0});
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) set(m, r, c, at(m, r, c) * (1 + rr.uniform(-1e-9, 1e-9)));
        ASSERT_TRUE(all_numbers(json::parse(rotation_json(m))));
    }
}
}  // namespace t_rotation_report_test
