// chaos.hpp — the chaos game: seeded RNG, walkers, burn-in, density histograms (per pixel and per
// map), auto-framing, coverage masks and IoU.
//
// Section index
//   1. Pcg32 — the RNG (same numbers natively and in wasm: 64-bit integer ops only)
//   2. AliasTable — O(1) map choice from one 32-bit random number
//   3. Histogram — counts per pixel (+ optional per-map planes), mergeable across engines/Workers
//   4. ChaosEngine — the fast single-thread engine: "run N more points into this histogram"
//   5. Reference loops — the one-walker baseline (benchmark) and the parity reference points
//   6. Auto-framing (attractor bounds, views) and 3D projections
//   7. Coverage masks and IoU (worksheet checker, chaos-vs-deterministic tests)
//
// Determinism: everything is a function of (IFS, seed, options). + - * / give the same bits natively
// and in wasm (no FMA: -ffp-contract=off), so the same seed gives the same points on both.
// Parallelism (Web Workers / threads) = several engines with different seeds (e.g. seed + k), each
// into its own Histogram of the same size and view, then merge(). Single-threaded core.
// Pixel convention: column 0 is xmin, row 0 is the TOP (ymax); pixel (col,row) covers
// x in [xmin + col·w, xmin + (col+1)·w), w = (xmax-xmin)/width, likewise y from the top.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ifs.hpp"
#include "result.hpp"

namespace tl {

// ---- 1. RNG --------------------------------------------------------------------------------------
// PCG32 (O'Neill, XSH-RR 64/32): 64-bit LCG state, 32-bit output.
class Pcg32 {
public:
    explicit Pcg32(uint64_t seed = 1, uint64_t stream = 0);  // same (seed, stream) -> same sequence
    uint32_t next_u32();                                     // uniform in [0, 2^32)
    double next_double();                                    // uniform in [0, 1), 32 random bits
    float next_float();                                      // uniform in [0, 1), 24 random bits
    uint64_t state = 0, inc = 1;                             // public for SIMD-free interleaving
};

// ---- 2. Alias table (Vose) ---------------------------------------------------------------------
struct AliasTable {
    std::vector<uint32_t> threshold;                         // per column: keep column if low bits < threshold
    std::vector<uint32_t> alias;                             // per column: the other map
    static AliasTable build(const std::vector<double>& probabilities);  // probabilities sum to 1 (> 0)
    // Map index from one random u32: column = (r·N) >> 32, low 32 bits of r·N compared to threshold.
    uint32_t pick(uint32_t r) const {
        const uint64_t x = uint64_t(r) * uint64_t(threshold.size());
        const uint32_t col = uint32_t(x >> 32);
        const uint32_t keep = 0u - uint32_t(uint32_t(x) < threshold[col]);   // branchless select
        return (col & keep) | (alias[col] & ~keep);
    }
};

// ---- 3. Histogram ------------------------------------------------------------------------------
struct Histogram {
    int width = 0, height = 0;                               // pixels
    Bounds2 view;                                            // window in attractor coordinates (y up)
    int planes = 0;                                          // per-map planes (0 = density only)
    std::vector<uint32_t> counts;                            // width·height hits, row 0 = top
    std::vector<uint32_t> map_counts;                        // planes·width·height: plane k = hits by map k
    uint64_t plotted = 0;                                    // points that landed inside the view
    uint64_t outside = 0;                                    // points computed outside the view
    uint64_t runaway = 0;                                    // walkers that escaped (counted, dropped, restarted)

    // A cleared histogram. planes > 0 records, per pixel, which map produced each hit (for colour
    // by map); maps with index >= planes are folded into the last plane.
    static Histogram make(int width, int height, const Bounds2& view, int planes = 0);
    void clear();                                            // zero counts and statistics, keep size/view
    uint32_t max_count() const;                              // largest pixel count (0 when empty)
    size_t covered() const;                                  // pixels with count > 0
    bool same_layout(const Histogram& o) const;              // width, height, view and planes equal
    uint64_t points() const { return plotted + outside; }    // all points computed (runaways excluded)
};
// Adds src into dst (counts saturate at 2^32-1). Error when the layouts differ (message says which field).
Result<bool> merge(Histogram& dst, const Histogram& src);

// ---- 4. ChaosEngine --------------------------------------------------------------------------------
struct ChaosOptions {
    uint64_t seed = 1;                                       // walker k uses Pcg32(seed, k)
    int walkers = 8;                                         // independent walkers, interleaved (1..64)
    int burn_in = 20;                                        // iterations per walker before plotting (0..10000)
    double escape_radius = 0;                                // |x|+|y|(+|z|) beyond this = runaway; 0 = auto
    glm::dmat4 projection{1.0};                              // 3D only: histogram (x, y) = (P·p).xy
};

// The lab's engine: float math in the hot loop, alias-table map choice, one PCG32 per walker,
// interleaved walkers, 32-bit counts; for 2D IFS with at most 8 maps, 8 walkers at a time in SIMD
// lanes with a xoshiro128+ stream each (the same bits natively and in wasm). Cheap to create
// (rebuild it on every edit).
class ChaosEngine {
public:
    // Validates the IFS (errors from validate()) and precomputes the float tables.
    static Result<ChaosEngine> create(const Ifs& ifs, const ChaosOptions& options = {});
    // Plots n more points (over all walkers) into h; continues the walkers where they stopped, so
    // repeated calls = progressive rendering. Per-map planes are filled when h.planes > 0.
    // A walker that runs away (or becomes NaN) is restarted with burn-in while the call's restart budget
    // lasts (kRestartWorkPerPoint·n + kRestartWorkFloor burn-in steps, ifs_limits.hpp), then at the start
    // point without burn-in: the work of one call is at most n steps + that budget, whatever the IFS.
    void run(Histogram& h, uint64_t n);
    // The next n points (continuing the walkers, round-robin), xy (dim 2) or xyz (dim 3), floats;
    // map_out (optional, n entries) receives the map that produced each point. A point that runs away is
    // tried again after a restart, at most kMaxTriesPerPoint times; then the start point (a fixed point on
    // the attractor) is returned instead and counted in fallbacks(). Never a hang: at most
    // n·kMaxTriesPerPoint steps + the restart budget.
    void points(float* out, size_t n, uint8_t* map_out = nullptr);
    std::vector<float> sample(size_t n);                     // points() as a vector (dim·n floats)
    void set_projection(const glm::dmat4& p);                // 3D: change the view without rebuilding
    void reseed(uint64_t seed);                              // restart every walker (with burn-in)
    int dim() const { return dim_; }
    int map_count() const { return int(maps_.size() / 12); }
    uint64_t iterations() const { return iterations_; }      // points produced so far (all walkers)
    uint64_t runaways() const { return runaways_; }          // walker restarts since the last reseed
    uint64_t fallbacks() const { return fallbacks_; }        // points() that returned the start point instead
    // Work since the last reseed, in map applications: one per point, the retries of points() and the
    // burn-in steps of restarts (the first burn-in of each walker not included).
    uint64_t work() const { return iterations_ + retry_steps_ + burn_steps_; }
    const std::vector<double>& probabilities() const { return probs_; }
    const ChaosOptions& options() const { return opt_; }

private:
    ChaosEngine() = default;
    void restart(int walker);                                // start point + burn-in for one walker
    template <int D, bool PerMap, bool Small> void run_impl(Histogram& h, uint64_t n);
    // 2D, <= 8 maps: 8 walkers per step as two 4-lane vectors (SSE2 natively, wasm SIMD128 in the
    // browser), xoshiro128+ per lane for the map choice; `steps` steps of walkers [0, 8·groups).
    // Density counts go to `low` (16-bit, half the cache footprint; a wrap adds 65536 to h.counts)
    // when it is given, else straight to h.counts.
    template <bool PerMap> void run_simd2(Histogram& h, uint64_t steps, int groups, uint64_t& plotted,
                                          uint64_t& outside, uint64_t& runaway, uint16_t* low);
    uint32_t pick(uint32_t r) const;                         // map index from one random u32
    int dim_ = 2;
    ChaosOptions opt_;
    std::vector<float> maps_;                                // 12 floats per map: 3x3 row-major + t
    std::vector<double> probs_;
    AliasTable alias_;                                       // map choice for more than 8 maps
    uint64_t cum_[8] = {0};                                  // <= 8 maps: cumulative thresholds·2^32 (branchless)
    std::vector<Pcg32> rng_;                                 // per walker: scalar steps, restarts, points()
    std::vector<uint32_t> xs_;                               // per walker: xoshiro128+ state (4 words), SIMD lanes
    std::vector<uint16_t> low_;                              // 16-bit density accumulator (all zero between runs)
    std::vector<float> pos_;                                 // 3 floats per walker
    float escape_ = 1e6f;
    float proj_[8] = {1, 0, 0, 0, 0, 1, 0, 0};               // 2 rows of P (x, y) as 4 floats
    uint64_t iterations_ = 0;
    uint64_t runaways_ = 0, fallbacks_ = 0, retry_steps_ = 0, burn_steps_ = 0;
    uint64_t budget_ = 0;                                    // burn-in steps left for restarts in this call
    float start_[3] = {0, 0, 0};                             // start point (a fixed point on the attractor)
    uint8_t start_map_ = 0;                                  // the map whose fixed point it is
    size_t rr_ = 0;                                          // next walker for points()
};

// ---- 5. Reference loops ------------------------------------------------------------------------------
// The benchmark baseline: one walker, double math, linear search in the cumulative probability
// table, PCG32(seed, 0), same histogram. Returns the number of points plotted inside the view.
// Restarts of a runaway walker burn in again within the same budget as the engine's, then restart at
// the start point without burn-in.
Result<uint64_t> run_one_walker(const Ifs& ifs, Histogram& h, uint64_t n, uint64_t seed = 1, int burn_in = 20);
// Parity reference: the first n points (after burn_in unplotted iterations) of a one-walker game in
// double precision with PCG32(seed, 0) and the cumulative table; dim·n doubles. Identical natively and in wasm.
// A runaway point is dropped and the walker restarted (with burn-in); when the restarts' steps pass
// kRestartWorkPerPoint·n + kRestartWorkFloor the result is an error (Errc::Budget) rather than a hang.
// Errors: validate()'s (with its code: an IFS whose maps stretch on average is Errc::Degenerate).
Result<std::vector<double>> chaos_points(const Ifs& ifs, uint64_t seed, size_t n, int burn_in = 20);
// FNV-1a 64 over the bit patterns (a short fingerprint to compare natively vs wasm), as 16 hex digits.
std::string points_fingerprint(const std::vector<double>& pts);
std::string points_fingerprint(const std::vector<float>& pts);
std::string counts_fingerprint(const std::vector<uint32_t>& counts);   // the same FNV-1a over histogram counts

// ---- 6. Auto-framing ------------------------------------------------------------------------------------
// Attractor bounds from `points` chaos-game points (2D; 3D through `projection`). Min/max when every
// map contracts; with a non-contractive map the 0.5%..99.5% quantiles (runaways ignored). Errors:
// validate()'s (with its code), and Errc::Degenerate when more than a quarter of the points had to fall
// back to the start point (they keep running away) or the bounds are not finite.
Result<Bounds2> attractor_bounds(const Ifs& ifs, uint64_t points = 200000, uint64_t seed = 1,
                                 const glm::dmat4& projection = glm::dmat4(1.0));
Result<Bounds3> attractor_bounds3(const Ifs& ifs, uint64_t points = 200000, uint64_t seed = 1);  // 3D box
// A view of the given pixel aspect containing b with a margin (fraction of the size on each side).
Bounds2 frame_view(const Bounds2& b, int width, int height, double margin = 0.05);
// An orthographic view direction for 3D: rotate by yaw about y, then pitch about x (degrees).
glm::dmat4 oblique_projection(double yaw_deg = 30, double pitch_deg = 20);

// ---- 7. Coverage masks and IoU ------------------------------------------------------------------------
struct Mask {
    int width = 0, height = 0;
    Bounds2 view;
    std::vector<uint8_t> on;                                 // width·height, 1 = covered, row 0 = top
    size_t count() const;                                    // covered pixels
};
Mask mask_from_histogram(const Histogram& h, uint32_t min_count = 1);
// The attractor as a binary mask: chaos game with `points` points (0 = auto, 40 per pixel, at least
// 200,000) into width×height over view (dim 3: through projection). Errors from validate().
Result<Mask> coverage_mask(const Ifs& ifs, int width, int height, const Bounds2& view, uint64_t points = 0,
                           uint64_t seed = 1, const glm::dmat4& projection = glm::dmat4(1.0));
Mask dilate(const Mask& m, int radius);                      // square dilation (tolerance of ±radius pixels)
// |a ∩ b| / |a ∪ b|; 1 when both are empty; 0 when the sizes differ.
double iou(const Mask& a, const Mask& b);

}  // namespace tl
