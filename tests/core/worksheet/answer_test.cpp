// answer_test.cpp — every way a file states an answer becomes its own alternative of the typed Answer,
// and the policy vocabulary is the one the schema checks against.
#include <gtest/gtest.h>

#include <algorithm>

#include "worksheet/answer.hpp"
#include "ws_test_util.hpp"

namespace t_answer_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Answer, EachFormIsItsOwnAlternative) {
    auto kind = [](const json& answer, const char* step_kind, const json& extra = json::object()) {
        json s = {{"kind", step_kind}, {"title", "t"}, {"prompt", "p"}, {"answer", answer}};
        for (auto it = extra.begin(); it != extra.end(); ++it) s[it.key()] = it.value();
        return one_step(s).steps[0].answer.index();
    };
    const json opts = {{"options", {{{"id", "yes"}, {"label", "yes"}}, {{"id", "no"}, {"label", "no"}}}}};
    EXPECT_EQ(kind({{"expr", "T(1,2)"}}, "matrix"), 1u);
    EXPECT_EQ(kind({{"inverse", "T(1,2)"}}, "matrix"), 2u);
    EXPECT_EQ(kind(json::parse(R"({"solve": {"from": [[0,0],[1,0],[0,1]], "to": [[1,1],[2,1],[1,2]]}})"), "matrix"), 3u);
    EXPECT_EQ(kind({{"apply", "T(1,2)"}, {"to", {1, 1}}}, "point"), 4u);
    EXPECT_EQ(kind({{"invertible", "S(2)"}}, "choice", opts), 5u);
    EXPECT_EQ(kind({{"correct", {"yes"}}}, "choice", opts), 6u);
    EXPECT_EQ(kind({{"maps", {"S(0.5)", "T(0.5,0) S(0.5)"}}}, "ifs"), 7u);
    // an explore step has none
    EXPECT_TRUE(std::holds_alternative<std::monostate>(
        one_step({{"kind", "explore"}, {"title", "t"}, {"prompt", "p"}, {"figure", {{"figure", "compose"}}}, {"tries", {"x"}}})
            .steps[0].answer));
}

TEST(Answer, PolicyItemsAreTheLanguagesNamesAndTheShortcutKinds) {
    const auto& items = policy_items();
    for (const char* name : {"T", "R", "S", "H", "Hx", "Hy", "Rex", "Rey", "Rl", "M", "I", "inv", "power", "negative_power",
                             "centre", "matrix", "Rx", "Ry", "Rz", "Q", "Euler", "Rv"})
        EXPECT_NE(std::find(items.begin(), items.end(), name), items.end()) << name;
    EXPECT_EQ(items.size(), 22u);
}
}  // namespace t_answer_test
