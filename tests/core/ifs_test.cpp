// ifs_test.cpp — the IFS model: maps and matrices, probability modes, validation, contraction factors,
// similarity ratios and dimension, bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "ifs.hpp"

namespace t_ifs_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
Ifs make2(std::vector<IfsMap> maps, ProbMode mode = ProbMode::Given) {
    Ifs f;
    f.name = "t";
    f.maps = std::move(maps);
    f.mode = mode;
    return f;
}
bool has(const std::vector<std::string>& v, const std::string& needle) {
    for (const auto& s : v)
        if (s.find(needle) != std::string::npos) return true;
    return false;
}
// A warning of this code whose message contains the needle.
bool has(const std::vector<Warning>& v, WarnCode code, const std::string& needle) {
    for (const auto& w : v)
        if (w.code == code && w.message.find(needle) != std::string::npos) return true;
    return false;
}
}  // namespace

TEST(IfsMap, FractintRowMeaning) {
    // x' = a x + b y + e, y' = c x + d y + f
    IfsMap m = IfsMap::from_2d(1, 2, 3, 4, 5, 6, 0.5);
    Vec2 q = m.apply(Vec2(10, 100));
    EXPECT_DOUBLE_EQ(q.x, 1 * 10 + 2 * 100 + 5);
    EXPECT_DOUBLE_EQ(q.y, 3 * 10 + 4 * 100 + 6);
    EXPECT_DOUBLE_EQ(m.p, 0.5);
    // the same through the 3x3 homogeneous matrix
    Image im = apply_point(to_mat3(m), Vec2(10, 100));
    EXPECT_DOUBLE_EQ(im.point.x, q.x);
    EXPECT_DOUBLE_EQ(im.point.y, q.y);
    IfsMap back = map_from_mat3(to_mat3(m), 0.5);
    EXPECT_EQ(back.m, m.m);
    EXPECT_EQ(back.t, m.t);
}

TEST(IfsMap, ThreeDRowAndMat4) {
    IfsMap m = IfsMap::from_3d({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}, 1);
    glm::dvec3 q = m.apply(glm::dvec3(1, 10, 100));
    EXPECT_DOUBLE_EQ(q.x, 1 + 20 + 300 + 10);
    EXPECT_DOUBLE_EQ(q.y, 4 + 50 + 600 + 11);
    EXPECT_DOUBLE_EQ(q.z, 7 + 80 + 900 + 12);
    glm::dvec4 h = to_mat4(m) * glm::dvec4(1, 10, 100, 1);
    EXPECT_DOUBLE_EQ(h.x, q.x);
    EXPECT_DOUBLE_EQ(h.y, q.y);
    EXPECT_DOUBLE_EQ(h.z, q.z);
    IfsMap back = map_from_mat4(to_mat4(m));
    EXPECT_EQ(back.m, m.m);
    EXPECT_EQ(back.t, m.t);
}

TEST(IfsMap, ComposeIsFirstThenSecond) {
    IfsMap f = IfsMap::from_2d(0.5, 0, 0, 0.5, 1, 0, 0.5);
    IfsMap g = IfsMap::from_2d(0, -1, 1, 0, 0, 2, 0.4);  // rotate 90 then move up 2
    IfsMap gf = compose(f, g);
    Vec2 p(3, -7);
    Vec2 want = g.apply(f.apply(p));
    Vec2 got = gf.apply(p);
    EXPECT_DOUBLE_EQ(got.x, want.x);
    EXPECT_DOUBLE_EQ(got.y, want.y);
    EXPECT_DOUBLE_EQ(gf.p, 0.5 * 0.4);
}

TEST(Probabilities, GivenAreNormalized) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1), IfsMap::from_2d(.5, 0, 0, .5, 1, 0, 3)});
    auto p = probabilities(f);
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_DOUBLE_EQ(p.value()[0], 0.25);
    EXPECT_DOUBLE_EQ(p.value()[1], 0.75);
}

TEST(Probabilities, EqualIgnoresTheColumn) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 0.9), IfsMap::from_2d(.5, 0, 0, .5, 1, 0, 0.05),
                   IfsMap::from_2d(.5, 0, 0, .5, 1, 1, 0.05)},
                  ProbMode::Equal);
    auto p = probabilities(f);
    ASSERT_TRUE(p.ok());
    for (double v : p.value()) EXPECT_DOUBLE_EQ(v, 1.0 / 3);
}

TEST(Probabilities, DetWeightsWithFloor) {
    // The Barnsley fern: |det| = 0 (floored to 0.01), 0.85·0.85+0.04·0.04 = 0.7241,
    // 0.2·0.22+0.26·0.23 = 0.1038, |-0.15·0.24-0.28·0.26| = 0.1088.
    Ifs f = make2({IfsMap::from_2d(0, 0, 0, .16, 0, 0, .01), IfsMap::from_2d(.85, .04, -.04, .85, 0, 1.6, .85),
                   IfsMap::from_2d(.2, -.26, .23, .22, 0, 1.6, .07), IfsMap::from_2d(-.15, .28, .26, .24, 0, .44, .07)},
                  ProbMode::Det);
    const double w[4] = {kDetFloor, 0.7241, 0.1038, 0.1088};
    const double sum = w[0] + w[1] + w[2] + w[3];
    auto p = probabilities(f);
    ASSERT_TRUE(p.ok());
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.value()[size_t(i)], w[i] / sum, 1e-12) << "map " << i;
    auto raw = raw_weights(f);
    EXPECT_NEAR(raw[0], 0.01, 1e-15);
    EXPECT_NEAR(raw[3], 0.1088, 1e-12);  // |det|, not det (a reflection has det < 0)
}

TEST(Probabilities, DetIn3DUsesTheCube) {
    Ifs f;
    f.dim = 3;
    f.mode = ProbMode::Det;
    f.maps = {IfsMap::from_3d({.5, 0, 0, 0, .5, 0, 0, 0, .5, 0, 0, 0}), IfsMap::from_3d({.25, 0, 0, 0, .5, 0, 0, 0, .5, 1, 0, 0})};
    auto p = probabilities(f);
    ASSERT_TRUE(p.ok());
    EXPECT_NEAR(p.value()[0], 0.125 / (0.125 + 0.0625), 1e-12);
}

TEST(Probabilities, ZeroSumIsAnErrorButOtherModesWork) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 0), IfsMap::from_2d(.5, 0, 0, .5, 1, 0, 0)});
    auto p = probabilities(f);
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error().find("sum to 0"), std::string::npos) << p.error();
    Validation v = validate(f);
    EXPECT_FALSE(v.ok());
    f.mode = ProbMode::Equal;
    EXPECT_TRUE(probabilities(f).ok());
    EXPECT_TRUE(validate(f).ok());
}

TEST(Probabilities, NegativeCountsAsZero) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, -0.5), IfsMap::from_2d(.5, 0, 0, .5, 1, 0, 0.5)});
    auto p = probabilities(f);
    ASSERT_TRUE(p.ok());
    EXPECT_DOUBLE_EQ(p.value()[0], 0.0);
    EXPECT_DOUBLE_EQ(p.value()[1], 1.0);
    Validation v = validate(f);
    EXPECT_TRUE(v.ok());
    EXPECT_TRUE(has(v.warnings, WarnCode::NegativeProbability, "map 1: negative probability")) << v.message();
}

TEST(Validation, NoMaps) {
    Ifs f;
    Validation v = validate(f);
    ASSERT_FALSE(v.ok());
    EXPECT_TRUE(has(v.errors, "no maps"));
    EXPECT_FALSE(probabilities(f).ok());
}

TEST(Validation, NonFiniteNamesMapAndNumber) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1), IfsMap::from_2d(.5, 0, 0, .5, NAN, 0, 1)});
    Validation v = validate(f);
    ASSERT_FALSE(v.ok());
    EXPECT_TRUE(has(v.errors, "map 2: number 5 (e) is not finite")) << v.message();
    Ifs g;
    g.dim = 3;
    g.maps = {IfsMap::from_3d({.5, 0, 0, 0, .5, 0, 0, 0, INFINITY, 0, 0, 0})};
    v = validate(g);
    ASSERT_FALSE(v.ok());
    EXPECT_TRUE(has(v.errors, "map 1: number 9 (i) is not finite")) << v.message();
}

TEST(Validation, BadDimension) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1)});
    f.dim = 4;
    EXPECT_FALSE(validate(f).ok());
}

TEST(Contraction, LargestSingularValue) {
    const double c = std::cos(0.7), s = std::sin(0.7);
    EXPECT_NEAR(contraction_factor(IfsMap::from_2d(0.5 * c, -0.5 * s, 0.5 * s, 0.5 * c, 3, 4), 2), 0.5, 1e-14);
    EXPECT_NEAR(contraction_factor(IfsMap::from_2d(0.3, 0, 0, -0.8, 0, 0), 2), 0.8, 1e-14);
    // shear [1 1; 0 1]: singular values are the golden ratio and its inverse
    EXPECT_NEAR(contraction_factor(IfsMap::from_2d(1, 1, 0, 1, 0, 0), 2), (1 + std::sqrt(5.0)) / 2, 1e-12);
    EXPECT_NEAR(contraction_factor(IfsMap::from_2d(0, 0, 0, 0, 1, 1), 2), 0.0, 1e-15);
    EXPECT_NEAR(contraction_factor(IfsMap::from_3d({0.2, 0, 0, 0, 0.9, 0, 0, 0, -0.5, 0, 0, 0}), 3), 0.9, 1e-12);
    // rotation about z times 0.4, then a shear: compare with the 2D closed form on the xy block
    IfsMap m3 = IfsMap::from_3d({0.4 * c, -0.4 * s, 0, 0.4 * s, 0.4 * c, 0, 0, 0, 0.1, 0, 0, 0});
    EXPECT_NEAR(contraction_factor(m3, 3), 0.4, 1e-12);
    IfsMap sh = IfsMap::from_3d({1, 1, 0, 0, 1, 0, 0, 0, 0.2, 0, 0, 0});
    EXPECT_NEAR(contraction_factor(sh, 3), (1 + std::sqrt(5.0)) / 2, 1e-9);
}

TEST(Contraction, NonContractiveReportedByIndex) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1), IfsMap::from_2d(-1, 0, 0, -1, 0, 10, 1),
                   IfsMap::from_2d(1.5, 0, 0, 0.2, 0, 0, 1)});
    Validation v = validate(f);
    EXPECT_TRUE(v.ok());  // renderable: rendering stays bounded
    ASSERT_EQ(v.non_contractive.size(), 2u);
    EXPECT_EQ(v.non_contractive[0].index, 1);
    EXPECT_NEAR(v.non_contractive[0].factor, 1.0, 1e-15);
    EXPECT_EQ(v.non_contractive[1].index, 2);
    EXPECT_NEAR(v.non_contractive[1].factor, 1.5, 1e-15);
    EXPECT_TRUE(has(v.warnings, WarnCode::NonContractive, "map 2 does not contract: factor 1 ")) << v.message();
    EXPECT_TRUE(has(v.warnings, WarnCode::NonContractive, "map 3 does not contract: factor 1.5 ")) << v.message();
}

TEST(Similarity, RatioOnlyForSimilarities) {
    const double c = std::cos(1.1), s = std::sin(1.1);
    auto r = similarity_ratio(IfsMap::from_2d(0.3 * c, -0.3 * s, 0.3 * s, 0.3 * c, 0, 0), 2);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR(*r, 0.3, 1e-14);
    auto refl = similarity_ratio(IfsMap::from_2d(0.3, 0, 0, -0.3, 0, 0), 2);  // reflections are similarities
    ASSERT_TRUE(refl.has_value());
    EXPECT_NEAR(*refl, 0.3, 1e-15);
    EXPECT_FALSE(similarity_ratio(IfsMap::from_2d(0.3, 0, 0, 0.2, 0, 0), 2).has_value());
    EXPECT_FALSE(similarity_ratio(IfsMap::from_2d(0.3, 0.1, 0, 0.3, 0, 0), 2).has_value());
    EXPECT_FALSE(similarity_ratio(IfsMap::from_2d(0, 0, 0, 0, 0, 0), 2).has_value());
}

TEST(Similarity, DimensionSolvesMoransEquation) {
    // 3 maps of ratio 1/2: log 3 / log 2; ratios 1/2 and 1/4: (1/2)^s + (1/4)^s = 1 -> s = log2(golden ratio)
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0), IfsMap::from_2d(.5, 0, 0, .5, 1, 0), IfsMap::from_2d(.5, 0, 0, .5, 0, 1)});
    auto d = similarity_dimension(f);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(*d, std::log(3.0) / std::log(2.0), 1e-12);
    Ifs g = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0), IfsMap::from_2d(.25, 0, 0, .25, 1, 0)});
    d = similarity_dimension(g);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(*d, std::log((1 + std::sqrt(5.0)) / 2) / std::log(2.0), 1e-12);
    // not all similarities (the fern's stem is singular): undefined
    Ifs h = make2({IfsMap::from_2d(0, 0, 0, .16, 0, 0), IfsMap::from_2d(.5, 0, 0, .5, 0, 0)});
    EXPECT_FALSE(similarity_dimension(h).has_value());
    // a ratio >= 1: undefined
    Ifs k = make2({IfsMap::from_2d(1, 0, 0, 1, 0, 0), IfsMap::from_2d(.5, 0, 0, .5, 0, 0)});
    EXPECT_FALSE(similarity_dimension(k).has_value());
}

TEST(ProbModeNames, RoundTrip) {
    for (ProbMode m : {ProbMode::Given, ProbMode::Equal, ProbMode::Det}) {
        auto back = parse_prob_mode(prob_mode_name(m));
        ASSERT_TRUE(back.ok());
        EXPECT_EQ(back.value(), m);
    }
    EXPECT_TRUE(parse_prob_mode("|det|").ok());
    auto bad = parse_prob_mode("random");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().find("given, equal or det"), std::string::npos);
}

TEST(Bounds, ParseAndAspect) {
    auto b = parse_bounds("-1,2.5, 0 ,4");
    ASSERT_TRUE(b.ok()) << b.error();
    EXPECT_DOUBLE_EQ(b->xmin, -1);
    EXPECT_DOUBLE_EQ(b->xmax, 2.5);
    EXPECT_DOUBLE_EQ(b->ymax, 4);
    EXPECT_FALSE(parse_bounds("1,0,0,1").ok());   // xmin > xmax
    EXPECT_FALSE(parse_bounds("0,1,0").ok());     // three numbers
    EXPECT_FALSE(parse_bounds("0,1,0,1,5").ok()); // trailing text
    auto bad = parse_bounds("0,x,0,1");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.column(), 3);
    EXPECT_EQ(bad.error(), "bounds \"0,x,0,1\": expected 4 numbers xmin,xmax,ymin,ymax");
    // a huge --bounds is quoted by its start and length, not echoed whole
    auto huge = parse_bounds("0,1,0,1" + std::string(100000, ' ') + "x");
    ASSERT_FALSE(huge.ok());
    EXPECT_LT(huge.error().size(), 200u) << huge.error();
    EXPECT_NE(huge.error().find("(100008 bytes)"), std::string::npos) << huge.error();
    Bounds2 wide = Bounds2{0, 4, 0, 1}.with_aspect(1.0);
    EXPECT_DOUBLE_EQ(wide.width(), 4);
    EXPECT_DOUBLE_EQ(wide.height(), 4);
    EXPECT_DOUBLE_EQ(0.5 * (wide.ymin + wide.ymax), 0.5);
}

// ---- bounded attractors, limits (ifs_limits.hpp) ---------------------------------------------------------
namespace {
// The .ifs entry `huge { 1e300 0 0 1e300 0 0 .5  .5 0 0 .5 .5 0 .5 }`: one map stretches by 1e300.
Ifs huge_map() {
    return make2({IfsMap::from_2d(1e300, 0, 0, 1e300, 0, 0, .5), IfsMap::from_2d(.5, 0, 0, .5, .5, 0, .5)});
}
}  // namespace

TEST(Growth, AHugeMapHasNoBoundedAttractor) {
    Validation v = validate(huge_map());
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.code, Errc::Degenerate);
    EXPECT_EQ(v.error().code, Errc::Degenerate);
    EXPECT_TRUE(has(v.errors, "the IFS has no bounded attractor: map 1 stretches by 1e300 and is chosen with probability 0.5"))
        << v.message();
    EXPECT_TRUE(has(v.errors, "Make map 1 contract")) << v.message();
    auto g = growth(huge_map());
    ASSERT_TRUE(g.ok()) << g.error();
    EXPECT_EQ(g->steps, 0);                              // similarities: λ = Σ p log r exactly, no steps
    EXPECT_NEAR(g->rate, 0.5 * std::log(1e300) + 0.5 * std::log(0.5), 1e-9);
    EXPECT_TRUE(g->runs_away());
    EXPECT_EQ(g->worst, 0);
    EXPECT_DOUBLE_EQ(g->worst_factor, 1e300);            // not inf: the squares are taken scaled
}

TEST(Growth, ScaleTenThousandAtHalfProbabilityIsRefusedAndAtLowProbabilityDrawn) {
    Ifs f = make2({IfsMap::from_2d(1e4, 0, 0, 1e4, 0, 0, .5), IfsMap::from_2d(.5, 0, 0, .5, 1, 0, .5)});
    Validation v = validate(f);
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.code, Errc::Degenerate);
    EXPECT_TRUE(has(v.errors, "map 1 stretches by 10000")) << v.message();
    // the same map chosen once in a thousand steps: on average the maps contract, so the lab draws it and
    // warns (a stretching map with p > 0 makes the attractor unbounded in theory; the points settle anyway)
    f.maps[0].p = 0.001;
    f.maps[1].p = 0.999;
    Validation w = validate(f);
    EXPECT_TRUE(w.ok()) << w.message();
    ASSERT_EQ(w.non_contractive.size(), 1u);
    EXPECT_TRUE(has(w.warnings, WarnCode::NonContractive, "map 1 does not contract: factor 10000 (>= 1); the maps still "
                                                          "contract on average (at most ×"))
        << w.message();
}

TEST(Growth, AShearThatStretchesButShrinksInTheLongRunIsDrawn) {
    // |A| = 2.1 but A² = 0.25·[1 8; 0 1] ... Aⁿ -> 0: the growth rate is log 0.5, found by the estimate
    Ifs f = make2({IfsMap::from_2d(.5, 2, 0, .5, 0, 0, 1)});
    auto g = growth(f);
    ASSERT_TRUE(g.ok());
    EXPECT_GT(g->bound, 0.0);
    EXPECT_EQ(g->steps, kGrowthSteps);                   // the work of the estimate: exactly its steps
    EXPECT_NEAR(g->rate, std::log(0.5), 0.01);
    EXPECT_FALSE(g->runs_away());
    Validation v = validate(f);
    EXPECT_TRUE(v.ok()) << v.message();
    EXPECT_TRUE(has(v.warnings, WarnCode::NonContractive, "contract on average (about ×0.5")) << v.message();
}

TEST(Growth, IsometriesAreNeutralAndUnusedMapsDoNotCount) {
    const double c = std::cos(0.7), s = std::sin(0.7);
    Ifs f = make2({IfsMap::from_2d(c, -s, s, c, 0, 0, 1), IfsMap::from_2d(-1, 0, 0, 1, 2, 0, 1)});
    Validation v = validate(f);
    EXPECT_TRUE(v.ok()) << v.message();
    EXPECT_TRUE(has(v.warnings, WarnCode::NonContractive, "neither contract nor stretch")) << v.message();
    // a map that stretches but has probability 0 is never used by the chaos game
    Ifs u = make2({IfsMap::from_2d(1e300, 0, 0, 1e300, 0, 0, 0), IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1)});
    Validation w = validate(u);
    EXPECT_TRUE(w.ok()) << w.message();
    EXPECT_TRUE(has(w.warnings, WarnCode::NonContractive, "its probability is 0")) << w.message();
}

TEST(Growth, ThreeDMapsAndModes) {
    Ifs f;
    f.dim = 3;
    f.maps = {IfsMap::from_3d({1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300, 0, 0, 0}, 1),
              IfsMap::from_3d({.5, 0, 0, 0, .5, 0, 0, 0, .5, 1, 0, 0}, 1)};
    Validation v = validate(f);
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.code, Errc::Degenerate);
    // the det mode gives the huge map almost all the weight: still refused
    f.mode = ProbMode::Det;
    EXPECT_EQ(validate(f).code, Errc::Degenerate);
    // equal weights of a 3D stretch by 3 and a contraction by 0.1: Σ p log r = (log 3 + log 0.1) / 2 < 0
    f.mode = ProbMode::Equal;
    f.maps[0] = IfsMap::from_3d({3, 0, 0, 0, 3, 0, 0, 0, 3, 0, 0, 0});
    f.maps[1] = IfsMap::from_3d({.1, 0, 0, 0, .1, 0, 0, 0, .1, 1, 0, 0});
    EXPECT_TRUE(validate(f).ok()) << validate(f).message();
}

TEST(Validation, TranslationsBeyondTheLimitAreARangeError) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 1e300, 0, 1), IfsMap::from_2d(.5, 0, 0, .5, 0, -2e12, 1)});
    Validation v = validate(f);
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.code, Errc::Range);
    EXPECT_TRUE(has(v.errors, "map 1: number 5 (e) = 1e300 is too large")) << v.message();
    EXPECT_TRUE(has(v.errors, "map 2: number 6 (f) = -2e12 is too large")) << v.message();
    f.maps[0].t[0] = kMaxIfsTranslation;                 // at the limit: fine
    f.maps[1].t[1] = -kMaxIfsTranslation;
    EXPECT_TRUE(validate(f).ok()) << validate(f).message();
}

TEST(Validation, MapsAtTheLimitAndOneMore) {
    std::vector<IfsMap> maps(kMaxIfsMaps, IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1));
    for (size_t i = 0; i < maps.size(); ++i) maps[i].t[0] = double(i);
    Ifs f = make2(maps);
    EXPECT_TRUE(validate(f).ok()) << validate(f).message();
    f.maps.push_back(f.maps.back());
    Validation v = validate(f);
    ASSERT_FALSE(v.ok());
    EXPECT_EQ(v.code, Errc::Budget);
    EXPECT_TRUE(has(v.errors, "the IFS has 256 maps, more than the lab's limit of 255")) << v.message();
    Ifs many = make2(std::vector<IfsMap>(10000, IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1)));
    EXPECT_EQ(validate(many).code, Errc::Budget);
}

TEST(Probabilities, WeightsNearTheTopOfTheDoubleRangeNormalize) {
    Ifs f = make2({IfsMap::from_2d(.5, 0, 0, .5, 0, 0, 1e308), IfsMap::from_2d(.5, 0, 0, .5, 1, 0, 1.7e308)});
    auto p = probabilities(f);
    ASSERT_TRUE(p.ok()) << p.error();   // the plain sum is inf
    EXPECT_NEAR(p.value()[0], 1 / 2.7, 1e-15);
    EXPECT_NEAR(p.value()[1], 1.7 / 2.7, 1e-15);
}

TEST(Contraction, HugeAndTinyEntriesDoNotOverflow) {
    EXPECT_DOUBLE_EQ(contraction_factor(IfsMap::from_2d(1e300, 0, 0, 1e300, 0, 0), 2), 1e300);
    EXPECT_DOUBLE_EQ(contraction_factor(IfsMap::from_2d(0, -1e-300, 1e-300, 0, 0, 0), 2), 1e-300);
    EXPECT_NEAR(contraction_factor(IfsMap::from_3d({0, 0, 2e200, 0, 1e200, 0, 1e190, 0, 0, 0, 0, 0}), 3) / 2e200, 1.0, 1e-12);
}
}  // namespace t_ifs_test
