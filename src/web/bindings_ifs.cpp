// bindings_ifs.cpp — embind bindings of the IFS core (ifs.hpp, ifs_file.hpp, chaos.hpp, hutchinson.hpp,
// ifs_view.hpp, tonemap.hpp, camera3d.hpp, ifs_json.hpp) and the IFS renderers (ifs_renderer.hpp), for
// web/js/ifs/*.js, ifs3d.js, ifs-worker.js and bench.js.
//
// Design note — marshalling only (filament's rule: no logic in a binding)
//   * Structured results cross as JSON strings that the core builds (ifs_json.hpp): the same JSON
//     `transformlab ifs-info --json` prints where the CLI has one, unit-tested natively
//     (tests/core/ifs_json_test.cpp), snake_case keys, never NaN (null). JS parses them with one helper
//     (web/js/core-json.js). Why strings and not emscripten::val objects: the JSON is built and tested
//     natively where val does not exist; the binding only forwards it; and no embind value types are
//     registered, so the three binding files cannot clash over a registered name. Failures are
//     {"ok": false, "error", "code", "column"} (the code names the Errc: branch on it, never on the text).
//   * The exception: bulk buffers (histograms, the export pixels) cross as typed-array VIEWS of wasm
//     memory (typed_memory_view): no copy, but a view is invalidated when memory grows, so JS takes a
//     fresh view right before use and copies out (slice) anything it keeps. Workers send their histogram
//     deltas as transferred copies; the main thread writes them into the lab's scratch view and calls
//     mergeScratch (core merge()). Plain numbers and booleans cross as themselves.
//   * An IFS crosses as (rows, dim, mode): rows is a flat JS array (or Float64Array) of Fractint rows,
//     7 numbers per 2D map (a b c d e f p) or 13 per 3D map (a … l p); mode is "given" | "equal" | "det".
//     The JS side owns the editable model (undo/redo, the numeric editor); C++ owns everything numeric.
//   * Classes: IfsLab2D (canvas + histogram + engine: the 2D page and its live preview), IfsChaosJob (no GL:
//     one engine into its own histogram — what each Web Worker and the benchmark run), IfsImageJob (no GL:
//     one deterministic or adaptive picture or a PNG export, on the worker), IfsMeshJob, IfsLab3D (canvas +
//     orbit camera + points/cubes). Module functions: ifsParse, ifsWrite, ifsInfo, ifsPieceCount,
//     ifsBenchOneWalker, ifsChaosPoints (parity), ifsMapColours, ifsFrameView. All names carry an
//     "ifs"/"Ifs" prefix so they cannot clash with the other binding files.
//
// Section index
//   1. Marshalling helpers (JS rows -> Ifs, JSON text)
//   2. Module functions (parse, write, info, parity, one-walker benchmark); 2b. one 2D picture's request
//   3. IfsChaosJob (worker / benchmark engine)
//   4. IfsLab2D; 4a. IfsImageJob (worker: a level, the adaptive algorithm, a PNG export); 4b. cube meshes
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
#include "ifs_json.hpp"
#include "ifs_limits.hpp"
#include "ifs_renderer.hpp"
#include "ifs_view.hpp"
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
constexpr uint64_t kAdaptiveBoundsPoints = 100000;  // chaos-game points of the adaptive start box estimate
// The largest .ifs text the page hands to the reader (file picker, paste, drop; 2D and 3D) is the
// reader's own cap: the page refuses a bigger one before reading it, naming both sizes. Read by the
// page through ifsLimits().
constexpr double kMaxImportBytes = double(tl::kMaxIfsFileBytes);

// ---- 1. Marshalling helpers ------------------------------------------------------------------------
using tl::json_text;
using nlohmann::json;

std::string failure(const std::string& message) { return json_text(tl::failure_json(message)); }
std::string failure(const tl::Error& e) { return json_text(tl::failure_json(e)); }

// rows (flat JS array, 7 or 13 per map) -> Ifs (core ifs_from_rows).
tl::Result<tl::Ifs> ifs_from_rows(const val& rows, int dim, const std::string& mode) {
    return tl::ifs_from_rows(emscripten::convertJSArrayToNumberVector<double>(rows), dim, mode);
}

// ---- 2. Module functions ------------------------------------------------------------------------------
// ifsParse(text) -> ifs_read_json
std::string ifs_parse(const std::string& text) { return json_text(tl::ifs_read_json(tl::read_ifs_detailed(text))); }

// ifsWrite(name, rows, dim, mode) -> { ok, text }
std::string ifs_write(const std::string& name, const val& rows, int dim, const std::string& mode) {
    auto r = ifs_from_rows(rows, dim, mode);
    if (!r.ok()) return failure(r.err());
    r.value().name = name;
    return json_text(tl::ifs_write_json(r.value()));
}

// ifsInfo(rows, dim, mode) -> ifs_info_json
std::string ifs_info(const val& rows, int dim, const std::string& mode) {
    auto r = ifs_from_rows(rows, dim, mode);
    if (!r.ok()) return failure(r.err());
    return json_text(tl::ifs_info_json(r.value()));
}

// ifsPieceCount(maps, level, cap) -> { ok, count }
std::string ifs_piece_count(int maps, int level, double cap) {
    return json_text(tl::piece_count_json(size_t(std::max(0, maps)), level, size_t(std::max(1.0, cap))));
}

// The parity reference (chaos_points_json): the first n points of the double one-walker game and the
// engine's fingerprint.
std::string ifs_chaos_points(const val& rows, int dim, double seed, int n, int burn_in) {
    auto r = ifs_from_rows(rows, dim, "given");
    if (!r.ok()) return failure(r.err());
    return json_text(tl::chaos_points_json(r.value(), uint64_t(seed), size_t(std::clamp(n, 1, 100000)), burn_in));
}

// The benchmark baseline: the core's one-walker scalar loop (run_one_walker) into a w×h histogram over
// the given view, as `transformlab bench` does natively. Returns { ok, plotted, covered } (JS times it).
std::string ifs_bench_one_walker(const val& rows, int dim, double n, double xmin, double xmax, double ymin, double ymax,
                                 int w, int h, double seed) {
    auto r = ifs_from_rows(rows, dim, "given");
    if (!r.ok()) return failure(r.err());
    tl::Bounds2 b{xmin, xmax, ymin, ymax};
    if (!b.valid() || w < 1 || h < 1 || w > 8192 || h > 8192) return failure("bad view or histogram size");
    tl::Histogram hist = tl::Histogram::make(w, h, b);
    auto res = tl::run_one_walker(r.value(), hist, uint64_t(std::max(1.0, n)), uint64_t(seed));
    if (!res.ok()) return failure(res.err());
    return json_text(json{{"ok", true}, {"plotted", res.value()}, {"covered", hist.covered()}});
}

// frameView(xmin, xmax, ymin, ymax, w, h, margin) -> the core's frame_view as bounds_json
std::string ifs_frame_view(double xmin, double xmax, double ymin, double ymax, int w, int h, double margin) {
    return json_text(tl::bounds_json(tl::frame_view(tl::Bounds2{xmin, xmax, ymin, ymax}, std::max(1, w), std::max(1, h), margin)));
}

// ifsLimits() -> the caps the page checks before calling the core, so the page never repeats a number:
// { max_import_bytes, max_cubes, coarse_above, max_2d_pieces }
std::string ifs_limits() {
    return json_text(json{{"max_import_bytes", kMaxImportBytes}, {"max_cubes", kMaxCubes},
                          {"coarse_above", kCoarseAbove}, {"max_2d_pieces", kMax2dPieces}});
}

// The 2D lab's framing of an IFS: the attractor's bounds (chaos game), grown to include the unit square
// and every map's image of it (the handles), framed to w×h. Shared by IfsLab2D::frame and the worker
// (ifsFrame), so a slow estimate can run off the page thread.
tl::Bounds2 frame_2d(const tl::Ifs& ifs, int w, int h, bool include_handles) {
    auto b = tl::attractor_bounds(ifs, 60000, 3);
    tl::Bounds2 box = b.ok() ? b.value() : tl::Bounds2{0, 1, 0, 1};
    if (include_handles) {
        auto grow = [&](tl::Vec2 q) {
            if (!std::isfinite(q.x) || !std::isfinite(q.y)) return;
            box.xmin = std::min(box.xmin, q.x); box.xmax = std::max(box.xmax, q.x);
            box.ymin = std::min(box.ymin, q.y); box.ymax = std::max(box.ymax, q.y);
        };
        for (const auto& c : tl::unit_square()) {
            grow(c);
            for (const auto& m : ifs.maps) grow(m.apply(c));
        }
    }
    if (!(box.width() > 1e-9)) { box.xmin -= 0.5; box.xmax += 0.5; }
    if (!(box.height() > 1e-9)) { box.ymin -= 0.5; box.ymax += 0.5; }
    return tl::frame_view(box, w, h, 0.06);
}
// ifsFrame(rows, mode, w, h) -> bounds_json of frame_2d (with the handles), or a failure
std::string ifs_frame(const val& rows, const std::string& mode, int w, int h) {
    auto r = ifs_from_rows(rows, 2, mode);
    if (!r.ok()) return failure(r.err());
    return json_text(tl::bounds_json(frame_2d(r.value(), std::clamp(w, 1, 4096), std::clamp(h, 1, 4096), true)));
}

// Lab map colours (the palette of colour-by-map) as a JSON array of CSS strings, so the SVG overlay matches.
std::string ifs_map_colours(int n) {
    json a = json::array();
    for (const auto& c : tl::map_palette(std::clamp(n, 1, 256))) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
        a.push_back(buf);
    }
    return json_text(a);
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

// ---- 2b. One 2D picture: a deterministic level, the adaptive algorithm or a chaos-game export --------
// The page (IfsLab2D::showPicture, exportImage) and the worker (IfsImageJob) build the same request, so
// a picture drawn off the page thread is the one the page would draw (core render_ifs_histogram).
//   algo "level":    level k of the unit square or triangle (`start`), at most kMax2dPieces pieces
//   algo "adaptive": pieces of at most `pixels` px (0.25 … 64), doubled up to `max_pixels` while the
//                    count passes kMaxAdaptivePieces; the start box from kAdaptiveBoundsPoints points
//   algo "chaos":    `points` chaos-game points (1,000 … 200 M) from `seed`
// The view is grown to the image's aspect (an export of another shape than the canvas).
tl::Result<tl::ImageRequest> picture_request(const std::string& algo, int w, int h, const tl::Bounds2& view,
                                             double points, int level, const std::string& start, double pixels,
                                             double max_pixels, double seed) {
    using R = tl::Result<tl::ImageRequest>;
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
        return R::fail(tl::Errc::Range, "the image size must be between 1 and " + std::to_string(kMaxImageSide) + " pixels");
    if (!view.valid()) return R::fail("the view window is empty or not finite");
    tl::ImageRequest q;
    q.width = w;
    q.height = h;
    q.view = view.with_aspect(double(w) / double(h));    // the screen's view already has its aspect
    q.max_planes = kMaxPlanes;
    q.seed = uint64_t(std::clamp(std::isfinite(seed) ? seed : 1.0, 1.0, 9e15));
    if (algo == "level") {
        q.algorithm = tl::ImageAlgorithm::Level;
        q.level = level;
        q.start = start == "triangle" ? tl::StartShape::Triangle : tl::StartShape::Square;
        q.cap = kMax2dPieces;
    } else if (algo == "adaptive") {
        if (!(pixels >= 0.25 && pixels <= 64)) return R::fail(tl::Errc::Range, "the piece size must be between 0.25 and 64 pixels");
        q.algorithm = tl::ImageAlgorithm::Adaptive;
        q.piece_pixels = pixels;
        q.max_piece_pixels = std::clamp(std::isfinite(max_pixels) ? max_pixels : pixels, pixels, 64.0);
        q.cap = kMaxAdaptivePieces;
        q.bounds_points = kAdaptiveBoundsPoints;
    } else if (algo == "chaos") {
        q.algorithm = tl::ImageAlgorithm::Chaos;
        q.points = uint64_t(std::clamp(std::isfinite(points) ? points : 0.0, 1000.0, 200e6));
    } else {
        return R::fail("the algorithm '" + algo + "': expected level, adaptive or chaos");
    }
    return q;
}

// What was drawn: { ok, width, height, planes, plotted, outside, runaway } and, for a level, "pieces";
// for the adaptive algorithm adaptive_json's fields (pieces, min_level, max_level, pixels, cap).
std::string picture_json(const tl::ImageRequest& q, const tl::IfsImage& img) {
    json j = q.algorithm == tl::ImageAlgorithm::Adaptive ? tl::adaptive_json(img.adaptive, q.cap) : json{{"ok", true}};
    if (q.algorithm == tl::ImageAlgorithm::Level) j["pieces"] = img.pieces;
    j["width"] = img.hist.width;
    j["height"] = img.hist.height;
    j["planes"] = img.hist.planes;
    j["plotted"] = double(img.hist.plotted);
    j["outside"] = double(img.hist.outside);
    j["runaway"] = double(img.hist.runaway);
    return json_text(j);
}

// ---- 3. IfsChaosJob -------------------------------------------------------------------------------------
// One ChaosEngine into its own histogram. A Web Worker holds one; the benchmark holds one per worker.
class IfsChaosJob {
public:
    // setup(rows, dim, mode, xmin, xmax, ymin, ymax, width, height, planes, seed) -> { ok, error }
    std::string setup(const val& rows, int dim, const std::string& mode, double xmin, double xmax, double ymin,
                      double ymax, int width, int height, int planes, double seed) {
        auto r = ifs_from_rows(rows, dim, mode);
        if (!r.ok()) return failure(r.err());
        tl::Bounds2 b{xmin, xmax, ymin, ymax};
        if (!b.valid()) return failure("the view window is empty or not finite");
        if (width < 1 || height < 1 || width > 8192 || height > 8192) return failure("histogram size out of range");
        tl::ChaosOptions opt;
        opt.seed = uint64_t(seed);
        auto e = tl::ChaosEngine::create(r.value(), opt);
        if (!e.ok()) return failure(e.err());
        engine_ = std::make_unique<tl::ChaosEngine>(std::move(e.value()));
        hist_ = tl::Histogram::make(width, height, b, std::clamp(planes, 0, kMaxPlanes));
        return json_text(json{{"ok", true}});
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

    // Replace the IFS. On error the previous IFS stays (and keeps rendering). Returns ifs_info_json.
    std::string setIfs(const val& rows, const std::string& mode) {
        auto r = ifs_from_rows(rows, 2, mode);
        if (!r.ok()) return failure(r.err());
        std::string info = json_text(tl::ifs_info_json(r.value()));
        if (!tl::validate(r.value()).ok()) return info;
        tl::ChaosOptions opt;
        opt.seed = seed_;
        auto e = tl::ChaosEngine::create(r.value(), opt);
        if (!e.ok()) return failure(e.err());
        ifs_ = r.value();
        engine_ = std::make_unique<tl::ChaosEngine>(std::move(e.value()));
        has_ifs_ = true;
        return info;
    }

    // The attractor's bounds (chaos game), grown to include the unit square and every map's image of it
    // (the handles), framed to the canvas aspect. Sets and returns the view.
    std::string frame(bool include_handles) {
        if (!has_ifs_) return failure("no IFS");
        fit();
        view_ = frame_2d(ifs_, width_, height_, include_handles);
        reset_histogram();
        return json_text(tl::bounds_json(view_));
    }
    void setView(double xmin, double xmax, double ymin, double ymax) {
        tl::Bounds2 b{xmin, xmax, ymin, ymax};
        if (!b.valid()) return;
        fit();
        view_ = b.with_aspect(double(width_) / double(height_));
        reset_histogram();
    }
    std::string view() const { return json_text(tl::bounds_json(view_)); }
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
    // A deterministic level ("level", level k of `start`) or the adaptive algorithm ("adaptive", pieces
    // of at most `pixels` px, coarser up to `max_pixels` only when the cap says so) of the current view,
    // drawn on this thread into the histogram. picture_json; the previous picture stays on error.
    // (The page sends a large job to the worker's IfsImageJob instead and adopts its histogram.)
    std::string showPicture(const std::string& algo, int level, const std::string& start, double pixels, double max_pixels) {
        if (!has_ifs_) return failure("no IFS");
        fit();
        auto q = picture_request(algo, width_, height_, view_, 0, level, start, pixels, max_pixels, 1);
        if (!q.ok()) return failure(q.err());
        auto img = tl::render_ifs_histogram(ifs_, q.value());
        if (!img.ok()) return failure(img.err());
        hist_ = std::move(img.value().hist);
        return picture_json(q.value(), img.value());
    }
    // Tone-map the histogram, upload it as the texture, draw the quad.
    void render() {
        if (!renderer_.ok() || hist_.width == 0) return;
        const double t0 = emscripten_get_now();
        tl::fast_tonemap(hist_, tone_, image_, lut_);
        const double t1 = emscripten_get_now();
        renderer_.upload(image_.data(), hist_.width, hist_.height);
        renderer_.draw();
        tone_ms_ = t1 - t0;
        gl_ms_ = emscripten_get_now() - t1;
    }
    // Milliseconds of the last render(): { tone, gl } (CPU side; GL work may finish later).
    std::string renderTimings() const { return json_text(json{{"tone", tone_ms_}, {"gl", gl_ms_}}); }
    // Largest per-channel difference between the preview tone mapping and the core's tonemap() on the
    // current histogram (0 or 1 expected: rounding of float vs double v).
    int toneCheck() {
        std::vector<uint8_t> ref = tl::tonemap(hist_, tone_), fast;
        std::vector<float> lut;
        tl::fast_tonemap(hist_, tone_, fast, lut);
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

    // PNG export on this thread (the page uses the worker's IfsImageJob when it has one): the current view
    // at width×height with picture_request's algorithm, tone-mapped (core render_ifs_histogram + tonemap).
    // { ok, width, height, … picture_json }; the pixels: exportPixels() (RGBA, a view: copy it at once).
    std::string exportImage(const std::string& algo, int w, int h, double points, int level, const std::string& start,
                            double pixels) {
        if (!has_ifs_) return failure("no IFS");
        if (w < 16 || h < 16) return failure(tl::Error{tl::Errc::Range, "the image size must be between 16 and " + std::to_string(kMaxImageSide) + " pixels", -1});
        auto q = picture_request(algo, w, h, view_, points, level, start, pixels, 64.0, double(seed_));
        if (!q.ok()) return failure(q.err());
        auto img = tl::render_ifs_histogram(ifs_, q.value());
        if (!img.ok()) return failure(img.err());
        export_ = tl::tonemap(img.value().hist, tone_);
        return picture_json(q.value(), img.value());
    }
    // The last export's RGBA pixels (width·height·4), a view of wasm memory.
    val exportPixels() { return val(emscripten::typed_memory_view(export_.size(), export_.data())); }

private:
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

// ---- 4a. IfsImageJob ---------------------------------------------------------------------------------
// One 2D picture off the page thread (ifs-worker.js 'image'): a deterministic level or the adaptive
// algorithm for the screen (the page adopts counts()/mapCounts() into its histogram through
// mergeScratch), or a PNG export (tonemap() then rgba()). Same picture_request as IfsLab2D.
class IfsImageJob {
public:
    // build(rows, mode, algo, width, height, xmin, xmax, ymin, ymax, points, level, start, pixels, max_pixels, seed)
    // -> picture_json, or a failure.
    std::string build(const val& rows, const std::string& mode, const std::string& algo, int w, int h, double xmin,
                      double xmax, double ymin, double ymax, double points, int level, const std::string& start,
                      double pixels, double max_pixels, double seed) {
        auto r = ifs_from_rows(rows, 2, mode);
        if (!r.ok()) return failure(r.err());
        auto q = picture_request(algo, w, h, tl::Bounds2{xmin, xmax, ymin, ymax}, points, level, start, pixels, max_pixels, seed);
        if (!q.ok()) return failure(q.err());
        auto img = tl::render_ifs_histogram(r.value(), q.value());
        if (!img.ok()) return failure(img.err());
        hist_ = std::move(img.value().hist);
        return picture_json(q.value(), img.value());
    }
    val counts() { return val(emscripten::typed_memory_view(hist_.counts.size(), hist_.counts.data())); }
    val mapCounts() { return val(emscripten::typed_memory_view(hist_.map_counts.size(), hist_.map_counts.data())); }
    // The picture tone-mapped as IfsLab2D::setTone would (RGBA, width·height·4): rgba() after this.
    void tonemap(const std::string& mode, double gamma, double brightness) { rgba_ = tl::tonemap(hist_, tone_from(mode, gamma, brightness)); }
    val rgba() { return val(emscripten::typed_memory_view(rgba_.size(), rgba_.data())); }

private:
    tl::Histogram hist_;
    std::vector<uint8_t> rgba_;
};

// ---- 4b. The 3D cube meshes (shared by IfsLab3D and the worker's IfsMeshJob) ---------------------------
// The camera box of a 3D IFS (chaos-game estimate, a flat attractor still gets a visible box).
tl::Result<tl::Bounds3> box_3d(const tl::Ifs& ifs) {
    auto box = tl::attractor_bounds3(ifs, 100000, 5);
    if (!box.ok()) return box;
    tl::Bounds3 b = box.value();
    for (int k = 0; k < 3; ++k)
        if (b.hi[k] - b.lo[k] < 1e-6) { b.lo[k] -= 0.005; b.hi[k] += 0.005; }
    return b;
}
// Level k as meshes[0]; above kCoarseAbove pieces also level k-1 as meshes[1] (coarse_level, else -1).
tl::Result<int> build_meshes(const tl::Ifs& ifs, const tl::Bounds3& box, int level, tl::CubeMesh (&meshes)[2]) {
    auto pieces = tl::level_pieces(ifs, level, kMaxCubes);
    if (!pieces.ok()) return pieces.err();
    // started from the exact invariant box where it confirms the estimate, so that neighbouring
    // pieces share whole faces (Menger); otherwise from the estimated box (3D fern)
    const tl::Bounds3 start = tl::cube_start_box(ifs, box);
    meshes[0] = tl::build_cube_mesh(pieces.value(), start);
    meshes[1] = tl::CubeMesh{};
    if (pieces.value().size() > kCoarseAbove && level > 0) {
        auto coarser = tl::level_pieces(ifs, level - 1, kMaxCubes);
        if (coarser.ok()) { meshes[1] = tl::build_cube_mesh(coarser.value(), start); return level - 1; }
    }
    return -1;
}
// A mesh crosses between threads as four typed arrays: vertices (float), indices (uint32), a header
// (double: pieces, faces_total, faces_hidden, faces_visible, quads, then per group axis, side,
// first_quad, quads, planes count) and the groups' planes (double, concatenated).
std::vector<double> mesh_header(const tl::CubeMesh& m) {
    std::vector<double> h{double(m.pieces), double(m.faces_total), double(m.faces_hidden), double(m.faces_visible), double(m.quads)};
    for (const auto& g : m.groups)
        h.insert(h.end(), {double(g.axis), double(g.side), double(g.first_quad), double(g.quads), double(g.planes.size())});
    return h;
}
std::vector<double> mesh_planes(const tl::CubeMesh& m) {
    std::vector<double> p;
    for (const auto& g : m.groups) p.insert(p.end(), g.planes.begin(), g.planes.end());
    return p;
}
tl::CubeMesh mesh_from(const val& vertices, const val& indices, const val& header, const val& planes) {
    tl::CubeMesh m;
    m.vertices = emscripten::convertJSArrayToNumberVector<float>(vertices);
    m.indices = emscripten::convertJSArrayToNumberVector<uint32_t>(indices);
    const auto h = emscripten::convertJSArrayToNumberVector<double>(header);
    const auto p = emscripten::convertJSArrayToNumberVector<double>(planes);
    if (h.size() < 5) return m;
    m.pieces = size_t(h[0]); m.faces_total = size_t(h[1]); m.faces_hidden = size_t(h[2]);
    m.faces_visible = size_t(h[3]); m.quads = size_t(h[4]);
    size_t at = 0;
    for (size_t i = 5; i + 5 <= h.size(); i += 5) {
        tl::CubeMeshGroup g;
        g.axis = int(h[i]); g.side = int(h[i + 1]); g.first_quad = size_t(h[i + 2]); g.quads = size_t(h[i + 3]);
        const size_t n = std::min(size_t(h[i + 4]), p.size() - std::min(at, p.size()));
        g.planes.assign(p.begin() + long(at), p.begin() + long(at + n));
        at += n;
        m.groups.push_back(std::move(g));
    }
    return m;
}

// IfsMeshJob (no GL): what the worker runs for a big cube level. build(rows, mode, level) ->
// cube_mesh_json (or the cap's failure); part(slot, k) -> a view of mesh `slot`'s k-th array
// (0 vertices, 1 indices, 2 header, 3 planes) to copy out and transfer.
class IfsMeshJob {
public:
    std::string build(const val& rows, const std::string& mode, int level) {
        const double t0 = emscripten_get_now();
        auto r = ifs_from_rows(rows, 3, mode);
        if (!r.ok()) return failure(r.err());
        auto box = box_3d(r.value());
        if (!box.ok()) return failure(box.err());
        auto coarse = build_meshes(r.value(), box.value(), level, meshes_);
        if (!coarse.ok()) return failure(coarse.err());
        header_[0] = mesh_header(meshes_[0]); header_[1] = mesh_header(meshes_[1]);
        planes_[0] = mesh_planes(meshes_[0]); planes_[1] = mesh_planes(meshes_[1]);
        return json_text(tl::cube_mesh_json(meshes_[0], coarse.value(), meshes_[1], emscripten_get_now() - t0));
    }
    val part(int slot, int k) {
        const int s = slot == 1 ? 1 : 0;
        if (k == 0) return val(emscripten::typed_memory_view(meshes_[s].vertices.size(), meshes_[s].vertices.data()));
        if (k == 1) return val(emscripten::typed_memory_view(meshes_[s].indices.size(), meshes_[s].indices.data()));
        if (k == 2) return val(emscripten::typed_memory_view(header_[s].size(), header_[s].data()));
        return val(emscripten::typed_memory_view(planes_[s].size(), planes_[s].data()));
    }

private:
    tl::CubeMesh meshes_[2];
    std::vector<double> header_[2], planes_[2];
};

// ---- 5. IfsLab3D ------------------------------------------------------------------------------------------
class IfsLab3D {
public:
    explicit IfsLab3D(const std::string& selector) : renderer_(selector) {}
    bool ok() const { return renderer_.ok(); }
    std::string glError() const { return renderer_.error(); }

    // Replace the IFS (3D rows); frames the camera on the attractor's box. Previous IFS stays on error.
    std::string setIfs(const val& rows, const std::string& mode) {
        auto r = ifs_from_rows(rows, 3, mode);
        if (!r.ok()) return failure(r.err());
        std::string info = json_text(tl::ifs_info_json(r.value()));
        if (!tl::validate(r.value()).ok()) return info;
        auto box = box_3d(r.value());
        if (!box.ok()) return failure(box.err());
        ifs_ = r.value();
        box_ = box.value();
        has_ifs_ = true;
        const glm::dvec3 c = (box_.lo + box_.hi) * 0.5;
        const double radius = glm::length(box_.hi - box_.lo) * 0.5;
        camera_.frame(c, radius);
        return info;
    }
    // n chaos-game points (capped at 2,000,000) as one static point buffer. { ok, count, error }
    std::string setPoints(double n) {
        if (!has_ifs_) return failure("no IFS");
        const size_t count = size_t(std::clamp(n, 1.0, 2e6));
        tl::ChaosOptions opt;
        opt.seed = 1;
        auto e = tl::ChaosEngine::create(ifs_, opt);
        if (!e.ok()) return failure(e.err());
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
        return json_text(json{{"ok", true}, {"count", xyzm.size() / 4}});
    }
    // Level k of the deterministic algorithm started from the attractor's box, as cubes drawn as one
    // mesh of their visible surface; above kCoarseAbove pieces also level k-1 (drawn while the camera
    // moves: setCoarse). cube_mesh_json: { ok, count (pieces), faces, visible_faces, triangles, coarse_level (-1: none),
    // coarse_count, build_ms } — an error when m^k exceeds the cap (the previous cubes stay).
    std::string setCubes(int level) {
        if (!has_ifs_) return failure("no IFS");
        const double t0 = emscripten_get_now();
        tl::CubeMesh meshes[2];
        auto coarse = build_meshes(ifs_, box_, level, meshes);
        if (!coarse.ok()) return failure(coarse.err());
        mesh_[0] = std::move(meshes[0]);
        mesh_[1] = std::move(meshes[1]);
        return use_meshes(coarse.value(), emscripten_get_now() - t0);
    }
    // The meshes a worker built (IfsMeshJob.part arrays) for the current IFS: setMesh(0, …), then
    // setMesh(1, …) (empty arrays: none), then useMeshes(coarse_level, build_ms) -> cube_mesh_json.
    void setMesh(int slot, const val& vertices, const val& indices, const val& header, const val& planes) {
        mesh_[slot == 1 ? 1 : 0] = mesh_from(vertices, indices, header, planes);
    }
    std::string useMeshes(int coarse_level, double build_ms) {
        if (!has_ifs_) return failure("no IFS");
        return use_meshes(mesh_[1].quads > 0 ? coarse_level : -1, build_ms);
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
    std::string camera() const { return json_text(tl::camera_json(camera_)); }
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
    std::string use_meshes(int coarse_level, double build_ms) {
        renderer_.set_mesh(0, mesh_[0].vertices, mesh_[0].indices, int(ifs_.maps.size()));
        coarse_level_ = coarse_level;
        if (coarse_level_ >= 0) renderer_.set_mesh(1, mesh_[1].vertices, mesh_[1].indices, int(ifs_.maps.size()));
        renderer_.use_mesh(0);
        renderer_.show_points(false);
        return json_text(tl::cube_mesh_json(mesh_[0], coarse_level_, mesh_[1], build_ms));
    }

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
    function("ifsFrame", &ifs_frame);
    function("ifsLimits", &ifs_limits);

    class_<IfsMeshJob>("IfsMeshJob")
        .constructor<>()
        .function("build", &IfsMeshJob::build)
        .function("part", &IfsMeshJob::part);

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

    class_<IfsImageJob>("IfsImageJob")
        .constructor<>()
        .function("build", &IfsImageJob::build)
        .function("counts", &IfsImageJob::counts)
        .function("mapCounts", &IfsImageJob::mapCounts)
        .function("tonemap", &IfsImageJob::tonemap)
        .function("rgba", &IfsImageJob::rgba);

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
        .function("showPicture", &IfsLab2D::showPicture)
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
        .function("exportPixels", &IfsLab2D::exportPixels)
        .function("renderTimings", &IfsLab2D::renderTimings)
        .function("toneCheck", &IfsLab2D::toneCheck);

    class_<IfsLab3D>("IfsLab3D")
        .constructor<std::string>()
        .function("ok", &IfsLab3D::ok)
        .function("glError", &IfsLab3D::glError)
        .function("setIfs", &IfsLab3D::setIfs)
        .function("setPoints", &IfsLab3D::setPoints)
        .function("setCubes", &IfsLab3D::setCubes)
        .function("setMesh", &IfsLab3D::setMesh)
        .function("useMeshes", &IfsLab3D::useMeshes)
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
