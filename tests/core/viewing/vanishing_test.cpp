// vanishing_test.cpp — vanishing points: far points of several parallel lines projected one by one land on
// the vanishing point of their direction (random cameras and directions, fixed seeds); one-, two- and
// three-point perspective; a direction parallel to the image plane is at infinity with its image direction; the
// horizon of a plane passes through the vanishing points of its directions; and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "viewing/vanishing.hpp"
#include "viewing_test_util.hpp"

namespace t_vanishing_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::viewing;
using namespace tl::viewing::vtest;

namespace {



Vec2 ndc_of(const Mat4& pv, Vec3 x) {
    const Vec4 h = pv * Vec4(x, 1.0);
    return Vec2(h.x / h.w, h.y / h.w);
}

}  // namespace

TEST(ViewingVanishing, FarPointsOfParallelLinesMeetAtTheVanishingPoint) {
    std::mt19937_64 rng(1430);
    const Mat4 p = *perspective(70, 1.5, 0.1, 100);
    int checked = 0;
    for (int i = 0; i < 300; ++i) {
        const Mat4 pv = p * random_view(rng);
        const Vec3 d = glm::normalize(rand_vec(rng, -1, 1));
        auto vp = vanishing_point(d, pv);
        ASSERT_TRUE(vp.ok()) << vp.error();
        if (vp->at_infinity || vp->behind || glm::length(vp->ndc) > 50) continue;
        ++checked;
        // five parallel lines p_k + t d: their far points' pictures coincide and approach the vanishing point
        std::vector<Vec2> far;
        for (int k = 0; k < 5; ++k) {
            const Vec3 base = rand_vec(rng, -3, 3);
            const Vec2 a = ndc_of(pv, base + 1e4 * d), b = ndc_of(pv, base + 1e9 * d);
            EXPECT_LT(glm::length(b - vp->ndc), glm::length(a - vp->ndc) + 1e-9) << i;   // closer further out
            EXPECT_LT(glm::length(b - vp->ndc), 1e-5 * (1 + glm::length(vp->ndc))) << i;
            far.push_back(b);
        }
        for (const Vec2& f : far) EXPECT_LT(glm::length(f - far[0]), 2e-5 * (1 + glm::length(vp->ndc))) << i;
        // the length and the sign of d: -d has the same vanishing point (on the other side of the eye)
        auto scaled = vanishing_point(d * 40.0, pv);
        auto opposite = vanishing_point(-d, pv);
        EXPECT_LT(glm::length(scaled->ndc - vp->ndc), 1e-9 * (1 + glm::length(vp->ndc)));
        EXPECT_LT(glm::length(opposite->ndc - vp->ndc), 1e-9 * (1 + glm::length(vp->ndc)));
        EXPECT_TRUE(opposite->behind);
    }
    EXPECT_GT(checked, 100);
}

TEST(ViewingVanishing, OneTwoAndThreePointPerspective) {
    const Mat4 p = *perspective(90, 1, 1, 100);
    const Viewport vp = *make_viewport(0, 0, 400, 400);
    // one-point: the camera looks down -z; the receding edges (along -z) vanish at the centre, x and y at infinity
    const Mat4 one = p * *look_at({0, 1, 5}, {0, 1, 0}, {0, 1, 0});
    auto c = vanishing_point({0, 0, -1}, one, vp);
    ASSERT_TRUE(c.ok());
    EXPECT_FALSE(c->at_infinity);
    EXPECT_LT(glm::length(c->ndc), 1e-15);
    EXPECT_LT(glm::length(c->pixel - Vec2(200, 200)), 1e-12);
    auto x = vanishing_point({1, 0, 0}, one, vp);
    ASSERT_TRUE(x.ok());
    EXPECT_TRUE(x->at_infinity);
    EXPECT_LT(glm::length(x->ndc_direction - Vec2(1, 0)), 1e-15);
    EXPECT_LT(glm::length(x->pixel_direction - Vec2(1, 0)), 1e-15);
    EXPECT_TRUE(vanishing_point({0, 1, 0}, one, vp)->at_infinity);
    EXPECT_TRUE(vanishing_point({0, 0, 1}, one, vp)->behind);
    // two-point: turned 45 degrees about y; x and z vanish left and right on the horizon y = 0, y at infinity
    const Mat4 two = p * *look_at({5, 0, 5}, {0, 0, 0}, {0, 1, 0});
    auto vx = vanishing_point({-1, 0, 0}, two), vz = vanishing_point({0, 0, -1}, two);
    ASSERT_TRUE(vx.ok() && vz.ok());
    EXPECT_FALSE(vx->at_infinity || vz->at_infinity);
    EXPECT_NEAR(vx->ndc.y, 0, 1e-15);
    EXPECT_NEAR(vz->ndc.y, 0, 1e-15);
    EXPECT_NEAR(vx->ndc.x, -vz->ndc.x, 1e-12);
    EXPECT_TRUE(vanishing_point({0, 1, 0}, two)->at_infinity);
    // three-point: also tilted down; all three axes vanish at finite points
    const Mat4 three = p * *look_at({5, 5, 5}, {0, 0, 0}, {0, 1, 0});
    for (Vec3 d : {Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)}) EXPECT_FALSE(vanishing_point(d, three)->at_infinity);
}

TEST(ViewingVanishing, TheHorizonPassesThroughTheVanishingPointsOfThePlanesDirections) {
    std::mt19937_64 rng(1431);
    const Mat4 p = *perspective(60, 1.6, 0.1, 100);
    const Viewport vp = *make_viewport(5, 7, 1600, 1000);
    for (int i = 0; i < 200; ++i) {
        const Mat4 pv = p * random_view(rng);
        const Vec3 n = glm::normalize(rand_vec(rng, -1, 1));
        auto h = horizon(n, pv, vp);
        ASSERT_TRUE(h.ok()) << h.error();
        if (h->at_infinity) continue;
        EXPECT_NEAR(glm::length(Vec2(h->ndc.a, h->ndc.b)), 1, 1e-12);
        EXPECT_NEAR(h->ndc.a * h->ndc.point.x + h->ndc.b * h->ndc.point.y + h->ndc.c, 0, 1e-9);
        for (int k = 0; k < 5; ++k) {
            const Vec3 d = glm::cross(n, rand_vec(rng, -1, 1));   // a direction in the plane
            if (glm::length(d) < 0.1) continue;
            auto v = vanishing_point(d, pv, vp);
            ASSERT_TRUE(v.ok());
            if (v->at_infinity) {   // then the horizon runs along its image direction
                EXPECT_NEAR(h->ndc.a * v->ndc_direction.x + h->ndc.b * v->ndc_direction.y, 0, 1e-6) << i;
                continue;
            }
            const double s = 1 + glm::length(v->ndc);
            EXPECT_NEAR(h->ndc.a * v->ndc.x + h->ndc.b * v->ndc.y + h->ndc.c, 0, 1e-9 * s) << i;
            EXPECT_NEAR(h->pixel.a * v->pixel.x + h->pixel.b * v->pixel.y + h->pixel.c, 0, 1e-6 * s) << i;
        }
    }
}

TEST(ViewingVanishing, TheGroundsHorizonOfALevelCameraIsTheMiddleRow) {
    const Mat4 pv = *perspective(60, 1, 0.1, 100) * *look_at({0, 2, 0}, {0, 2, -5}, {0, 1, 0});
    auto h = horizon({0, 1, 0}, pv, *make_viewport(0, 0, 200, 100));
    ASSERT_TRUE(h.ok());
    EXPECT_FALSE(h->at_infinity);
    EXPECT_NEAR(std::fabs(h->ndc.b), 1, 1e-15);    // y_ndc = 0
    EXPECT_NEAR(h->ndc.c, 0, 1e-15);
    EXPECT_NEAR(std::fabs(h->pixel.b), 1, 1e-15);  // y = 50 pixels
    EXPECT_NEAR(h->pixel.point.y, 50, 1e-12);
    EXPECT_NEAR(std::fabs(h->pixel.direction.x), 1, 1e-15);
    // a plane parallel to the image plane (its normal along the view) has no horizon; nor has any plane
    // under an orthographic view
    EXPECT_TRUE(horizon({0, 0, 1}, pv)->at_infinity);
    const Mat4 ov = *ortho(-1, 1, -1, 1, 0.1, 100) * *look_at({0, 2, 0}, {0, 2, -5}, {0, 1, 0});
    EXPECT_TRUE(horizon({0, 1, 0}, ov)->at_infinity);
    EXPECT_TRUE(vanishing_point({1, 0, 0}, ov)->at_infinity);
}

TEST(ViewingVanishing, BadInputsAreRefused) {
    const Mat4 pv = *perspective(60, 1, 0.1, 100);
    EXPECT_EQ(vanishing_point({0, 0, 0}, pv).code(), Errc::Invalid);
    EXPECT_EQ(vanishing_point({NAN, 0, 1}, pv).code(), Errc::Invalid);
    EXPECT_EQ(horizon({0, 0, 0}, pv).code(), Errc::Invalid);
    EXPECT_EQ(horizon({INFINITY, 0, 0}, pv).code(), Errc::Invalid);
    Mat4 bad = pv;
    bad[2][2] = NAN;
    EXPECT_EQ(vanishing_point({0, 0, 1}, bad).code(), Errc::Invalid);
    EXPECT_EQ(horizon({0, 1, 0}, bad).code(), Errc::Invalid);
    // the direction of sight of an orthographic view is seen end-on: no image at all
    auto o = vanishing_point({0, 0, -1}, *ortho(-1, 1, -1, 1, 0.1, 100));
    EXPECT_EQ(o.code(), Errc::Degenerate);
    EXPECT_EQ(horizon({0, 1, 0}, Mat4(0.0)).code(), Errc::Degenerate);
    EXPECT_NE(vanishing_point({0, 0, 0}, pv).error().find("direction"), std::string::npos);
}
}  // namespace t_vanishing_test
