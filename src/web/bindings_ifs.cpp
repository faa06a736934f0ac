// bindings_ifs.cpp — embind bindings of the IFS core (ifs.hpp, ifs_file.hpp, chaos.hpp, hutchinson.hpp,
// tonemap.hpp, camera3d.hpp) and the IFS renderers (ifs_renderer.hpp), for web/js/ifs*.js and bench.js.
//
// Design note
//   * Same conventions as bindings_core.cpp: plain JS objects built with emscripten::val, never registered
//     value types or std::vector; every function that can fail returns { ok: false, error, … } (exception
//     catching is off in wasm). All names carry an "ifs"/"Ifs" prefix so they cannot clash with the other
//     binding files.
//   * An IFS crosses as (rows, dim, mode): rows is a flat JS array (or Float64Array) of Fractint rows,
//     7 numbers per 2D map (a b c d e f p) or 13 per 3D map (a … l p); mode is "given" | "equal" | "det".
//     The JS side owns the editable model (undo/redo, the numeric editor); C++ owns everything numeric.
//   * Big buffers (histograms, images) cross as typed-array VIEWS of wasm memory (typed_memory_view):
//     no copy, but a view is invalidated when memory grows, so JS takes a fresh view right before use and
//     copies out (slice) anything it keeps. Workers send their histogram deltas as transferred copies; the
//     main thread writes them into the lab's scratch view and calls mergeScratch (core merge()).
//   * Classes: IfsLab2D (canvas + histogram + engine: the 2D page and its live preview), IfsChaosJob (no GL:
//     one engine into its own histogram — what each Web Worker and the benchmark run), IfsLab3D (canvas +
//     orbit camera + points/cubes). Module functions: ifsParse, ifsWrite, ifsInfo, ifsPieceCount,
//     ifsBenchOneWalker, ifsChaosPoints (parity), ifsMapColours, ifsFrameView.
//
// Section index
//   1. Marshalling helpers (rows <-> Ifs, info objects)
//   2. Module functions (parse, write, info, parity, one-walker benchmark)
//   3. IfsChaosJob (worker / benchmark engine)
//   4. IfsLab2D
//   5. IfsLab3D
//   6. EMSCRIPTEN_BINDINGS
#include <emscripten/bind.h>
#include <emscripten/emscripten.h>
#include <emscripten/val.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "camera3d.hpp"
#include "chaos.hpp"
#include "cube_mesh.hpp"
#include "hutchinson.hpp"
#include "ifs.hpp"
#include "ifs_file.hpp"
#include "ifs_renderer.hpp"
#include "tonemap.hpp"

using emscripten::val;

namespace {

constexpr double kMaxRunPerCall = 50e6;      // points per run() call: keeps one call well under a second
constexpr size_t kMaxCubes = 400000;         // Menger level 4 = 160,000 fits; level 5 (3.2 M) does not
constexpr size_t kCoarseAbove = 20000;       // more cubes than this: level k-1 is kept for camera moves
constexpr size_t kMax2dPieces = 300000;      // deterministic 2D levels
constexpr size_t kMaxAdaptivePieces = 3000000;  // adaptive deterministic pieces (fern at 1 px on 800x600: ~1 M)
constexpr int kMaxPlanes = 12;               // per-map colour planes (more maps fold into the last one)
constexpr int kMaxImageSide = 8192;          // PNG export

// ---- 1. Marshalling helpers ------------------------------------------------------------------------
val failure(const std::string& message) {
    val o = val::object();
    o.set("ok", false);
    o.set("error", message);
    return o;
}

val string_array(const std::vector<std::string>& v) {
    val a = val::array();
    for (size_t i = 0; i < v.size(); ++i) a.set(i, v[i]);
    return a;
}

val number_array(const std::vector<double>& v) {
    val a = val::array();
    for (size_t i = 0; i < v.size(); ++i) a.set(i, v[i]);
    return a;
}

// rows (flat array, 7 or 13 per map) -> Ifs. Errors name the map and the coefficient.
tl::Result<tl::Ifs> ifs_from_rows(const val& rows, int dim, const std::string& mode) {
    using R = tl::Result<tl::Ifs>;
    if (dim != 2 && dim != 3) return R::fail("dimension must be 2 or 3");
    std::vector<double> v = emscripten::convertJSArrayToNumberVector<double>(rows);
    const size_t per = dim == 2 ? 7 : 13;
    if (v.empty()) return R::fail("the IFS has no maps: add at least one map");
    if (v.size() % per != 0) return R::fail("each map needs " + std::to_string(per) + " numbers");
    auto pm = tl::parse_prob_mode(mode);
    if (!pm.ok()) return R::fail(pm.error());
    tl::Ifs ifs;
    ifs.dim = dim;
    ifs.mode = pm.value();
    for (size_t i = 0; i < v.size(); i += per) {
        if (dim == 2) {
            ifs.maps.push_back(tl::IfsMap::from_2d(v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4], v[i + 5], v[i + 6]));
        } else {
            std::array<double, 12> a{};
            std::copy(v.begin() + i, v.begin() + i + 12, a.begin());
            ifs.maps.push_back(tl::IfsMap::from_3d(a, v[i + 12]));
        }
    }
    return ifs;
}

// Ifs -> flat rows in Fractint order.
val rows_of(const tl::Ifs& ifs) {
    val a = val::array();
    unsigned k = 0;
    for (const auto& m : ifs.maps) {
        if (ifs.dim == 2) {
            const double r[7] = {m.a(), m.b(), m.c(), m.d(), m.e(), m.f(), m.p};
            for (double x : r) a.set(k++, x);
        } else {
            for (int i = 0; i < 9; ++i) a.set(k++, m.m[i]);
            for (int i = 0; i < 3; ++i) a.set(k++, m.t[i]);
            a.set(k++, m.p);
        }
    }
    return a;
}

// Everything the info panel shows: validation, probabilities, contraction factors, dimension.
val info_of(const tl::Ifs& ifs) {
    val o = val::object();
    const tl::Validation v = tl::validate(ifs);
    o.set("ok", v.ok());
    o.set("errors", string_array(v.errors));
    o.set("warnings", string_array(v.warnings));
    o.set("error", v.errors.empty() ? std::string() : v.errors.front());
    auto p = tl::probabilities(ifs);
    o.set("probabilities", p.ok() ? number_array(p.value()) : val::array());
    o.set("contraction", number_array(tl::contraction_factors(ifs)));
    val nc = val::array();
    for (size_t i = 0; i < v.non_contractive.size(); ++i) {
        val e = val::object();
        e.set("index", v.non_contractive[i].index);
        e.set("factor", v.non_contractive[i].factor);
        nc.set(i, e);
    }
    o.set("nonContractive", nc);
    auto dim = tl::similarity_dimension(ifs);
    o.set("dimension", dim ? val(*dim) : val::null());
    std::vector<double> dets;
    for (const auto& m : ifs.maps) dets.push_back(tl::linear_det(m, ifs.dim));
    o.set("det", number_array(dets));
    o.set("mapCount", int(ifs.maps.size()));
    return o;
}

val bounds_object(const tl::Bounds2& b) {
    val o = val::object();
    o.set("xmin", b.xmin); o.set("xmax", b.xmax); o.set("ymin", b.ymin); o.set("ymax", b.ymax);
    return o;
}

// ---- 2. Module functions ------------------------------------------------------------------------------
// ifsParse(text) -> { ok, entries: [{ name, dim, rows, warnings }], warnings } or
//                   { ok: false, error, line, column, entry, expected, found }
val ifs_parse(const std::string& text) {
    const tl::IfsReadOutcome out = tl::read_ifs_detailed(text);
    if (!out.ok) {
        val o = failure(out.error.message());
        o.set("line", out.error.line);
        o.set("column", out.error.column);
        o.set("entry", out.error.entry);
        o.set("expected", out.error.expected);
        o.set("found", out.error.found);
        return o;
    }
    val o = val::object();
    o.set("ok", true);
    val entries = val::array();
    for (size_t i = 0; i < out.file.entries.size(); ++i) {
        const tl::Ifs& e = out.file.entries[i];
        val x = val::object();
        x.set("name", e.name);
        x.set("dim", e.dim);
        x.set("rows", rows_of(e));
        x.set("warnings", string_array(e.warnings));
        entries.set(i, x);
    }
    o.set("entries", entries);
    o.set("warnings", string_array(out.file.warnings));
    return o;
}

// ifsWrite(name, rows, dim, mode) -> { ok, text }
val ifs_write(const std::string& name, const val& rows, int dim, const std::string& mode) {
    auto r = ifs_from_rows(rows, dim, mode);
    if (!r.ok()) return failure(r.error());
    tl::Ifs ifs = r.value();
    ifs.name = name.empty() ? "untitled" : name;
    val o = val::object();
    o.set("ok", true);
    o.set("text", tl::write_ifs_entry(ifs));
    return o;
}

val ifs_info(const val& rows, int dim, const std::string& mode) {
    auto r = ifs_from_rows(rows, dim, mode);
    if (!r.ok()) return failure(r.error());
    return info_of(r.value());
}

// ifsPieceCount(maps, level, cap) -> { ok, count, error }
val ifs_piece_count(int maps, int level, double cap) {
    auto r = tl::piece_count(size_t(std::max(0, maps)), level, size_t(std::max(1.0, cap)));
    if (!r.ok()) return failure(r.error());
    val o = val::object();
    o.set("ok", true);
    o.set("count", double(r.value()));
    return o;
}

// The parity reference: the first n points of the double-precision one-walker game (and the lab
// engine's float points), with their fingerprints.
val ifs_chaos_points(const val& rows, int dim, double seed, int n, int burn_in) {
    auto r = ifs_from_rows(rows, dim, "given");
    if (!r.ok()) return failure(r.error());
    n = std::clamp(n, 1, 100000);
    auto pts = tl::chaos_points(r.value(), uint64_t(seed), size_t(n), burn_in);
    if (!pts.ok()) return failure(pts.error());
    val o = val::object();
    o.set("ok", true);
    o.set("fingerprint", tl::points_fingerprint(pts.value()));
    o.set("points", number_array(pts.value()));
    tl::ChaosOptions opt;
    opt.seed = uint64_t(seed);
    opt.burn_in = burn_in;
    auto eng = tl::ChaosEngine::create(r.value(), opt);
    if (eng.ok()) {
        std::vector<float> s = eng.value().sample(size_t(n));
        o.set("engineFingerprint", tl::points_fingerprint(s));
    }
    return o;
}

// The benchmark baseline: the core's one-walker scalar loop (run_one_walker) into a w×h histogram over
// the given view, as `transformlab bench` does natively. Returns { ok, plotted, covered } (JS times it).
val ifs_bench_one_walker(const val& rows, int dim, double n, double xmin, double xmax, double ymin, double ymax,
                         int w, int h, double seed) {
    auto r = ifs_from_rows(rows, dim, "given");
    if (!r.ok()) return failure(r.error());
    tl::Bounds2 b{xmin, xmax, ymin, ymax};
    if (!b.valid() || w < 1 || h < 1 || w > 8192 || h > 8192) return failure("bad view or histogram size");
    tl::Histogram hist = tl::Histogram::make(w, h, b);
    auto res = tl::run_one_walker(r.value(), hist, uint64_t(std::max(1.0, n)), uint64_t(seed));
    if (!res.ok()) return failure(res.error());
    val o = val::object();
    o.set("ok", true);
    o.set("plotted", double(res.value()));
    o.set("covered", double(hist.covered()));
    return o;
}

// frameView(xmin, xmax, ymin, ymax, w, h, margin) -> the core's frame_view (bench and tests use it)
val ifs_frame_view(double xmin, double xmax, double ymin, double ymax, int w, int h, double margin) {
    return bounds_object(tl::frame_view(tl::Bounds2{xmin, xmax, ymin, ymax}, std::max(1, w), std::max(1, h), margin));
}

// Lab map colours (the palette of colour-by-map) as CSS strings, so the SVG overlay matches.
val ifs_map_colours(int n) {
    val a = val::array();
    const auto pal = tl::map_palette(std::clamp(n, 1, 256));
    for (size_t i = 0; i < pal.size(); ++i) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", pal[i][0], pal[i][1], pal[i][2]);
        a.set(i, std::string(buf));
    }
    return a;
}

tl::ToneOptions tone_from(const std::string& mode, double gamma, double brightness) {
    tl::ToneOptions t;
    auto m = tl::parse_tone_mode(mode);
    t.mode = m.ok() ? m.value() : tl::ToneMode::ColorByMap;
    t.gamma = std::isfinite(gamma) && gamma > 0 ? gamma : 2.2;
    t.brightness = std::isfinite(brightness) && brightness >= 0 ? brightness : 1.0;
    if (t.mode == tl::ToneMode::ColorByMap || t.mode == tl::ToneMode::Density) {
        t.background = {12, 14, 22};
    }
    return t;
}

// ---- Fast tone mapping for the live preview ---------------------------------------------------------
// The same formula as the core's tonemap() (tonemap.hpp), but v(c) comes from a lookup table over the
// distinct counts (log1p and pow once per count value, not once per pixel) and the per-map colour mix
// runs only on visited pixels: ~10× cheaper, which is what keeps the drag preview interactive.
// ifs-parity.spec.mjs checks it against the core's tonemap() (IfsLab2D.toneCheck: max channel difference).
void fast_tonemap(const tl::Histogram& h, const tl::ToneOptions& o, std::vector<uint8_t>& out,
                  std::vector<float>& lut) {
    const size_t n = h.counts.size();
    out.resize(n * 4);
    const uint32_t m = h.max_count();
    const double gamma = (o.gamma > 0 && std::isfinite(o.gamma)) ? o.gamma : 2.2;
    const double bright = (o.brightness >= 0 && std::isfinite(o.brightness)) ? o.brightness : 1.0;
    const double inv = m > 0 ? 1.0 / std::log1p(double(m)) : 0.0;
    const double g = 1.0 / gamma;
    auto vof = [&](uint32_t c) {
        return float(std::clamp(std::pow(std::log1p(double(c)) * inv, g) * bright, 0.0, 1.0));
    };
    const uint32_t lut_n = std::min<uint32_t>(m, 1u << 16);
    lut.resize(size_t(lut_n) + 1);
    lut[0] = 0.0f;
    for (uint32_t c = 1; c <= lut_n; ++c) lut[c] = vof(c);
    tl::ToneMode mode = o.mode;
    if (mode == tl::ToneMode::ColorByMap && h.planes == 0) mode = tl::ToneMode::Density;
    const std::vector<tl::Rgb8> pal = o.palette.empty() ? tl::map_palette(std::max(1, h.planes)) : o.palette;
    const double floor = std::isfinite(o.ink_floor) ? std::clamp(o.ink_floor, 0.0, 1.0) : 0.55;
    const uint8_t bg[3] = {o.background[0], o.background[1], o.background[2]};
    const uint8_t paper[3] = {o.paper[0], o.paper[1], o.paper[2]};
    auto round8 = [](double x) { return uint8_t(std::lround(std::clamp(x, 0.0, 255.0))); };
    for (size_t i = 0; i < n; ++i) {
        uint8_t* px = &out[i * 4];
        px[3] = 255;
        const uint32_t c = h.counts[i];
        if (c == 0) {
            const uint8_t* b = mode == tl::ToneMode::Ink ? paper : bg;
            px[0] = b[0]; px[1] = b[1]; px[2] = b[2];
            continue;
        }
        const double v = c <= lut_n ? lut[c] : vof(c);
        if (mode == tl::ToneMode::Ink) {
            const double t = floor + (1 - floor) * v;
            for (int k = 0; k < 3; ++k) px[k] = uint8_t(std::lround(o.paper[size_t(k)] + (double(o.ink[size_t(k)]) - o.paper[size_t(k)]) * t));
            continue;
        }
        double col[3] = {double(o.colour[0]), double(o.colour[1]), double(o.colour[2])};
        if (mode == tl::ToneMode::ColorByMap) {
            double acc[3] = {0, 0, 0}, tot = 0;
            for (int k = 0; k < h.planes; ++k) {
                const double w = h.map_counts[size_t(k) * n + i];
                if (w == 0) continue;
                const tl::Rgb8& pc = pal[size_t(k) % pal.size()];
                acc[0] += w * pc[0]; acc[1] += w * pc[1]; acc[2] += w * pc[2];
                tot += w;
            }
            if (tot > 0) { col[0] = acc[0] / tot; col[1] = acc[1] / tot; col[2] = acc[2] / tot; }
        }
        for (int k = 0; k < 3; ++k) px[k] = round8(bg[k] + (col[k] - bg[k]) * v);
    }
}

// ---- 3. IfsChaosJob -------------------------------------------------------------------------------------
// One ChaosEngine into its own histogram. A Web Worker holds one; the benchmark holds one per worker.
class IfsChaosJob {
public:
    // setup(rows, dim, mode, xmin, xmax, ymin, ymax, width, height, planes, seed) -> { ok, error }
    val setup(const val& rows, int dim, const std::string& mode, double xmin, double xmax, double ymin,
              double ymax, int width, int height, int planes, double seed) {
        auto r = ifs_from_rows(rows, dim, mode);
        if (!r.ok()) return failure(r.error());
        tl::Bounds2 b{xmin, xmax, ymin, ymax};
        if (!b.valid()) return failure("the view window is empty or not finite");
        if (width < 1 || height < 1 || width > 8192 || height > 8192) return failure("histogram size out of range");
        tl::ChaosOptions opt;
        opt.seed = uint64_t(seed);
        auto e = tl::ChaosEngine::create(r.value(), opt);
        if (!e.ok()) return failure(e.error());
        engine_ = std::make_unique<tl::ChaosEngine>(std::move(e.value()));
        hist_ = tl::Histogram::make(width, height, b, std::clamp(planes, 0, kMaxPlanes));
        val o = val::object();
        o.set("ok", true);
        return o;
    }
    double run(double n) {  // plots n more points; returns points computed so far in this histogram
        if (!engine_ || !(n > 0)) return 0;
        engine_->run(hist_, uint64_t(std::min(n, kMaxRunPerCall)));
        return double(hist_.points());
    }
    void clear() { hist_.clear(); }
    val counts() { return val(emscripten::typed_memory_view(hist_.counts.size(), hist_.counts.data())); }
    val mapCounts() { return val(emscripten::typed_memory_view(hist_.map_counts.size(), hist_.map_counts.data())); }
    double plotted() const { return double(hist_.plotted); }
    double outside() const { return double(hist_.outside); }
    double runaway() const { return double(hist_.runaway); }
    double covered() const { return double(hist_.covered()); }
    std::string fingerprint() const { return tl::counts_fingerprint(hist_.counts); }   // parity with `points --histogram`

private:
    std::unique_ptr<tl::ChaosEngine> engine_;
    tl::Histogram hist_;
};

// ---- 4. IfsLab2D ------------------------------------------------------------------------------------------
class IfsLab2D {
public:
    explicit IfsLab2D(const std::string& selector) : renderer_(selector) {}
    bool ok() const { return renderer_.ok(); }
    std::string glError() const { return renderer_.error(); }

    // Replace the IFS. On error the previous IFS stays (and keeps rendering). Returns info_of().
    val setIfs(const val& rows, const std::string& mode) {
        auto r = ifs_from_rows(rows, 2, mode);
        if (!r.ok()) return failure(r.error());
        val info = info_of(r.value());
        if (!tl::validate(r.value()).ok()) return info;
        tl::ChaosOptions opt;
        opt.seed = seed_;
        auto e = tl::ChaosEngine::create(r.value(), opt);
        if (!e.ok()) return failure(e.error());
        ifs_ = r.value();
        engine_ = std::make_unique<tl::ChaosEngine>(std::move(e.value()));
        has_ifs_ = true;
        return info;
    }

    // The attractor's bounds (chaos game), grown to include the unit square and every map's image of it
    // (the handles), framed to the canvas aspect. Sets and returns the view.
    val frame(bool include_handles) {
        if (!has_ifs_) return failure("no IFS");
        fit();
        auto b = tl::attractor_bounds(ifs_, 60000, 3);
        tl::Bounds2 box = b.ok() ? b.value() : tl::Bounds2{0, 1, 0, 1};
        if (include_handles) {
            auto grow = [&](tl::Vec2 q) {
                if (!std::isfinite(q.x) || !std::isfinite(q.y)) return;
                box.xmin = std::min(box.xmin, q.x); box.xmax = std::max(box.xmax, q.x);
                box.ymin = std::min(box.ymin, q.y); box.ymax = std::max(box.ymax, q.y);
            };
            for (const auto& c : tl::unit_square()) {
                grow(c);
                for (const auto& m : ifs_.maps) grow(m.apply(c));
            }
        }
        if (!(box.width() > 1e-9)) { box.xmin -= 0.5; box.xmax += 0.5; }
        if (!(box.height() > 1e-9)) { box.ymin -= 0.5; box.ymax += 0.5; }
        view_ = tl::frame_view(box, width_, height_, 0.06);
        reset_histogram();
        return bounds_object(view_);
    }
    void setView(double xmin, double xmax, double ymin, double ymax) {
        tl::Bounds2 b{xmin, xmax, ymin, ymax};
        if (!b.valid()) return;
        fit();
        view_ = b.with_aspect(double(width_) / double(height_));
        reset_histogram();
    }
    val view() const { return bounds_object(view_); }
    void setTone(const std::string& mode, double gamma, double brightness) { tone_ = tone_from(mode, gamma, brightness); }
    void setSeed(double s) { seed_ = uint64_t(std::max(1.0, s)); if (engine_) engine_->reseed(seed_); }
    // Histogram pixels per canvas pixel, 1/scale (1..4): 2 while dragging = a quarter of the pixels to
    // tone-map and upload; the texture is drawn with linear filtering. Takes effect at the next clear().
    void setScale(int s) { scale_ = std::clamp(s, 1, 4); }

    // Fit the canvas, clear the histogram (keeps view and IFS) and restart the walkers.
    void clear() {
        fit();
        reset_histogram();
        if (engine_) engine_->reseed(seed_);
    }
    // n more chaos-game points into the histogram (progressive); returns the points so far.
    double run(double n) {
        if (!engine_ || !(n > 0)) return double(hist_.points());
        engine_->run(hist_, uint64_t(std::min(n, kMaxRunPerCall)));
        return double(hist_.points());
    }
    // Deterministic algorithm: level k from the unit square ("square") or triangle ("triangle"),
    // rasterized into the (cleared) histogram. { ok, pieces, error }.
    val showLevel(int level, const std::string& start) {
        if (!has_ifs_) return failure("no IFS");
        fit();
        reset_histogram();
        const tl::Polygon shape = start == "triangle" ? tl::unit_triangle() : tl::unit_square();
        auto lv = tl::hutchinson_level(ifs_, shape, level, kMax2dPieces);
        if (!lv.ok()) return failure(lv.error());
        tl::rasterize_level(lv.value(), hist_);
        val o = val::object();
        o.set("ok", true);
        o.set("pieces", double(lv.value().pieces.size()));
        return o;
    }
    // Adaptive deterministic algorithm: every image of the attractor's bounding box split until it
    // is at most `pixels` pixels across, rasterized into the (cleared) histogram. With `coarser` a size
    // whose piece count passes the cap is doubled (up to 32 px) until one fits.
    // { ok, pieces, minLevel, maxLevel, pixels (the size used), cap, error }. The previous picture
    // stays on error (the cap, a map that does not contract).
    val showAdaptive(double pixels, bool coarser) {
        if (!has_ifs_) return failure("no IFS");
        if (!(pixels >= 0.25 && pixels <= 64)) return failure("the piece size must be between 0.25 and 64 pixels");
        fit();
        tl::Histogram h = tl::Histogram::make(width_, height_, view_, std::min<int>(int(ifs_.maps.size()), kMaxPlanes));
        double used = 0;
        auto st = rasterize_adaptive_view(h, pixels, coarser ? 32.0 : pixels, used);
        if (!st.ok()) return failure(st.error());
        hist_ = std::move(h);
        val o = val::object();
        o.set("ok", true);
        o.set("pieces", double(st.value().pieces));
        o.set("minLevel", st.value().min_level);
        o.set("maxLevel", st.value().max_level);
        o.set("pixels", used);
        o.set("cap", double(kMaxAdaptivePieces));
        return o;
    }
    // Tone-map the histogram, upload it as the texture, draw the quad.
    void render() {
        if (!renderer_.ok() || hist_.width == 0) return;
        const double t0 = emscripten_get_now();
        fast_tonemap(hist_, tone_, image_, lut_);
        const double t1 = emscripten_get_now();
        renderer_.upload(image_.data(), hist_.width, hist_.height);
        renderer_.draw();
        tone_ms_ = t1 - t0;
        gl_ms_ = emscripten_get_now() - t1;
    }
    // Milliseconds of the last render(): { tone, gl } (CPU side; GL work may finish later).
    val renderTimings() const {
        val o = val::object();
        o.set("tone", tone_ms_);
        o.set("gl", gl_ms_);
        return o;
    }
    // Largest per-channel difference between the preview tone mapping and the core's tonemap() on the
    // current histogram (0 or 1 expected: rounding of float vs double v).
    int toneCheck() {
        std::vector<uint8_t> ref = tl::tonemap(hist_, tone_), fast;
        std::vector<float> lut;
        fast_tonemap(hist_, tone_, fast, lut);
        if (ref.size() != fast.size()) return 255;
        int worst = 0;
        for (size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::abs(int(ref[i]) - int(fast[i])));
        return worst;
    }
    double points() const { return double(hist_.points()); }
    double plotted() const { return double(hist_.plotted); }
    double runaway() const { return double(hist_.runaway); }
    int width() const { return width_; }
    int height() const { return height_; }
    int planes() const { return hist_.planes; }

    // Worker merge: JS writes a delta into these views (same layout), then calls mergeScratch.
    val scratchCounts() {
        scratch_.counts.resize(hist_.counts.size());
        return val(emscripten::typed_memory_view(scratch_.counts.size(), scratch_.counts.data()));
    }
    val scratchMapCounts() {
        scratch_.map_counts.resize(hist_.map_counts.size());
        return val(emscripten::typed_memory_view(scratch_.map_counts.size(), scratch_.map_counts.data()));
    }
    bool mergeScratch(double plotted, double outside, double runaway) {
        scratch_.width = hist_.width; scratch_.height = hist_.height; scratch_.view = hist_.view;
        scratch_.planes = hist_.planes;
        scratch_.counts.resize(hist_.counts.size());
        scratch_.map_counts.resize(hist_.map_counts.size());
        scratch_.plotted = uint64_t(plotted); scratch_.outside = uint64_t(outside); scratch_.runaway = uint64_t(runaway);
        return tl::merge(hist_, scratch_).ok();
    }

    // PNG export: the current view at width×height with `points` chaos-game points (or level k when
    // level >= 0, or the adaptive algorithm down to `adaptive_pixels` export pixels when that is > 0),
    // tone-mapped. { ok, width, height, rgba: Uint8Array (a copy) }.
    val exportImage(int w, int h, double points, int level, const std::string& start, double adaptive_pixels) {
        if (!has_ifs_) return failure("no IFS");
        if (w < 16 || h < 16 || w > kMaxImageSide || h > kMaxImageSide)
            return failure("the image size must be between 16 and " + std::to_string(kMaxImageSide) + " pixels");
        tl::Histogram hist = tl::Histogram::make(w, h, view_.with_aspect(double(w) / double(h)),
                                                 std::min<int>(int(ifs_.maps.size()), kMaxPlanes));
        const tl::Polygon shape = start == "triangle" ? tl::unit_triangle() : tl::unit_square();
        if (level >= 0) {
            auto lv = tl::hutchinson_level(ifs_, shape, level, kMax2dPieces);
            if (!lv.ok()) return failure(lv.error());
            tl::rasterize_level(lv.value(), hist);
        } else if (adaptive_pixels > 0) {   // the adaptive algorithm in export pixels, coarser only if the cap says so
            double used = 0;
            auto st = rasterize_adaptive_view(hist, adaptive_pixels, 64.0, used);
            if (!st.ok()) return failure(st.error());
        } else {
            tl::ChaosOptions opt;
            opt.seed = seed_;
            auto e = tl::ChaosEngine::create(ifs_, opt);
            if (!e.ok()) return failure(e.error());
            e.value().run(hist, uint64_t(std::clamp(points, 1000.0, 200e6)));
        }
        export_ = tl::tonemap(hist, tone_);
        val o = val::object();
        o.set("ok", true);
        o.set("width", w);
        o.set("height", h);
        val view = val(emscripten::typed_memory_view(export_.size(), export_.data()));
        o.set("rgba", view.call<val>("slice"));
        return o;
    }

private:
    // The adaptive algorithm from the attractor's bounding box (it contains the attractor, so the
    // pieces cover it; a unit square far from it would only sample it) into h, pieces at most
    // `pixels` of h's pixels across. While the piece count passes the cap and the size is below
    // `max_pixels`, the size doubles: found by counting (count_adaptive) before anything is drawn.
    // `used` receives the size drawn with.
    tl::Result<tl::AdaptiveStats> rasterize_adaptive_view(tl::Histogram& h, double pixels, double max_pixels,
                                                          double& used) {
        auto box = tl::attractor_bounds(ifs_, 100000);
        if (!box.ok()) return tl::Result<tl::AdaptiveStats>::fail(box.error());
        const tl::Polygon start = tl::rect_polygon(box.value());
        const double unit = tl::pixel_size(h.view, h.width, h.height);
        used = pixels;
        while (used * 2 <= max_pixels) {
            auto n = tl::count_adaptive(ifs_, start, used * unit, kMaxAdaptivePieces);
            if (n.ok() || n.error().find("needs more than") == std::string::npos) break;
            used *= 2;
        }
        return tl::rasterize_adaptive(ifs_, start, used * unit, h, kMaxAdaptivePieces);
    }
    void fit() {
        int w = 1, h = 1;
        renderer_.fit(w, h);
        width_ = std::clamp((w + scale_ - 1) / scale_, 1, 4096);
        height_ = std::clamp((h + scale_ - 1) / scale_, 1, 4096);
    }
    void reset_histogram() {
        const int planes = has_ifs_ ? std::min<int>(int(ifs_.maps.size()), kMaxPlanes) : 0;
        if (hist_.width == width_ && hist_.height == height_ && hist_.planes == planes &&
            hist_.view.xmin == view_.xmin && hist_.view.xmax == view_.xmax &&
            hist_.view.ymin == view_.ymin && hist_.view.ymax == view_.ymax) {
            hist_.clear();
        } else {
            hist_ = tl::Histogram::make(width_, height_, view_, planes);
        }
    }

    tl::web::IfsImageRenderer renderer_;
    tl::Ifs ifs_;
    bool has_ifs_ = false;
    std::unique_ptr<tl::ChaosEngine> engine_;
    tl::Histogram hist_, scratch_;
    tl::Bounds2 view_;
    tl::ToneOptions tone_ = tone_from("color", 2.2, 1.0);
    std::vector<uint8_t> image_, export_;
    std::vector<float> lut_;
    double tone_ms_ = 0, gl_ms_ = 0;
    int width_ = 1, height_ = 1, scale_ = 1;
    uint64_t seed_ = 1;
};

// ---- 5. IfsLab3D ------------------------------------------------------------------------------------------
class IfsLab3D {
public:
    explicit IfsLab3D(const std::string& selector) : renderer_(selector) {}
    bool ok() const { return renderer_.ok(); }
    std::string glError() const { return renderer_.error(); }

    // Replace the IFS (3D rows); frames the camera on the attractor's box. Previous IFS stays on error.
    val setIfs(const val& rows, const std::string& mode) {
        auto r = ifs_from_rows(rows, 3, mode);
        if (!r.ok()) return failure(r.error());
        val info = info_of(r.value());
        if (!tl::validate(r.value()).ok()) return info;
        auto box = tl::attractor_bounds3(r.value(), 100000, 5);
        if (!box.ok()) return failure(box.error());
        ifs_ = r.value();
        box_ = box.value();
        for (int k = 0; k < 3; ++k)            // a flat attractor still gets a visible box
            if (box_.hi[k] - box_.lo[k] < 1e-6) { box_.lo[k] -= 0.005; box_.hi[k] += 0.005; }
        has_ifs_ = true;
        const glm::dvec3 c = (box_.lo + box_.hi) * 0.5;
        const double radius = glm::length(box_.hi - box_.lo) * 0.5;
        camera_.frame(c, radius);
        return info;
    }
    // n chaos-game points (capped at 2,000,000) as one static point buffer. { ok, count, error }
    val setPoints(double n) {
        if (!has_ifs_) return failure("no IFS");
        const size_t count = size_t(std::clamp(n, 1.0, 2e6));
        tl::ChaosOptions opt;
        opt.seed = 1;
        auto e = tl::ChaosEngine::create(ifs_, opt);
        if (!e.ok()) return failure(e.error());
        std::vector<float> xyz(count * 3);
        std::vector<uint8_t> maps(count);
        e.value().points(xyz.data(), count, maps.data());
        std::vector<float> xyzm;
        xyzm.reserve(count * 4);
        for (size_t i = 0; i < count; ++i) {
            const float x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
            if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
            xyzm.insert(xyzm.end(), {x, y, z, float(maps[i])});
        }
        renderer_.set_points(xyzm, int(ifs_.maps.size()));
        renderer_.show_points(true);
        val o = val::object();
        o.set("ok", true);
        o.set("count", double(xyzm.size() / 4));
        return o;
    }
    // Level k of the deterministic algorithm started from the attractor's box, as cubes drawn as one
    // mesh of their visible surface; above kCoarseAbove pieces also level k-1 (drawn while the camera
    // moves: setCoarse). { ok, count (pieces), faces, visibleFaces, triangles, coarseLevel (-1: none),
    // coarseCount, buildMs, error } — error when m^k exceeds the cap (the previous cubes stay).
    val setCubes(int level) {
        if (!has_ifs_) return failure("no IFS");
        const double t0 = emscripten_get_now();
        auto pieces = tl::level_pieces(ifs_, level, kMaxCubes);
        if (!pieces.ok()) return failure(pieces.error());
        // started from the exact invariant box where it confirms the estimate, so that neighbouring
        // pieces share whole faces (Menger); otherwise from the estimated box (3D fern)
        const tl::Bounds3 start = tl::cube_start_box(ifs_, box_);
        mesh_[0] = tl::build_cube_mesh(pieces.value(), start);
        renderer_.set_mesh(0, mesh_[0].vertices, mesh_[0].indices, int(ifs_.maps.size()));
        coarse_level_ = -1;
        mesh_[1] = tl::CubeMesh{};
        if (pieces.value().size() > kCoarseAbove && level > 0) {
            auto coarser = tl::level_pieces(ifs_, level - 1, kMaxCubes);
            if (coarser.ok()) {
                mesh_[1] = tl::build_cube_mesh(coarser.value(), start);
                renderer_.set_mesh(1, mesh_[1].vertices, mesh_[1].indices, int(ifs_.maps.size()));
                coarse_level_ = level - 1;
            }
        }
        renderer_.use_mesh(0);
        renderer_.show_points(false);
        val o = val::object();
        o.set("ok", true);
        o.set("count", double(mesh_[0].pieces));
        o.set("faces", double(mesh_[0].faces_total));
        o.set("visibleFaces", double(mesh_[0].faces_visible));
        o.set("triangles", double(mesh_[0].indices.size() / 3));
        o.set("coarseLevel", coarse_level_);
        o.set("coarseCount", double(mesh_[1].pieces));
        o.set("buildMs", emscripten_get_now() - t0);
        return o;
    }
    // Draw the coarser level (while the camera moves) or the chosen one; false when there is none.
    bool setCoarse(bool coarse) {
        const bool can = coarse && coarse_level_ >= 0;
        renderer_.use_mesh(can ? 1 : 0);
        return can;
    }
    // Triangles the last draw sent to WebGL (the faces turned towards the eye).
    double sentTriangles() const { return double(sent_) / 3.0; }
    void showPoints(bool p) { renderer_.show_points(p); }
    void setPointSize(double s) { renderer_.set_point_size(float(std::clamp(s, 1.0, 8.0))); }
    void rotate(double dyaw, double dpitch) { camera_.rotate(dyaw, dpitch); }
    void zoom(double factor) { camera_.zoom(factor); }
    void setAngles(double yaw, double pitch) { camera_.set_angles(yaw, pitch); }
    void resetCamera() {
        if (!has_ifs_) return;
        camera_.set_angles(0.6, 0.45);
        camera_.frame((box_.lo + box_.hi) * 0.5, glm::length(box_.hi - box_.lo) * 0.5);
    }
    val camera() const {
        val o = val::object();
        o.set("yaw", camera_.yaw());
        o.set("pitch", camera_.pitch());
        o.set("distance", camera_.distance());
        return o;
    }
    // Fit the canvas and draw with the camera's view and perspective matrices (from camera3d).
    void draw() {
        int w = 1, h = 1;
        renderer_.fit(w, h);
        const glm::mat4 view(camera_.view());
        const glm::mat4 proj(camera_.projection(double(w) / double(h)));
        auto ranges = tl::visible_ranges(mesh_[renderer_.active_mesh()], camera_.eye());  // faces turned away: not sent
        sent_ = 0;
        for (const auto& r : ranges) sent_ += r.count;
        renderer_.set_visible(std::move(ranges));
        renderer_.draw(&view[0][0], &proj[0][0]);
    }

private:
    tl::web::Ifs3dRenderer renderer_;
    tl::Ifs ifs_;
    tl::Bounds3 box_;
    tl::CubeMesh mesh_[2];                   // the chosen level and one coarser (for the per-frame visible ranges)
    int coarse_level_ = -1;
    size_t sent_ = 0;
    bool has_ifs_ = false;
    tl::OrbitCamera camera_;
};

}  // namespace

// ---- 6. Bindings ----------------------------------------------------------------------------------------
EMSCRIPTEN_BINDINGS(tl_ifs) {
    using namespace emscripten;
    function("ifsParse", &ifs_parse);
    function("ifsWrite", &ifs_write);
    function("ifsInfo", &ifs_info);
    function("ifsPieceCount", &ifs_piece_count);
    function("ifsChaosPoints", &ifs_chaos_points);
    function("ifsBenchOneWalker", &ifs_bench_one_walker);
    function("ifsMapColours", &ifs_map_colours);
    function("ifsFrameView", &ifs_frame_view);

    class_<IfsChaosJob>("IfsChaosJob")
        .constructor<>()
        .function("setup", &IfsChaosJob::setup)
        .function("run", &IfsChaosJob::run)
        .function("clear", &IfsChaosJob::clear)
        .function("counts", &IfsChaosJob::counts)
        .function("mapCounts", &IfsChaosJob::mapCounts)
        .function("plotted", &IfsChaosJob::plotted)
        .function("outside", &IfsChaosJob::outside)
        .function("runaway", &IfsChaosJob::runaway)
        .function("covered", &IfsChaosJob::covered)
        .function("fingerprint", &IfsChaosJob::fingerprint);

    class_<IfsLab2D>("IfsLab2D")
        .constructor<std::string>()
        .function("ok", &IfsLab2D::ok)
        .function("glError", &IfsLab2D::glError)
        .function("setIfs", &IfsLab2D::setIfs)
        .function("frame", &IfsLab2D::frame)
        .function("setView", &IfsLab2D::setView)
        .function("view", &IfsLab2D::view)
        .function("setTone", &IfsLab2D::setTone)
        .function("setSeed", &IfsLab2D::setSeed)
        .function("setScale", &IfsLab2D::setScale)
        .function("clear", &IfsLab2D::clear)
        .function("run", &IfsLab2D::run)
        .function("showLevel", &IfsLab2D::showLevel)
        .function("showAdaptive", &IfsLab2D::showAdaptive)
        .function("render", &IfsLab2D::render)
        .function("points", &IfsLab2D::points)
        .function("plotted", &IfsLab2D::plotted)
        .function("runaway", &IfsLab2D::runaway)
        .function("width", &IfsLab2D::width)
        .function("height", &IfsLab2D::height)
        .function("planes", &IfsLab2D::planes)
        .function("scratchCounts", &IfsLab2D::scratchCounts)
        .function("scratchMapCounts", &IfsLab2D::scratchMapCounts)
        .function("mergeScratch", &IfsLab2D::mergeScratch)
        .function("exportImage", &IfsLab2D::exportImage)
        .function("renderTimings", &IfsLab2D::renderTimings)
        .function("toneCheck", &IfsLab2D::toneCheck);

    class_<IfsLab3D>("IfsLab3D")
        .constructor<std::string>()
        .function("ok", &IfsLab3D::ok)
        .function("glError", &IfsLab3D::glError)
        .function("setIfs", &IfsLab3D::setIfs)
        .function("setPoints", &IfsLab3D::setPoints)
        .function("setCubes", &IfsLab3D::setCubes)
        .function("setCoarse", &IfsLab3D::setCoarse)
        .function("sentTriangles", &IfsLab3D::sentTriangles)
        .function("showPoints", &IfsLab3D::showPoints)
        .function("setPointSize", &IfsLab3D::setPointSize)
        .function("rotate", &IfsLab3D::rotate)
        .function("zoom", &IfsLab3D::zoom)
        .function("setAngles", &IfsLab3D::setAngles)
        .function("resetCamera", &IfsLab3D::resetCamera)
        .function("camera", &IfsLab3D::camera)
        .function("draw", &IfsLab3D::draw);
}
