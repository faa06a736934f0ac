// ifs_library_test.cpp — the classic library in worksheets/ifs/: every entry reads, validates, contracts,
// has exact coefficients, and the similarity dimension where it is defined.
#include <gtest/gtest.h>

#include <cmath>

#include "ifs_file.hpp"

namespace t_ifs_library_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;

namespace {
IfsFile load(const std::string& name) {
    auto f = read_ifs_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/" + name);
    EXPECT_TRUE(f.ok()) << f.error();
    return f.ok() ? f.value() : IfsFile{};
}
Ifs entry(const IfsFile& f, const std::string& name) {
    auto e = find_entry(f, name);
    EXPECT_TRUE(e.ok()) << e.error();
    return e.ok() ? e.value() : Ifs{};
}
}  // namespace

TEST(Library, EveryEntryIsValidAndContractive) {
    const IfsFile f2 = load("classic.ifs"), f3 = load("classic3d.ifs");
    const std::vector<std::string> names2 = {"sierpinski", "fern", "dragon", "levy", "koch", "carpet", "cantor", "maple", "spiral"};
    const std::vector<std::string> names3 = {"tetrahedron", "menger", "fern3d"};
    EXPECT_EQ(f2.entries.size(), names2.size());
    EXPECT_EQ(f3.entries.size(), names3.size());
    for (const auto& n : names2) {
        Ifs e = entry(f2, n);
        EXPECT_EQ(e.name, n);  // the deep-link name, lower case
        EXPECT_EQ(e.dim, 2) << n;
        Validation v = validate(e);
        EXPECT_TRUE(v.ok()) << n << ": " << v.message();
        EXPECT_TRUE(v.non_contractive.empty()) << n << ": " << v.message();
        EXPECT_TRUE(e.warnings.empty()) << n;
        auto p = probabilities(e);
        ASSERT_TRUE(p.ok());
        double sum = 0;
        for (const auto& m : e.maps) sum += m.p;
        EXPECT_NEAR(sum, 1.0, 1e-9) << n << ": the p column of the file sums to 1";
    }
    for (const auto& n : names3) {
        Ifs e = entry(f3, n);
        EXPECT_EQ(e.dim, 3) << n;
        Validation v = validate(e);
        EXPECT_TRUE(v.ok() && v.non_contractive.empty()) << n << ": " << v.message();
    }
    EXPECT_EQ(entry(f3, "menger").maps.size(), 20u);
}

TEST(Library, ExactCoefficients) {
    const IfsFile f2 = load("classic.ifs"), f3 = load("classic3d.ifs");
    // 17 significant digits read back as the nearest double of the exact value
    Ifs carpet = entry(f2, "carpet");
    EXPECT_EQ(carpet.maps[0].a(), 1.0 / 3);
    EXPECT_EQ(carpet.maps[2].e(), 2.0 / 3);
    Ifs koch = entry(f2, "koch");
    EXPECT_EQ(koch.maps[1].c(), std::sqrt(3.0) / 6);
    EXPECT_EQ(koch.maps[1].a(), 1.0 / 6);
    Ifs tri = entry(f2, "sierpinski");
    EXPECT_EQ(tri.maps[2].f(), std::sqrt(3.0) / 4);
    Ifs fern = entry(f2, "fern");
    EXPECT_EQ(fern.maps[1].b(), 0.04);
    EXPECT_EQ(fern.maps[3].f(), 0.44);
    Ifs menger = entry(f3, "menger");
    for (const auto& m : menger.maps) {
        EXPECT_EQ(m.m[0], 1.0 / 3);
        int centre = 0;  // at most one coordinate of the sub-cube index is the middle one
        for (double t : m.t) centre += t == 1.0 / 3;
        EXPECT_LE(centre, 1);
    }
}

TEST(Library, SimilarityDimensions) {
    const IfsFile f2 = load("classic.ifs"), f3 = load("classic3d.ifs");
    struct Want { const IfsFile* f; const char* name; double dim; };
    const Want wants[] = {
        {&f2, "sierpinski", std::log(3.0) / std::log(2.0)}, {&f2, "carpet", std::log(8.0) / std::log(3.0)},
        {&f2, "koch", std::log(4.0) / std::log(3.0)},       {&f2, "cantor", std::log(4.0) / std::log(3.0)},
        {&f2, "dragon", 2.0},                               {&f2, "levy", 2.0},
        {&f3, "menger", std::log(20.0) / std::log(3.0)},    {&f3, "tetrahedron", 2.0},
    };
    for (const auto& w : wants) {
        auto d = similarity_dimension(entry(*w.f, w.name));
        ASSERT_TRUE(d.has_value()) << w.name;
        EXPECT_NEAR(*d, w.dim, 1e-12) << w.name;
    }
    // the spiral: two similarities of ratios 0.92 and 0.18, so 0.92^s + 0.18^s = 1
    auto s = similarity_dimension(entry(f2, "spiral"));
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(std::pow(0.92, *s) + std::pow(0.18, *s), 1.0, 1e-12);
    EXPECT_GT(*s, 1.0);
    EXPECT_LT(*s, 2.0);
    // not made of similarities: undefined
    EXPECT_FALSE(similarity_dimension(entry(f2, "fern")).has_value());
    EXPECT_FALSE(similarity_dimension(entry(f2, "maple")).has_value());
    EXPECT_FALSE(similarity_dimension(entry(f3, "fern3d")).has_value());
}
}  // namespace t_ifs_library_test
