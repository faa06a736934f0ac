// ifs_limits.hpp — the lab's limits on IFS input and IFS work, in one place. The reader (ifs_file),
// validation (ifs), the chaos game (chaos) and the page (through ifs_limits_json() in ifs_json, the
// "limits" field of every parsed file) use these numbers, so the CLI and the page refuse the same things
// with the same figures. README "hostile inputs" lists them.
//
// Why these values: a course's IFS have 2..20 maps and a library file tens of entries (iterated-dynamics'
// id.ifs: 20). Each limit is far above that and keeps the work of one input bounded and linear.
//
//   limit                    value      what happens at it
//   kMaxIfsFileBytes         4 MiB      reading a larger .ifs text fails (Errc::Budget) at the line where the
//                                       limit is passed; read_ifs_file reads at most this much + 1 byte. The
//                                       page refuses larger files before reading them (same number).
//   kMaxIfsEntries           10,000     the 10,001st entry of a file fails (Errc::Budget, its line). 500x
//                                       id.ifs; a file at the limit parses in milliseconds (duplicate names
//                                       are found with a hash set).
//   kMaxIfsMaps              255        a 256th map in an entry fails (Errc::Budget, its line); validate()
//                                       and ifs_from_rows() refuse more (the page's rows). Fractint allowed 32
//                                       (later 64); the engine records each point's map in one byte.
//   kMaxIfsTranslation       1e12       validate() refuses a larger |e|, |f| (3D |j|, |k|, |l|) (Errc::Range):
//                                       the chaos game runs in single precision (to 3.4e38) and its escape
//                                       radius is 1e5 times the largest translation.
//   kGrowthTolerance         1e-6       validate() refuses an IFS whose maps stretch on average: growth rate
//                                       λ (mean log stretch per chaos-game step) > this (Errc::Degenerate).
//   kGrowthSteps             20,000     seeded steps of the λ estimate (only when Σ p log r >= 0 and some map
//                                       is not a similarity; otherwise λ needs no steps).
//   kRestartWorkPerPoint     16         burn-in steps the chaos game may spend on restarting runaway walkers,
//   kRestartWorkFloor        1,000,000  per call: 16 per requested point + 1e6. Beyond it the engine restarts
//                                       at the start point without burn-in (the start point lies on the
//                                       attractor); the one-walker reference (chaos_points) fails (Errc::Budget).
//   kMaxTriesPerPoint        16         ChaosEngine::points(): restarts for one point before the start point
//                                       itself is returned (counted in fallbacks()).
//   kMaxMeshCoordinate       1e30       build_cube_mesh() leaves out a level piece reaching beyond it (its
//                                       vertices are floats, to 3.4e38): no inf vertex reaches WebGL.
#pragma once
#include <cstddef>
#include <cstdint>

namespace tl {

// ---- reading ----------------------------------------------------------------------------------------
constexpr size_t kMaxIfsFileBytes = size_t(4) * 1024 * 1024;  // bytes of one .ifs text (the page's 4 MB)
constexpr size_t kMaxIfsEntries = 10000;                      // entries in one file
constexpr size_t kMaxIfsMaps = 255;                           // maps in one entry / IFS

// ---- validation ---------------------------------------------------------------------------------------
constexpr double kMaxIfsTranslation = 1e12;                   // |translation| of any map
constexpr double kGrowthTolerance = 1e-6;                     // growth rate per step above this: refused
constexpr int kGrowthSteps = 20000;                           // steps of the growth-rate estimate

// ---- chaos-game work -------------------------------------------------------------------------------------
constexpr uint64_t kRestartWorkPerPoint = 16;                 // restart burn-in steps per requested point
constexpr uint64_t kRestartWorkFloor = 1000000;               // ... plus this many per call
constexpr int kMaxTriesPerPoint = 16;                         // ChaosEngine::points(): restarts for one point

// ---- 3D mesh ------------------------------------------------------------------------------------------------
constexpr double kMaxMeshCoordinate = 1e30;                   // |vertex coordinate| of a cube-mesh piece

}  // namespace tl
