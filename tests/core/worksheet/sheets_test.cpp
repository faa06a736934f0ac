// sheets_test.cpp — the lecture worksheets themselves (worksheets/*.json) say what they check: prompts
// agree with their reference answers, a prompt does not show the matrix a step asks for, steps do not
// repeat one another, hints do not print the answer, equations read as a person writes them, and a
// required term is taught where it is asked.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "variant.hpp"
#include "worksheet/api.hpp"
#include "ws_test_util.hpp"
#include "worksheet/model.hpp"
#include "worksheet/reference.hpp"
#include "worksheet/render.hpp"

namespace t_sheets_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

namespace {
using nlohmann::json;
using namespace tl;
using namespace tl::ws;
using namespace tl::ws::test;

const char* kSheets[] = {"what-is-a-transformation", "composition", "homogeneous", "classes", "inverses",
                         "rotate-about-point", "four-points", "ifs"};
constexpr std::uint32_t kVariants = 6;


Params params_of(const Worksheet& ws, std::uint32_t variant) {
    auto p = variant_params(ws, variant);
    EXPECT_TRUE(p.ok()) << ws.id << " variant " << variant;
    return p.ok() ? *p : Params{};
}

int step_index(const Worksheet& ws, const std::string& id) {
    for (std::size_t k = 0; k < ws.steps.size(); ++k)
        if (ws.steps[k].id == id) return static_cast<int>(k);
    ADD_FAILURE() << ws.id << " has no step " << id;
    return -1;
}

std::string plain(const json& segs) {
    std::string s;
    for (const auto& g : segs) s += g.value("text", "");
    return s;
}

// "−0.5" and "-0.5" both read as -0.5
std::vector<double> numbers_in(std::string s) {
    for (std::size_t p; (p = s.find("\xE2\x88\x92")) != std::string::npos;) s.replace(p, 3, "-");
    std::vector<double> out;
    std::regex num(R"(-?\d+(\.\d+)?)");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), num); it != std::sregex_iterator(); ++it)
        out.push_back(std::stod(it->str()));
    return out;
}

bool same(const Mat3& a, const Mat3& b, double tol = 1e-9) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (std::fabs(at(a, r, c) - at(b, r, c)) > tol) return false;
    return true;
}

bool matrix_like(StepKind k) { return k == StepKind::Matrix || k == StepKind::Expression || k == StepKind::Manipulate; }

// ---- equations as a person writes them ------------------------------------------------------------

TEST(SheetText, LinearFormPrintsCoefficientsAsAPersonWritesThem) {
    const Params p = {{"a", 2}, {"b", 1}, {"c", 1}, {"d", 1}, {"e", -1}, {"f", -3}, {"z", 0}, {"h", 0.5}};
    auto t = [&](const std::string& s) {
        auto r = substitute_text(s, p);
        EXPECT_TRUE(r.ok()) << s << ": " << (r.ok() ? "" : r.error());
        return r.ok() ? *r : std::string();
    };
    EXPECT_EQ(t("x' = {{linear: a, b, c}}"), "x' = 2x + y + 1");
    EXPECT_EQ(t("y' = {{linear: d, e, f}}"), "y' = x \xE2\x88\x92 y \xE2\x88\x92 3");
    EXPECT_EQ(t("{{linear: z, h, z}}"), "0.5y");
    EXPECT_EQ(t("{{linear: -a, z, -c}}"), "\xE2\x88\x92" "2x \xE2\x88\x92 1");
    EXPECT_EQ(t("{{linear: z, z, z}}"), "0");
    EXPECT_EQ(t("{{linear: a+c, b*h, f}}"), "3x + 0.5y \xE2\x88\x92 3");
    auto bad = substitute_text("{{linear: a, b}}", p);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().find("three numbers"), std::string::npos) << bad.error();
    EXPECT_FALSE(substitute_text("{{linear: a, q, c}}", p).ok());  // an unknown name is an error, not "q"
}

TEST(SheetText, WhatIsATransformationPrintsNoRawCoefficients) {
    const std::string text = text_of("what-is-a-transformation");
    for (std::uint32_t v = 1; v <= kVariants; ++v) {
        json inst = json::parse(ws_instantiate(text, v));
        ASSERT_TRUE(inst["ok"].get<bool>());
        for (const auto& st : inst["steps"]) {
            const std::string s = plain(st["prompt"]);
            if (s.find("x' =") == std::string::npos) continue;
            for (const char* raw : {"1x", "1y", "0x", "0y", "+ -", "+ 0 ", "+ 0,", "+ \xE2\x88\x92"})
                EXPECT_EQ(s.find(raw), std::string::npos) << "variant " << v << ": \"" << raw << "\" in: " << s;
        }
        if (v == 1) EXPECT_NE(plain(inst["steps"][0]["prompt"]).find("x' = 2x + y + 1, y' = y + 2"), std::string::npos)
                        << plain(inst["steps"][0]["prompt"]);
    }
    // the course has projective maps too: the intro must not claim every map has the affine form
    const Worksheet ws = sheet("what-is-a-transformation");
    EXPECT_EQ(ws.intro.find("The ones in this course have the form"), std::string::npos);
    EXPECT_NE(ws.intro.find("projective"), std::string::npos);
}

TEST(SheetText, FractintLetteringIsNamedWhereItMeetsTheLectures) {
    // wherever an IFS text prints Fractint's x' = a x + b y + e, it says that the lecture's c is its e
    const Worksheet ws = sheet("ifs");
    int seen = 0;
    for (const Step& st : ws.steps) {
        std::vector<std::string> texts = st.tries;
        texts.push_back(st.other_way);
        texts.push_back(st.prompt);
        for (const auto& t : texts) {
            if (t.find("b y + e") == std::string::npos) continue;
            ++seen;
            EXPECT_NE(t.find("Fractint"), std::string::npos) << t;
        }
    }
    EXPECT_GE(seen, 1);
    const std::string one_map = ws.steps.at(step_index(ws, "one-map")).other_way;
    EXPECT_NE(one_map.find("lecture"), std::string::npos) << one_map;
}

// ---- prompts agree with their answers -----------------------------------------------------------------

TEST(SheetAnswers, IfsSierpinskiPromptNamesTheCornersOfTheReferenceAttractor) {
    const Worksheet ws = sheet("ifs");
    const int k = step_index(ws, "sierpinski");
    ASSERT_GE(k, 0);
    auto ref = reference_answer(ws.steps[k], {});
    ASSERT_TRUE(ref.ok());
    // the corners of the attractor are the fixed points of the three maps: p = L p + t
    std::vector<Vec2> fixed;
    for (const Mat3& m : ref->ifs_maps) {
        const double a = 1 - at(m, 0, 0), b = -at(m, 0, 1), c = -at(m, 1, 0), d = 1 - at(m, 1, 1);
        const double det = a * d - b * c;
        ASSERT_GT(std::fabs(det), 1e-9);
        const double tx = at(m, 0, 2), ty = at(m, 1, 2);
        fixed.push_back(Vec2((d * tx - b * ty) / det, (a * ty - c * tx) / det));
    }
    // the corners the prompt names: "(0, 0), (1, 0) and (1/2, 1)"
    std::regex pair(R"(\(([-0-9./]+), ([-0-9./]+)\))");
    const std::string prompt = ws.steps[k].prompt.substr(0, ws.steps[k].prompt.find("Each map"));  // not the example
    std::vector<Vec2> named;
    for (auto it = std::sregex_iterator(prompt.begin(), prompt.end(), pair); it != std::sregex_iterator(); ++it) {
        auto x = eval_over((*it)[1].str(), {}), y = eval_over((*it)[2].str(), {});
        ASSERT_TRUE(x.ok() && y.ok()) << it->str();
        named.push_back(Vec2(*x, *y));
    }
    ASSERT_EQ(named.size(), 3u) << prompt;
    for (const Vec2& q : named) {
        bool hit = false;
        for (const Vec2& f : fixed) hit = hit || (std::fabs(f.x - q.x) < 1e-9 && std::fabs(f.y - q.y) < 1e-9);
        EXPECT_TRUE(hit) << "the prompt names the corner (" << q.x << ", " << q.y << "), which no reference map keeps";
    }
}

TEST(SheetAnswers, NoPromptShowsTheMatrixThatItsOrALaterStepAsksFor) {
    for (const char* id : kSheets) {
        const std::string text = text_of(id);
        const Worksheet ws = sheet(id);
        for (std::uint32_t v = 1; v <= kVariants; ++v) {
            json inst = json::parse(ws_instantiate(text, v));
            ASSERT_TRUE(inst["ok"].get<bool>()) << id;
            const Params p = params_of(ws, v);
            for (std::size_t j = 0; j < ws.steps.size(); ++j) {
                if (!matrix_like(ws.steps[j].kind)) continue;
                auto ref = reference_answer(ws.steps[j], p);
                ASSERT_TRUE(ref.ok()) << id << " step " << j;
                for (std::size_t i = 0; i <= j; ++i)
                    for (const auto& seg : inst["steps"][i]["prompt"]) {
                        if (!seg.contains("matrix")) continue;
                        Mat3 shown(1.0);
                        for (int r = 0; r < 3; ++r)
                            for (int c = 0; c < 3; ++c) shown[c][r] = seg["matrix"][r][c].get<double>();
                        EXPECT_FALSE(same(shown, ref->matrix, 1e-6))
                            << id << " variant " << v << ": step " << i + 1 << "'s prompt shows the matrix step " << j + 1
                            << " asks for";
                    }
            }
        }
    }
}

TEST(SheetAnswers, RotateAboutPointStepsEachCheckTheirOwnMatrix) {
    const Worksheet ws = sheet("rotate-about-point");
    const int steps[] = {step_index(ws, "expr"), step_index(ws, "matrix"), step_index(ws, "match")};
    for (std::uint32_t v = 1; v <= kVariants; ++v) {
        const Params p = params_of(ws, v);
        std::vector<Mat3> refs;
        for (int k : steps) {
            auto r = reference_answer(ws.steps.at(k), p);
            ASSERT_TRUE(r.ok());
            refs.push_back(r->matrix);
        }
        for (std::size_t a = 0; a < refs.size(); ++a)
            for (std::size_t b = a + 1; b < refs.size(); ++b)
                EXPECT_FALSE(same(refs[a], refs[b], 1e-6))
                    << "variant " << v << ": steps " << steps[a] + 1 << " and " << steps[b] + 1 << " check the same matrix";
    }
}

TEST(SheetAnswers, NoHintPrintsTheAnswerMatrix) {
    // a bracketed literal "[1.5 −0.5; −0.5 1.5]" in a hint that equals the answer (its 2×2 block or all of it)
    std::regex literal(R"(\[([^\]]*;[^\]]*)\])");
    for (const char* id : kSheets) {
        const Worksheet ws = sheet(id);
        for (std::uint32_t v = 1; v <= kVariants; ++v) {
            const Params p = params_of(ws, v);
            for (std::size_t k = 0; k < ws.steps.size(); ++k) {
                if (!matrix_like(ws.steps[k].kind)) continue;
                auto ref = reference_answer(ws.steps[k], p);
                ASSERT_TRUE(ref.ok());
                const Mat3& m = ref->matrix;
                const std::vector<double> block = {at(m, 0, 0), at(m, 0, 1), at(m, 1, 0), at(m, 1, 1)};
                for (const auto& h : ws.steps[k].hints) {
                    auto t = substitute_text(h, p);
                    ASSERT_TRUE(t.ok());
                    for (auto it = std::sregex_iterator(t->begin(), t->end(), literal); it != std::sregex_iterator(); ++it) {
                        auto n = numbers_in((*it)[1].str());
                        if (n.size() != 4) continue;
                        bool all = true;
                        for (int q = 0; q < 4; ++q) all = all && std::fabs(n[q] - block[q]) < 1e-3;
                        EXPECT_FALSE(all) << id << " variant " << v << " step " << k + 1 << ": a hint prints the answer: " << *t;
                    }
                }
            }
        }
    }
}

// ---- no question asked twice ------------------------------------------------------------------------------

TEST(SheetAnswers, NoTwoChoiceStepsAskTheSameQuestionOfTheSameMatrix) {
    struct Asked { std::string where; int how; Mat3 m; };
    for (std::uint32_t v = 1; v <= kVariants; ++v) {
        std::vector<Asked> asked;
        for (const char* id : kSheets) {
            const Worksheet ws = sheet(id);
            const Params p = params_of(ws, v);
            for (std::size_t k = 0; k < ws.steps.size(); ++k) {
                if (ws.steps[k].kind != StepKind::Choice) continue;
                auto ref = reference_answer(ws.steps[k], p);
                ASSERT_TRUE(ref.ok());
                if (ref->how == Reference::Correct) continue;   // a conceptual question: no matrix
                const std::string where = std::string(id) + " step " + std::to_string(k + 1);
                for (const auto& a : asked)
                    EXPECT_FALSE(a.how == ref->how && same(a.m, ref->matrix))
                        << "variant " << v << ": " << a.where << " and " << where << " ask the same question";
                asked.push_back({where, ref->how, ref->matrix});
            }
        }
    }
}

TEST(SheetAnswers, TheInvertibilityStepAsksTheLecturesUniformScaleByZero) {
    // the lecture: "are these operations invertible? yes, except scale = 0" — variant 1 asks S(0) itself
    const Worksheet ws = sheet("inverses");
    const int k = step_index(ws, "singular");
    auto ref = reference_answer(ws.steps.at(k), params_of(ws, 1));
    ASSERT_TRUE(ref.ok());
    EXPECT_EQ(ref->how, Reference::Invertible);
    EXPECT_TRUE(same(ref->matrix, Mat3(glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1))));
    for (std::uint32_t v = 2; v <= kVariants; ++v) {   // and every variant a uniform scale
        auto r = reference_answer(ws.steps.at(k), params_of(ws, v));
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(at(r->matrix, 0, 0), at(r->matrix, 1, 1)) << "variant " << v;
    }
}

// ---- terms are taught where they are asked ----------------------------------------------------------------

TEST(SheetText, CrossRatiosAreDefinedWhereTheyAreAnOption) {
    int seen = 0;
    for (const char* id : kSheets) {
        const Worksheet ws = sheet(id);
        for (const Step& st : ws.steps)
            for (const auto& op : st.options)
                if (op.id == "cross-ratios") {
                    ++seen;
                    EXPECT_NE(st.prompt.find("cross-ratio of four points"), std::string::npos)
                        << id << " step " << st.id << " asks for cross-ratios without saying what one is";
                }
    }
    EXPECT_GE(seen, 1);
}

TEST(SheetText, HomogeneousLastQuestionIsNotAnsweredByTheIntro) {
    // the words of the right option must not all stand in the intro and the earlier prompts already
    const Worksheet ws = sheet("homogeneous");
    const int k = step_index(ws, "w-zero");
    ASSERT_EQ(k, static_cast<int>(ws.steps.size()) - 1);
    std::string told = ws.intro;
    for (int i = 0; i < k; ++i) told += " " + ws.steps[i].prompt;
    auto ref = reference_answer(ws.steps[k], params_of(ws, 1));
    ASSERT_TRUE(ref.ok());
    ASSERT_EQ(ref->choice.size(), 1u);
    std::string right;
    for (const auto& op : ws.steps[k].options)
        if (op.id == ref->choice[0]) right = op.label;
    std::regex word(R"([a-z]{5,})");
    int words = 0, known = 0;
    for (auto it = std::sregex_iterator(right.begin(), right.end(), word); it != std::sregex_iterator(); ++it) {
        ++words;
        std::string w = it->str();
        known += told.find(w) != std::string::npos;
    }
    ASSERT_GT(words, 0);
    EXPECT_LT(known, words) << "every word of \"" << right << "\" was told before the question";
}

TEST(SheetText, CompositionTryDoesNotClaimUniformScaleCommutesWithTranslation) {
    const Worksheet ws = sheet("composition");
    for (const auto& t : ws.steps.at(0).tries) EXPECT_EQ(t.find("now S and T commute"), std::string::npos) << t;
    // the claim was false: in every variant S and T (t ≠ 0) do not commute
    for (std::uint32_t v = 1; v <= kVariants; ++v) {
        const Params p = params_of(ws, v);
        auto st = eval_transform("S(" + std::to_string(p.at("sx")) + "," + std::to_string(p.at("sy")) + ") T(" +
                                 std::to_string(p.at("tx")) + "," + std::to_string(p.at("ty")) + ")");
        auto ts = eval_transform("T(" + std::to_string(p.at("tx")) + "," + std::to_string(p.at("ty")) + ") S(" +
                                 std::to_string(p.at("sx")) + "," + std::to_string(p.at("sy")) + ")");
        ASSERT_TRUE(st.ok() && ts.ok());
        EXPECT_FALSE(same(*st, *ts)) << "variant " << v;
    }
}

TEST(SheetAnswers, CompositionHasTheCs184OrderExample) {
    // CS184 lecture 4: R(45)·T(1,0) against T(1,0)·R(45), with both orders in the Compose figure
    const Worksheet ws = sheet("composition");
    const int k = step_index(ws, "rotate-translate");
    ASSERT_GE(k, 0);
    const Step& st = ws.steps[k];
    EXPECT_EQ(st.kind, StepKind::Point);
    EXPECT_EQ(st.figure.value("figure", ""), "compose");
    auto first = eval_transform(st.figure.value("first", "")), then = eval_transform(st.figure.value("then", ""));
    auto r45 = eval_transform("R(45)"), t10 = eval_transform("T(1,0)");
    ASSERT_TRUE(first.ok() && then.ok() && r45.ok() && t10.ok());
    EXPECT_TRUE(same(*first, *t10) && same(*then, *r45));
    for (std::uint32_t v = 1; v <= kVariants; ++v) {
        auto ref = reference_answer(st, params_of(ws, v));
        ASSERT_TRUE(ref.ok());
        EXPECT_TRUE(same(ref->matrix, *r45 * *t10));   // translate first: R(45)·T(1,0)
        EXPECT_NEAR(ref->point.x / ref->point.z, std::sqrt(2.0), 1e-12);
        EXPECT_NEAR(ref->point.y / ref->point.z, std::sqrt(2.0), 1e-12);
    }
    // the other order's image of (1, 0), (1 + √2/2, √2/2), is diagnosed as the reversed order
    const std::string text = text_of("composition");
    const double h = std::sqrt(2.0) / 2;
    json answer = {{"point", {format_number(1 + h), format_number(h)}}};
    json verdict = json::parse(ws_check(text, 1, k, answer.dump()));
    EXPECT_FALSE(verdict["correct"].get<bool>());
    ASSERT_TRUE(verdict["diagnosis"].is_object()) << verdict.dump();
    EXPECT_EQ(verdict["diagnosis"]["id"], "reversed_order");
    json right = {{"point", {"sqrt(2)", "sqrt(2)"}}};
    EXPECT_TRUE(json::parse(ws_check(text, 1, k, right.dump()))["correct"].get<bool>());
}

TEST(SheetText, TheLecturesNumbersAreClaimedOnlyByComposition) {
    // variant 1 uses the slides' numbers (Scale(2,2), Translate(3,1)) only in the composition sheet
    for (const char* id : kSheets) {
        json inst = json::parse(ws_instantiate(text_of(id), 1));
        ASSERT_TRUE(inst.contains("lecture_numbers")) << id;
        EXPECT_EQ(inst["lecture_numbers"].get<bool>(), std::string(id) == "composition") << id;
    }
}

}  // namespace
}  // namespace t_sheets_test
