// verdict_test.cpp — one verdict, turned into JSON in one place: the message is headline + detail,
// the status decides what counts as an attempt, and the offers follow the attempts.
#include <gtest/gtest.h>

#include "worksheet/verdict.hpp"
#include "ws_test_util.hpp"

namespace t_verdict_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Verdict, MessageIsHeadlineAndDetail) {
    Verdict v;
    v.headline = "Not yet";
    v.detail = "2 cells are wrong (marked).";
    EXPECT_EQ(v.message(), "Not yet \xE2\x80\x94 2 cells are wrong (marked).");
    v.detail.clear();
    EXPECT_EQ(v.message(), "Not yet.");
    v.headline.clear();
    v.detail = "row 1, column 2: division by zero";
    EXPECT_EQ(v.message(), "row 1, column 2: division by zero");
}

TEST(Verdict, JsonCarriesStatusCountingAndTheDiagnosisParts) {
    Worksheet ws = lecture_ts();
    json r = check_step(ws, 1, 0, cells({{"2", "0", "6"}, {"0", "2", "2"}, {"0", "0", "1"}}), 1);
    EXPECT_EQ(r["status"], "wrong");
    EXPECT_EQ(r["headline"], "Not yet");
    EXPECT_EQ(r["detail"], "2 cells are wrong (marked).");
    EXPECT_EQ(r["message"], "Not yet \xE2\x80\x94 2 cells are wrong (marked).");
    EXPECT_TRUE(r["counts_as_attempt"].get<bool>());
    EXPECT_EQ(r["diagnosis"]["id"], "reversed_order");
    EXPECT_EQ(r["diagnosis"]["headline"], "The order is reversed");
    EXPECT_EQ(r["diagnosis"]["message"].get<std::string>(),
              r["diagnosis"]["headline"].get<std::string>() + ": " + r["diagnosis"]["detail"].get<std::string>());
    EXPECT_TRUE(r["offer_hint"].is_boolean());
    json bad = check_step(ws, 1, 0, cells({{"2", "x", "6"}, {"0", "2", "2"}, {"0", "0", "1"}}), 9);
    EXPECT_EQ(bad["status"], "input_error");
    EXPECT_FALSE(bad["counts_as_attempt"].get<bool>());
    EXPECT_FALSE(bad["offer_solution"].get<bool>());   // unreadable is not wrong
    json done = check_step(ws, 1, 0, cells({{"2", "0", "3"}, {"0", "2", "1"}, {"0", "0", "1"}}), 9);
    EXPECT_EQ(done["status"], "correct");
    EXPECT_FALSE(done["counts_as_attempt"].get<bool>());
}

TEST(Verdict, OffersFollowWrongAttemptsFromTheWorksheet) {
    json step = matrix_step("T(3,1)", {{"hints", {"one", "two"}}});
    Worksheet ws = one_step(step);
    const json wrong = cells({{"1", "0", "0"}, {"0", "1", "0"}, {"0", "0", "1"}});
    EXPECT_FALSE(check_step(ws, 1, 0, wrong, 0)["offer_hint"].get<bool>());   // 1st wrong attempt
    json second = check_step(ws, 1, 0, wrong, 1);                           // 2nd: hint_after = 2
    EXPECT_TRUE(second["offer_hint"].get<bool>());
    EXPECT_EQ(second["hints_unlocked"], 2);
    EXPECT_FALSE(second["offer_solution"].get<bool>());
    EXPECT_TRUE(check_step(ws, 1, 0, wrong, 2)["offer_solution"].get<bool>());  // 3rd: solution_after = 3
}
}  // namespace t_verdict_test
