// cells_fuzz.cpp — libFuzzer target for the number cells a student types (eval_number, and the worksheet
// engine's read_cells of a 3x3 answer grid, worksheet/compare.hpp). The input is either JSON (given to
// read_cells as the "cells" value, whatever its shape) or text whose '|'-separated parts are the cells
// (fewer or more than 9 included). Never a crash or sanitizer report; and what is read holds:
//   - ok exactly when there are no errors, every error names a cell (row, col in 0..2) and says something;
//   - every value read is finite (a cell that is not finite is an error), equal to eval_number of its
//     text (so the grid reads the same numbers as a single cell);
//   - format_number of a value reads back to the same bits.
// Built with /usr/bin/clang++ -fsanitize=fuzzer,address,undefined by tests/fuzz/CMakeLists.txt.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "expr.hpp"
#include "worksheet/compare.hpp"
#include "fuzz_check.hpp"

namespace {

using fuzzcheck::check;


void check_read(const tl::ws::ReadCells& r) {
    check(r.ok == r.errors.empty());
    for (const auto& e : r.errors) {
        check(e.row >= 0 && e.row < 3 && e.col >= 0 && e.col < 3);
        check(!e.message.empty());
    }
    if (r.ok) check(tl::all_finite(r.m));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 1 << 17) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);

    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_discarded()) check_read(tl::ws::read_cells(j));

    // text cells split at '|', filled into a 3x3 grid row by row (missing cells stay "0")
    std::vector<std::string> parts(1);
    for (char ch : text) {
        if (ch == '|') parts.emplace_back();
        else parts.back() += ch;
    }
    nlohmann::json grid = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (int c = 0; c < 3; ++c) {
            const size_t k = static_cast<size_t>(r * 3 + c);
            row.push_back(k < parts.size() ? parts[k] : std::string("0"));
        }
        grid.push_back(row);
    }
    const tl::ws::ReadCells r = tl::ws::read_cells(grid);
    check_read(r);
    for (int row = 0; row < 3; ++row)
        for (int c = 0; c < 3; ++c) {
            const size_t k = static_cast<size_t>(row * 3 + c);
            if (k >= parts.size()) continue;
            bool cell_failed = false;
            for (const auto& e : r.errors) cell_failed = cell_failed || (e.row == row && e.col == c);
            if (cell_failed) continue;
            const double v = tl::at(r.m, row, c);
            check(std::isfinite(v));
            auto one = tl::eval_number(parts[k]);   // read_cells trims the text first: compare untrimmed only when it reads
            if (one) check(one.value() == v);
            auto back = tl::eval_number(tl::format_number(v));
            check(back.ok() && back.value() == v);
        }
    return 0;
}
