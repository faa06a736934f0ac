// ifs_test_util.hpp — helpers shared by the .ifs reader/writer tests (tests/core/ifs_file_test.cpp and
// tests/shared_data/real_ifs_files_test.cpp, which finds this header through its include path).
//
//   slurp(path)             the whole file as a string ("" when it cannot be read)
//   expect_same(a, b)       two IFS entries have the same name, dimension and maps (exact values)
//   library_entry(file, name)  an entry of the shipped library worksheets/ifs/<file> (fails the test when absent)
//   round_trip_file(path)   read a file, write it, read it back: the same entries, and writing is a fixed point
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "ifs.hpp"
#include "ifs_file.hpp"

namespace tl::test {

inline Ifs library_entry(const std::string& file, const std::string& name) {
    auto f = read_ifs_file(std::string(TL_SOURCE_DIR) + "/worksheets/ifs/" + file);
    EXPECT_TRUE(f.ok()) << f.error();
    auto e = find_entry(f.value(), name);
    EXPECT_TRUE(e.ok()) << e.error();
    return e.ok() ? e.value() : Ifs{};
}

inline std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

inline void expect_same(const Ifs& a, const Ifs& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.dim, b.dim);
    ASSERT_EQ(a.maps.size(), b.maps.size());
    for (size_t i = 0; i < a.maps.size(); ++i) {
        EXPECT_EQ(a.maps[i].m, b.maps[i].m) << a.name << " map " << i;
        EXPECT_EQ(a.maps[i].t, b.maps[i].t) << a.name << " map " << i;
        EXPECT_EQ(a.maps[i].p, b.maps[i].p) << a.name << " map " << i;
    }
}

inline void round_trip_file(const std::string& path) {
    auto f = read_ifs_file(path);
    ASSERT_TRUE(f.ok()) << f.error();
    ASSERT_FALSE(f->entries.empty());
    const std::string text = write_ifs(f->entries, "round trip of " + path);
    auto g = read_ifs(text);
    ASSERT_TRUE(g.ok()) << g.error() << "\n" << text;
    ASSERT_EQ(f->entries.size(), g->entries.size());
    for (size_t i = 0; i < f->entries.size(); ++i) expect_same(f->entries[i], g->entries[i]);
    EXPECT_EQ(write_ifs(g->entries, "round trip of " + path), text);  // writing is a fixed point
}

}  // namespace tl::test
