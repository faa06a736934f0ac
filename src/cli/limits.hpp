// limits.hpp — every limit of the native tool, in one place (README: hostile inputs). A value beyond a limit
// is refused with a message naming the option (exit 2) before any work or allocation starts.
#pragma once
#include <cstddef>
#include <cstdint>

#include "ifs_limits.hpp"

namespace tl::cli {

// Input files (.ifs for render/ifs-info/points, worksheets and index.json for validate): a regular file of at
// most this many bytes. Devices (/dev/zero), pipes and folders are refused before anything is read, and no
// more than this many bytes are ever read (a file that grows while it is read is refused too).
constexpr std::uintmax_t kMaxInputBytes = 16u << 20;   // 16 MiB: worksheets and index.json
// .ifs files: the core reader's own limit (ifs_limits.hpp), the same number the page refuses above.
constexpr std::uintmax_t kMaxIfsInputBytes = tl::kMaxIfsFileBytes;   // 4 MiB (the shipped library is 30 KiB)

// render: the image is --size x --size pixels; the histogram, tone map and PNG need about 27 bytes per
// pixel (measured: --size 16384 took 7.3 GB), so 4096 x 4096 = 16.8 Mpx needs about 0.5 GB, which fits a
// student laptop as well as CI (24 GiB, shared by 2 cores).
constexpr int kMaxRenderSize = 4096;
constexpr std::uint64_t kMaxRenderPixels = std::uint64_t(kMaxRenderSize) * kMaxRenderSize;
// render (chaos game) --points: at most this many points (the default at --size 4096 is 40 per pixel, 6.7e8).
// Measured on the 2-core machine under load from other builds: 2e9 points at 4096 x 4096 took 382 s.
constexpr std::uint64_t kMaxRenderPoints = 1000000000ull;
// render --adaptive --max-pieces: the piece cap (default 2e6) may be raised to at most this. Measured under
// the same load: reaching 5e6 pieces took 15 s (2e7: 41 s; 1e9 ran for minutes), in 25 MB.
constexpr std::uint64_t kMaxAdaptivePieces = 5000000ull;
// render --deterministic K: level K of the deterministic algorithm (its pieces are capped by the core too).
constexpr int kMaxDeterministicLevel = 64;
// render/points --walkers, bench --walkers: independent chaos-game walkers (the engine's range, chaos.hpp).
constexpr int kMaxWalkers = 64;
// render/points --burn-in: unplotted iterations per walker (the engine's range, chaos.hpp).
constexpr int kMaxBurnIn = 10000;
// render --piece-size: pixels (greater than 0).
constexpr double kMaxPieceSize = kMaxRenderSize;
// render --yaw / --pitch (3D view), degrees.
constexpr double kMaxYaw = 360, kMaxPitch = 90;
// render --gamma and --brightness: finite and in these ranges.
constexpr double kMinGamma = 0.1, kMaxGamma = 10;
constexpr double kMaxBrightness = 100;   // > 0
// bench: --points per run and --reps; --points x --reps at most kMaxBenchWork (each repetition runs both
// loops, so a bench does at most 2 x 2e9 points: about a minute).
constexpr std::uint64_t kMinBenchPoints = 100000ull, kMaxBenchPoints = 2000000000ull;
constexpr int kMaxBenchReps = 50;
constexpr std::uint64_t kMaxBenchWork = 2000000000ull;
// points: --n without --histogram (points printed as JSON) and with it.
constexpr std::uint64_t kMaxPrintedPoints = 10000000ull;
constexpr std::uint64_t kMaxHistogramPoints = 200000000ull;
constexpr int kMinHistogramSize = 16, kMaxHistogramSize = 4096;

}  // namespace tl::cli
