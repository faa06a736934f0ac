// numbers.hpp — the core's shared constants: π and the machine epsilon of a double.
#pragma once
#include <limits>

namespace tl {
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kEps = std::numeric_limits<double>::epsilon();   // 2^-52, the spacing of doubles at 1
}  // namespace tl
