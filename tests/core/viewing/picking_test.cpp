// picking_test.cpp — unproject(project(p)) = p for random cameras and points (perspective and orthographic,
// fixed seeds); the ray through a pixel passes through what is drawn there (through the eye for a perspective,
// along the view for an orthographic one); the intersections of rays with spheres, boxes and triangles; the
// nearest hit; and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_access.hpp>

#include "viewing/picking.hpp"
#include "viewing_test_util.hpp"

namespace t_picking_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::viewing;
using namespace tl::viewing::vtest;

namespace {



// A random point inside the view volume of (P, V): an NDC point unprojected by hand (inverse of P V).
Vec3 point_in_view(std::mt19937_64& rng, const Mat4& p, const Mat4& v) {
    const Vec3 ndc = rand_vec(rng, -0.95, 0.95);
    const Vec4 h = *inverse(p * v) * Vec4(ndc, 1.0);
    return Vec3(h) / h.w;
}

Vec3 project(const Mat4& p, const Mat4& v, const Viewport& vp, Vec3 x) {
    const Vec4 h = p * v * Vec4(x, 1.0);
    return ndc_to_window(Vec3(h) / h.w, vp);
}

}  // namespace

TEST(ViewingUnproject, UndoesProjectForRandomCamerasAndPoints) {
    std::mt19937_64 rng(1420);
    const Viewport vp = *make_viewport(0, 0, 1280, 720);
    const Mat4 projs[2] = {*perspective(55, 1280.0 / 720, 0.5, 80), *ortho(-8, 8, -4.5, 4.5, 0.5, 80)};
    for (const Mat4& p : projs) {
        for (int i = 0; i < 500; ++i) {
            const Mat4 v = random_view(rng);
            const Vec3 x = point_in_view(rng, p, v);
            const Vec3 w = project(p, v, vp, x);
            auto back = unproject(w, p, v, vp);
            ASSERT_TRUE(back.ok()) << back.error();
            EXPECT_LT(glm::length(*back - x), 1e-8 * (1 + glm::length(x))) << i;
        }
    }
}

TEST(ViewingUnproject, SingularProjectionsAndBadInputsAreRefused) {
    const Viewport vp = *make_viewport(0, 0, 100, 100);
    auto a = unproject({50, 50, 0.5}, rpi_ortho(), Mat4(1.0), vp);
    EXPECT_EQ(a.code(), Errc::Singular);
    EXPECT_NE(a.error().find("Po"), std::string::npos);
    EXPECT_EQ(unproject({50, 50, 0.5}, *rpi_perspective(2), Mat4(1.0), vp).code(), Errc::Singular);
    EXPECT_EQ(unproject({NAN, 50, 0.5}, Mat4(1.0), Mat4(1.0), vp).code(), Errc::Invalid);
    Mat4 bad(1.0);
    bad[1][1] = INFINITY;
    EXPECT_EQ(unproject({50, 50, 0.5}, bad, Mat4(1.0), vp).code(), Errc::Invalid);
    EXPECT_EQ(pixel_ray(NAN, 1, Mat4(1.0), Mat4(1.0), vp).code(), Errc::Invalid);
    // a projective matrix whose inverse sends an NDC point to infinity: w = 0 after the inverse
    const Mat4 p = from_rows4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1});   // inverse: w' = -z + w
    EXPECT_EQ(unproject_ndc({0, 0, 1}, p, Mat4(1.0)).code(), Errc::Degenerate);
}

TEST(ViewingRay, ThroughAPixelPassesThroughWhatIsDrawnThere) {
    std::mt19937_64 rng(1421);
    const Viewport vp = *make_viewport(0, 0, 640, 480);
    const Mat4 persp = *perspective(60, 640.0 / 480, 0.1, 50);
    const Mat4 orth = *ortho(-4, 4, -3, 3, 0.1, 50);
    for (int i = 0; i < 300; ++i) {
        const Mat4 v = random_view(rng);
        const Vec3 eye = Vec3(*inverse(v) * Vec4(0, 0, 0, 1));
        const Vec3 view_dir = -Vec3(glm::row(v, 2));   // the camera's -z axis in world space
        for (const Mat4* p : {&persp, &orth}) {
            const Vec3 x = point_in_view(rng, *p, v);
            const Vec3 w = project(*p, v, vp, x);
            auto r = pixel_ray(w.x, w.y, *p, v, vp);
            ASSERT_TRUE(r.ok()) << r.error();
            EXPECT_NEAR(glm::length(r->direction), 1, 1e-12);
            // x lies on the ray, ahead of its origin (the near plane)
            const Vec3 ox = x - r->origin;
            const double t = glm::dot(ox, r->direction);
            EXPECT_GT(t, 0) << i;
            EXPECT_LT(glm::length(ox - t * r->direction), 1e-8 * (1 + glm::length(x))) << i;
            if (p == &persp) {  // the line of the ray passes through the eye
                const Vec3 oe = eye - r->origin;
                EXPECT_LT(glm::length(oe - glm::dot(oe, r->direction) * r->direction), 1e-8 * (1 + glm::length(eye))) << i;
            } else {            // parallel to the view direction
                EXPECT_LT(glm::length(r->direction - view_dir), 1e-10) << i;
            }
        }
    }
    // the centre pixel of a camera at the origin looking down -z: the ray along -z from the near plane
    auto c = pixel_ray(320, 240, persp, Mat4(1.0), vp);
    ASSERT_TRUE(c.ok());
    EXPECT_NEAR(c->origin.z, -0.1, 1e-12);
    EXPECT_NEAR(c->direction.z, -1, 1e-12);
}

TEST(ViewingIntersect, SpheresBoxesTriangles) {
    const Ray r{{0, 0, 10}, {0, 0, -1}};
    EXPECT_NEAR(*intersect(r, Sphere{{0, 0, 0}, 2}), 8, 1e-12);
    EXPECT_FALSE(intersect(r, Sphere{{3, 0, 0}, 2}));                         // beside
    EXPECT_FALSE(intersect(r, Sphere{{0, 0, 20}, 2}));                        // behind the origin
    EXPECT_NEAR(*intersect(Ray{{0, 0, 0}, {0, 0, -1}}, Sphere{{0, 0, 0}, 2}), 2, 1e-12);   // from inside: the far side
    EXPECT_NEAR(*intersect(r, Sphere{{1, 0, 0}, 2}), 10 - std::sqrt(3.0), 1e-12);   // off centre
    EXPECT_FALSE(intersect(r, Sphere{{0, 0, 0}, 0}));                         // degenerate: never hit
    EXPECT_NEAR(*intersect(r, Box{{-1, -1, -1}, {1, 1, 1}}), 9, 1e-12);
    EXPECT_FALSE(intersect(r, Box{{2, -1, -1}, {3, 1, 1}}));
    EXPECT_FALSE(intersect(Ray{{5, 0, 0}, {0, 0, -1}}, Box{{-1, -1, -1}, {1, 1, 1}}));   // parallel, outside the slab
    EXPECT_NEAR(*intersect(Ray{{0, 0, 0}, {1, 0, 0}}, Box{{-1, -1, -1}, {1, 1, 1}}), 1, 1e-12);   // inside: far side
    EXPECT_FALSE(intersect(r, Box{{1, 1, 1}, {-1, -1, -1}}));                 // lo > hi: never hit
    EXPECT_NEAR(*intersect(r, Triangle{{-1, -1, 3}, {1, -1, 3}, {0, 1, 3}}), 7, 1e-12);
    EXPECT_NEAR(*intersect(r, Triangle{{-1, -1, 3}, {0, 1, 3}, {1, -1, 3}}), 7, 1e-12);   // the back face too
    EXPECT_FALSE(intersect(r, Triangle{{1, 1, 3}, {2, 1, 3}, {1, 2, 3}}));
    EXPECT_FALSE(intersect(r, Triangle{{0, 0, 3}, {1, 1, 3}, {2, 2, 3}}));    // zero area
    EXPECT_FALSE(intersect(Ray{{0, 0, 10}, {1, 0, 0}}, Triangle{{-1, -1, 3}, {1, -1, 3}, {0, 1, 3}}));   // parallel
}

TEST(ViewingPick, TheNearestHitOrNone) {
    Scene s;
    s.spheres = {{{0, 0, -10}, 1}, {{0, 0, -5}, 1}};
    s.boxes = {{{-1, -1, -8}, {1, 1, -7}}};
    s.triangles = {{{-5, -5, -3}, {5, -5, -3}, {0, 5, -3}}};
    const Ray r{{0, 0, 0}, {0, 0, -1}};
    auto h = pick(r, s);
    ASSERT_TRUE(h.ok());
    ASSERT_TRUE(h->has_value());
    EXPECT_EQ((*h)->shape, Shape::Triangle);
    EXPECT_NEAR((*h)->t, 3, 1e-12);
    EXPECT_NEAR((*h)->point.z, -3, 1e-12);
    s.triangles.clear();
    h = pick(r, s);
    EXPECT_EQ((*h)->shape, Shape::Sphere);
    EXPECT_EQ((*h)->index, 1);
    EXPECT_NEAR((*h)->t, 4, 1e-12);
    s.spheres.pop_back();
    h = pick(r, s);
    EXPECT_EQ((*h)->shape, Shape::Box);
    EXPECT_NEAR((*h)->t, 7, 1e-12);
    // no hit
    auto none = pick(Ray{{0, 0, 0}, {0, 1, 0}}, s);
    ASSERT_TRUE(none.ok());
    EXPECT_FALSE(none->has_value());
    EXPECT_STREQ(shape_name(Shape::Box), "box");
}

TEST(ViewingPick, ClickingOnAProjectedSpherePicksIt) {
    std::mt19937_64 rng(1422);
    const Viewport vp = *make_viewport(0, 0, 800, 600);
    const Mat4 p = *perspective(60, 800.0 / 600, 0.1, 100);
    for (int i = 0; i < 200; ++i) {
        const Mat4 v = random_view(rng);
        Scene s;
        for (int k = 0; k < 5; ++k) s.spheres.push_back({point_in_view(rng, p, v), 0.05});
        const int want = i % 5;
        const Vec3 w = project(p, v, vp, s.spheres[static_cast<size_t>(want)].center);
        auto r = pixel_ray(w.x, w.y, p, v, vp);
        ASSERT_TRUE(r.ok());
        auto h = pick(*r, s);
        ASSERT_TRUE(h.ok() && h->has_value()) << i;
        // the wanted sphere, unless another one lies in front of it on that ray
        const double t_want = *intersect(*r, s.spheres[static_cast<size_t>(want)]);
        EXPECT_LE((*h)->t, t_want + 1e-12) << i;
        if ((*h)->index != want) {
            EXPECT_TRUE(intersect(*r, s.spheres[static_cast<size_t>((*h)->index)])) << i;
        }
    }
}

TEST(ViewingPick, BadInputsAreRefusedNamingTheObject) {
    const Ray r{{0, 0, 0}, {0, 0, -1}};
    Scene s;
    s.spheres = {{{0, 0, -3}, 1}, {{0, 0, -5}, -1}};
    auto a = pick(r, s);
    EXPECT_EQ(a.code(), Errc::Invalid);
    EXPECT_NE(a.error().find("sphere 1"), std::string::npos);
    s.spheres.pop_back();
    s.boxes = {{{1, 0, 0}, {0, 1, 1}}};
    EXPECT_NE(pick(r, s).error().find("box 0"), std::string::npos);
    s.boxes.clear();
    s.triangles = {{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}};
    EXPECT_NE(pick(r, s).error().find("triangle 0"), std::string::npos);
    s.triangles.clear();
    EXPECT_EQ(pick(Ray{{0, 0, 0}, {0, 0, -2}}, s).code(), Errc::Invalid);     // not unit
    EXPECT_EQ(pick(Ray{{NAN, 0, 0}, {0, 0, -1}}, s).code(), Errc::Invalid);
    Scene big;
    big.spheres.assign(kMaxPickObjects + 1, Sphere{});
    EXPECT_EQ(pick(r, big).code(), Errc::Budget);
    big.spheres.pop_back();
    EXPECT_TRUE(pick(r, big).ok());
}
}  // namespace t_picking_test
