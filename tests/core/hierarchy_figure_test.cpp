// hierarchy_figure_test.cpp — the hierarchy figure's answers (hierarchy_figure.hpp): the skeleton's trace,
// the flattened scene where a shoulder edit moves the upper arm alone, RPI's check, bad input named.
#include <gtest/gtest.h>

#include "hierarchy.hpp"
#include "hierarchy_figure.hpp"

namespace t_hierarchy_figure_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using nlohmann::json;

namespace {
std::string skeleton() { return hierarchy::skeleton_program(); }
json pose_with(const std::string& joint, double deg) {
    json p = json::object();
    for (const auto& [k, v] : hierarchy::skeleton_params()) p[k] = v;
    p[joint] = deg;
    return p;
}
int count_part(const json& draws, const std::string& part) {
    int n = 0;
    for (const json& d : draws) n += d["part"] == part;
    return n;
}
}  // namespace

TEST(HierarchyFigure, SkeletonTraceHasFourteenPartsAndEndsWithAnEmptyStack) {
    const json j = hierarchy_figure(skeleton(), pose_with("head", 0).dump(), "");
    ASSERT_FALSE(j.contains("error")) << j.dump();
    EXPECT_EQ(j["draws"].size(), 14u);
    EXPECT_EQ(count_part(j["draws"], "hand"), 2);
    EXPECT_EQ(j["steps"].back()["depth"], 0);
    EXPECT_TRUE(j["flat"].is_null());
    // the torso at (0, 10, 0)
    EXPECT_DOUBLE_EQ(j["draws"][0]["matrix"][1][3].get<double>(), 10);
}

TEST(HierarchyFigure, FlatSceneMovesTheUpperArmAloneTheHierarchyTheWholeArm) {
    const json base = pose_with("shoulder_l", 0), now = pose_with("shoulder_l", 40);
    const json j = hierarchy_figure(skeleton(), now.dump(), base.dump());
    ASSERT_FALSE(j.contains("error")) << j.dump();
    ASSERT_TRUE(j["flat"].is_object());
    EXPECT_EQ(j["flat"]["moved"], 1);
    EXPECT_EQ(j["flat"]["moved_hierarchy"], 3);
    for (const json& d : j["flat"]["draws"])
        if (d["moved"].get<bool>()) EXPECT_EQ(d["part"], "upper_arm") << d.dump();
    EXPECT_NE(j["flat"]["program"].get<std::string>().find("load"), std::string::npos);
    // an unchanged pose: nothing moved either way
    const json same = hierarchy_figure(skeleton(), base.dump(), base.dump());
    EXPECT_EQ(same["flat"]["moved"], 0);
    EXPECT_EQ(same["flat"]["moved_hierarchy"], 0);
}

TEST(HierarchyFigure, RpiSceneGraphEqualsTheProduct) {
    const json p = hierarchy_presets();
    EXPECT_TRUE(p["rpi_check"]["equal"].get<bool>()) << p["rpi_check"].dump();
    EXPECT_DOUBLE_EQ(p["rpi_check"]["product"][1][3].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(p["rpi_check"]["product"][0][0].get<double>(), 2);
    EXPECT_EQ(p["skeleton"]["pose"].size(), 13u);
    const json j = hierarchy_figure(p["rpi"]["program"].get<std::string>(), "{}", "");
    ASSERT_FALSE(j.contains("error")) << j.dump();
    EXPECT_EQ(j["draws"].size(), 1u);
    EXPECT_EQ(j["draws"][0]["matrix"], p["rpi_check"]["product"]);
}

TEST(HierarchyFigure, BadInputNamesTheFieldAndLine) {
    EXPECT_EQ(hierarchy_figure("push\nfrobnicate 3", "{}", "")["field"], "program");
    EXPECT_EQ(hierarchy_figure(skeleton(), "not json", "")["field"], "pose");
    EXPECT_EQ(hierarchy_figure(skeleton(), R"({"head": "x"})", "")["field"], "pose");
    EXPECT_EQ(hierarchy_figure(skeleton(), R"({"head": 1e9})", "")["code"], "range");
    EXPECT_EQ(hierarchy_figure(skeleton(), "{}", "")["field"], "program");   // joints with no value: a run error
    EXPECT_EQ(hierarchy_figure(skeleton(), pose_with("head", 0).dump(), "[1]")["field"], "base");
}
}  // namespace t_hierarchy_figure_test
