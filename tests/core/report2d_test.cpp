// report2d_test.cpp — the JSON shapes shared by the CLI's --json and the page (report2d.hpp), and the page's
// JSON-text API (tl::api2d) that src/web/bindings_core.cpp passes through unchanged.
#include <gtest/gtest.h>

#include <functional>

#include "report2d.hpp"

namespace t_report2d_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using nlohmann::json;

namespace {
// No NaN / infinity reached the JSON (nlohmann writes them as null): every null is one the schema allows.
void expect_no_stray_null(const json& j, const std::string& path = "") {
    if (j.is_null()) {
        const bool allowed = path == "/point" || path == "/direction";
        EXPECT_TRUE(allowed) << "null at " << path;
        return;
    }
    if (j.is_number()) {
        EXPECT_TRUE(std::isfinite(j.get<double>())) << path;
    }
    if (j.is_object())
        for (auto it = j.begin(); it != j.end(); ++it) expect_no_stray_null(it.value(), path + "/" + it.key());
    if (j.is_array())
        for (size_t i = 0; i < j.size(); ++i) expect_no_stray_null(j[i], path + "/" + std::to_string(i));
}
}  // namespace

// "nan" or "inf" as a word of its own ("sent to infinity" is fine).
bool names_nan_or_inf(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (size_t p = s.find("nan"); p != std::string::npos; p = s.find("nan", p + 1))
        if ((p == 0 || !std::isalpha(static_cast<unsigned char>(s[p - 1]))) &&
            (p + 3 >= s.size() || !std::isalpha(static_cast<unsigned char>(s[p + 3]))))
            return true;
    for (size_t p = s.find("inf"); p != std::string::npos; p = s.find("inf", p + 1))
        if (s.compare(p, 8, "infinity") != 0 && s.compare(p, 4, "info") != 0) return true;
    return false;
}

TEST(Report2d, TransformReportShape) {
    const json j = transform_report(translate(3, 1) * scale(2));
    EXPECT_EQ(j["matrix"], json::parse("[[2,0,3],[0,2,1],[0,0,1]]"));
    EXPECT_EQ(j["det"], 4);
    EXPECT_EQ(j["class"], "similarity");
    EXPECT_EQ(j["invertible"], true);
    EXPECT_EQ(j["rcond"], 1);
    EXPECT_EQ(j["rank"], 3);
    EXPECT_EQ(transform_report(scale(0, 1))["rank"], 2);
    EXPECT_EQ(transform_report(scale(0))["rank"], 1);
    const json c = classify_report(rotate(Angle::deg(90)));
    EXPECT_EQ(c["class"], "rigid");
    EXPECT_EQ(c["is_rigid"], true);
    EXPECT_EQ(c["is_linear"], true);
}

TEST(Report2d, DetBeyondDoublePrecisionIsADocumentedNull) {
    const json j = transform_report(scale(1e200));
    EXPECT_TRUE(j["det"].is_null());
    EXPECT_EQ(j["det_overflows"], true);
    EXPECT_EQ(j["class"], "similarity");
    EXPECT_EQ(det_text(scale(1e200)), "too large for double precision (above about 1.8e308)");
    EXPECT_NE(det_text(scale(1e-200)).find("underflows"), std::string::npos);
    EXPECT_EQ(det_text(scale(1e-7)), "1e-14");
}

TEST(Report2d, ImageReportPointDirectionAndNothing) {
    auto p = image_report(translate(3, 1), Vec3(1, 1, 1));
    ASSERT_TRUE(p.ok());
    EXPECT_EQ((*p)["point"], json::parse("[4,2]"));
    EXPECT_TRUE((*p)["direction"].is_null());
    auto d = image_report(translate(3, 1), Vec3(1, 1, 0));
    ASSERT_TRUE(d.ok());
    EXPECT_EQ((*d)["at_infinity"], true);
    EXPECT_EQ((*d)["direction"], json::parse("[1,1]"));
    auto none = image_report(scale(0), Vec3(1, 1, 0));  // S(0) on a direction: (0, 0, 0)
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(none.code(), Errc::Singular);
    auto huge = image_report(scale(1e300), Vec3(1e300, 1, 1));
    ASSERT_FALSE(huge.ok());
    EXPECT_EQ(huge.code(), Errc::Range);
    // the message names the coordinates that overflowed (it printed "(inf, inf)" before the check)
    EXPECT_NE(huge.error().find("the image's x coordinate is beyond double precision"), std::string::npos) << huge.error();
    auto both = image_report(scale(10), Vec3(1e308, 1e308, 1));
    ASSERT_FALSE(both.ok());
    EXPECT_NE(both.error().find("the image's x and y coordinates are"), std::string::npos) << both.error();
    for (const auto* r : {&huge, &both}) {
        EXPECT_EQ(r->error().find("inf"), std::string::npos);
        EXPECT_EQ(r->error().find("nan"), std::string::npos);
    }
}

TEST(Report2d, ApiReturnsTheSameJsonAsTheReports) {
    const std::string m = "[2,0,3, 0,2,1, 0,0,1]";
    EXPECT_EQ(json::parse(api2d::classify(m)), classify_report(translate(3, 1) * scale(2)));
    EXPECT_EQ(json::parse(api2d::decompose(m)), *decomposition_report(translate(3, 1) * scale(2)));
    EXPECT_EQ(json::parse(api2d::apply(m, 1, 1, 1)), *image_report(translate(3, 1) * scale(2), Vec3(1, 1, 1)));
    const json e = json::parse(api2d::eval_transform("T(3,1) S(2,2)"));
    EXPECT_EQ(e["matrix"], json::parse("[[2,0,3],[0,2,1],[0,0,1]]"));
    EXPECT_EQ(e["expression"], "T(3, 1) S(2, 2)");
    EXPECT_EQ(json::parse(api2d::compose("[1,0,0,0,1,0,0,0,1]", m))["matrix"], e["matrix"]);
    EXPECT_EQ(json::parse(api2d::invert(m))["matrix"], json::parse("[[0.5,0,-1.5],[0,0.5,-0.5],[0,0,1]]"));
    EXPECT_EQ(json::parse(api2d::eval_number("sqrt(4)/4"))["value"], 0.5);
    EXPECT_EQ(json::parse(api2d::det(m))["det"], 4);
    const json s = json::parse(api2d::solve("[[0,0,3,1],[1,0,5,1],[0,1,3,3]]"));
    EXPECT_EQ(s["matrix"], json::parse("[[2,0,3],[0,2,1],[0,0,1]]"));
    EXPECT_EQ(s["kind"], "affine");
}

TEST(Report2d, ApiErrorsAreDataWithCodeAndColumn) {
    const json bad = json::parse(api2d::eval_transform("T(1 2)"));
    EXPECT_EQ(bad["column"], 5);
    EXPECT_FALSE(bad["code"].get<std::string>().empty());
    const json sing = json::parse(api2d::invert("[0,0,0, 0,0,0, 0,0,1]"));
    EXPECT_EQ(sing["code"], "singular");
    EXPECT_NE(sing["error"].get<std::string>().find("det = 0"), std::string::npos);
    const json nonfinite = json::parse(api2d::classify("[1,0,0, 0,null,0, 0,0,1]"));
    EXPECT_EQ(nonfinite["error"], "matrix entry row 2, column 2 is not a finite number");
    EXPECT_EQ(json::parse(api2d::classify("[1,2]"))["error"], "expected 9 matrix entries, got 2");
    EXPECT_EQ(json::parse(api2d::solve("[[0,0,1,1],[1,1,2,2],[2,2,0,0]]"))["code"], "degenerate");
    EXPECT_EQ(json::parse(api2d::apply("[0,0,0,0,0,0,0,0,0]", 1, 1, 1))["code"], "singular");
}

TEST(Report2d, ExtremeInputsGiveNoNanInfOrStrayNull) {
    const double vals[] = {5e-324, 1e-300, 1e-160, 1e-13, 1, 1e13, 1e160, 1e300, -1e300, 1.7976931348623157e308};
    int errors = 0, reports = 0;
    for (double a : vals)
        for (double b : vals) {
            const Mat3 ms[] = {scale(a, b), from_rows({a, 0, 0, 0, a, 0, 0, 0, a}), from_rows({a, b, 1, b, a, 1, 0, 0, 1}),
                               from_rows({1, 0, a, 0, 1, b, 0, 0, 1}), from_rows({a, 0, 0, 0, b, 0, 1, 1, 1}),
                               from_rows({a, b, 0, -b, a, 0, b, 0, a})};
            for (const Mat3& m : ms) {
                std::string flat = "[";
                for (int i = 0; i < 9; ++i) flat += (i ? "," : "") + json(to_rows(m)[i]).dump();
                flat += "]";
                for (const std::string& out : {api2d::classify(flat), api2d::invert(flat), api2d::decompose(flat),
                                               api2d::apply(flat, 1, 1, 1), api2d::apply(flat, a, b, 0), api2d::det(flat)}) {
                    const json j = json::parse(out);
                    if (j.contains("error")) {
                        ++errors;
                        EXPECT_FALSE(j["error"].get<std::string>().empty());
                        continue;
                    }
                    ++reports;
                    if (j.contains("det_overflows")) {
                        json k = j;
                        k.erase("det");
                        expect_no_stray_null(k);
                    } else {
                        expect_no_stray_null(j);
                    }
                    if (j.contains("summary")) {
                        EXPECT_FALSE(names_nan_or_inf(j["summary"].get<std::string>())) << out;
                    }
                }
            }
        }
    EXPECT_GT(reports, errors);  // most extreme inputs still get an answer
}
}  // namespace t_report2d_test
