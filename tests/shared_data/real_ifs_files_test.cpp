// real_ifs_files_test.cpp — the reader against the two real .ifs files from iterated-dynamics
// (Fractint's successor, GPL data), read in place from TL_SHARED_DATA_DIR and never copied into the
// project. This executable is built only where that folder exists (see tests/CMakeLists.txt); the
// same quirks (comments inside entries, name(3D), 13-number rows, a negative probability) are
// covered by project-owned inputs in tests/core/ifs_file_test.cpp everywhere.
#include <gtest/gtest.h>

#include "ifs.hpp"
#include "ifs_file.hpp"
#include "ifs_test_util.hpp"  // tests/core: slurp, expect_same, round_trip_file

using namespace tl;
using namespace tl::test;

namespace {
// Entry count of a real file counted independently of the reader: the '{' outside comments.
int count_braces(const std::string& text) {
    int n = 0;
    bool comment = false;
    for (char c : text) {
        if (c == '\n') comment = false;
        else if (c == ';') comment = true;
        else if (c == '{' && !comment) ++n;
    }
    return n;
}
}  // namespace

// ---- the real files from iterated-dynamics ---------------------------------------------------------------
TEST(RealFiles, IdIfsEveryEntry) {
    const std::string path = std::string(TL_SHARED_DATA_DIR) + "/ifs/id.ifs";
    const std::string text = slurp(path);
    ASSERT_FALSE(text.empty()) << "cannot read " << path;
    auto f = read_ifs_file(path);
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_EQ(int(f->entries.size()), count_braces(text));
    auto fern = find_entry(f.value(), "fern");
    ASSERT_TRUE(fern.ok());
    EXPECT_EQ(fern->dim, 2);
    EXPECT_EQ(fern->maps.size(), 4u);
    EXPECT_DOUBLE_EQ(fern->maps[1].a(), 0.85);
    auto f3 = find_entry(f.value(), "3dfern");  // written "3dfern(3D) {"
    ASSERT_TRUE(f3.ok());
    EXPECT_EQ(f3->dim, 3);
    EXPECT_EQ(f3->maps.size(), 4u);
    EXPECT_DOUBLE_EQ(f3->maps[1].t[1], 1.6);
    auto binary = find_entry(f.value(), "binary");  // comments after '{' and inside
    ASSERT_TRUE(binary.ok());
    EXPECT_EQ(binary->maps.size(), 3u);
    int threeD = 0;
    for (const auto& e : f->entries) {
        threeD += e.dim == 3;
        EXPECT_TRUE(validate(e).ok()) << e.name << ": " << validate(e).message();
    }
    EXPECT_GE(threeD, 6);
}

TEST(RealFiles, HanmerIfsEveryEntryWithTheNegativeProbability) {
    const std::string path = std::string(TL_SHARED_DATA_DIR) + "/ifs/hanmer.ifs";
    const std::string text = slurp(path);
    ASSERT_FALSE(text.empty()) << "cannot read " << path;
    auto f = read_ifs_file(path);
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_EQ(int(f->entries.size()), count_braces(text));
    auto dc = find_entry(f.value(), "DC022b6c");
    ASSERT_TRUE(dc.ok());
    EXPECT_EQ(dc->maps.size(), 5u);
    EXPECT_DOUBLE_EQ(dc->maps[0].p, 0.0);
    ASSERT_FALSE(dc->warnings.empty());
    EXPECT_EQ(dc->warnings[0].code, WarnCode::NegativeProbability);
    EXPECT_NE(dc->warnings[0].message.find("negative probability"), std::string::npos);
    auto p = probabilities(dc.value());
    ASSERT_TRUE(p.ok());
    EXPECT_DOUBLE_EQ(p.value()[0], 0.0);
    // td081 has a map -1 0 0 -1 (a point reflection): reported, factor exactly 1
    auto td = find_entry(f.value(), "td081");
    ASSERT_TRUE(td.ok());
    Validation v = validate(td.value());
    EXPECT_TRUE(v.ok());
    ASSERT_EQ(v.non_contractive.size(), 1u);
    EXPECT_EQ(v.non_contractive[0].index, 1);
}

TEST(IfsWrite, RoundTripRealFiles) {
    round_trip_file(std::string(TL_SHARED_DATA_DIR) + "/ifs/id.ifs");
    round_trip_file(std::string(TL_SHARED_DATA_DIR) + "/ifs/hanmer.ifs");
}

