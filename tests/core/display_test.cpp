// display_test.cpp — the one formatter of numbers and matrices for people (src/core/display.hpp).
#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <limits>

#include "display.hpp"

namespace t_display_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

TEST(Display, TwelveSignificantDigitsAndShortestSpelling) {
    EXPECT_EQ(display_number(1.5000000000000004), "1.5");
    EXPECT_EQ(display_number(0.1 + 0.2), "0.3");
    EXPECT_EQ(display_number(1.0 / 3), "0.333333333333");
    EXPECT_EQ(display_number(2), "2");
    EXPECT_EQ(display_number(-2.5), "-2.5");
    EXPECT_EQ(display_number(123456789012345.0), "123456789012000");
    EXPECT_EQ(display_number(1e20), "1e20");
    EXPECT_EQ(display_number(2.5e-20), "2.5e-20");
}

TEST(Display, TinyValuesKeepTheirDigitsOnlyExactZeroIsZero) {
    EXPECT_EQ(display_number(1e-13), "1e-13");
    EXPECT_EQ(display_number(1e-7), "1e-7");
    EXPECT_EQ(display_number(6.123233995736766e-17), "6.12323399574e-17");
    EXPECT_EQ(display_number(5e-324), "5e-324");  // the shortest spelling of that double
    EXPECT_EQ(display_number(0.0), "0");
    EXPECT_EQ(display_number(-0.0), "0");
}

TEST(Display, NeverNanOrInf) {
    for (double v : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
        for (const std::string& s : {display_number(v), display_short(v), display_point(v, 1)}) {
            EXPECT_EQ(s.find("nan"), std::string::npos) << s;
            EXPECT_EQ(s.find("inf"), std::string::npos) << s;
            EXPECT_EQ(s.find("NaN"), std::string::npos) << s;
        }
        EXPECT_FALSE(is_displayable(v));
    }
    EXPECT_TRUE(is_displayable(1e308));
}

TEST(Display, DecimalPointIsADotInAnyLocale) {
    const char* old = std::setlocale(LC_NUMERIC, nullptr);
    const std::string saved = old ? old : "C";
    const bool german = std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr;
    EXPECT_EQ(display_number(0.5), "0.5");
    EXPECT_EQ(display_short(1.25), "1.25");
    std::setlocale(LC_NUMERIC, saved.c_str());
    if (!german) GTEST_LOG_(INFO) << "de_DE.UTF-8 is not installed here: checked in the current locale only";
}

TEST(Display, ShortNumbersForSentencesTreatRelativeNoiseAsZero) {
    EXPECT_EQ(display_short(1.0 / 3), "0.333333");
    EXPECT_EQ(display_short(1e6), "1e6");
    EXPECT_EQ(display_short(1e-17, 1), "0");        // noise next to 1
    EXPECT_EQ(display_short(1e-13), "1e-13");       // alone it is a number
    EXPECT_EQ(display_point(1e-17, 1), "(0, 1)");
    EXPECT_EQ(display_point(1e-13, 1e-13), "(1e-13, 1e-13)");
    EXPECT_EQ(display_point(-0.0, 2), "(0, 2)");
}

TEST(Display, MatrixRowsAlignedWithFullDisplayNumbers) {
    const Mat3 m = from_rows({2, 0, 3, 0, 1e-13, -1, 0, 0, 1});
    EXPECT_EQ(display_matrix(m, "  "), "  [ 2     0  3 ]\n  [ 0 1e-13 -1 ]\n  [ 0     0  1 ]\n");
    EXPECT_EQ(matrix_text(m), display_matrix(m));  // the old name
}

TEST(Display, QuotedTextIsBoundedAndNeverCutInsideACharacter) {
    EXPECT_EQ(display_quoted("1,2"), "\"1,2\"");
    const std::string at(kQuotedBytes, 'x');
    EXPECT_EQ(display_quoted(at), "\"" + at + "\"");                 // at the limit: in full
    const std::string huge(60000, '1');
    const std::string q = display_quoted(huge);
    EXPECT_LT(q.size(), kQuotedBytes + 40) << q;
    EXPECT_NE(q.find("(60000 bytes)"), std::string::npos) << q;
    // a 2-byte character straddling the cut is left out whole
    const std::string accents = std::string(kQuotedBytes - 1, 'a') + "é" + std::string(10, 'b');
    const std::string qa = display_quoted(accents);
    EXPECT_EQ(qa.substr(0, kQuotedBytes + 4), "\"" + std::string(kQuotedBytes - 1, 'a') + "…\"") << qa;
}
}  // namespace t_display_test
