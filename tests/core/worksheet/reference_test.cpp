// reference_test.cpp — reference answers are a visit over the typed answer, parameters substituted on
// the tree: the lecture's TS, an inverse written with primitives, a solve, an image, a class.
#include <gtest/gtest.h>

#include "worksheet/mistakes.hpp"
#include "worksheet/reference.hpp"
#include "ws_test_util.hpp"

namespace t_reference_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Reference, TransformFactorsAreSubstitutedTrees) {
    Worksheet ws = lecture_ts();
    auto ref = reference_answer(ws.steps[0], {{"sx", 2}, {"sy", 2}, {"tx", -3}, {"ty", 1}});
    ASSERT_TRUE(ref.ok()) << ref.error();
    EXPECT_EQ(ref->how, Reference::Transform);
    ASSERT_TRUE(ref->expr.has_value());
    EXPECT_EQ(print(*ref->expr), "T(-3, 1) S(2, 2)");
    ASSERT_EQ(ref->factors.size(), 2u);
    EXPECT_EQ(print(ref->factors[1]), "S(2, 2)");
    EXPECT_EQ(at(ref->matrix, 0, 2), -3);
}

TEST(Reference, AnInverseIsWrittenWithPrimitivesRightToLeft) {
    json s = {{"kind", "matrix"}, {"title", "i"}, {"prompt", "p"}, {"answer", {{"inverse", "T(3,1) S(2,2)"}}}};
    Worksheet ws = one_step(s);
    auto ref = reference_answer(ws.steps[0], {});
    ASSERT_TRUE(ref.ok()) << ref.error();
    EXPECT_EQ(print(*ref->expr), "S(1/2, 1/2) T(-3, -1)");
    EXPECT_TRUE(same_matrix(ref->matrix, *inverse(*eval_transform("T(3,1) S(2,2)"))));
}

TEST(Reference, SolveImageAndClass) {
    json solve = {{"kind", "matrix"}, {"title", "s"}, {"prompt", "p"},
                  {"answer", json::parse(R"({"solve": {"from": [[0, 0], [1, 0], [0, 1]],
                                                      "to": [["tx", 1], ["tx+2", 1], ["tx", 3]]}})")}};
    Worksheet ws = one_step(solve, json::array({{{"name", "tx"}, {"lecture", 3}}}));
    auto r = reference_answer(ws.steps[0], {{"tx", 3}});
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_TRUE(same_matrix(r->matrix, *eval_transform("T(3,1) S(2,2)")));
    EXPECT_FALSE(r->expr.has_value());
    ASSERT_EQ(r->solve_from.size(), 3u);

    Worksheet dir = point_ws("T(3,1) S(2)", json::array({1, 2, 0}), true);
    auto d = reference_answer(dir.steps[0], {});
    ASSERT_TRUE(d.ok());
    EXPECT_TRUE(d->direction());
    EXPECT_EQ(d->point, Vec3(2, 4, 0));

    json cls = {{"kind", "choice"}, {"title", "c"}, {"prompt", "p"}, {"answer", {{"classify", "T(1,2) R(30)"}}},
                {"options", {{{"id", "rigid"}, {"label", "rigid"}}, {{"id", "affine"}, {"label", "affine"}}}}};
    auto c = reference_answer(one_step(cls).steps[0], {});
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->choice, std::vector<std::string>{"rigid"});
}

TEST(Reference, AMissingParameterValueIsAnErrorNotAGuess) {
    Worksheet ws = lecture_ts();
    auto ref = reference_answer(ws.steps[0], {{"sx", 2}});
    ASSERT_FALSE(ref.ok());
    EXPECT_EQ(ref.code(), Errc::NotFound);
}
}  // namespace t_reference_test
