// ifs.cpp — see ifs.hpp for the section index and conventions.
#include "ifs.hpp"

#include "display.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace tl {


// ---- 1. Maps ----------------------------------------------------------------------------------------
IfsMap IfsMap::from_2d(double a, double b, double c, double d, double e, double f, double p) {
    IfsMap m;
    m.m = {a, b, 0, c, d, 0, 0, 0, 1};
    m.t = {e, f, 0};
    m.p = p;
    return m;
}

IfsMap IfsMap::from_3d(const std::array<double, 12>& v, double p) {
    IfsMap m;
    for (int i = 0; i < 9; ++i) m.m[i] = v[i];
    m.t = {v[9], v[10], v[11]};
    m.p = p;
    return m;
}

Vec2 IfsMap::apply(Vec2 q) const { return Vec2(m[0] * q.x + m[1] * q.y + t[0], m[3] * q.x + m[4] * q.y + t[1]); }

glm::dvec3 IfsMap::apply(const glm::dvec3& q) const {
    return glm::dvec3(m[0] * q.x + m[1] * q.y + m[2] * q.z + t[0], m[3] * q.x + m[4] * q.y + m[5] * q.z + t[1],
                      m[6] * q.x + m[7] * q.y + m[8] * q.z + t[2]);
}

Mat3 to_mat3(const IfsMap& map) {
    Mat3 r(1.0);
    set(r, 0, 0, map.m[0]); set(r, 0, 1, map.m[1]); set(r, 0, 2, map.t[0]);
    set(r, 1, 0, map.m[3]); set(r, 1, 1, map.m[4]); set(r, 1, 2, map.t[1]);
    return r;
}

IfsMap map_from_mat3(const Mat3& m, double p) {
    return IfsMap::from_2d(at(m, 0, 0), at(m, 0, 1), at(m, 1, 0), at(m, 1, 1), at(m, 0, 2), at(m, 1, 2), p);
}

glm::dmat4 to_mat4(const IfsMap& map) {
    glm::dmat4 r(1.0);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) r[j][i] = map.m[i * 3 + j];  // GLM: r[col][row]
        r[3][i] = map.t[i];
    }
    return r;
}

glm::mat4 to_mat4f(const IfsMap& map) { return glm::mat4(to_mat4(map)); }

IfsMap map_from_mat4(const glm::dmat4& r, double p) {
    IfsMap m;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m.m[i * 3 + j] = r[j][i];
        m.t[i] = r[3][i];
    }
    m.p = p;
    return m;
}

IfsMap compose(const IfsMap& first, const IfsMap& then) {
    IfsMap r;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            double s = 0;
            for (int k = 0; k < 3; ++k) s += then.m[i * 3 + k] * first.m[k * 3 + j];
            r.m[i * 3 + j] = s;
        }
        double s = then.t[i];
        for (int k = 0; k < 3; ++k) s += then.m[i * 3 + k] * first.t[k];
        r.t[i] = s;
    }
    r.p = first.p * then.p;
    return r;
}

// ---- 2. Probability modes ---------------------------------------------------------------------------
std::string prob_mode_name(ProbMode m) {
    switch (m) {
        case ProbMode::Given: return "given";
        case ProbMode::Equal: return "equal";
        case ProbMode::Det: return "det";
    }
    return "given";
}

Result<ProbMode> parse_prob_mode(const std::string& s) {
    std::string l;
    for (char c : s) l += char(std::tolower(static_cast<unsigned char>(c)));
    if (l == "given" || l == "file") return ProbMode::Given;
    if (l == "equal") return ProbMode::Equal;
    if (l == "det" || l == "|det|" || l == "area") return ProbMode::Det;
    return Result<ProbMode>::fail("unknown probability mode '" + s + "': expected given, equal or det");
}

double linear_det(const IfsMap& map, int dim) {
    const auto& m = map.m;
    if (dim == 2) return m[0] * m[4] - m[1] * m[3];
    return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

std::vector<double> raw_weights(const Ifs& ifs) {
    std::vector<double> w;
    w.reserve(ifs.maps.size());
    for (const auto& m : ifs.maps) {
        switch (ifs.mode) {
            case ProbMode::Given: w.push_back(m.p > 0 ? m.p : 0.0); break;
            case ProbMode::Equal: w.push_back(1.0); break;
            case ProbMode::Det: {
                const double d = std::fabs(linear_det(m, ifs.dim));   // overflowed (inf): the largest weight
                w.push_back(std::isnan(d) ? kDetFloor : std::min(std::max(d, kDetFloor), std::numeric_limits<double>::max()));
                break;
            }
        }
    }
    return w;
}

Result<std::vector<double>> probabilities(const Ifs& ifs) {
    using R = Result<std::vector<double>>;
    if (ifs.maps.empty()) return R::fail("the IFS has no maps: add at least one map");
    std::vector<double> w = raw_weights(ifs);
    double top = 0;
    for (size_t i = 0; i < w.size(); ++i) {
        if (!std::isfinite(w[i]) || (ifs.mode == ProbMode::Given && !std::isfinite(ifs.maps[i].p)))
            return R::fail("map " + std::to_string(i + 1) + ": probability is not a finite number");
        top = std::max(top, w[i]);
    }
    if (!(top > 0)) return R::fail("probabilities sum to 0: give at least one map p > 0");
    // scaled by the largest weight first, so that weights near the top of the double range (1e308) cannot
    // overflow the sum
    double sum = 0;
    for (double& v : w) sum += (v /= top);
    for (double& v : w) v /= sum;
    return w;
}

// ---- 3. Validation and contractivity ------------------------------------------------------------------
namespace {
// Eigenvalues of a symmetric 3x3 matrix by cyclic Jacobi rotations.
std::array<double, 3> sym_eigen3(std::array<double, 9> a) {
    for (int sweep = 0; sweep < 50; ++sweep) {
        double off = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
        if (off < 1e-30) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                const double apq = a[p * 3 + q];
                if (std::fabs(apq) < 1e-300) continue;
                const double app = a[p * 3 + p], aqq = a[q * 3 + q];
                const double theta = (aqq - app) / (2 * apq);
                const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
                const double c = 1 / std::sqrt(t * t + 1), s = t * c;
                for (int k = 0; k < 3; ++k) {  // A <- Jᵀ A J
                    const double akp = a[k * 3 + p], akq = a[k * 3 + q];
                    a[k * 3 + p] = c * akp - s * akq;
                    a[k * 3 + q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p * 3 + k], aqk = a[q * 3 + k];
                    a[p * 3 + k] = c * apk - s * aqk;
                    a[q * 3 + k] = s * apk + c * aqk;
                }
            }
    }
    return {a[0], a[4], a[8]};
}

// AᵀA of the linear part (dim 2 uses the 2x2 block, rest zero).
std::array<double, 9> gram(const IfsMap& map, int dim) {
    std::array<double, 9> g{};
    for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) {
            double s = 0;
            for (int k = 0; k < dim; ++k) s += map.m[k * 3 + i] * map.m[k * 3 + j];
            g[i * 3 + j] = s;
        }
    return g;
}

// The largest |entry| of the linear part (NaN when one is NaN).
double largest_entry(const IfsMap& map, int dim) {
    double big = 0;
    for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) {
            const double v = std::fabs(map.m[size_t(i * 3 + j)]);
            if (std::isnan(v)) return v;
            big = std::max(big, v);
        }
    return big;
}

const char* coeff_letter(int dim, int k) {
    static const char* l2[] = {"a", "b", "c", "d", "e", "f", "p"};
    static const char* l3[] = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "p"};
    return dim == 2 ? l2[k] : l3[k];
}
}  // namespace

double contraction_factor(const IfsMap& map, int dim) {
    // Squares of entries beyond 1e150 overflow (and below 1e-150 underflow): such a linear part is
    // scaled to a largest entry of 1 first and the factor scaled back (1e300 -> 1e300, not inf).
    const double big = largest_entry(map, dim);
    if (std::isfinite(big) && big > 0 && (big > 1e150 || big < 1e-150)) {
        IfsMap scaled = map;
        for (double& v : scaled.m) v /= big;
        return big * contraction_factor(scaled, dim);
    }
    if (dim == 2) {
        const double a = map.m[0], b = map.m[1], c = map.m[3], d = map.m[4];
        const double s = a * a + b * b + c * c + d * d;
        const double det = a * d - b * c;
        const double disc = std::max(0.0, s * s - 4 * det * det);
        return std::sqrt(std::max(0.0, (s + std::sqrt(disc)) / 2));
    }
    auto e = sym_eigen3(gram(map, 3));
    return std::sqrt(std::max({0.0, e[0], e[1], e[2]}));
}

std::vector<double> contraction_factors(const Ifs& ifs) {
    std::vector<double> r;
    for (const auto& m : ifs.maps) r.push_back(contraction_factor(m, ifs.dim));
    return r;
}

std::string Validation::message() const {
    std::string s;
    for (const auto& e : errors) s += (s.empty() ? "" : "\n") + e;
    for (const auto& w : warnings) s += (s.empty() ? "" : "\n") + w.message;
    return s;
}

Error Validation::error() const {
    std::string s;
    for (const auto& e : errors) s += (s.empty() ? "" : "; ") + e;
    return Error{errors.empty() ? Errc::Invalid : code, s, -1};
}

namespace {
// splitmix64: the growth estimate's map choices (the same numbers in every build).
struct SplitMix {
    uint64_t s = 0x2545F4914F6CDD1DULL;
    uint64_t next() {
        uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    double unit() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1), 53 bits
};

// "1e300", or words when the factor is not a finite number.
std::string factor_text(double f) { return std::isfinite(f) ? display_short(f) : "more than 1e308"; }
// "×0.9" for e^rate, words beyond the double range.
std::string per_step_text(double rate) {
    if (!(rate < 709)) return "more than ×1e308";
    if (!(rate > -745)) return "×0";
    return "×" + display_short(std::exp(rate));
}
}  // namespace

Result<Growth> growth(const Ifs& ifs) {
    using R = Result<Growth>;
    if (ifs.maps.empty()) return R::fail("the IFS has no maps: add at least one map");
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        for (double v : ifs.maps[i].m)
            if (!std::isfinite(v)) return R::fail("map " + std::to_string(i + 1) + " has a coefficient that is not finite");
    }
    auto pr = probabilities(ifs);
    if (!pr) return pr.err();
    const std::vector<double>& p = pr.value();
    const int dim = ifs.dim == 3 ? 3 : 2;
    Growth g;
    bool similar = true;
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        if (!(p[i] > 0)) continue;
        const double r = contraction_factor(ifs.maps[i], dim);
        g.bound += p[i] * std::log(r);                   // r = 0 (a map onto one point): -inf, contracts
        if (g.worst < 0 || r > g.worst_factor) { g.worst = int(i); g.worst_factor = r; g.worst_p = p[i]; }
        similar = similar && similarity_ratio(ifs.maps[i], dim).has_value();
    }
    if (std::isnan(g.bound)) g.bound = std::numeric_limits<double>::infinity();   // inf (stretch) + -inf (collapse)
    g.rate = g.bound;
    if (g.bound < 0 || similar) return g;
    // The estimate: a unit vector carried by the linear parts of randomly chosen maps, renormalized each
    // step; the mean log of the stretches converges to λ (Furstenberg–Kesten).
    std::vector<double> cum(p.size());
    double acc = 0;
    for (size_t i = 0; i < p.size(); ++i) cum[i] = (acc += p[i]);
    SplitMix rng;
    double v[3] = {0.8017837257372732, 0.5345224838248488, 0.2672612419124244};   // (3, 2, 1)/√14: no axis
    if (dim == 2) { v[0] = 0.8320502943378437; v[1] = 0.5547001962252291; v[2] = 0; }   // (3, 2)/√13
    double sum = 0, sum2 = 0;
    int n = 0;
    double rate = 0;
    for (; n < kGrowthSteps; ++n) {
        const double u = rng.unit();
        size_t k = size_t(std::upper_bound(cum.begin(), cum.end(), u) - cum.begin());
        if (k >= p.size()) k = p.size() - 1;
        while (!(p[k] > 0) && k > 0) --k;                // rounding at the top of cum: a used map
        const auto& m = ifs.maps[k].m;
        double w[3] = {0, 0, 0}, top = 0;
        for (int i = 0; i < dim; ++i) {
            for (int j = 0; j < dim; ++j) w[i] += m[size_t(i * 3 + j)] * v[j];
            top = std::max(top, std::fabs(w[i]));
        }
        double len2 = 0;                                 // |w| without squaring 1e300
        for (int i = 0; i < dim; ++i) len2 += top > 0 ? (w[i] / top) * (w[i] / top) : 0;
        const double len = top * std::sqrt(len2);
        if (!(len > 0)) { rate = -std::numeric_limits<double>::infinity(); ++n; break; }   // collapsed
        if (!std::isfinite(len)) { rate = std::numeric_limits<double>::infinity(); ++n; break; }
        const double l = std::log(len);
        sum += l;
        sum2 += l * l;
        for (int i = 0; i < dim; ++i) v[i] = w[i] / len;
    }
    g.steps = n;
    if (n == kGrowthSteps) {
        rate = sum / n;
        const double var = std::max(0.0, sum2 / n - rate * rate);
        g.spread = 3 * std::sqrt(var / n);
    }
    g.rate = std::min(g.bound, rate);
    return g;
}

Validation validate(const Ifs& ifs) {
    Validation v;
    auto error = [&](Errc code, std::string message) {
        if (v.errors.empty()) v.code = code;
        v.errors.push_back(std::move(message));
    };
    if (ifs.dim != 2 && ifs.dim != 3) {
        error(Errc::Invalid, "dimension must be 2 or 3, not " + std::to_string(ifs.dim));
        return v;
    }
    if (ifs.maps.empty()) {
        error(Errc::Invalid, "the IFS has no maps: add at least one map");
        return v;
    }
    if (ifs.maps.size() > kMaxIfsMaps) {
        error(Errc::Budget, "the IFS has " + std::to_string(ifs.maps.size()) + " maps, more than the lab's limit of " +
                                std::to_string(kMaxIfsMaps) + ": use at most " + std::to_string(kMaxIfsMaps) + " maps");
        return v;
    }
    bool finite = true;
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        const auto& m = ifs.maps[i];
        std::vector<double> nums;
        if (ifs.dim == 2)
            nums = {m.m[0], m.m[1], m.m[3], m.m[4], m.t[0], m.t[1], m.p};
        else
            nums = {m.m[0], m.m[1], m.m[2], m.m[3], m.m[4], m.m[5], m.m[6], m.m[7], m.m[8], m.t[0], m.t[1], m.t[2], m.p};
        for (size_t k = 0; k < nums.size(); ++k)
            if (!std::isfinite(nums[k])) {
                error(Errc::Invalid, "map " + std::to_string(i + 1) + ": number " + std::to_string(k + 1) + " (" +
                                         coeff_letter(ifs.dim, int(k)) + ") is not finite");
                finite = false;
            }
        if (ifs.mode == ProbMode::Given && std::isfinite(m.p) && m.p < 0)
            v.warnings.push_back({WarnCode::NegativeProbability,
                                  "map " + std::to_string(i + 1) + ": negative probability " + display_short(m.p) + " is treated as 0"});
    }
    if (!finite) return v;
    bool in_range = true;
    for (size_t i = 0; i < ifs.maps.size(); ++i)
        for (int d = 0; d < ifs.dim; ++d) {
            const double t = ifs.maps[i].t[size_t(d)];
            if (std::fabs(t) <= kMaxIfsTranslation) continue;
            const int k = ifs.dim == 2 ? 4 + d : 9 + d;  // index of the number in the row
            error(Errc::Range, "map " + std::to_string(i + 1) + ": number " + std::to_string(k + 1) + " (" +
                                   coeff_letter(ifs.dim, k) + ") = " + display_short(t) +
                                   " is too large: the lab keeps every translation within ±" +
                                   display_short(kMaxIfsTranslation) + " (it draws in single precision); scale the IFS down");
            in_range = false;
        }
    if (!in_range) return v;
    auto p = probabilities(ifs);
    if (!p) error(Errc::Invalid, p.error());
    std::optional<Growth> g;
    if (p) {
        auto gr = growth(ifs);
        if (gr) g = gr.value();
    }
    if (g && g->runs_away()) {
        const int w = g->worst;
        const std::string mw = "map " + std::to_string(w + 1);
        error(Errc::Degenerate,
              "the IFS has no bounded attractor: " + mw + " stretches by " + factor_text(g->worst_factor) +
                  " and is chosen with probability " + display_short(g->worst_p) + ", so on average the maps stretch by " +
                  std::string(g->estimated() ? "about " : "") + per_step_text(g->rate) +
                  " per step and the points run away. Make " + mw + " contract (factor < 1) or lower its probability");
    }
    for (size_t i = 0; i < ifs.maps.size(); ++i) {
        const double f = contraction_factor(ifs.maps[i], ifs.dim);
        if (!(f < 1.0)) {
            v.non_contractive.push_back({int(i), f});
            std::string why = "points that run away are dropped";
            if (p && !(p.value()[i] > 0)) {
                why = "its probability is 0, so the chaos game never uses it (the deterministic levels do)";
            } else if (g && g->runs_away()) {
                why = "see the error above";
            } else if (g && g->rate < -kGrowthTolerance) {
                const std::string how = g->estimated() ? "about " : g->rate == g->bound && g->bound < 0 ? "at most " : "";
                why = "the maps still contract on average (" + how + per_step_text(g->rate) +
                      " per step), so the picture is drawn and points that run away are dropped";
            } else if (g) {
                why = "on average the maps neither contract nor stretch, so the points wander; those that run away are dropped";
            }
            v.warnings.push_back({WarnCode::NonContractive, "map " + std::to_string(i + 1) + " does not contract: factor " +
                                                                 factor_text(f) + " (>= 1); " + why});
        }
    }
    return v;
}

// ---- 4. Similarity dimension -----------------------------------------------------------------------------
std::optional<double> similarity_ratio(const IfsMap& map, int dim, double tol) {
    if (dim != 2 && dim != 3) return std::nullopt;
    const double big = largest_entry(map, dim);          // scaled like contraction_factor(): 1e300 I has ratio 1e300
    if (std::isfinite(big) && big > 0 && (big > 1e150 || big < 1e-150)) {
        IfsMap scaled = map;
        for (double& v : scaled.m) v /= big;
        auto r = similarity_ratio(scaled, dim, tol);
        if (r) *r *= big;
        return r;
    }
    auto g = gram(map, dim);
    double tr = 0;
    for (int i = 0; i < dim; ++i) tr += g[i * 3 + i];
    const double r2 = tr / dim;
    if (!(r2 > 0) || !std::isfinite(r2)) return std::nullopt;
    for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) {
            const double want = i == j ? r2 : 0.0;
            if (std::fabs(g[i * 3 + j] - want) > tol * r2) return std::nullopt;
        }
    return std::sqrt(r2);
}

std::optional<double> similarity_dimension(const Ifs& ifs) {
    if (ifs.maps.empty()) return std::nullopt;
    std::vector<double> r;
    for (const auto& m : ifs.maps) {
        auto s = similarity_ratio(m, ifs.dim);
        if (!s || !(*s < 1.0)) return std::nullopt;
        r.push_back(*s);
    }
    auto f = [&](double s) {
        double sum = 0;
        for (double ri : r) sum += std::pow(ri, s);
        return sum - 1;
    };
    if (r.size() == 1) return 0.0;
    double lo = 0, hi = 1;
    while (f(hi) > 0 && hi < 1e6) hi *= 2;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        (f(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// ---- 5. Bounds ---------------------------------------------------------------------------------------------
bool Bounds2::valid() const {
    return std::isfinite(xmin) && std::isfinite(xmax) && std::isfinite(ymin) && std::isfinite(ymax) && xmax > xmin &&
           ymax > ymin && std::isfinite(xmax - xmin) && std::isfinite(ymax - ymin);
}

Bounds2 Bounds2::padded(double fraction) const {
    const double dx = width() * fraction, dy = height() * fraction;
    return Bounds2{xmin - dx, xmax + dx, ymin - dy, ymax + dy};
}

Bounds2 Bounds2::with_aspect(double aspect) const {
    Bounds2 b = *this;
    if (!(aspect > 0) || !std::isfinite(aspect)) return b;
    const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
    double w = width(), h = height();
    if (w / h < aspect) w = h * aspect; else h = w / aspect;
    b.xmin = cx - w / 2; b.xmax = cx + w / 2;
    b.ymin = cy - h / 2; b.ymax = cy + h / 2;
    return b;
}

Result<Bounds2> parse_bounds(const std::string& s) {
    using R = Result<Bounds2>;
    const std::string q = "bounds " + display_quoted(s);
    double v[4];
    const char* p = s.c_str();
    for (int i = 0; i < 4; ++i) {
        while (*p == ' ') ++p;
        char* end = nullptr;
        v[i] = std::strtod(p, &end);
        if (end == p) return R::fail(q + ": expected 4 numbers xmin,xmax,ymin,ymax", int(p - s.c_str()) + 1);
        p = end;
        while (*p == ' ') ++p;
        if (i < 3) {
            if (*p != ',') return R::fail(q + ": expected ',' after number " + std::to_string(i + 1), int(p - s.c_str()) + 1);
            ++p;
        }
    }
    if (*p != '\0') return R::fail(q + ": unexpected text after 4 numbers", int(p - s.c_str()) + 1);
    Bounds2 b{v[0], v[1], v[2], v[3]};
    if (!b.valid()) return R::fail(q + ": need finite xmin < xmax and ymin < ymax");
    return b;
}

bool Bounds3::valid() const {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || hi[i] < lo[i]) return false;
    return true;
}

}  // namespace tl
