// render_test.cpp — instantiation: parameters and matrices rendered, the composition worksheet begins with the lecture's example.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/api.hpp"
#include "worksheet/reference.hpp"
#include "worksheet/render.hpp"
#include "worksheet/model.hpp"
#include "ws_test_util.hpp"

namespace t_render_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

namespace fs = std::filesystem;
using nlohmann::json;
using namespace tl::ws;
using namespace tl::ws::test;

TEST(Worksheet, InstantiateRendersParamsAndMatrices) {
    std::string text = slurp(kShipped / "composition.json");
    json v = json::parse(ws_instantiate(text, 1));
    ASSERT_TRUE(v["ok"].get<bool>()) << v.dump();
    EXPECT_EQ(v["id"], "composition");
    EXPECT_EQ(v["variant"], 1);
    const json& ts = v["steps"][1];
    EXPECT_EQ(ts["kind"], "matrix");
    // "write the single matrix": numbers only, so the matrix form only
    EXPECT_EQ(ts["accept"], json::parse("[\"matrix\"]"));
    EXPECT_EQ(ts["policy"], "numbers");
    bool has_matrix = false;
    for (const auto& seg : ts["prompt"])
        if (seg.contains("matrix")) {
            has_matrix = true;
            EXPECT_NE(seg["mathml"].get<std::string>().find("<mtable>"), std::string::npos);
        }
    EXPECT_TRUE(has_matrix);
    EXPECT_NE(ts["prompt_text"].get<std::string>().find("scales by (2, 2) and then translates by (3, 1)"), std::string::npos)
        << ts["prompt_text"];
    EXPECT_EQ(v["steps"][0]["figure"], json::parse(R"J({"figure":"compose","first":"S(2, 2)","then":"T(3, 1)"})J"));
    EXPECT_FALSE(v.dump().find("\"answer\"") != std::string::npos);  // answers are not sent to the player
    json h = json::parse(ws_hints(text, 1, 1));
    ASSERT_TRUE(h["ok"].get<bool>());
    EXPECT_EQ(h["hints"].size(), 3u);
}

TEST(Worksheet, CompositionBeginsWithTheLectureExample) {
    std::string text = slurp(kShipped / "composition.json");
    Loaded l = load_worksheet(text);
    ASSERT_TRUE(l.ok());
    auto params = variant_params(l.ws, 1);
    ASSERT_TRUE(params.ok());
    // first matrix step: scale (2,2) then translate (3,1) = TS
    int first_matrix = -1;
    for (std::size_t k = 0; k < l.ws.steps.size(); ++k)
        if (l.ws.steps[k].kind == StepKind::Matrix) { first_matrix = static_cast<int>(k); break; }
    ASSERT_GE(first_matrix, 0);
    auto ts = reference_answer(l.ws.steps[first_matrix], *params);
    ASSERT_TRUE(ts.ok());
    EXPECT_EQ(matrix_rows(ts->matrix), (std::vector<std::vector<double>>{{2, 0, 3}, {0, 2, 1}, {0, 0, 1}}));
    auto st = reference_answer(l.ws.steps[first_matrix + 1], *params);
    ASSERT_TRUE(st.ok());
    EXPECT_EQ(matrix_rows(st->matrix), (std::vector<std::vector<double>>{{2, 0, 6}, {0, 2, 2}, {0, 0, 1}}));
    auto p1 = reference_answer(l.ws.steps[first_matrix + 2], *params), p2 = reference_answer(l.ws.steps[first_matrix + 3], *params);
    ASSERT_TRUE(p1.ok() && p2.ok());
    EXPECT_EQ(p1->point, tl::Vec3(5, 3, 1));
    EXPECT_EQ(p2->point, tl::Vec3(8, 4, 1));
    // then randomized variants
    auto v2 = variant_params(l.ws, 2);
    ASSERT_TRUE(v2.ok());
    EXPECT_NE(*v2, *params);
    // the ST answer to the TS step gets the order diagnosis through the string API
    json r = json::parse(ws_check(text, 1, first_matrix, R"J({"cells": [["2","0","6"],["0","2","2"],["0","0","1"]]})J"));
    EXPECT_EQ(r["diagnosis"]["id"], "reversed_order");
}
}  // namespace t_render_test
