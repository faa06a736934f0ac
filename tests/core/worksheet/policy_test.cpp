// policy_test.cpp — steps say what a student may use: the shortcuts that let the tool do the work are
// refused with a reason and are not wrong attempts; what the step asks for passes.
#include <gtest/gtest.h>

#include "worksheet/policy.hpp"
#include "worksheet/validate.hpp"
#include "ws_test_util.hpp"

namespace t_policy_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

namespace {
json inverse_step(const std::string& of, const json& extra = json::object()) {
    json s = {{"kind", "matrix"}, {"title", "i"}, {"prompt", "Write the inverse of " + of}, {"answer", {{"inverse", of}}}};
    for (auto it = extra.begin(); it != extra.end(); ++it) s[it.key()] = it.value();
    return s;
}
void expect_refused(const json& r, const std::string& rule, const std::string& words) {
    EXPECT_TRUE(r["ok"].get<bool>());
    EXPECT_EQ(r["status"], "refused") << r.dump();
    EXPECT_FALSE(r["correct"].get<bool>());
    EXPECT_FALSE(r["counts_as_attempt"].get<bool>());
    EXPECT_FALSE(r["offer_hint"].get<bool>());
    EXPECT_EQ(r["refusal"]["rule"], rule);
    EXPECT_NE(r["message"].get<std::string>().find(words), std::string::npos) << r["message"];
}
}  // namespace

TEST(Policy, InvAndNegativePowersAreRefusedOnAnInverseStep) {
    Worksheet ws = one_step(inverse_step("T(3,1)"));
    expect_refused(check_step(ws, 1, 0, {{"expression", "inv(T(3,1))"}}, 5), "forbid", "compute the inverse yourself");
    expect_refused(check_step(ws, 1, 0, {{"expression", "T(3,1)^-1"}}, 5), "forbid", "^-1");
    // the student's own inverse, written with primitives, passes; a wrong one is a wrong attempt
    json ok = check_step(ws, 1, 0, {{"expression", "T(-3,-1)"}});
    EXPECT_TRUE(ok["correct"].get<bool>());
    json wrong = check_step(ws, 1, 0, {{"expression", "T(3,1)"}});
    EXPECT_EQ(wrong["status"], "wrong");
    EXPECT_TRUE(wrong["counts_as_attempt"].get<bool>());
    EXPECT_TRUE(check_step(ws, 1, 0, cells({{"1", "0", "-3"}, {"0", "1", "-1"}, {"0", "0", "1"}}))["correct"].get<bool>());
}

TEST(Policy, TheSingleMatrixStepTakesNumbersOnly) {
    Worksheet ws = lecture_ts();
    ASSERT_EQ(ws.steps[0].policy.mode, AnswerPolicy::Numbers);
    EXPECT_EQ(ws.steps[0].accept, std::vector<std::string>{"matrix"});
    expect_refused(check_step(ws, 1, 0, {{"expression", "T(3,1) S(2,2)"}}), "numbers", "multiply it out yourself");
    // even an expression that does not parse is refused for its form, not reported as a typo
    expect_refused(check_step(ws, 1, 0, {{"expression", "T(3,"}}), "numbers", "write the entries");
    EXPECT_TRUE(check_step(ws, 1, 0, cells({{"2", "0", "3"}, {"0", "2", "1"}, {"0", "0", "1"}}))["correct"].get<bool>());
}

TEST(Policy, ARotationAboutAPointMustBeBuiltWhenTheStepSaysSo) {
    json s = {{"kind", "expression"}, {"title", "r"}, {"prompt", "The rotation by 90 about (1, 1)"},
              {"answer", {{"expr", "T(1,1) R(90) T(-1,-1)"}}}, {"answer_policy", {{"forbid", {"centre"}}}}};
    Worksheet ws = one_step(s);
    json r = check_step(ws, 1, 0, {{"expression", "T(1,1) R(90,1,1)"}});
    expect_refused(r, "forbid", "about the point yourself");
    EXPECT_EQ(r["refusal"]["item"], "centre");
    EXPECT_EQ(r["refusal"]["column"], 8);  // where R(90,1,1) starts
    EXPECT_TRUE(check_step(ws, 1, 0, {{"expression", "T(1,1) R(90) T(-1,-1)"}})["correct"].get<bool>());
}

TEST(Policy, AnAllowListNamesWhatIsTaken) {
    json s = {{"kind", "expression"}, {"title", "r"}, {"prompt", "p"}, {"answer", {{"expr", "T(1,1) S(2)"}}},
              {"answer_policy", {{"allow", {"T", "S"}}}}};
    Worksheet ws = one_step(s);
    expect_refused(check_step(ws, 1, 0, {{"expression", "M(2,0,1, 0,2,1)"}}), "allow", "only T, S");
    EXPECT_TRUE(check_step(ws, 1, 0, {{"expression", "T(1,1) S(2)"}})["correct"].get<bool>());
}

TEST(Policy, TheSchemaChecksPolicies) {
    json doc = {{"id", "t"}, {"title", "t"}, {"section", "t"},
                {"steps", {{{"kind", "matrix"}, {"title", "m"}, {"prompt", "p"}, {"answer", {{"expr", "T(1,1)"}}},
                            {"answer_policy", {{"forbid", {"sqrt"}}}}},
                           {{"kind", "matrix"}, {"title", "m"}, {"prompt", "p"}, {"answer", {{"expr", "T(1,1)"}}},
                            {"answer_policy", "numbers"}, {"accept", {"matrix", "expression"}}}}}};
    Loaded l = load_worksheet(doc.dump(2));
    ASSERT_EQ(l.problems.size(), 2u);
    EXPECT_NE(l.problems[0].message.find("unknown item \"sqrt\""), std::string::npos) << l.problems[0].message;
    EXPECT_NE(l.problems[1].message.find("cannot accept an expression"), std::string::npos) << l.problems[1].message;
}

TEST(Policy, ShortcutsForTheValidatorComeFromTheAnswer) {
    Worksheet ws = one_step(inverse_step("T(tx,1)"), json::array({{{"name", "tx"}, {"lecture", 3}}}));
    auto sc = shortcut_answers(ws.steps[0], {{"tx", 3}});
    ASSERT_EQ(sc.size(), 2u);
    EXPECT_EQ(print(sc[0]), "inv(T(3, 1))");
    EXPECT_EQ(print(sc[1]), "T(3, 1)^-1");
    for (const auto& e : sc) EXPECT_TRUE(refuse_expression(ws.steps[0], e).has_value()) << print(e);
}

TEST(Policy, TheValidatorReportsAShortcutThePolicyLetsThrough) {
    // an inverse step whose file allows everything: inv(T(3,1)) would pass, and validate says so
    json doc = {{"id", "t"}, {"title", "t"}, {"section", "t"},
                {"steps", {inverse_step("T(3,1)", {{"answer_policy", "expression"}})}}};
    auto problems = validate_text(doc.dump(2), 1);
    ASSERT_FALSE(problems.empty());
    EXPECT_NE(problem_text(problems[0]).find("the shortcut inv(T(3, 1)) is not refused (it passes)"), std::string::npos)
        << problem_text(problems[0]);
}
}  // namespace t_policy_test
