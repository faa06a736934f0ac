// chaos.cpp — see chaos.hpp for the section index.
// The hot loop (ChaosEngine::run_impl) runs groups of 4 walkers interleaved: 4 independent PCG32
// streams and 4 independent float points per step, so the CPU overlaps their dependency chains.
// For 2D IFS with <= 8 maps, run_simd2 runs 8 walkers as two 4-lane vectors (GCC/Clang vector
// extensions: SSE2 natively, SIMD128 under emscripten -msimd128): xoshiro128+ lanes, branchless map
// choice and coefficient select, and only the histogram increments are scalar.
#include "chaos.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

namespace tl {

// ---- 1. RNG --------------------------------------------------------------------------------------------
namespace {
constexpr uint64_t kPcgMul = 6364136223846793005ULL;
inline uint32_t pcg_step(uint64_t& state, uint64_t inc) {
    const uint64_t old = state;
    state = old * kPcgMul + inc;
    const uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((0u - rot) & 31u));
}
}  // namespace

Pcg32::Pcg32(uint64_t seed, uint64_t stream) {
    state = 0;
    inc = (stream << 1u) | 1u;
    next_u32();
    state += seed;
    next_u32();
}
uint32_t Pcg32::next_u32() { return pcg_step(state, inc); }
double Pcg32::next_double() { return double(next_u32()) * (1.0 / 4294967296.0); }
float Pcg32::next_float() { return float(next_u32() >> 8) * (1.0f / 16777216.0f); }

// ---- 2. Alias table ------------------------------------------------------------------------------------
AliasTable AliasTable::build(const std::vector<double>& p) {
    AliasTable t;
    const size_t n = p.size();
    t.threshold.assign(n, 0xFFFFFFFFu);
    t.alias.resize(n);
    for (size_t i = 0; i < n; ++i) t.alias[i] = uint32_t(i);
    if (n == 0) return t;
    double sum = 0;
    for (double v : p) sum += (v > 0 && std::isfinite(v)) ? v : 0;
    std::vector<double> q(n);
    for (size_t i = 0; i < n; ++i) q[i] = sum > 0 ? ((p[i] > 0 && std::isfinite(p[i])) ? p[i] : 0) * double(n) / sum : 1.0;
    std::vector<uint32_t> small, large;
    for (size_t i = 0; i < n; ++i) (q[i] < 1.0 ? small : large).push_back(uint32_t(i));
    auto to_u32 = [](double f) -> uint32_t {
        if (!(f > 0)) return 0;
        if (f >= 1) return 0xFFFFFFFFu;
        return uint32_t(f * 4294967296.0);
    };
    while (!small.empty() && !large.empty()) {
        const uint32_t s = small.back(); small.pop_back();
        const uint32_t l = large.back();
        t.threshold[s] = to_u32(q[s]);
        t.alias[s] = l;
        q[l] = (q[l] + q[s]) - 1.0;
        if (q[l] < 1.0) { large.pop_back(); small.push_back(l); }
    }
    for (uint32_t i : large) { t.threshold[i] = 0xFFFFFFFFu; t.alias[i] = i; }
    for (uint32_t i : small) {  // rounding leftovers: keep the column unless its weight is 0
        t.threshold[i] = q[i] > 1e-12 ? 0xFFFFFFFFu : 0;
        if (t.threshold[i] == 0) {
            // point the column at some positive-weight map
            for (size_t j = 0; j < n; ++j) if (p[j] > 0) { t.alias[i] = uint32_t(j); break; }
        }
    }
    return t;
}

// ---- 3. Histogram --------------------------------------------------------------------------------------
Histogram Histogram::make(int width, int height, const Bounds2& view, int planes) {
    Histogram h;
    h.width = std::max(0, width);
    h.height = std::max(0, height);
    h.view = view;
    h.planes = std::max(0, planes);
    h.counts.assign(size_t(h.width) * size_t(h.height), 0);
    h.map_counts.assign(size_t(h.planes) * size_t(h.width) * size_t(h.height), 0);
    return h;
}

void Histogram::clear() {
    std::fill(counts.begin(), counts.end(), 0u);
    std::fill(map_counts.begin(), map_counts.end(), 0u);
    plotted = outside = runaway = 0;
}

uint32_t Histogram::max_count() const {
    uint32_t m = 0;
    for (uint32_t c : counts) m = std::max(m, c);
    return m;
}

size_t Histogram::covered() const {
    size_t n = 0;
    for (uint32_t c : counts) n += c > 0;
    return n;
}

bool Histogram::same_layout(const Histogram& o) const {
    return width == o.width && height == o.height && planes == o.planes && view.xmin == o.view.xmin &&
           view.xmax == o.view.xmax && view.ymin == o.view.ymin && view.ymax == o.view.ymax;
}

Result<bool> merge(Histogram& dst, const Histogram& src) {
    using R = Result<bool>;
    if (dst.width != src.width || dst.height != src.height)
        return R::fail("cannot merge histograms: size " + std::to_string(src.width) + "x" + std::to_string(src.height) +
                       " into " + std::to_string(dst.width) + "x" + std::to_string(dst.height));
    if (dst.planes != src.planes)
        return R::fail("cannot merge histograms: " + std::to_string(src.planes) + " per-map planes into " +
                       std::to_string(dst.planes));
    if (!dst.same_layout(src)) return R::fail("cannot merge histograms: the view windows differ");
    auto add = [](std::vector<uint32_t>& d, const std::vector<uint32_t>& s) {
        for (size_t i = 0; i < d.size() && i < s.size(); ++i) {
            const uint64_t v = uint64_t(d[i]) + s[i];
            d[i] = v > 0xFFFFFFFFull ? 0xFFFFFFFFu : uint32_t(v);
        }
    };
    add(dst.counts, src.counts);
    add(dst.map_counts, src.map_counts);
    dst.plotted += src.plotted;
    dst.outside += src.outside;
    dst.runaway += src.runaway;
    return true;
}

// ---- helpers shared by the engine and the reference loops ----------------------------------------------
namespace {

// A point on the attractor to start from: the fixed point of the most probable contractive map
// (solves (I - A) x = t); the origin when no map contracts. `which` receives that map (0 when none).
glm::dvec3 start_point(const Ifs& ifs, const std::vector<double>& probs, int* which = nullptr) {
    int best = -1;
    for (size_t i = 0; i < ifs.maps.size(); ++i)
        if (contraction_factor(ifs.maps[i], ifs.dim) < 1.0 && (best < 0 || probs[i] > probs[size_t(best)])) best = int(i);
    if (which) *which = std::max(best, 0);
    if (best < 0) return glm::dvec3(0.0);
    const IfsMap& m = ifs.maps[size_t(best)];
    // the engine computes in float: a fixed point beyond ±1e30 (a factor within 1e-16 of 1) is no start
    auto usable = [](const glm::dvec3& p) {
        return std::fabs(p.x) <= 1e30 && std::fabs(p.y) <= 1e30 && std::fabs(p.z) <= 1e30 ? p : glm::dvec3(0.0);
    };
    if (ifs.dim == 2) {
        const double a = 1 - m.m[0], b = -m.m[1], c = -m.m[3], d = 1 - m.m[4];
        const double det = a * d - b * c;
        if (std::fabs(det) < 1e-300) return glm::dvec3(0.0);
        return usable(glm::dvec3((d * m.t[0] - b * m.t[1]) / det, (-c * m.t[0] + a * m.t[1]) / det, 0.0));
    }
    glm::dmat3 a(1.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[j][i] = (i == j ? 1.0 : 0.0) - m.m[i * 3 + j];
    if (std::fabs(glm::determinant(a)) < 1e-300) return glm::dvec3(0.0);
    return usable(glm::inverse(a) * glm::dvec3(m.t[0], m.t[1], m.t[2]));
}

double auto_escape(const Ifs& ifs) {
    double s = 1;
    for (const auto& m : ifs.maps)
        for (double v : m.t) s = std::max(s, std::fabs(v));
    return 1e5 * s;
}

// Picks a map by linear search in the cumulative table (the scalar baseline's way).
inline size_t pick_cumulative(const std::vector<double>& cum, double u) {
    size_t i = 0;
    const size_t last = cum.size() - 1;
    while (i < last && u >= cum[i]) ++i;
    return i;
}

// validate()'s errors as one Error (its first code), or nothing when the IFS is renderable.
std::optional<Error> validation_error(const Ifs& ifs) {
    Validation v = validate(ifs);
    if (v.ok()) return std::nullopt;
    return v.error();
}

// The burn-in steps one call may spend on restarting runaway walkers (ifs_limits.hpp).
uint64_t restart_budget(uint64_t n) {
    const uint64_t per = kRestartWorkPerPoint;
    return (n > (UINT64_MAX - kRestartWorkFloor) / per ? UINT64_MAX : n * per + kRestartWorkFloor);
}

}  // namespace

// ---- 4. ChaosEngine ------------------------------------------------------------------------------------
Result<ChaosEngine> ChaosEngine::create(const Ifs& ifs, const ChaosOptions& options) {
    using R = Result<ChaosEngine>;
    if (auto err = validation_error(ifs)) return *err;
    auto probs = tl::probabilities(ifs);
    if (!probs) return R::fail(probs.error());
    static_assert(kMaxIfsMaps <= 255, "the engine records each point's map in one byte");
    if (ifs.maps.size() > kMaxIfsMaps)   // validate() refuses them already
        return R::fail(Errc::Budget, "too many maps (" + std::to_string(ifs.maps.size()) + "): at most " + std::to_string(kMaxIfsMaps));
    ChaosEngine e;
    e.dim_ = ifs.dim;
    e.opt_ = options;
    e.opt_.walkers = std::clamp(options.walkers, 1, 64);
    e.opt_.burn_in = std::clamp(options.burn_in, 0, 10000);
    e.probs_ = probs.value();
    e.alias_ = AliasTable::build(e.probs_);
    {   // cumulative thresholds: map k is chosen when cum[k-1] <= r < cum[k]; unused entries 2^32
        double acc = 0;
        for (int k = 0; k < 8; ++k) e.cum_[k] = uint64_t(1) << 32;
        for (size_t k = 0; k + 1 < e.probs_.size() && k < 8; ++k) {
            acc += e.probs_[k];
            e.cum_[k] = std::min<uint64_t>(uint64_t(1) << 32, uint64_t(std::llround(acc * 4294967296.0)));
        }
    }
    e.maps_.resize(ifs.maps.size() * 12);
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        const IfsMap& m = ifs.maps[i];
        float* o = &e.maps_[i * 12];
        for (int k = 0; k < 9; ++k) o[k] = float(m.m[size_t(k)]);
        for (int k = 0; k < 3; ++k) o[9 + k] = float(m.t[size_t(k)]);
    }
    const double esc = options.escape_radius > 0 && std::isfinite(options.escape_radius) ? options.escape_radius
                                                                                         : auto_escape(ifs);
    e.escape_ = float(std::min(esc, 1e30));
    int start_map = 0;
    const glm::dvec3 s = start_point(ifs, e.probs_, &start_map);
    e.start_[0] = float(s.x); e.start_[1] = float(s.y); e.start_[2] = float(s.z);
    e.start_map_ = uint8_t(start_map);
    e.set_projection(options.projection);
    e.reseed(options.seed);
    return e;
}

void ChaosEngine::set_projection(const glm::dmat4& p) {
    opt_.projection = p;
    for (int c = 0; c < 4; ++c) {  // GLM p[col][row]
        proj_[c] = float(p[c][0]);
        proj_[4 + c] = float(p[c][1]);
    }
}

void ChaosEngine::reseed(uint64_t seed) {
    opt_.seed = seed;
    budget_ = UINT64_MAX;                                  // the first burn-in of every walker
    rng_.clear();
    pos_.assign(size_t(opt_.walkers) * 3, 0.0f);
    xs_.assign(size_t(opt_.walkers) * 4, 0u);
    for (int k = 0; k < opt_.walkers; ++k) {
        rng_.emplace_back(seed, uint64_t(k));
        uint64_t sm = seed * 0x9E3779B97F4A7C15ULL + uint64_t(k) * 0xD1B54A32D192ED03ULL + 1;
        for (int w = 0; w < 4; ++w) {                     // splitmix64: never an all-zero state
            uint64_t z = (sm += 0x9E3779B97F4A7C15ULL);
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
            xs_[size_t(k) * 4 + size_t(w)] = uint32_t((z ^ (z >> 31)) >> 32) | (w == 0 ? 1u : 0u);
        }
        restart(k);
    }
    iterations_ = 0;
    rr_ = 0;
    runaways_ = fallbacks_ = retry_steps_ = burn_steps_ = 0;
}

namespace {
// Map choice for <= 8 maps: the number of cumulative thresholds r is at or above (no branches).
inline uint32_t pick_small(const uint64_t* cum, uint32_t r) {
    const uint64_t v = r;
    return uint32_t(v >= cum[0]) + uint32_t(v >= cum[1]) + uint32_t(v >= cum[2]) + uint32_t(v >= cum[3]) +
           uint32_t(v >= cum[4]) + uint32_t(v >= cum[5]) + uint32_t(v >= cum[6]);
}
// One step of one walker: pick a map, apply it in float.
template <int D, bool Small>
inline uint32_t step(const float* maps, const AliasTable& al, const uint64_t* cum, uint64_t& st, uint64_t inc,
                     float& x, float& y, float& z) {
    const uint32_t r = pcg_step(st, inc);
    const uint32_t k = Small ? pick_small(cum, r) : al.pick(r);
    const float* m = maps + size_t(k) * 12;
    if (D == 2) {
        const float nx = m[0] * x + m[1] * y + m[9];
        const float ny = m[3] * x + m[4] * y + m[10];
        x = nx; y = ny;
    } else {
        const float nx = m[0] * x + m[1] * y + m[2] * z + m[9];
        const float ny = m[3] * x + m[4] * y + m[5] * z + m[10];
        const float nz = m[6] * x + m[7] * y + m[8] * z + m[11];
        x = nx; y = ny; z = nz;
    }
    return k;
}
}  // namespace

uint32_t ChaosEngine::pick(uint32_t r) const {
    return maps_.size() <= 8 * 12 ? pick_small(cum_, r) : alias_.pick(r);
}

void ChaosEngine::restart(int k) {
    float* p = &pos_[size_t(k) * 3];
    p[0] = start_[0]; p[1] = start_[1]; p[2] = start_[2];
    ++runaways_;
    // within the call's budget, burn in again; beyond it the start point itself (it lies on the
    // attractor) is where the walker goes on, so a runaway-heavy IFS costs one step per point, not 1 + burn-in
    const uint64_t burn = uint64_t(opt_.burn_in);
    if (budget_ < burn) return;
    budget_ -= burn;
    burn_steps_ += burn;
    Pcg32& g = rng_[size_t(k)];
    for (int i = 0; i < opt_.burn_in; ++i) {
        const bool small = maps_.size() <= 8 * 12;
        if (dim_ == 2) small ? step<2, true>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2])
                             : step<2, false>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2]);
        else small ? step<3, true>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2])
                   : step<3, false>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2]);
    }
}

// ---- SIMD kernel (2D, <= 8 maps) -------------------------------------------------------------------
namespace {
typedef float f4 __attribute__((vector_size(16)));
typedef int32_t i4 __attribute__((vector_size(16)));
typedef uint32_t u4 __attribute__((vector_size(16)));
inline i4 select_bits(i4 mask, i4 a, i4 b) { return (mask & a) | (~mask & b); }
inline f4 select_f(i4 mask, f4 a, f4 b) { return (f4)select_bits(mask, (i4)a, (i4)b); }
inline f4 splat(float v) { return f4{v, v, v, v}; }
inline u4 splat_u(uint32_t v) { return u4{v, v, v, v}; }
}  // namespace

template <bool PerMap>
void ChaosEngine::run_simd2(Histogram& h, uint64_t steps, int groups, uint64_t& plotted, uint64_t& outside,
                            uint64_t& runaway, uint16_t* low) {
    const int nm = int(maps_.size() / 12);
    // thresholds below 2^32 (a threshold of 2^32 is never reached: those maps sit at the end)
    uint32_t cum[7];
    int ncum = 0;
    for (int k = 0; k + 1 < nm && k < 7; ++k)
        if (cum_[k] < (uint64_t(1) << 32)) cum[ncum++] = uint32_t(cum_[k]);
    // per map: a b e c d f as splats
    f4 A[8], B[8], E[8], C[8], Dm[8], F[8];
    for (int k = 0; k < nm; ++k) {
        const float* m = &maps_[size_t(k) * 12];
        A[k] = splat(m[0]); B[k] = splat(m[1]); E[k] = splat(m[9]);
        C[k] = splat(m[3]); Dm[k] = splat(m[4]); F[k] = splat(m[10]);
    }
    const f4 x0 = splat(float(h.view.xmin)), y1 = splat(float(h.view.ymax));
    const f4 sx = splat(float(double(h.width) / h.view.width())), sy = splat(float(double(h.height) / h.view.height()));
    const f4 fw = splat(float(h.width)), fh = splat(float(h.height)), zero = splat(0.0f);
    const i4 hw = i4{h.width, h.width, h.width, h.width};
    uint32_t* counts = h.counts.data();
    uint32_t* planes = h.map_counts.data();
    const size_t plane_size = size_t(h.width) * size_t(h.height);
    const int last_plane = std::max(0, h.planes - 1);
    uint32_t sink = 0;                                    // target of the increments of lanes outside the view
    uint16_t sink16 = 0;
    for (int g = 0; g < groups; ++g) {
        const int w0 = g * 8;                             // walkers w0..w0+7: vectors P (0..3) and Q (4..7)
        u4 s0[2], s1[2], s2[2], s3[2];
        f4 x[2], y[2];
        for (int v = 0; v < 2; ++v)
            for (int l = 0; l < 4; ++l) {
                const size_t k = size_t(w0 + v * 4 + l);
                s0[v][l] = xs_[k * 4]; s1[v][l] = xs_[k * 4 + 1]; s2[v][l] = xs_[k * 4 + 2]; s3[v][l] = xs_[k * 4 + 3];
                x[v][l] = pos_[k * 3]; y[v][l] = pos_[k * 3 + 1];
            }
        i4 in_count = i4{0, 0, 0, 0};
        for (uint64_t s = 0; s < steps; ++s) {
            i4 idx[2], in[2], mk[2];
            for (int v = 0; v < 2; ++v) {
                // xoshiro128+: r = s0 + s3, then the state update
                const u4 r = s0[v] + s3[v];
                const u4 t = s1[v] << 9;
                s2[v] ^= s0[v]; s3[v] ^= s1[v]; s1[v] ^= s2[v]; s0[v] ^= s3[v]; s2[v] ^= t;
                s3[v] = (s3[v] << 11) | (s3[v] >> 21);
                i4 k = i4{0, 0, 0, 0};
                for (int j = 0; j < ncum; ++j) k -= (i4)(r >= splat_u(cum[j]));   // compare gives -1
                f4 a = A[0], b = B[0], e = E[0], c = C[0], d = Dm[0], f = F[0];
                for (int j = 1; j < nm; ++j) {
                    const i4 m = k == i4{j, j, j, j};
                    a = select_f(m, A[j], a); b = select_f(m, B[j], b); e = select_f(m, E[j], e);
                    c = select_f(m, C[j], c); d = select_f(m, Dm[j], d); f = select_f(m, F[j], f);
                }
                const f4 nx = a * x[v] + b * y[v] + e;
                const f4 ny = c * x[v] + d * y[v] + f;
                x[v] = nx; y[v] = ny;
                const f4 fx = (nx - x0) * sx, fy = (y1 - ny) * sy;
                in[v] = (fx >= zero) & (fx < fw) & (fy >= zero) & (fy < fh);
                const i4 ix = __builtin_convertvector(select_f(in[v], fx, zero), i4);
                const i4 iy = __builtin_convertvector(select_f(in[v], fy, zero), i4);
                idx[v] = iy * hw + ix;
                mk[v] = k;
                in_count -= in[v];
            }
            if ((s & 0xFFFFFu) == 0xFFFFFu) {             // flush the lane counters long before they overflow
                for (int l = 0; l < 4; ++l) plotted += uint64_t(in_count[l]);
                in_count = i4{0, 0, 0, 0};
            }
            for (int v = 0; v < 2; ++v)
                for (int l = 0; l < 4; ++l) {
                    if (low) {
                        uint16_t* p = in[v][l] ? low + idx[v][l] : &sink16;
                        if (++*p == 0 && in[v][l]) counts[idx[v][l]] += 65536u;   // wrapped: carry
                    } else {
                        uint32_t* p = in[v][l] ? counts + idx[v][l] : &sink;
                        ++*p;
                    }
                    if (PerMap) {
                        const int pl = std::min(int(mk[v][l]), last_plane);
                        uint32_t* q = in[v][l] ? planes + size_t(pl) * plane_size + size_t(idx[v][l]) : &sink;
                        ++*q;
                    }
                }
            for (int v = 0; v < 2; ++v) {
                if ((in[v][0] & in[v][1] & in[v][2] & in[v][3]) != 0) continue;   // all inside: common case
                for (int l = 0; l < 4; ++l) {
                    if (in[v][l]) continue;
                    const float mag = std::fabs(x[v][l]) + std::fabs(y[v][l]);
                    if (mag <= escape_) { ++outside; continue; }
                    ++runaway;                            // escaped or NaN: restart this walker
                    const int k = w0 + v * 4 + l;
                    restart(k);
                    x[v][l] = pos_[size_t(k) * 3]; y[v][l] = pos_[size_t(k) * 3 + 1];
                }
            }
        }
        for (int l = 0; l < 4; ++l) plotted += uint64_t(in_count[l]);
        for (int v = 0; v < 2; ++v)
            for (int l = 0; l < 4; ++l) {
                const size_t k = size_t(w0 + v * 4 + l);
                xs_[k * 4] = s0[v][l]; xs_[k * 4 + 1] = s1[v][l]; xs_[k * 4 + 2] = s2[v][l]; xs_[k * 4 + 3] = s3[v][l];
                pos_[k * 3] = x[v][l]; pos_[k * 3 + 1] = y[v][l];
            }
    }
}

// Hot loop: groups of G walkers interleaved, each runs `steps` steps.
template <int D, bool PerMap, bool Small>
void ChaosEngine::run_impl(Histogram& h, uint64_t n) {
    const int W = opt_.walkers;
    const uint64_t steps = n / uint64_t(W);
    const int extra = int(n % uint64_t(W));
    const float x0 = float(h.view.xmin), y1 = float(h.view.ymax);
    const float sx = float(double(h.width) / h.view.width()), sy = float(double(h.height) / h.view.height());
    const float fw = float(h.width), fh = float(h.height);
    const int hw = h.width;
    uint32_t* counts = h.counts.data();
    uint32_t* planes = h.map_counts.data();
    const size_t plane_size = size_t(h.width) * size_t(h.height);
    const uint32_t last_plane = uint32_t(std::max(0, h.planes - 1));
    const float* maps = maps_.data();
    const float esc = escape_;
    const float p0 = proj_[0], p1 = proj_[1], p2 = proj_[2], p3 = proj_[3];
    const float q0 = proj_[4], q1 = proj_[5], q2 = proj_[6], q3 = proj_[7];
    uint64_t plotted = 0, outside = 0, runaway = 0;

    // Returns true when the walker escaped (the caller restarts it; the point is dropped).
    auto plot = [&](float x, float y, float z, uint32_t map) -> bool {
        float hx = x, hy = y;
        if (D == 3) {
            hx = p0 * x + p1 * y + p2 * z + p3;
            hy = q0 * x + q1 * y + q2 * z + q3;
        }
        const float fx = (hx - x0) * sx, fy = (y1 - hy) * sy;
        if (fx >= 0.0f && fx < fw && fy >= 0.0f && fy < fh) {
            const size_t idx = size_t(int(fy)) * size_t(hw) + size_t(int(fx));
            ++counts[idx];
            if (PerMap) ++planes[size_t(map < last_plane ? map : last_plane) * plane_size + idx];
            ++plotted;
        } else {
            const float mag = D == 3 ? std::fabs(x) + std::fabs(y) + std::fabs(z) : std::fabs(x) + std::fabs(y);
            if (!(mag <= esc)) {  // escaped or NaN
                ++runaway;
                return true;
            }
            ++outside;
        }
        return false;
    };
    // Rare path: restart walker k (its RNG state lives in st/inc during the loop).
    auto rescue = [&](int k, uint64_t& st, float& x, float& y, float& z) {
        rng_[size_t(k)].state = st;
        restart(k);
        st = rng_[size_t(k)].state;
        const float* p = &pos_[size_t(k) * 3];
        x = p[0]; y = p[1]; z = p[2];
    };

    constexpr int G = 4;
    int k0 = 0;
    if (D == 2 && Small && W >= 8) {                     // SIMD: walkers 0 .. 8·(W/8)-1
        const int groups = W / 8;
        // Big histograms (beyond the CPU's L2 at 32 bits) with enough points to pay for one pass:
        // accumulate in 16 bits, then add into the 32-bit counts.
        const size_t px = size_t(h.width) * size_t(h.height);
        const bool compact = px >= (size_t(1) << 18) && n >= px / 2;
        if (compact && low_.size() != px) low_.assign(px, 0);
        run_simd2<PerMap>(h, steps, groups, plotted, outside, runaway, compact ? low_.data() : nullptr);
        if (compact) {
            for (size_t i = 0; i < px; ++i) {   // one pass: add in and clear (counts >= 2^32 are not reached here)
                counts[i] += low_[i];
                low_[i] = 0;
            }
        }
        k0 = groups * 8;
    }
    for (; k0 + G <= W; k0 += G) {
        uint64_t st[G], inc[G];
        float x[G], y[G], z[G];
        for (int j = 0; j < G; ++j) {
            st[j] = rng_[size_t(k0 + j)].state; inc[j] = rng_[size_t(k0 + j)].inc;
            x[j] = pos_[size_t(k0 + j) * 3]; y[j] = pos_[size_t(k0 + j) * 3 + 1]; z[j] = pos_[size_t(k0 + j) * 3 + 2];
        }
        for (uint64_t s = 0; s < steps; ++s) {
            uint32_t mk[G];
            for (int j = 0; j < G; ++j) mk[j] = step<D, Small>(maps, alias_, cum_, st[j], inc[j], x[j], y[j], z[j]);
            for (int j = 0; j < G; ++j)
                if (plot(x[j], y[j], z[j], mk[j])) rescue(k0 + j, st[j], x[j], y[j], z[j]);
        }
        for (int j = 0; j < G; ++j) {
            rng_[size_t(k0 + j)].state = st[j];
            pos_[size_t(k0 + j) * 3] = x[j]; pos_[size_t(k0 + j) * 3 + 1] = y[j]; pos_[size_t(k0 + j) * 3 + 2] = z[j];
        }
    }
    for (; k0 < W; ++k0) {  // leftover walkers one at a time
        Pcg32& g = rng_[size_t(k0)];
        float* p = &pos_[size_t(k0) * 3];
        float x = p[0], y = p[1], z = p[2];
        for (uint64_t s = 0; s < steps; ++s) {
            const uint32_t mk = step<D, Small>(maps, alias_, cum_, g.state, g.inc, x, y, z);
            if (plot(x, y, z, mk)) rescue(k0, g.state, x, y, z);
        }
        p[0] = x; p[1] = y; p[2] = z;
    }
    for (int k = 0; k < extra; ++k) {  // the remainder: one more step for the first `extra` walkers
        Pcg32& g = rng_[size_t(k)];
        float* p = &pos_[size_t(k) * 3];
        float x = p[0], y = p[1], z = p[2];
        const uint32_t mk = step<D, Small>(maps, alias_, cum_, g.state, g.inc, x, y, z);
        if (plot(x, y, z, mk)) rescue(k, g.state, x, y, z);
        p[0] = x; p[1] = y; p[2] = z;
    }
    h.plotted += plotted;
    h.outside += outside;
    h.runaway += runaway;
    iterations_ += n;
}

void ChaosEngine::run(Histogram& h, uint64_t n) {
    if (h.width <= 0 || h.height <= 0 || !h.view.valid() || n == 0) return;
    budget_ = restart_budget(n);
    const bool per_map = h.planes > 0, small = maps_.size() <= 8 * 12;
    if (dim_ == 2) {
        if (small) per_map ? run_impl<2, true, true>(h, n) : run_impl<2, false, true>(h, n);
        else per_map ? run_impl<2, true, false>(h, n) : run_impl<2, false, false>(h, n);
    } else {
        if (small) per_map ? run_impl<3, true, true>(h, n) : run_impl<3, false, true>(h, n);
        else per_map ? run_impl<3, true, false>(h, n) : run_impl<3, false, false>(h, n);
    }
}

void ChaosEngine::points(float* out, size_t n, uint8_t* map_out) {
    const int W = opt_.walkers;
    budget_ = restart_budget(n);
    for (size_t i = 0; i < n; ++i) {
        const int k = int(rr_);
        rr_ = (rr_ + 1) % size_t(W);
        Pcg32& g = rng_[size_t(k)];
        float* p = &pos_[size_t(k) * 3];
        uint32_t mk = 0;
        for (int tries = 0;; ++tries) {
            const bool small = maps_.size() <= 8 * 12;
            if (dim_ == 2) mk = small ? step<2, true>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2])
                                      : step<2, false>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2]);
            else mk = small ? step<3, true>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2])
                            : step<3, false>(maps_.data(), alias_, cum_, g.state, g.inc, p[0], p[1], p[2]);
            const float mag = std::fabs(p[0]) + std::fabs(p[1]) + std::fabs(p[2]);
            if (mag <= escape_) break;   // (NaN fails the test: escaped)
            restart(k);                  // escaped: drop the point, restart, try again
            if (tries + 1 >= kMaxTriesPerPoint) {   // every try ran away: the start point (on the attractor)
                p[0] = start_[0]; p[1] = start_[1]; p[2] = start_[2];
                mk = start_map_;
                ++fallbacks_;
                break;
            }
            ++retry_steps_;
        }
        for (int d = 0; d < dim_; ++d) out[i * size_t(dim_) + size_t(d)] = p[d];
        if (map_out) map_out[i] = uint8_t(mk);
    }
    iterations_ += n;
}

std::vector<float> ChaosEngine::sample(size_t n) {
    std::vector<float> v(n * size_t(dim_));
    points(v.data(), n);
    return v;
}

// ---- 5. Reference loops --------------------------------------------------------------------------------
namespace {
// What a single walker needs: the cumulative probabilities, its start point, the escape radius.
struct Walk {
    std::vector<double> cum;
    glm::dvec3 start{0.0};
    double escape = 0;
};
Walk prepare_walk(const Ifs& ifs) {
    Walk w;
    const auto probs = probabilities(ifs).value();
    w.cum.resize(probs.size());
    double acc = 0;
    for (size_t i = 0; i < probs.size(); ++i) w.cum[i] = (acc += probs[i]);
    w.start = start_point(ifs, probs);
    w.escape = auto_escape(ifs);
    return w;
}
}  // namespace

Result<uint64_t> run_one_walker(const Ifs& ifs, Histogram& h, uint64_t n, uint64_t seed, int burn_in) {
    using R = Result<uint64_t>;
    if (auto err = validation_error(ifs)) return *err;
    if (h.width <= 0 || h.height <= 0 || !h.view.valid()) return R::fail("the histogram has no pixels or no valid view");
    const Walk w = prepare_walk(ifs);
    const auto& cum = w.cum;
    const glm::dvec3 s0 = w.start;
    const double esc = w.escape;
    Pcg32 rng(seed, 0);
    double x = s0.x, y = s0.y, z = s0.z;
    const size_t nm = ifs.maps.size();
    std::vector<double> tab(nm * 12);
    for (size_t i = 0; i < nm; ++i) {
        for (int k = 0; k < 9; ++k) tab[i * 12 + size_t(k)] = ifs.maps[i].m[size_t(k)];
        for (int k = 0; k < 3; ++k) tab[i * 12 + 9 + size_t(k)] = ifs.maps[i].t[size_t(k)];
    }
    const bool d3 = ifs.dim == 3;
    auto apply = [&](size_t k) {
        const double* m = &tab[k * 12];
        if (!d3) {
            const double nx = m[0] * x + m[1] * y + m[9], ny = m[3] * x + m[4] * y + m[10];
            x = nx; y = ny;
        } else {
            const double nx = m[0] * x + m[1] * y + m[2] * z + m[9], ny = m[3] * x + m[4] * y + m[5] * z + m[10],
                         nz = m[6] * x + m[7] * y + m[8] * z + m[11];
            x = nx; y = ny; z = nz;
        }
    };
    for (int i = 0; i < burn_in; ++i) apply(pick_cumulative(cum, rng.next_double()));
    const double sx = h.width / h.view.width(), sy = h.height / h.view.height();
    uint64_t plotted = 0, outside = 0, runaway = 0;
    uint64_t budget = restart_budget(n);                  // burn-in steps of restarts (then none)
    for (uint64_t i = 0; i < n; ++i) {
        apply(pick_cumulative(cum, rng.next_double()));
        const double fx = (x - h.view.xmin) * sx, fy = (h.view.ymax - y) * sy;
        if (fx >= 0 && fx < h.width && fy >= 0 && fy < h.height) {
            ++h.counts[size_t(fy) * size_t(h.width) + size_t(fx)];
            ++plotted;
        } else if (!(std::fabs(x) + std::fabs(y) + std::fabs(z) <= esc)) {
            ++runaway;
            x = s0.x; y = s0.y; z = s0.z;
            if (budget >= uint64_t(std::max(burn_in, 0))) {
                budget -= uint64_t(std::max(burn_in, 0));
                for (int b = 0; b < burn_in; ++b) apply(pick_cumulative(cum, rng.next_double()));
            }
        } else {
            ++outside;
        }
    }
    h.plotted += plotted;
    h.outside += outside;
    h.runaway += runaway;
    return plotted;
}

Result<std::vector<double>> chaos_points(const Ifs& ifs, uint64_t seed, size_t n, int burn_in) {
    using R = Result<std::vector<double>>;
    if (auto err = validation_error(ifs)) return *err;
    const Walk w = prepare_walk(ifs);
    const auto& cum = w.cum;
    const glm::dvec3 s0 = w.start;
    const double esc = w.escape;
    Pcg32 rng(seed, 0);
    glm::dvec3 p = s0;
    auto stepd = [&]() { p = ifs.maps[pick_cumulative(cum, rng.next_double())].apply(p); };
    burn_in = std::clamp(burn_in, 0, 10000);
    for (int i = 0; i < burn_in; ++i) stepd();
    std::vector<double> out;
    out.reserve(n * size_t(ifs.dim));
    // every restart costs its burn-in and the step that ran away: within the budget, or an error
    const uint64_t budget = restart_budget(uint64_t(n));
    uint64_t spent = 0, restarts = 0;
    for (size_t i = 0; i < n; ++i) {
        stepd();
        if (!(std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z) <= esc)) {  // runaway: restart, not output
            ++restarts;
            spent += uint64_t(burn_in) + 1;
            if (spent > budget)
                return R::fail(Errc::Budget, "the chaos game's points keep running away: " + std::to_string(restarts) +
                                                 " restarts after " + std::to_string(out.size() / size_t(ifs.dim)) +
                                                 " of " + std::to_string(n) +
                                                 " points, more work than the lab allows; make the maps contract");
            p = s0;
            for (int b = 0; b < burn_in; ++b) stepd();
            --i;
            continue;
        }
        out.push_back(p.x);
        out.push_back(p.y);
        if (ifs.dim == 3) out.push_back(p.z);
    }
    return out;
}

namespace {
template <class T>
std::string fingerprint(const std::vector<T>& v) {
    uint64_t h = 1469598103934665603ULL;
    for (T x : v) {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &x, sizeof(T));
        for (unsigned char c : b) { h ^= c; h *= 1099511628211ULL; }
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}
}  // namespace
std::string points_fingerprint(const std::vector<double>& pts) { return fingerprint(pts); }
std::string counts_fingerprint(const std::vector<uint32_t>& counts) { return fingerprint(counts); }
std::string points_fingerprint(const std::vector<float>& pts) { return fingerprint(pts); }

// ---- 6. Auto-framing -----------------------------------------------------------------------------------
namespace {
// More than a quarter of the sample fell back to the start point: the points keep running away.
std::optional<Error> runaway_error(const ChaosEngine& e, uint64_t points) {
    if (e.fallbacks() * 4 <= points) return std::nullopt;
    return Error{Errc::Degenerate, "the chaos game's points keep running away (" + std::to_string(e.fallbacks()) +
                                       " of " + std::to_string(points) +
                                       " sample points never stayed): the picture cannot be framed; make the maps contract"};
}
bool any_non_contractive(const Ifs& ifs) {
    for (const auto& m : ifs.maps)
        if (!(contraction_factor(m, ifs.dim) < 1.0)) return true;
    return false;
}
// Min and max of v (or robust quantiles when `robust`).
std::pair<double, double> range_of(std::vector<double>& v, bool robust) {
    if (v.empty()) return {0, 0};
    if (!robust) {
        auto mm = std::minmax_element(v.begin(), v.end());
        return {*mm.first, *mm.second};
    }
    const size_t lo = v.size() / 200, hi = v.size() - 1 - v.size() / 200;
    std::nth_element(v.begin(), v.begin() + long(lo), v.end());
    const double a = v[lo];
    std::nth_element(v.begin(), v.begin() + long(hi), v.end());
    return {a, v[hi]};
}
}  // namespace

Result<Bounds2> attractor_bounds(const Ifs& ifs, uint64_t points, uint64_t seed, const glm::dmat4& projection) {
    using R = Result<Bounds2>;
    ChaosOptions o;
    o.seed = seed;
    o.projection = projection;
    auto e = ChaosEngine::create(ifs, o);
    if (!e) return e.err();
    points = std::clamp<uint64_t>(points, 1000, 50000000);
    std::vector<float> pts = e.value().sample(size_t(points));
    if (auto err = runaway_error(e.value(), points)) return *err;
    const int d = ifs.dim;
    std::vector<double> xs, ys;
    xs.reserve(size_t(points)); ys.reserve(size_t(points));
    for (size_t i = 0; i < size_t(points); ++i) {
        const float* p = &pts[i * size_t(d)];
        if (d == 2) { xs.push_back(p[0]); ys.push_back(p[1]); }
        else {
            glm::dvec4 q = projection * glm::dvec4(p[0], p[1], p[2], 1.0);
            xs.push_back(q.x); ys.push_back(q.y);
        }
    }
    const bool robust = any_non_contractive(ifs);
    auto [x0, x1] = range_of(xs, robust);
    auto [y0, y1] = range_of(ys, robust);
    Bounds2 b{x0, x1, y0, y1};
    if (!std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) || !std::isfinite(y1))
        return R::fail(Errc::Degenerate, "the attractor's bounds are not finite");
    return b;
}

Result<Bounds3> attractor_bounds3(const Ifs& ifs, uint64_t points, uint64_t seed) {
    using R = Result<Bounds3>;
    ChaosOptions o;
    o.seed = seed;
    auto e = ChaosEngine::create(ifs, o);
    if (!e) return e.err();
    points = std::clamp<uint64_t>(points, 1000, 50000000);
    std::vector<float> pts = e.value().sample(size_t(points));
    if (auto err = runaway_error(e.value(), points)) return *err;
    const int d = ifs.dim;
    std::vector<double> c[3];
    for (size_t i = 0; i < size_t(points); ++i)
        for (int k = 0; k < 3; ++k) c[k].push_back(k < d ? pts[i * size_t(d) + size_t(k)] : 0.0);
    const bool robust = any_non_contractive(ifs);
    Bounds3 b;
    for (int k = 0; k < 3; ++k) {
        auto [lo, hi] = range_of(c[k], robust);
        b.lo[k] = lo; b.hi[k] = hi;
    }
    if (!b.valid()) return R::fail(Errc::Degenerate, "the attractor's bounds are not finite");
    return b;
}

Bounds2 frame_view(const Bounds2& b0, int width, int height, double margin) {
    Bounds2 b = b0;
    double w = b.width(), h = b.height();
    if (!std::isfinite(w) || !std::isfinite(h)) return Bounds2{-1, 1, -1, 1};
    const double s = std::max({w, h, 1e-9 * std::max({std::fabs(b.xmin), std::fabs(b.ymin), 1.0})});
    if (!(w > 0)) { const double c = 0.5 * (b.xmin + b.xmax); b.xmin = c - s / 2; b.xmax = c + s / 2; }
    if (!(h > 0)) { const double c = 0.5 * (b.ymin + b.ymax); b.ymin = c - s / 2; b.ymax = c + s / 2; }
    const double aspect = (width > 0 && height > 0) ? double(width) / double(height) : 1.0;
    return b.padded(margin).with_aspect(aspect);
}

glm::dmat4 oblique_projection(double yaw_deg, double pitch_deg) {
    const double yaw = yaw_deg * M_PI / 180.0, pitch = pitch_deg * M_PI / 180.0;
    glm::dmat4 ry = glm::rotate(glm::dmat4(1.0), yaw, glm::dvec3(0, 1, 0));
    glm::dmat4 rx = glm::rotate(glm::dmat4(1.0), pitch, glm::dvec3(1, 0, 0));
    return rx * ry;
}

// ---- 7. Coverage masks and IoU ----------------------------------------------------------------------------
size_t Mask::count() const {
    size_t n = 0;
    for (uint8_t v : on) n += v != 0;
    return n;
}

Mask mask_from_histogram(const Histogram& h, uint32_t min_count) {
    Mask m;
    m.width = h.width;
    m.height = h.height;
    m.view = h.view;
    m.on.resize(h.counts.size());
    for (size_t i = 0; i < h.counts.size(); ++i) m.on[i] = h.counts[i] >= std::max<uint32_t>(1, min_count);
    return m;
}

Result<Mask> coverage_mask(const Ifs& ifs, int width, int height, const Bounds2& view, uint64_t points, uint64_t seed,
                           const glm::dmat4& projection) {
    using R = Result<Mask>;
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        return R::fail("mask size " + std::to_string(width) + "x" + std::to_string(height) + " must be 1..16384");
    if (!view.valid()) return R::fail("the view window must have finite xmin < xmax and ymin < ymax");
    ChaosOptions o;
    o.seed = seed;
    o.projection = projection;
    auto e = ChaosEngine::create(ifs, o);
    if (!e) return e.err();
    if (points == 0) points = std::max<uint64_t>(200000, uint64_t(width) * uint64_t(height) * 40);
    Histogram h = Histogram::make(width, height, view);
    e.value().run(h, points);
    return mask_from_histogram(h);
}

Mask dilate(const Mask& m, int radius) {
    if (radius <= 0) return m;
    Mask r = m;
    const int w = m.width, h = m.height;
    std::vector<uint8_t> tmp(m.on.size(), 0);
    for (int y = 0; y < h; ++y)  // horizontal pass
        for (int x = 0; x < w; ++x) {
            uint8_t v = 0;
            for (int dx = -radius; dx <= radius && !v; ++dx) {
                const int xx = x + dx;
                if (xx >= 0 && xx < w) v = m.on[size_t(y) * size_t(w) + size_t(xx)];
            }
            tmp[size_t(y) * size_t(w) + size_t(x)] = v ? 1 : 0;
        }
    for (int y = 0; y < h; ++y)  // vertical pass
        for (int x = 0; x < w; ++x) {
            uint8_t v = 0;
            for (int dy = -radius; dy <= radius && !v; ++dy) {
                const int yy = y + dy;
                if (yy >= 0 && yy < h) v = tmp[size_t(yy) * size_t(w) + size_t(x)];
            }
            r.on[size_t(y) * size_t(w) + size_t(x)] = v ? 1 : 0;
        }
    return r;
}

double iou(const Mask& a, const Mask& b) {
    if (a.width != b.width || a.height != b.height || a.on.size() != b.on.size()) return 0.0;
    size_t inter = 0, uni = 0;
    for (size_t i = 0; i < a.on.size(); ++i) {
        const bool x = a.on[i] != 0, y = b.on[i] != 0;
        inter += x && y;
        uni += x || y;
    }
    return uni == 0 ? 1.0 : double(inter) / double(uni);
}

}  // namespace tl
