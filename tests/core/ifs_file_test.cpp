// ifs_file_test.cpp — the Fractint .ifs reader and writer: good files, every kind of malformed file,
// round trips. The real iterated-dynamics files are read by tests/shared_data/real_ifs_files_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "ifs_file.hpp"
#include "ifs_test_util.hpp"

namespace t_ifs_file_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

using namespace tl;
using namespace tl::test;

namespace {
IfsReadError err(const std::string& text) {
    IfsReadOutcome o = read_ifs_detailed(text);
    EXPECT_FALSE(o.ok) << "expected an error for:\n" << text;
    return o.error;
}
}  // namespace

TEST(IfsRead, Simple2D) {
    auto f = read_ifs("tri {\n .5 0 0 .5 0 0 .33\n .5 0 0 .5 1 0 .33\n .5 0 0 .5 .5 1 .34\n}\n");
    ASSERT_TRUE(f.ok()) << f.error();
    ASSERT_EQ(f->entries.size(), 1u);
    const Ifs& e = f->entries[0];
    EXPECT_EQ(e.name, "tri");
    EXPECT_EQ(e.dim, 2);
    ASSERT_EQ(e.maps.size(), 3u);
    EXPECT_DOUBLE_EQ(e.maps[2].e(), 0.5);
    EXPECT_DOUBLE_EQ(e.maps[2].f(), 1.0);
    EXPECT_DOUBLE_EQ(e.maps[2].p, 0.34);
    EXPECT_TRUE(e.warnings.empty());
}

TEST(IfsRead, CommentsCommasTabsAndRowsAcrossLines) {
    const char* text =
        "; header comment\n"
        "a { ; after the brace\n"
        "  ; a whole-line comment\n"
        "\t1,0,\t0, 1 ; trailing\n"
        "   2 3 1\n"
        "}\n"
        "b{0.5 0 0 0.5 0 0 1}";
    auto f = read_ifs(text);
    ASSERT_TRUE(f.ok()) << f.error();
    ASSERT_EQ(f->entries.size(), 2u);
    EXPECT_DOUBLE_EQ(f->entries[0].maps[0].e(), 2);
    EXPECT_DOUBLE_EQ(f->entries[0].maps[0].f(), 3);
    EXPECT_EQ(f->entries[1].name, "b");
}

TEST(IfsRead, ThreeDMarkerTouchingOrSeparate) {
    const std::string row = " .5 0 0 0 .5 0 0 0 .5 1 2 3 1\n";
    for (std::string head : {"t(3D) {", "t (3D) {", "t(3d){"}) {
        auto f = read_ifs(head + row + "}");
        ASSERT_TRUE(f.ok()) << head << ": " << f.error();
        const Ifs& e = f->entries[0];
        EXPECT_EQ(e.name, "t");
        EXPECT_EQ(e.dim, 3);
        ASSERT_EQ(e.maps.size(), 1u);
        EXPECT_DOUBLE_EQ(e.maps[0].m[8], 0.5);
        EXPECT_DOUBLE_EQ(e.maps[0].t[2], 3);
    }
}

TEST(IfsRead, NegativeProbabilityIsAWarningAndZero) {
    auto f = read_ifs("n {\n .5 0 0 .5 0 0 -0.25\n .5 0 0 .5 1 0 1\n}");
    ASSERT_TRUE(f.ok());
    const Ifs& e = f->entries[0];
    EXPECT_DOUBLE_EQ(e.maps[0].p, 0.0);
    ASSERT_EQ(e.warnings.size(), 1u);
    EXPECT_EQ(e.warnings[0].code, WarnCode::NegativeProbability);
    EXPECT_EQ(e.warnings[0].message, "map 1: negative probability -0.25 treated as 0");
    ASSERT_EQ(f->warnings.size(), 1u);
    EXPECT_EQ(f->warnings[0].code, WarnCode::NegativeProbability);
    EXPECT_EQ(f->warnings[0].message, "entry 'n': map 1: negative probability -0.25 treated as 0");
}

TEST(IfsRead, EmptyFileAndCommentsOnly) {
    auto f = read_ifs("");
    ASSERT_TRUE(f.ok());
    EXPECT_TRUE(f->entries.empty());
    f = read_ifs("; nothing here\n;\n");
    ASSERT_TRUE(f.ok());
    EXPECT_TRUE(f->entries.empty());
}

TEST(IfsReadErrors, BadNumberHasLineColumnEntry) {
    IfsReadError e = err("ok {\n 1 0 0 1 0 0 1\n}\nfern {\n  0 0 x 0.16 0 0 .01\n}\n");
    EXPECT_EQ(e.line, 5);
    EXPECT_EQ(e.column, 7);
    EXPECT_EQ(e.entry, "fern");
    EXPECT_EQ(e.expected, "a number or '}'");
    EXPECT_EQ(e.found, "'x'");
    EXPECT_EQ(e.message(), "line 5, column 7: entry 'fern': expected a number or '}', found 'x'");
    auto r = read_ifs("fern {\n  0 0 x 0.16 0 0 .01\n}\n");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.column(), 7);
    EXPECT_NE(r.error().find("line 2, column 7"), std::string::npos) << r.error();
}

TEST(IfsReadErrors, MissingBrace) {
    IfsReadError e = err("fern\n 0 0 0 .16 0 0 .01\n}");
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.column, 2);
    EXPECT_EQ(e.entry, "fern");
    EXPECT_EQ(e.expected, "'{' after the entry name");
    e = err("fern");
    EXPECT_EQ(e.found, "end of file");
}

TEST(IfsReadErrors, UnclosedEntry) {
    IfsReadError e = err("a {\n 1 0 0 1 0 0 1\n");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.entry, "a");
    EXPECT_EQ(e.found, "end of file");
    EXPECT_NE(e.expected.find("opened on line 1"), std::string::npos) << e.expected;
}

TEST(IfsReadErrors, WrongNumberCountNamesTheRow) {
    IfsReadError e = err("a {\n 1 0 0 1 0 0 1\n 1 0 0 1 0 0\n}");
    EXPECT_EQ(e.line, 4);
    EXPECT_EQ(e.column, 1);
    EXPECT_NE(e.expected.find("7 numbers per map"), std::string::npos) << e.expected;
    EXPECT_NE(e.expected.find("line 3, column 2 has only 6"), std::string::npos) << e.expected;
    e = err("b(3D) {\n 1 0 0 1 0 0 1\n}");  // a 2D row in a 3D entry
    EXPECT_NE(e.expected.find("13 numbers per map"), std::string::npos) << e.expected;
}

TEST(IfsReadErrors, EmptyEntry) {
    IfsReadError e = err("a { ; nothing\n}");
    EXPECT_EQ(e.line, 2);
    EXPECT_NE(e.expected.find("at least one map"), std::string::npos);
}

TEST(IfsReadErrors, StrayBracesAndMarkers) {
    IfsReadError e = err("}\n");
    EXPECT_EQ(e.line, 1);
    EXPECT_EQ(e.column, 1);
    EXPECT_EQ(e.expected, "an entry name");
    e = err("a { 1 0 0 1 0 0 1 { }");
    EXPECT_EQ(e.found, "'{'");
    e = err("a (2D) { 1 0 0 1 0 0 1 }");
    EXPECT_EQ(e.expected, "'{' or '(3D)' after the entry name");
    EXPECT_EQ(e.column, 3);
    e = err("(3D) { 1 0 0 1 0 0 1 }");
    EXPECT_NE(e.expected.find("entry name"), std::string::npos);
}

TEST(IfsReadErrors, NotPlainDecimals) {
    for (const char* bad : {"nan", "inf", "0x10", "1e", "--1", ".", "1.2.3", "1e999"}) {
        std::string text = std::string("a {\n 1 0 0 1 0 0 ") + bad + "\n}";
        IfsReadError e = err(text);
        EXPECT_EQ(e.line, 2) << bad;
        EXPECT_EQ(e.column, 14) << bad;
    }
    auto ok = read_ifs("a { +1 -0 .5 5. 1e-3 2E+2 1 }");
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_DOUBLE_EQ(ok->entries[0].maps[0].d(), 5.0);
    EXPECT_DOUBLE_EQ(ok->entries[0].maps[0].f(), 200.0);
}

TEST(IfsReadErrors, ColumnsCountCharactersNotBytes) {
    IfsReadError e = err("é {\n 1 0 0 1 0 0 1 }\nü { ✓ }");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.column, 5);
    EXPECT_EQ(e.entry, "ü");
}

TEST(IfsEntries, FindIsCaseInsensitiveAndListsNames) {
    auto f = read_ifs("Fern { 1 0 0 1 0 0 1 }\nTree { 1 0 0 1 0 0 1 }");
    ASSERT_TRUE(f.ok());
    auto e = find_entry(f.value(), "fern");
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(e->name, "Fern");
    auto missing = find_entry(f.value(), "maple");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().find("Fern, Tree"), std::string::npos) << missing.error();
}

TEST(IfsEntries, DuplicateNamesWarn) {
    auto f = read_ifs("a { 1 0 0 1 0 0 1 }\nA { 0.5 0 0 1 0 0 1 }");
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f->entries.size(), 2u);
    ASSERT_EQ(f->entries[1].warnings.size(), 1u);
    EXPECT_EQ(f->entries[1].warnings[0].code, WarnCode::DuplicateEntry);
    EXPECT_TRUE(f->entries[0].warnings.empty());
    EXPECT_DOUBLE_EQ(find_entry(f.value(), "a")->maps[0].a(), 1.0);
}

TEST(IfsFileIo, MissingFile) {
    auto f = read_ifs_file("/nonexistent/x.ifs");
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.error().find("cannot open /nonexistent/x.ifs"), std::string::npos);
}

// ---- writer ----------------------------------------------------------------------------------------------------
TEST(IfsWrite, NumbersShortestRoundTrip) {
    EXPECT_EQ(format_ifs_number(0.5), "0.5");
    EXPECT_EQ(format_ifs_number(-0.25), "-0.25");
    EXPECT_EQ(format_ifs_number(1), "1");
    EXPECT_EQ(format_ifs_number(-0.0), "0");
    EXPECT_EQ(format_ifs_number(1.0 / 3), "0.3333333333333333");
    for (double v : {1.0 / 3, 2.0 / 3, 0.1, 1e-300, 12345.678901234567, -7.0e22})
        EXPECT_EQ(std::strtod(format_ifs_number(v).c_str(), nullptr), v) << v;
}

TEST(IfsWrite, RoundTripLibrary) {
    round_trip_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic.ifs");
    round_trip_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/classic3d.ifs");
}

TEST(IfsWrite, ExactValuesAndModes) {
    Ifs f;
    f.name = "thirds and spaces";
    f.maps = {IfsMap::from_2d(1.0 / 3, 0, 0, 1.0 / 3, 2.0 / 3, 0, 1), IfsMap::from_2d(1.0 / 3, 0, 0, 1.0 / 3, 0, 0, 3)};
    const std::string text = write_ifs_entry(f);
    EXPECT_EQ(text.rfind("thirds_and_spaces {", 0), 0u) << text;
    auto back = read_ifs(text);
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back->entries[0].maps[0].a(), 1.0 / 3);
    EXPECT_EQ(back->entries[0].maps[0].e(), 2.0 / 3);
    // Equal mode writes the effective probabilities and says so in a comment
    f.mode = ProbMode::Equal;
    const std::string eq = write_ifs_entry(f);
    EXPECT_NE(eq.find("; probabilities: equal mode"), std::string::npos) << eq;
    auto b2 = read_ifs(eq);
    ASSERT_TRUE(b2.ok());
    EXPECT_EQ(b2->entries[0].maps[0].p, 0.5);
    EXPECT_EQ(b2->entries[0].maps[1].p, 0.5);
    // 3D entries carry the marker
    Ifs t;
    t.name = "cube";
    t.dim = 3;
    t.maps = {IfsMap::from_3d({.5, 0, 0, 0, .5, 0, 0, 0, .5, 1, 2, 3}, 1)};
    const std::string t3 = write_ifs_entry(t);
    EXPECT_EQ(t3.rfind("cube(3D) {", 0), 0u) << t3;
    auto b3 = read_ifs(t3);
    ASSERT_TRUE(b3.ok());
    expect_same(t, b3->entries[0]);
}

// ---- limits (ifs_limits.hpp) ---------------------------------------------------------------------------------
namespace {
// n entries, one per line, each a small valid map; names of `name_len` characters (upper case, so that
// every comparison of the old reader lower-cased both), the last 8 the entry's number modulo `distinct`.
std::string many_entries(size_t n, size_t name_len, size_t distinct) {
    std::string out;
    char num[16];
    for (size_t i = 0; i < n; ++i) {
        std::snprintf(num, sizeof num, "%08zu", i % distinct);
        out += std::string(name_len - 8, 'N') + num + "{.5 0 0 .5 0 0 1}\n";
    }
    return out;
}
}  // namespace

TEST(IfsReadLimits, EntriesUpToTheLimitParseWithDuplicatesFoundByHash) {
    // the limit's worth of entries with 300-character names, half of them repeats: the reader used to
    // compare every name, lower-casing both, with every earlier one (5e7 comparisons here, 215 s for
    // 32,000 entries in the page); with the hash set it is one pass
    const std::string text = many_entries(kMaxIfsEntries, 300, kMaxIfsEntries / 2);
    ASSERT_LE(text.size(), kMaxIfsFileBytes);
    IfsReadOutcome o = read_ifs_detailed(text);
    ASSERT_TRUE(o.ok) << o.error.message();
    ASSERT_EQ(o.file.entries.size(), kMaxIfsEntries);
    size_t dups = 0;
    for (const auto& w : o.file.warnings) dups += w.code == WarnCode::DuplicateEntry;
    EXPECT_EQ(dups, kMaxIfsEntries / 2);
    EXPECT_TRUE(o.file.entries[kMaxIfsEntries / 2 - 1].warnings.empty());
    ASSERT_EQ(o.file.entries[kMaxIfsEntries / 2].warnings.size(), 1u);
    EXPECT_NE(o.file.entries[kMaxIfsEntries / 2].warnings[0].message.find("line 5001"), std::string::npos);
}

TEST(IfsReadLimits, ThirtyTwoThousandEntriesStopAtTheEntryLimitWithItsLine) {
    const std::string text = many_entries(32000, 8, 32000);   // 32,000 distinct entries
    ASSERT_LT(text.size(), kMaxIfsFileBytes);
    IfsReadOutcome o = read_ifs_detailed(text);
    ASSERT_FALSE(o.ok);
    EXPECT_EQ(o.error.code, Errc::Budget);
    EXPECT_EQ(o.error.line, int(kMaxIfsEntries) + 1);
    EXPECT_EQ(o.error.column, 1);
    EXPECT_EQ(o.error.message(), "line 10001, column 1: expected at most 10000 entries in one file (the lab's limit), "
                                 "found entry 10001");
    auto r = read_ifs(text);
    EXPECT_EQ(r.code(), Errc::Budget);
    EXPECT_EQ(r.column(), 1);
}

TEST(IfsReadLimits, MapsPerEntryUpToTheLimit) {
    std::string rows;
    for (size_t i = 0; i < kMaxIfsMaps; ++i) rows += " .5 0 0 .5 " + std::to_string(i) + " 0 1\n";
    auto ok = read_ifs("big {\n" + rows + "}\n");
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_EQ(ok->entries[0].maps.size(), kMaxIfsMaps);
    IfsReadOutcome o = read_ifs_detailed("big {\n" + rows + " .5 0 0 .5 9 0 1\n}\n");
    ASSERT_FALSE(o.ok);
    EXPECT_EQ(o.error.code, Errc::Budget);
    EXPECT_EQ(o.error.line, int(kMaxIfsMaps) + 2);        // the 256th map's line
    EXPECT_EQ(o.error.column, 2);
    EXPECT_EQ(o.error.entry, "big");
    EXPECT_NE(o.error.message().find("at most 255 maps in one entry (the lab's limit), found the start of map 256"),
              std::string::npos) << o.error.message();
    // 10,000 maps (the page's 16 s) stop at the same place: the reader never holds more
    std::string many;
    for (int i = 0; i < 10000; ++i) many += ".5 0 0 .5 0 0 1\n";
    EXPECT_EQ(read_ifs_detailed("m{\n" + many + "}").error.line, int(kMaxIfsMaps) + 2);
    std::string rows3;   // 3D rows count maps, not numbers
    for (size_t i = 0; i <= kMaxIfsMaps; ++i) rows3 += ".5 0 0 0 .5 0 0 0 .5 0 0 0 1\n";
    IfsReadOutcome o3 = read_ifs_detailed("c(3D){\n" + rows3 + "}");
    ASSERT_FALSE(o3.ok);
    EXPECT_EQ(o3.error.line, int(kMaxIfsMaps) + 2);
}

TEST(IfsReadLimits, TextBeyondTheByteLimitNamesTheLineWhereItIsPassed) {
    std::string text = "a {.5 0 0 .5 0 0 1}\n";
    const std::string comment = "; " + std::string(97, 'x') + "\n";   // 100-byte lines
    while (text.size() + comment.size() <= kMaxIfsFileBytes) text += comment;
    text.resize(kMaxIfsFileBytes, ' ');
    ASSERT_TRUE(read_ifs(text).ok());                    // exactly at the limit: read
    const int lines = 1 + int((kMaxIfsFileBytes - 20) / 100);
    text += "x";
    IfsReadOutcome o = read_ifs_detailed(text);
    ASSERT_FALSE(o.ok);
    EXPECT_EQ(o.error.code, Errc::Budget);
    EXPECT_EQ(o.error.line, lines + 1);
    EXPECT_NE(o.error.message().find("expected an .ifs text of at most 4194304 bytes (4 MiB, the lab's limit), found 4194305 bytes"),
              std::string::npos) << o.error.message();
}

TEST(IfsReadLimits, TheFileReaderReadsNoMoreThanTheLimit) {
    // an endless file: read_ifs_file used to read it whole (memory without end)
    auto z = read_ifs_file("/dev/zero");
    ASSERT_FALSE(z.ok());
    EXPECT_EQ(z.code(), Errc::Budget);
    EXPECT_NE(z.error().find("/dev/zero: line 1, column 4194305: expected an .ifs text of at most 4194304 bytes"),
              std::string::npos) << z.error();
    EXPECT_NE(z.error().find("found a longer file"), std::string::npos) << z.error();
    const std::string path = "/tmp/tl_ifs_limit_" + std::to_string(::getpid()) + ".ifs";
    {
        std::ofstream f(path, std::ios::binary);
        f << "a {.5 0 0 .5 0 0 1}\n" << std::string(kMaxIfsFileBytes, '\n');
    }
    auto big = read_ifs_file(path);
    EXPECT_EQ(big.code(), Errc::Budget);
    std::remove(path.c_str());
}
}  // namespace t_ifs_file_test
