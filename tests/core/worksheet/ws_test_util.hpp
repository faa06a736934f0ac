// ws_test_util.hpp — helpers shared by the worksheet engine's tests: one-step worksheets loaded through
// the real schema reader, answers as JSON, the lecture's composition example.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/check.hpp"
#include "worksheet/model.hpp"
#include "worksheet/render.hpp"

namespace tl::ws::test {
using nlohmann::json;


// The text of worksheets/<id>.json in the source tree.
inline std::string text_of(const std::string& id) {
    std::ifstream in(std::string(TL_SOURCE_DIR) + "/worksheets/" + id + ".json");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// worksheets/<id>.json loaded through the real schema reader (a failure is reported with its first problem).
inline Worksheet sheet(const std::string& id) {
    Loaded l = load_worksheet(text_of(id));
    EXPECT_TRUE(l.ok()) << id << ": " << (l.problems.empty() ? "" : l.problems[0].message);
    return l.ws;
}

// A one-step worksheet around `step` (a JSON object), loaded through the real schema reader.
inline Worksheet one_step(const json& step, const json& params = json::array()) {
    json doc = {{"id", "t"}, {"title", "t"}, {"section", "t"}, {"params", params}, {"steps", json::array({step})}};
    Loaded l = load_worksheet(doc.dump(2));
    EXPECT_TRUE(l.ok()) << (l.problems.empty() ? "" : l.problems[0].message);
    return l.ws;
}

inline json matrix_step(const std::string& answer_expr, const json& extra = json::object()) {
    json s = {{"kind", "matrix"}, {"title", "m"}, {"prompt", "p"}, {"answer", {{"expr", answer_expr}}}};
    for (auto it = extra.begin(); it != extra.end(); ++it) s[it.key()] = it.value();
    return s;
}

inline json cells(const std::vector<std::vector<std::string>>& rows) { return {{"cells", rows}}; }
inline json of_expr(const std::string& e) {  // the matrix of an expression, as numeric cells
    auto m = eval_transform(e);
    EXPECT_TRUE(m.ok()) << m.error();
    return {{"matrix", matrix_rows(*m)}};
}
inline std::string diag(const json& r) { return r["diagnosis"].is_object() ? r["diagnosis"]["id"].get<std::string>() : ""; }
inline std::string diag_msg(const json& r) { return r["diagnosis"].is_object() ? r["diagnosis"]["message"].get<std::string>() : ""; }

// The lecture's composition example as a worksheet (scale (2,2), then translate (3,1)).
// extra: more members of the step, e.g. {"answer_policy": "expression"} to take expressions too.
inline Worksheet lecture_ts(const json& extra = json::object()) {
    return one_step(matrix_step("T(tx,ty) S(sx,sy)", extra),
                    json::array({{{"name", "sx"}, {"lecture", 2}}, {{"name", "sy"}, {"lecture", 2}},
                                 {{"name", "tx"}, {"lecture", 3}}, {{"name", "ty"}, {"lecture", 1}}}));
}

inline Worksheet point_ws(const std::string& expr, const json& to, bool homogeneous = false) {
    json s = {{"kind", "point"}, {"title", "p"}, {"prompt", "p"}, {"answer", {{"apply", expr}, {"to", to}}},
              {"homogeneous", homogeneous}};
    return one_step(s);
}

// ---- the shipped worksheets and the broken ones (tests/worksheets-bad) ------------------------------
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
inline const std::filesystem::path kShipped = std::filesystem::path(TL_SOURCE_DIR) / "worksheets";
inline const std::filesystem::path kBad = std::filesystem::path(TL_SOURCE_DIR) / "tests" / "worksheets-bad";
inline std::vector<std::filesystem::path> shipped() {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(kShipped))
        if (e.path().extension() == ".json" && e.path().filename() != "index.json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace tl::ws::test
