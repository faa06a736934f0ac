// classify3d_test.cpp — kinds, flags, preserved properties and summaries of classify(Mat4), scale-free
// (k * M gets the same class), and the 4x4 JSON of report3d.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "classify3d.hpp"
#include "report3d.hpp"

namespace t_classify3d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
bool has(const Classification& c, const std::string& p) {
    return std::find(c.preserves.begin(), c.preserves.end(), p) != c.preserves.end();
}
bool says(const Classification& c, const std::string& words) { return c.summary.find(words) != std::string::npos; }
Mat4 random_rotation(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1, 1), a(-180, 180);
    return rotate_axis(Angle::deg(a(rng)), *unit_axis(Vec3(u(rng), u(rng), u(rng) + 0.01)));
}
}  // namespace

TEST(Classify3d, IdentityAndItsMultiples) {
    auto id = classify(identity4());
    EXPECT_EQ(id.kind, Kind::Identity);
    EXPECT_TRUE(has(id, "every point") && has(id, "volumes") && has(id, "the origin"));
    EXPECT_EQ(classify(identity4() * 7.0).kind, Kind::Identity);
    EXPECT_EQ(classify(identity4() * -1e-200).kind, Kind::Identity);
}

TEST(Classify3d, RotationsAreRigidWithDetPlusOne) {
    auto r = classify(rotate_z(Angle::deg(90)));
    EXPECT_EQ(r.kind, Kind::Rigid);
    EXPECT_FALSE(r.reflection);
    EXPECT_TRUE(r.is_rigid && r.is_similarity && r.is_affine && r.is_linear);
    EXPECT_TRUE(has(r, "lengths") && has(r, "angles") && has(r, "orientation") && has(r, "the origin"));
    EXPECT_EQ(r.summary, "Rigid (Euclidean): a rotation by 90° about (0, 0, 1); lengths and angles are preserved.");
    EXPECT_TRUE(says(classify(rotate_x(Angle::deg(-30))), "a rotation by 30° about (-1, 0, 0)"));
    EXPECT_TRUE(says(classify(rotate_axis(Angle::deg(120), *unit_axis(Vec3(1, 1, 1)))), "a rotation by 120° about (0.57735, 0.57735, 0.57735)"));
    auto rt = classify(translate3(1, 2, 3) * rotate_x(Angle::deg(30)));
    EXPECT_EQ(rt.kind, Kind::Rigid);
    EXPECT_FALSE(rt.is_linear);
    EXPECT_FALSE(has(rt, "the origin"));
    EXPECT_TRUE(says(rt, "a rotation by 30° about (1, 0, 0), then a translation by (1, 2, 3)")) << rt.summary;
    auto t = classify(translate3(0, 0, 5));
    EXPECT_EQ(t.kind, Kind::Rigid);
    EXPECT_TRUE(says(t, "Rigid (Euclidean): a translation by (0, 0, 5)")) << t.summary;
}

TEST(Classify3d, MirrorsAreReflections) {
    auto m = classify(scale3(1, 1, -1));
    EXPECT_EQ(m.kind, Kind::Rigid);
    EXPECT_TRUE(m.reflection);
    EXPECT_FALSE(has(m, "orientation"));
    EXPECT_TRUE(says(m, "a reflection across the plane through the origin with normal (0, 0, 1)")) << m.summary;
    EXPECT_TRUE(says(m, "but orientation is reversed.")) << m.summary;
    auto p = classify(scale3(-1));
    EXPECT_TRUE(p.reflection);
    EXPECT_TRUE(says(p, "a point reflection through the origin")) << p.summary;
    auto rr = classify(rotate_z(Angle::deg(40)) * scale3(1, 1, -1));  // a rotoreflection
    EXPECT_EQ(rr.kind, Kind::Rigid);
    EXPECT_TRUE(rr.reflection);
    EXPECT_TRUE(says(rr, "a rotation combined with a reflection (det < 0)")) << rr.summary;
    // a mirror across a tilted plane: I - 2 n n^T, n = (1, 1, 0) / sqrt 2
    auto tilt = classify(from_rows4({0, -1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
    EXPECT_TRUE(says(tilt, "normal (0.707107, 0.707107, 0)")) << tilt.summary;
}

TEST(Classify3d, SimilarityLinearAffineProjective) {
    auto s = classify(scale3(2) * rotate_y(Angle::deg(10)));
    EXPECT_EQ(s.kind, Kind::Similarity);
    EXPECT_TRUE(says(s, "a rotation by 10° about (0, 1, 0) and a scaling of every length by 2")) << s.summary;
    EXPECT_FALSE(has(s, "lengths"));
    EXPECT_TRUE(has(s, "angles"));
    auto l = classify(scale3(1, 2, 3));
    EXPECT_EQ(l.kind, Kind::Linear);
    EXPECT_FALSE(has(l, "angles"));
    auto v = classify(scale3(1, 2, 0.5));  // det 1: volumes kept
    EXPECT_TRUE(has(v, "volumes"));
    auto a = classify(translate3(1, 0, 0) * scale3(1, 2, 3));
    EXPECT_EQ(a.kind, Kind::Affine);
    EXPECT_TRUE(has(a, "parallel lines") && has(a, "ratios of volumes"));
    const Mat4 persp = from_rows4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 1});
    auto p = classify(persp);
    EXPECT_EQ(p.kind, Kind::Projective);
    EXPECT_FALSE(p.is_affine);
    EXPECT_TRUE(says(p, "the plane -z + 1 = 0 is sent to infinity")) << p.summary;
}

TEST(Classify3d, DegenerateSaysWhatSpaceCollapsesOnto) {
    auto d = classify(scale3(1, 1, 0));
    EXPECT_EQ(d.kind, Kind::Degenerate);
    EXPECT_FALSE(d.invertible);
    EXPECT_EQ(d.summary, "Not invertible (det = 0): it collapses space onto a plane, so it cannot be undone.");
    EXPECT_TRUE(says(classify(scale3(1, 0, 0)), "onto a line"));
    EXPECT_TRUE(says(classify(scale3(0)), "onto a single point"));
    EXPECT_TRUE(says(classify(Mat4(0.0)), "zero matrix"));
    Mat4 bad(1.0);
    set(bad, 0, 0, INFINITY);
    EXPECT_EQ(classify(bad).kind, Kind::Degenerate);
}

TEST(Classify3d, ScaleFreeSameClassForEveryMultiple) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int n = 0; n < 200; ++n) {
        Mat4 m;
        switch (n % 5) {
            case 0: m = translate3(u(rng), u(rng), u(rng)) * random_rotation(rng); break;                    // rigid
            case 1: m = random_rotation(rng) * scale3(2.5) * random_rotation(rng); break;                   // similarity
            case 2: m = random_rotation(rng) * scale3(1, 2, 3) * random_rotation(rng); break;               // linear
            case 3: m = translate3(1, 2, 3) * random_rotation(rng) * scale3(1, 2, 3); break;                // affine
            default: m = random_rotation(rng) * from_rows4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0.2, 0.1, 1}); break;
        }
        const Kind want[5] = {Kind::Rigid, Kind::Similarity, Kind::Linear, Kind::Affine, Kind::Projective};
        const Classification c = classify(m);
        EXPECT_EQ(c.kind, want[n % 5]) << n << " " << c.summary;
        for (double k : {1e-200, 1e200, -3.0}) {
            const Classification ck = classify(m * k);
            EXPECT_EQ(ck.kind, c.kind) << n << " k=" << k;
            EXPECT_EQ(ck.reflection, c.reflection) << n << " k=" << k;
            EXPECT_EQ(ck.preserves, c.preserves) << n << " k=" << k;
        }
        // a reflection composed in flips the flag
        EXPECT_NE(classify(m * scale3(1, -1, 1)).reflection, c.reflection) << n;
    }
}

TEST(Classify3d, JsonHasFourRowsAndTheClass) {
    const nlohmann::json j = classify_report(translate3(1, 2, 3) * rotate_z(Angle::deg(90)));
    ASSERT_EQ(j["matrix"].size(), 4u);
    ASSERT_EQ(j["matrix"][0].size(), 4u);
    EXPECT_EQ(j["matrix"][0][3], 1.0);   // rows as printed: the x translation
    EXPECT_EQ(j["matrix"][1][0], 1.0);   // Rz(90): y' = x
    EXPECT_EQ(j["matrix"][3][3], 1.0);
    EXPECT_EQ(j["class"], "rigid");
    EXPECT_EQ(j["det"], 1.0);
    EXPECT_EQ(j["rank"], 4);
    EXPECT_EQ(j["reflection"], false);
    EXPECT_EQ(j["is_rigid"], true);
    EXPECT_EQ(j["is_linear"], false);
    EXPECT_EQ(j["tol"], kTol);
    EXPECT_FALSE(j.dump().find("-0,") != std::string::npos);  // no negative zero from -sin(90)
    const nlohmann::json big = transform_report(scale3(1e200));
    EXPECT_TRUE(big["det"].is_null());
    EXPECT_EQ(big["det_overflows"], true);
    EXPECT_EQ(transform_report(scale3(1, 1, 0))["rank"], 3);
}

TEST(Classify3d, PageApiReadsSixteenNumbers) {
    const auto j = nlohmann::json::parse(api3d::classify("[0,-1,0,0, 1,0,0,0, 0,0,1,0, 0,0,0,1]"));
    EXPECT_EQ(j["class"], "rigid");
    const auto e = nlohmann::json::parse(api3d::classify("[1,2,3]"));
    EXPECT_EQ(e["error"], "expected 16 matrix entries, got 3");
    const auto n = nlohmann::json::parse(api3d::decompose("[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,\"x\",1]"));
    EXPECT_EQ(n["error"], "matrix entry row 4, column 3 is not a finite number");
    const auto s = nlohmann::json::parse(api3d::invert("[1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]"));
    EXPECT_EQ(s["code"], "singular");
    const auto i = nlohmann::json::parse(api3d::invert("[2,0,0,1, 0,2,0,0, 0,0,2,0, 0,0,0,1]"));
    EXPECT_EQ(i["matrix"][0][0], 0.5);
    EXPECT_EQ(i["matrix"][0][3], -0.5);
    const auto d = nlohmann::json::parse(api3d::decompose("[2,0,0,1, 0,3,0,0, 0,0,4,0, 0,0,0,1]"));
    EXPECT_EQ(d["translation"][0], 1.0);
    EXPECT_NEAR(d["scale_factors"][0].get<double>(), 4, 1e-15);
}
}  // namespace t_classify3d_test
