// model_test.cpp — loading: schema problems with their lines (tests/worksheets-bad/*.json, each with a .expect file "LINE: message part"), line_of, garbage never crashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/api.hpp"
#include "worksheet/model.hpp"
#include "ws_test_util.hpp"
#include "worksheet/validate.hpp"
#include "worksheet/model.hpp"

namespace t_model_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

namespace fs = std::filesystem;
using nlohmann::json;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Worksheet, LineOfFindsPointers) {
    std::string text = "{\n  \"id\": \"x\",\n  \"steps\": [\n    {\"kind\": \"matrix\"},\n    {\n      \"kind\": \"point\"\n    }\n  ]\n}\n";
    EXPECT_EQ(line_of(text, "/id"), 2);
    EXPECT_EQ(line_of(text, "/steps"), 3);
    EXPECT_EQ(line_of(text, "/steps/0"), 4);
    EXPECT_EQ(line_of(text, "/steps/1"), 5);
    EXPECT_EQ(line_of(text, "/steps/1/kind"), 6);
    EXPECT_EQ(line_of(text, "/steps/2"), 0);
    EXPECT_EQ(line_of(text, "/nothing"), 0);
    EXPECT_EQ(line_of("{\"a\": \"}\\\"{\", \"b\": 1}", "/b"), 1);  // braces inside strings are skipped
}

// LineIndex (one scan for every pointer: what the schema reader and validate use) answers as line_of does,
// duplicate keys included (the first one counts), on the shipped worksheets and a broken text.
TEST(Worksheet, LineIndexAgreesWithLineOf) {
    std::string text = "{\n  \"id\": \"x\",\n  \"steps\": [\n    {\"kind\": \"matrix\"},\n    {\n      \"kind\": \"point\"\n    }\n  ],\n  \"id\": 2\n}\n";
    const LineIndex ix(text);
    for (const char* p : {"", "/id", "/steps", "/steps/0", "/steps/0/kind", "/steps/1", "/steps/1/kind", "/steps/2", "/nothing"})
        EXPECT_EQ(ix.line(p), line_of(text, p)) << p;
    EXPECT_EQ(ix.line("/id"), 2);
    const std::string broken = "{\"a\": [1, 2,\n \"b\": {";
    const LineIndex bx(broken);
    for (const char* p : {"/a", "/a/0", "/a/1", "/a/2", "/b"}) EXPECT_EQ(bx.line(p), line_of(broken, p)) << p;
    int pointers = 0;
    for (const auto& e : fs::directory_iterator(fs::path(TL_SOURCE_DIR) / "worksheets")) {
        if (e.path().extension() != ".json") continue;
        std::ifstream f(e.path());
        std::stringstream ss;
        ss << f.rdbuf();
        const std::string t = ss.str();
        const LineIndex wx(t);
        const json flat = json::parse(t).flatten();
        for (const auto& item : flat.items()) {   // every leaf and each of its ancestors
            std::string ptr = item.key();
            for (;;) {
                EXPECT_EQ(wx.line(ptr), line_of(t, ptr)) << e.path() << " " << ptr;
                ++pointers;
                const auto slash = ptr.rfind('/');
                if (slash == std::string::npos || slash == 0) break;
                ptr = ptr.substr(0, slash);
            }
        }
    }
    EXPECT_GT(pointers, 1000);
}

TEST(Worksheet, EveryBrokenFileGivesItsMessageOnItsLine) {
    int files = 0;
    for (const auto& e : fs::directory_iterator(kBad)) {
        if (e.path().extension() != ".json") continue;
        ++files;
        fs::path expect = e.path();
        expect.replace_extension(".expect");
        ASSERT_TRUE(fs::exists(expect)) << expect;
        std::vector<Problem> problems = validate_text(slurp(e.path()), 6);
        ASSERT_FALSE(problems.empty()) << e.path() << " is accepted";
        std::istringstream lines(slurp(expect));
        std::string want;
        while (std::getline(lines, want)) {
            if (want.empty()) continue;
            auto colon = want.find(": ");
            ASSERT_NE(colon, std::string::npos) << expect;
            int line = std::stoi(want.substr(0, colon));
            std::string part = want.substr(colon + 2);
            bool found = false;
            for (const auto& p : problems) found = found || (p.line == line && p.message.find(part) != std::string::npos);
            std::string all;
            for (const auto& p : problems) all += "\n  " + std::to_string(p.line) + ": " + p.message;
            EXPECT_TRUE(found) << e.path().filename() << ": expected line " << line << " with \"" << part << "\", got:" << all;
        }
    }
    EXPECT_GE(files, 12);
}

TEST(Worksheet, SchemaCollectsEveryProblem) {
    std::string text = R"JSON({
  "id": "Bad Id",
  "title": "",
  "steps": [
    {"kind": "choice", "title": "c", "prompt": "p", "options": [{"id": "a", "label": "A"}, {"id": "a", "label": "B"}], "answer": {"correct": ["a"]}},
    {"kind": "matrix", "title": "m", "prompt": "p", "answer": {"expr": "T(1,1)", "apply": "T(1,1)"}, "mistakes": ["bogus"]}
  ]
})JSON";
    Loaded l = load_worksheet(text);
    ASSERT_FALSE(l.ok());
    auto has = [&](int line, const std::string& part) {
        for (const auto& p : l.problems)
            if (p.line == line && p.message.find(part) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(has(2, "\"id\" must use only"));
    EXPECT_TRUE(has(3, "must not be empty"));
    EXPECT_TRUE(has(1, "missing \"section\""));
    EXPECT_TRUE(has(5, "used twice"));
    EXPECT_TRUE(has(6, "exactly one of"));
    EXPECT_TRUE(has(6, "unknown mistake \"bogus\""));
}

TEST(Worksheet, GarbageNeverCrashes) {
    for (std::string text : {"", "null", "[]", "{", "{\"steps\": 5}", "{\"id\": 5, \"steps\": [null, 3, \"x\"]}",
                             "{\"id\":\"a\",\"title\":\"a\",\"section\":\"a\",\"steps\":[{\"kind\":\"matrix\",\"title\":\"t\",\"prompt\":\"p\",\"answer\":{\"solve\":{\"from\":[[0,0]],\"to\":5}}}]}"}) {
        Loaded l = load_worksheet(text);
        EXPECT_FALSE(l.ok()) << text;
        for (const auto& p : l.problems) EXPECT_GE(p.line, 1) << text;
        json j = json::parse(ws_instantiate(text, 1));
        EXPECT_FALSE(j["ok"].get<bool>());
    }
}


TEST(Worksheet, AnswersAreTypedAndParsedOnceAtLoad) {
    json doc = {{"id", "t"}, {"title", "t"}, {"section", "t"},
                {"params", {{{"name", "tx"}, {"lecture", 3}}}},
                {"steps", {{{"kind", "matrix"}, {"title", "m"}, {"prompt", "p"}, {"answer", {{"inverse", "T(tx, 1) R(30)"}}},
                            {"mistakes", {{{"id", "own"}, {"answer", "T(-tx, 1)"}, {"message", "m"}}}}},
                           {{"kind", "point"}, {"title", "p"}, {"prompt", "p"}, {"answer", {{"apply", "S(2)"}, {"to", {"tx", 1}}}}}}}};
    Loaded l = load_worksheet(doc.dump(2));
    ASSERT_TRUE(l.ok()) << (l.problems.empty() ? "" : l.problems[0].message);
    const auto* inv = std::get_if<InverseAnswer>(&l.ws.steps[0].answer);
    ASSERT_NE(inv, nullptr);
    EXPECT_EQ(tl::print(inv->of), "T(tx, 1) R(30)");           // a tree with a parameter slot
    ASSERT_TRUE(l.ws.steps[0].mistakes[0].answer.has_value());
    const auto* img = std::get_if<ImageAnswer>(&l.ws.steps[1].answer);
    ASSERT_NE(img, nullptr);
    ASSERT_EQ(img->to.size(), 2u);
    EXPECT_EQ(img->to[0].op, tl::NumExpr::Param);
    // an expression that does not parse, or names an unknown parameter, stops the load at its line
    doc["steps"][0]["answer"]["inverse"] = "T(ty, 1)";
    Loaded bad = load_worksheet(doc.dump(2));
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.problems[0].message.find("unknown name 'ty'"), std::string::npos) << bad.problems[0].message;
    EXPECT_GT(bad.problems[0].line, 1);
}
}  // namespace t_model_test
