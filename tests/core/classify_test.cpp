// classify_test.cpp — kinds, flags, preserved properties and summaries of classify(), including
// property tests over random rigid / similarity / affine / projective matrices (fixed seed).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "transform2d.hpp"

namespace t_classify_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
bool has(const Classification& c, const std::string& p) {
    return std::find(c.preserves.begin(), c.preserves.end(), p) != c.preserves.end();
}
Mat3 random_rotation(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> a(-180, 180);
    return rotate(Angle::deg(a(rng)));
}
Vec2 random_vec(std::mt19937_64& rng, double r = 10) {
    std::uniform_real_distribution<double> u(-r, r);
    return Vec2(u(rng), u(rng));
}
}  // namespace

TEST(Classify, KindNames) {
    EXPECT_EQ(kind_name(Kind::Identity), "identity");
    EXPECT_EQ(kind_name(Kind::Rigid), "rigid");
    EXPECT_EQ(kind_name(Kind::Similarity), "similarity");
    EXPECT_EQ(kind_name(Kind::Linear), "linear");
    EXPECT_EQ(kind_name(Kind::Affine), "affine");
    EXPECT_EQ(kind_name(Kind::Projective), "projective");
    EXPECT_EQ(kind_name(Kind::Degenerate), "degenerate");
}

TEST(Classify, LectureExamples) {
    auto id = classify(identity());
    EXPECT_EQ(id.kind, Kind::Identity);
    EXPECT_TRUE(has(id, "every point"));
    // a homogeneous multiple of the identity is the identity transform
    EXPECT_EQ(classify(from_rows({7, 0, 0, 0, 7, 0, 0, 0, 7})).kind, Kind::Identity);

    auto t = classify(translate(3, 1));
    EXPECT_EQ(t.kind, Kind::Rigid);
    EXPECT_FALSE(t.is_linear);
    EXPECT_TRUE(has(t, "lengths") && has(t, "angles") && has(t, "orientation"));
    EXPECT_FALSE(has(t, "the origin"));
    EXPECT_NE(t.summary.find("translation by (3, 1)"), std::string::npos) << t.summary;

    auto r = classify(rotate(Angle::deg(30)));
    EXPECT_EQ(r.kind, Kind::Rigid);
    EXPECT_TRUE(r.is_linear && r.is_rigid && r.is_similarity && r.is_affine);
    EXPECT_TRUE(has(r, "the origin"));
    EXPECT_NE(r.summary.find("rotation by 30°"), std::string::npos) << r.summary;

    auto rc = classify(rotate_about(Angle::deg(90), Vec2(1, 1)));
    EXPECT_EQ(rc.kind, Kind::Rigid);
    EXPECT_NE(rc.summary.find("about the point (1, 1)"), std::string::npos) << rc.summary;

    auto ts = classify(from_rows({2, 0, 3, 0, 2, 1, 0, 0, 1}));
    EXPECT_EQ(ts.kind, Kind::Similarity);
    EXPECT_TRUE(has(ts, "angles") && has(ts, "ratios of lengths"));
    EXPECT_FALSE(has(ts, "lengths"));

    auto lin = classify(rotate(Angle::deg(45)) * scale(1, 2) * rotate(Angle::deg(-45)));
    EXPECT_EQ(lin.kind, Kind::Linear);
    EXPECT_TRUE(has(lin, "parallel lines") && has(lin, "the origin"));
    EXPECT_FALSE(has(lin, "angles"));

    auto sh = classify(shear_x(1));
    EXPECT_EQ(sh.kind, Kind::Linear);
    EXPECT_TRUE(has(sh, "areas"));

    auto aff = classify(translate(1, 2) * shear_x(1));
    EXPECT_EQ(aff.kind, Kind::Affine);
    EXPECT_TRUE(has(aff, "ratios along a line") && has(aff, "parallel lines") && has(aff, "straight lines"));

    auto proj = classify(from_rows({1, 0, 0, 0, 1, 0, 0.5, 0, 1}));
    EXPECT_EQ(proj.kind, Kind::Projective);
    EXPECT_FALSE(proj.is_affine);
    EXPECT_TRUE(has(proj, "straight lines"));
    EXPECT_FALSE(has(proj, "parallel lines"));
    EXPECT_NE(proj.summary.find("sent to infinity"), std::string::npos);
}

TEST(Classify, ReflectionFlag) {
    auto rx = classify(reflect_x());
    EXPECT_EQ(rx.kind, Kind::Rigid);
    EXPECT_TRUE(rx.reflection);
    EXPECT_FALSE(has(rx, "orientation"));
    EXPECT_NE(rx.summary.find("across the x axis"), std::string::npos) << rx.summary;
    auto rl = classify(reflect_line(Angle::deg(30)));
    EXPECT_TRUE(rl.reflection);
    EXPECT_NE(rl.summary.find("at 30°"), std::string::npos) << rl.summary;
    EXPECT_FALSE(classify(rotate(Angle::deg(180))).reflection);
    EXPECT_TRUE(classify(scale(-1, 2)).reflection);
}

TEST(Classify, DegenerateSaysWhatCollapses) {
    auto p = classify(scale(0));
    EXPECT_EQ(p.kind, Kind::Degenerate);
    EXPECT_FALSE(p.invertible);
    EXPECT_NE(p.summary.find("single point"), std::string::npos) << p.summary;
    auto l = classify(scale(1, 0));
    EXPECT_EQ(l.kind, Kind::Degenerate);
    EXPECT_NE(l.summary.find("onto a line"), std::string::npos) << l.summary;
    auto pr = classify(from_rows({1, 2, 3, 2, 4, 6, 1, 1, 1}));
    EXPECT_EQ(pr.kind, Kind::Degenerate);
    auto nan = classify(from_rows({NAN, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_EQ(nan.kind, Kind::Degenerate);
    EXPECT_NE(nan.summary.find("finite"), std::string::npos);
}

TEST(Classify, PropertyRandomRigidSimilarityAffineProjective) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-3, 3), pos(0.2, 5);
    for (int i = 0; i < 500; ++i) {
        const Vec2 t = random_vec(rng);
        const Mat3 rigid = translate(t.x, t.y) * random_rotation(rng);
        auto c = classify(rigid);
        EXPECT_EQ(c.kind, Kind::Rigid) << i;
        EXPECT_FALSE(c.reflection);

        const Mat3 mirror = rigid * reflect_x();
        auto cm = classify(mirror);
        EXPECT_EQ(cm.kind, Kind::Rigid) << i;
        EXPECT_TRUE(cm.reflection);

        double k = pos(rng);
        if (std::fabs(k - 1) < 1e-3) k = 2;
        auto cs = classify(rigid * scale(k));
        EXPECT_EQ(cs.kind, Kind::Similarity) << i;

        double sx = pos(rng), sy = pos(rng);
        if (std::fabs(sx - sy) < 1e-3) sy = sx + 1;
        auto ca = classify(rigid * scale(sx, sy) * random_rotation(rng) * translate(1, 0));
        EXPECT_TRUE(ca.kind == Kind::Affine || ca.kind == Kind::Linear) << i;
        EXPECT_TRUE(ca.is_affine);
        EXPECT_FALSE(ca.is_similarity);

        Mat3 p = rigid;
        set(p, 2, 0, u(rng) * 0.1 + 0.05);
        set(p, 2, 1, u(rng) * 0.1);
        auto cp = classify(p);
        EXPECT_EQ(cp.kind, Kind::Projective) << i;
        // a homogeneous multiple is the same transform
        EXPECT_EQ(classify(rigid * 3.0).kind, Kind::Rigid);
    }
}

// ---- scale-free classes (issue 9): kM is the same transform as M ----------------------------------------
namespace {
// Random well-conditioned matrices of every class: rigid, similarity, linear, affine, projective.
std::vector<Mat3> random_classed(std::mt19937_64& rng, int n) {
    std::uniform_real_distribution<double> u(-1, 1), s(0.5, 2);
    std::vector<Mat3> out;
    for (int i = 0; i < n; ++i) {
        const Vec2 t = random_vec(rng);
        out.push_back(translate(t.x, t.y) * random_rotation(rng));                                     // rigid
        out.push_back(translate(t.x, t.y) * random_rotation(rng) * scale(s(rng) + 0.1));                // similarity
        out.push_back(random_rotation(rng) * scale(s(rng), s(rng) + 2.5) * random_rotation(rng));      // linear
        out.push_back(translate(t.x, t.y) * random_rotation(rng) * scale(s(rng), s(rng) + 2.5));      // affine
        Mat3 p = random_rotation(rng) * scale(s(rng), s(rng));
        set(p, 2, 0, 0.3 * u(rng) + 0.4);
        set(p, 2, 1, 0.3 * u(rng));
        out.push_back(p);                                                                               // projective
    }
    return out;
}
}  // namespace

TEST(Classify, PropertyEveryNonZeroMultipleHasTheSameClass) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> expo(-9, 9);
    int checked = 0;
    for (const Mat3& m : random_classed(rng, 60)) {
        const Classification c = classify(m);
        ASSERT_NE(c.kind, Kind::Degenerate);
        for (int rep = 0; rep < 6; ++rep) {
            const double k = std::pow(10.0, expo(rng)) * (rep % 2 ? -1 : 1);
            const Classification ck = classify(m * k);
            EXPECT_EQ(kind_name(ck.kind), kind_name(c.kind)) << "k = " << k;
            EXPECT_EQ(ck.preserves, c.preserves) << "k = " << k;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 300 * 6);
}

TEST(Classify, TranslationsAndScalesOfAnySizeKeepTheirClass) {
    for (double t : {1e-8, 1.0, 1e4, 1e8, 1e12}) {
        EXPECT_EQ(classify(translate(t, -t)).kind, Kind::Rigid) << t;
        EXPECT_TRUE(inverse(translate(t, -t)).ok()) << t;
    }
    for (double s : {1e-8, 1e-6, 1e-3, 2.0, 1e6, 1e10, 1e12}) {
        EXPECT_EQ(classify(scale(s)).kind, Kind::Similarity) << s;
        EXPECT_EQ(classify(rotate(Angle::deg(30)) * scale(s)).kind, Kind::Similarity) << s;
        const auto inv = inverse(scale(s));
        ASSERT_TRUE(inv.ok()) << s;
        EXPECT_EQ(classify(*inv).kind, Kind::Similarity) << "the inverse of S(" << s << ") is invertible too";
    }
    // non-uniform: condition number s, linear up to the tolerance's 1e9
    for (double s : {1e-8, 1e-6, 1e6, 1e8}) EXPECT_EQ(classify(scale(s, 1)).kind, Kind::Linear) << s;
    EXPECT_EQ(classify(scale(1e10, 1)).kind, Kind::Degenerate);
    // 1e-110 times the identity is the identity
    EXPECT_EQ(classify(from_rows({1e-110, 0, 0, 0, 1e-110, 0, 0, 0, 1e-110})).kind, Kind::Identity);
}

TEST(Classify, TolSetsTheOneRule) {
    // S(1e6, 1): sigma_min / sigma_max = 1e-6
    EXPECT_EQ(classify(scale(1e6, 1)).kind, Kind::Linear);
    EXPECT_EQ(classify(scale(1e6, 1), 1e-5).kind, Kind::Degenerate);
    EXPECT_FALSE(inverse(scale(1e6, 1), 1e-5).ok());
    EXPECT_EQ(inverse(scale(1e6, 1), 1e-5).code(), Errc::Singular);
    // a rotation by 1e-4 degrees is the identity at tol 1e-3, not at the default
    EXPECT_EQ(classify(rotate(Angle::deg(1e-4))).kind, Kind::Rigid);
    EXPECT_EQ(classify(rotate(Angle::deg(1e-4)), 1e-3).kind, Kind::Identity);
    // projective matrices follow the same rule on the whole 3x3
    const Mat3 p = from_rows({1, 0, 0, 0, 1e-7, 0, 0.5, 0, 1});
    EXPECT_EQ(classify(p).kind, Kind::Projective);
    EXPECT_EQ(classify(p, 1e-6).kind, Kind::Degenerate);
    EXPECT_TRUE(has(classify(translate(1, 2)), "cross-ratios"));
}
}  // namespace t_classify_test
