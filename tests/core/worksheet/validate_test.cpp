// validate_test.cpp — every shipped worksheet validates over several variants (reference passes, listed mistakes diagnosed), the index lists them all, the README example is valid.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/api.hpp"
#include "worksheet/render.hpp"
#include "worksheet/validate.hpp"
#include "worksheet/model.hpp"
#include "ws_test_util.hpp"

namespace t_validate_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

namespace fs = std::filesystem;
using nlohmann::json;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Worksheet, ShippedWorksheetsAreValid) {
    auto files = shipped();
    EXPECT_GE(files.size(), 13u);  // IndexListsEveryWorksheet checks the list itself
    std::set<std::string> ids;
    std::set<std::string> kinds;
    for (const auto& f : files) {
        std::string text = slurp(f);
        Loaded l = load_worksheet(text);
        ASSERT_TRUE(l.ok()) << f << ": " << l.problems[0].line << ": " << l.problems[0].message;
        ids.insert(l.ws.id);
        EXPECT_EQ(l.ws.id + ".json", f.filename().string());
        EXPECT_GE(l.ws.steps.size(), 4u) << f;
        EXPECT_LE(l.ws.steps.size(), 10u) << f;
        for (const auto& s : l.ws.steps) {
            kinds.insert(kind_name(s.kind));
            if (s.kind != StepKind::Explore && s.kind != StepKind::Ifs) {
                EXPECT_FALSE(s.hints.empty()) << f << " " << s.id;
            }
        }
        auto problems = validate_worksheet(l.ws, text, 8);
        for (const auto& p : problems) ADD_FAILURE() << f.filename() << ":" << p.line << ": " << p.message;
        // every variant renders without leftovers or NaN
        for (std::uint32_t v = 1; v <= 5; ++v) {
            std::string out = instantiate(l.ws, v).dump();
            EXPECT_EQ(out.find("{{"), std::string::npos) << f << " variant " << v;
            // a NaN or inf printed as a number (not the letters inside a word such as "determinant")
            static const std::regex kNonFinite("(^|[^A-Za-z])(-?nan|-?inf|NaN|Infinity)([^A-Za-z]|$)");
            EXPECT_FALSE(std::regex_search(out, kNonFinite)) << f << " variant " << v;
            EXPECT_EQ(out.find("\"ok\":false"), std::string::npos) << f << " variant " << v << out.substr(0, 300);
        }
    }
    for (const char* id : {"what-is-a-transformation", "classes", "homogeneous", "composition", "four-points", "inverses",
                           "rotate-about-point", "ifs", "frames", "linearity", "reflections", "points-vectors", "decompositions"})
        EXPECT_TRUE(ids.count(id)) << id;
    for (const char* k : {"explore", "matrix", "expression", "point", "choice", "manipulate", "ifs"})
        EXPECT_TRUE(kinds.count(k)) << "no shipped step of kind " << k;
}

TEST(Worksheet, IndexListsEveryWorksheet) {
    json idx = json::parse(slurp(kShipped / "index.json"));
    ASSERT_TRUE(idx["worksheets"].is_array());
    auto files = shipped();
    ASSERT_EQ(idx["worksheets"].size(), files.size());
    for (const auto& e : idx["worksheets"]) {
        fs::path f = kShipped / e["file"].get<std::string>();
        ASSERT_TRUE(fs::exists(f)) << f;
        Loaded l = load_worksheet(slurp(f));
        EXPECT_EQ(l.ws.id, e["id"]);
        EXPECT_EQ(l.ws.title, e["title"]);
    }
}

TEST(Worksheet, ReadmeExampleIsValid) {
    std::string md = slurp(kShipped / "README.md");
    auto start = md.find("```json\n");
    ASSERT_NE(start, std::string::npos);
    start += 8;
    auto end = md.find("```", start);
    std::string example = md.substr(start, end - start);
    auto problems = validate_text(example, 10);
    for (const auto& p : problems) ADD_FAILURE() << "README example:" << p.line << ": " << p.message;
    Loaded l = load_worksheet(example);
    ASSERT_TRUE(l.ok());
    EXPECT_EQ(l.ws.steps.size(), 4u);
}
}  // namespace t_validate_test
