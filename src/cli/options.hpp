// options.hpp — numeric options of the tool, checked when the command line is parsed: a whole number or a
// finite real number in a stated range. A bad value is a usage error (exit 2) whose message names the option
// and the allowed range, e.g. "--points: must be a whole number from 1 to 2000000000, not -1". Integers never
// wrap ("-1" is not 2^64-1), "1e6" is a whole number, non-finite values (nan, inf) are refused and never echoed.
#pragma once
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

#include "display.hpp"

namespace tl::cli {

namespace detail {

inline std::string option_name(const std::string& flags) {   // "--colour,--color" -> "--colour"
    return flags.substr(0, flags.find(','));
}
// The value as it was typed, for messages: only when it is a finite number's spelling (never "nan", "inf").
inline std::string typed(const std::string& s, long double v) {
    if (!std::isfinite(v)) return "";
    return ", not " + (s.size() <= 40 ? s : s.substr(0, 40) + "...");
}
inline std::string range_text(long double lo, long double hi) {
    return display_number(double(lo)) + " to " + display_number(double(hi));
}
// Parses a real number's full text; false when it is not one (NaN when it spells nan/inf: callers say "finite").
inline bool parse_real(const std::string& s, long double& v) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtold(s.c_str(), &end);
    return end != s.c_str() && *end == '\0';
}

}  // namespace detail

// A whole-number option in lo..hi (both included). Accepts digits with an optional sign, or an exact whole
// number in exponent form (1e6). The range is added to the help text.
template <class T>
CLI::Option* add_whole(CLI::App* app, const std::string& flags, T& target, T lo, T hi, const std::string& help) {
    static_assert(std::is_integral<T>::value, "add_whole: integral targets");
    const std::string name = detail::option_name(flags);
    const std::string range = "from " + std::to_string(lo) + " to " + std::to_string(hi);
    auto fn = [&target, name, lo, hi, range](const std::string& s) {
        long double v = 0;
        const bool digits = !s.empty() && s.find_first_not_of("0123456789", s[0] == '-' || s[0] == '+' ? 1 : 0) ==
                                              std::string::npos && s.size() > (s[0] == '-' || s[0] == '+' ? 1u : 0u);
        if (digits) {
            errno = 0;
            const bool neg = s[0] == '-';
            const unsigned long long mag = std::strtoull(s.c_str() + (neg || s[0] == '+' ? 1 : 0), nullptr, 10);
            if (errno == ERANGE)
                throw CLI::ValidationError(name, "must be a whole number " + range + ", not " +
                                                     (s.size() <= 40 ? s : s.substr(0, 40) + "..."));
            v = neg ? -static_cast<long double>(mag) : static_cast<long double>(mag);
        } else if (!detail::parse_real(s, v) || !std::isfinite(v) || v != std::floor(v)) {
            const bool finite = detail::parse_real(s, v) && std::isfinite(v);
            throw CLI::ValidationError(name, "must be a whole number " + range +
                                                 (finite ? detail::typed(s, v) : std::string()));
        }
        if (v < static_cast<long double>(lo) || v > static_cast<long double>(hi))
            throw CLI::ValidationError(name, "must be a whole number " + range + detail::typed(s, v));
        target = static_cast<T>(v);
    };
    CLI::Option* o = app->add_option_function<std::string>(flags, fn, help + " [" + std::to_string(lo) + ".." +
                                                                          std::to_string(hi) + "]");
    o->type_name("INT");
    return o;
}

// A finite real-number option in lo..hi; lo_open: lo itself is excluded ("greater than lo").
inline CLI::Option* add_real(CLI::App* app, const std::string& flags, double& target, double lo, double hi,
                             bool lo_open, const std::string& help) {
    const std::string name = detail::option_name(flags);
    const std::string range = lo_open ? "greater than " + display_number(lo) + " and at most " + display_number(hi)
                                      : "from " + detail::range_text(lo, hi);
    auto fn = [&target, name, lo, hi, lo_open, range](const std::string& s) {
        long double v = 0;
        if (!detail::parse_real(s, v) || !std::isfinite(v))
            throw CLI::ValidationError(name, "must be a finite number " + range);
        if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi))
            throw CLI::ValidationError(name, "must be a finite number " + range + detail::typed(s, v));
        target = static_cast<double>(v);
    };
    CLI::Option* o = app->add_option_function<std::string>(
        flags, fn, help + " [" + (lo_open ? "> " + display_number(lo) + ", <= " + display_number(hi) : detail::range_text(lo, hi)) + "]");
    o->type_name("NUM");
    return o;
}

}  // namespace tl::cli
