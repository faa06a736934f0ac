// solve_fuzz.cpp — libFuzzer target for the point-pair readers of `solve`: the tool's "x,y->u,v" pairs
// (parse_point_pair, solve.hpp) and
// the page's JSON pairs [[x, y, u, v], …] (api2d::solve, report2d.hpp), then solve_pairs. Input: text
// starting with '[' is the page's JSON; any other text is one pair per line, as the tool's arguments.
// Never a crash, hang or sanitizer report; what holds:
//   - a pair that does not read has a message naming the pair ("pair N …");
//   - pairs that read are finite, and 3 or 4 of them solve to a finite matrix or an error with a message;
//   - the page's route says the same as the tool's for the same numbers: the JSON of the pairs (doubles
//     print so they read back bit-exactly) gives an error exactly when solve_pairs does, else the same
//     matrix; every number in a report is finite.
// Built with /usr/bin/clang++ -fsanitize=fuzzer,address,undefined by tests/fuzz/CMakeLists.txt.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solve.hpp"
#include "report2d.hpp"
#include "fuzz_check.hpp"

namespace {

using fuzzcheck::check;
using fuzzcheck::check_finite;



// the page's answer for pairs: the report (matrix rows) or an error
nlohmann::json page_solve(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(tl::api2d::solve(text), nullptr, false);
    check(!j.is_discarded() && j.is_object());
    if (j.contains("error")) check(j["error"].is_string() && !j["error"].get<std::string>().empty());
    else check(j.contains("matrix"));
    check_finite(j);
    return j;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 1 << 16) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    if (!text.empty() && text[0] == '[') {
        page_solve(text);
        return 0;
    }
    std::vector<tl::PointPair> pairs;
    size_t start = 0;
    for (int index = 1; start <= text.size() && index <= 6; ++index) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        auto pr = tl::parse_point_pair(line, index);
        if (pr) {
            const tl::PointPair& p = pr.value();
            check(std::isfinite(p.from.x) && std::isfinite(p.from.y) && std::isfinite(p.to.x) && std::isfinite(p.to.y));
            pairs.push_back(p);
        } else {
            check(pr.error().rfind("pair " + std::to_string(index), 0) == 0);
            return 0;
        }
        start = end + 1;
    }
    auto r = tl::solve_pairs(pairs);
    if (r) check(tl::all_finite(r.value()));
    else check(!r.error().empty());
    if (pairs.size() != 3 && pairs.size() != 4) {
        check(!r);
        return 0;
    }
    nlohmann::json js = nlohmann::json::array();
    for (const auto& p : pairs) js.push_back({p.from.x, p.from.y, p.to.x, p.to.y});
    nlohmann::json page = page_solve(js.dump());
    check(page.contains("error") == !r.ok());
    if (r) check(page["matrix"] == tl::matrix_rows_json(r.value()));
    return 0;
}
