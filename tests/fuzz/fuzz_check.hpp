// fuzz_check.hpp — the checks every fuzz target shares. A failed check aborts, so libFuzzer keeps the
// input that broke the property (and ctest's fuzz.<name> fails).
#pragma once

#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

namespace fuzzcheck {

// abort unless the property holds
inline void check(bool ok) {
    if (!ok) std::abort();
}

// every number in j is finite (a json holding NaN/Inf dumps it as null, so look at the values themselves)
inline void check_finite(const nlohmann::json& j) {
    if (j.is_number_float()) check(std::isfinite(j.get<double>()));
    else if (j.is_structured())
        for (const auto& kid : j) check_finite(kid);
}

}  // namespace fuzzcheck
