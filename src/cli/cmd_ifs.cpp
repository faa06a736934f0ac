// cmd_ifs.cpp — the IFS subcommands of the native tool:
//   render   FILE.ifs [--entry NAME] --out OUT.png [--size N] [--points N] [--seed S] [--deterministic K]
//            [--adaptive [--piece-size PX] [--max-pieces N]] [--bounds xmin,xmax,ymin,ymax]
//            [--mode given|equal|det] [--colour color|density|ink] ...
//   ifs-info FILE.ifs [--json]        entries, maps, probabilities, contraction factors, dimension, warnings
//   bench    [--json]                 chaos-game throughput: one-walker baseline vs the lab's engine
//   points   FILE.ifs [--entry NAME] [--n N] [--seed S]   first N chaos-game points (parity reference)
// Exit 0 ok, 2 bad input (message on stderr: file, line, column; option and its range), 1 when the output
// cannot be written (the path and the system's error). Limits: limits.hpp.
// This file holds the one STB_IMAGE_WRITE_IMPLEMENTATION of the tool.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "chaos.hpp"
#include "commands.hpp"
#include "display.hpp"
#include "hutchinson.hpp"
#include "ifs.hpp"
#include "ifs_file.hpp"
#include "ifs_json.hpp"
#include "ifs_view.hpp"
#include "io.hpp"
#include "limits.hpp"
#include "options.hpp"
#include "raster.hpp"
#include "tonemap.hpp"

namespace tl::cli {
namespace {

int bad(const std::string& msg) {
    std::cerr << "error: " << msg << "\n";
    exit_code() = kBadInput;
    return kBadInput;
}

// A system error (an output that cannot be written): message on stderr, exit code 1.
int failed(const std::string& msg) {
    std::cerr << "error: " << msg << "\n";
    exit_code() = kError;
    return kError;
}

// The FILE argument's help: the size limit from limits.hpp.
const std::string kIfsFileHelp =
    "a Fractint .ifs file (a regular file of at most " + std::to_string(kMaxIfsInputBytes >> 20) + " MiB)";

// A .ifs file: a regular file of at most kMaxIfsInputBytes (limits.hpp: the reader's own limit), parsed by the core's reader.
Result<IfsFile> read_ifs_input(const std::string& path) {
    auto text = read_input_file(path, kMaxIfsInputBytes);
    if (!text) return Result<IfsFile>::fail(text.code(), path + ": " + text.error());
    auto r = read_ifs(text.value());
    if (!r) return Result<IfsFile>::fail(r.code(), path + ": " + r.error(), r.column());
    return r;
}

// Writes the PNG and checks every write and the close: "" when it was written, else the reason.
std::string write_png(const std::string& path, int w, int h, const uint8_t* rgba) {
    errno = 0;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return "cannot write " + path + ": " + std::strerror(errno);
    struct Sink { FILE* f; bool ok; int err; } sink{f, true, 0};
    const int made = stbi_write_png_to_func(
        [](void* ctx, void* data, int size) {
            auto* k = static_cast<Sink*>(ctx);
            if (!k->ok) return;
            errno = 0;
            if (std::fwrite(data, 1, size_t(size), k->f) != size_t(size)) { k->ok = false; k->err = errno; }
        },
        &sink, w, h, 4, rgba, w * 4);
    errno = 0;
    if (sink.ok && std::fflush(f) != 0) { sink.ok = false; sink.err = errno; }
    errno = 0;
    if (std::fclose(f) != 0 && sink.ok) { sink.ok = false; sink.err = errno; }
    if (!made) return "cannot write " + path + ": the PNG could not be encoded";
    if (!sink.ok) return "cannot write " + path + (sink.err ? std::string(": ") + std::strerror(sink.err) : std::string());
    return "";
}

// "x 0..1, y -2..3" in the core's short numbers.
std::string view_text(const Bounds2& v) {
    return "x " + display_short(v.xmin) + ".." + display_short(v.xmax) + ", y " + display_short(v.ymin) + ".." +
           display_short(v.ymax);
}

// Reads the file and picks the entry (first one when name is empty).
bool load_entry(const std::string& path, const std::string& name, Ifs& out) {
    auto f = read_ifs_input(path);
    if (!f) { bad(f.error()); return false; }
    if (f->entries.empty()) { bad(path + ": the file has no entries"); return false; }
    if (name.empty()) { out = f->entries.front(); return true; }
    auto e = find_entry(f.value(), name);
    if (!e) { bad(path + ": " + e.error()); return false; }
    out = e.value();
    return true;
}

// ---- render ----------------------------------------------------------------------------------------------
struct RenderArgs {
    std::string file, entry, out, bounds, mode, colour, start = "box";
    int size = 512, burn_in = 20, walkers = 8;
    uint64_t points = 0, seed = 1;
    int deterministic = -1;
    bool adaptive = false;                 // adaptive deterministic pieces (2D), down to piece_size pixels
    double piece_size = 1;                 // pixels
    uint64_t max_pieces = kDefaultPieceCap;
    bool piece_size_given = false, max_pieces_given = false;
    double gamma = 2.2, brightness = 1.0, yaw = 30, pitch = 20;
};

int render(const RenderArgs& a) {
    Ifs ifs;
    if (!load_entry(a.file, a.entry, ifs)) return kBadInput;
    if (!a.mode.empty()) {
        auto m = parse_prob_mode(a.mode);
        if (!m) return bad(m.error());
        ifs.mode = m.value();
    }
    const bool shaded = ifs.dim == 3 && (a.colour.empty() || a.colour == "shaded");
    auto tone = parse_tone_mode(a.colour.empty() || a.colour == "shaded" ? "color" : a.colour);
    if (!tone) return bad(tone.error() + " (3D also: shaded)");
    // --size, --points, … are checked when parsed (options.hpp); the pixel count is the memory (limits.hpp)
    if (uint64_t(a.size) * uint64_t(a.size) > kMaxRenderPixels)
        return bad("--size " + std::to_string(a.size) + ": at most " + std::to_string(kMaxRenderPixels) + " pixels");
    Validation v = validate(ifs);
    if (!v.ok()) return bad(a.file + ": entry '" + ifs.name + "': " + v.message());
    for (const auto& w : reported_warnings(ifs, v)) std::cerr << "warning: entry '" << ifs.name << "': " << w.message << "\n";

    double piece_px = 1;
    size_t cap = kDefaultPieceCap;
    if (a.piece_size_given && !a.adaptive) return bad("--piece-size: only with --adaptive");
    if (a.max_pieces_given && !a.adaptive) return bad("--max-pieces: only with --adaptive");
    if (a.adaptive) {
        if (a.deterministic >= 0) return bad("--adaptive and --deterministic K exclude each other: choose one");
        if (ifs.dim != 2)
            return bad("--adaptive draws 2D IFS only; entry '" + ifs.name + "' is 3D: use --deterministic K");
        piece_px = a.piece_size;          // > 0 and finite (checked when parsed)
        cap = size_t(a.max_pieces);       // 1..kMaxAdaptivePieces
    }

    const glm::dmat4 proj = ifs.dim == 3 ? oblique_projection(a.yaw, a.pitch) : glm::dmat4(1.0);
    const int W = a.size, H = a.size;
    std::optional<Bounds2> view;
    if (!a.bounds.empty()) {
        auto b = parse_bounds(a.bounds);
        if (!b) return bad("--bounds: " + b.error());
        view = b.value();
    }
    StartShape start = StartShape::Box;
    if (a.adaptive || a.deterministic >= 0) {
        auto s = parse_start_shape(a.start);
        if (!s) return bad("--start '" + a.start + "': expected box, square or triangle");
        start = s.value();
    }
    if (shaded) {
        ShadedOptions o;
        o.size = a.size;
        o.points = a.points;
        o.seed = a.seed;
        o.burn_in = a.burn_in;
        o.walkers = a.walkers;
        o.level = a.deterministic;
        o.projection = proj;
        o.view = view;
        auto img = render3d_shaded(ifs, o);
        if (!img) return bad(img.error());
        const std::string werr = write_png(a.out, W, H, img->rgba.data());
        if (!werr.empty()) return failed(werr);
        std::cout << a.out << ": " << W << "x" << H << ", 3D shaded, view " << view_text(img->view) << ", "
                  << img->covered << " pixels covered\n";
        return 0;
    }
    ImageRequest q;
    q.width = W;
    q.height = H;
    q.view = view;
    q.algorithm = a.adaptive ? ImageAlgorithm::Adaptive : a.deterministic >= 0 ? ImageAlgorithm::Level : ImageAlgorithm::Chaos;
    q.points = a.points;
    q.seed = a.seed;
    q.burn_in = a.burn_in;
    q.walkers = a.walkers;
    q.projection = proj;
    q.level = std::max(0, a.deterministic);
    q.start = start;
    q.piece_pixels = q.max_piece_pixels = piece_px;   // the size asked for, never coarser
    q.cap = a.adaptive ? cap : kDefaultPieceCap;
    q.max_planes = 64;
    auto img = render_ifs_histogram(ifs, q);
    if (!img) {
        if (!a.adaptive) return bad(img.error());
        // the cap is the one thing the user can change here: say how
        return bad("--adaptive: " + img.error() + (img.code() == Errc::Budget ? " (--max-pieces N)" : ""));
    }
    const Histogram& h = img->hist;
    std::string adaptive_note;
    if (a.adaptive)
        adaptive_note = "adaptive: " + std::to_string(img->adaptive.stats.pieces) + " pieces, each at most " +
                        display_short(piece_px) + " px (" + display_short(piece_px * pixel_size(h.view, W, H)) +
                        ") across, levels " + std::to_string(img->adaptive.stats.min_level) + ".." +
                        std::to_string(img->adaptive.stats.max_level) + "\n";
    if (q.algorithm == ImageAlgorithm::Chaos && h.runaway > 0)
        std::cerr << "warning: " << h.runaway << " runaway points were dropped\n";
    ToneOptions t;
    t.mode = tone.value();
    t.gamma = a.gamma;
    t.brightness = a.brightness;
    if (a.deterministic >= 0 || a.adaptive) t.gamma = 1e9;  // flat fill: every covered pixel at full colour
    std::vector<uint8_t> rgba = tonemap(h, t);
    const std::string werr = write_png(a.out, W, H, rgba.data());
    if (!werr.empty()) return failed(werr);
    std::cout << a.out << ": " << W << "x" << H << ", view " << view_text(h.view) << ", " << h.covered()
              << " pixels covered\n"
              << adaptive_note;
    return 0;
}

// ---- ifs-info ----------------------------------------------------------------------------------------------

// A number of the report, or what stands for one the core could not compute (JSON null: beyond double range).
std::string info_number(const nlohmann::json& x) {
    return x.is_number() ? display_short(x.get<double>()) : std::string("(beyond double range)");
}
std::string pad_left(const std::string& t, size_t w) { return t.size() >= w ? t : std::string(w - t.size(), ' ') + t; }

// Exit 2 when an entry has errors (the report is printed all the same, errors included).
int ifs_info(const std::string& path, bool json) {
    auto f = read_ifs_input(path);
    if (!f) return bad(f.error());
    nlohmann::json out;
    out["file"] = path;
    out["entries"] = nlohmann::json::array();
    for (const Ifs& ifs : f->entries) out["entries"].push_back(ifs_info_json(ifs));   // the same JSON the page shows
    size_t with_errors = 0;
    for (const auto& e : out["entries"]) with_errors += e["errors"].empty() ? 0 : 1;
    auto finish = [&] {
        if (with_errors == 0) return 0;
        std::cerr << "error: " << path << ": " << with_errors << " of " << f->entries.size()
                  << " entries have errors (see above)\n";
        exit_code() = kBadInput;
        return kBadInput;
    };
    if (json) {
        std::cout << json_text(out, 2) << "\n";
        return finish();
    }
    std::cout << path << ": " << f->entries.size() << " entries\n";
    for (const auto& e : out["entries"]) {
        std::cout << "\n" << e["name"].get<std::string>() << " (" << e["dim"].get<int>() << "D, " << e["maps"].size()
                  << " maps)";
        if (e["fractal_dimension"].is_number())
            std::cout << "  similarity dimension " << display_short(e["fractal_dimension"].get<double>());
        std::cout << "\n";
        for (size_t i = 0; i < e["maps"].size(); ++i) {
            std::cout << "  map " << i + 1 << ":";
            for (const auto& x : e["maps"][i]) std::cout << " " << pad_left(info_number(x), 10);
            const nlohmann::json p = i < e["probabilities"].size() ? e["probabilities"][i] : nlohmann::json(0.0);
            const nlohmann::json c = i < e["contraction"].size() ? e["contraction"][i] : nlohmann::json(nullptr);
            std::cout << "   p " << info_number(p) << "  contraction " << info_number(c) << "\n";
        }
        for (const auto& w : e["warnings"]) std::cout << "  warning: " << w.get<std::string>() << "\n";
        for (const auto& w : e["errors"]) std::cout << "  error: " << w.get<std::string>() << "\n";
    }
    return finish();
}

// ---- bench -----------------------------------------------------------------------------------------------------
int bench(bool json, uint64_t points, int reps, int walkers) {
    // each option's range is checked when parsed (options.hpp); here their product, the work of the bench
    if (points * uint64_t(reps) > kMaxBenchWork)
        return bad("--points x --reps: at most " + std::to_string(kMaxBenchWork) + " points in all (" +
                   std::to_string(points) + " x " + std::to_string(reps) + " asked)");
    // Barnsley fern (the same coefficients as worksheets/ifs/classic.ifs), 1024x1024 histogram.
    Ifs fern;
    fern.name = "fern";
    fern.maps = {IfsMap::from_2d(0, 0, 0, 0.16, 0, 0, 0.01), IfsMap::from_2d(0.85, 0.04, -0.04, 0.85, 0, 1.6, 0.85),
                 IfsMap::from_2d(0.2, -0.26, 0.23, 0.22, 0, 1.6, 0.07), IfsMap::from_2d(-0.15, 0.28, 0.26, 0.24, 0, 0.44, 0.07)};
    const Bounds2 view = frame_view(Bounds2{-2.182, 2.6558, 0, 9.9983}, 1024, 1024, 0.02);
    Histogram h = Histogram::make(1024, 1024, view);
    ChaosOptions o;
    o.walkers = walkers;
    auto eng = ChaosEngine::create(fern, o);
    if (!eng) return bad(eng.error());
    // CPU time of this thread (CLOCK_THREAD_CPUTIME_ID): on a shared machine other processes do not
    // distort it; on an idle machine it equals the wall time of this single-threaded loop.
    auto cpu_now = [] {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
    };
    auto time_mpts = [&](auto&& fn) {
        const double t0 = cpu_now();
        fn();
        const double s = std::max(1e-9, cpu_now() - t0);
        return double(points) / s / 1e6;
    };
    // Warm-up (caches, page faults of the histogram), then alternate the two loops `reps` times.
    (void)run_one_walker(fern, h, points / 4, 99);
    (void)eng.value().run(h, points / 4);  // warm-up: the count is not needed
    std::vector<double> one, engine;
    for (int r = 0; r < reps; ++r) {
        h.clear();
        one.push_back(time_mpts([&] { (void)run_one_walker(fern, h, points, uint64_t(r) + 1); }));
        h.clear();
        engine.push_back(time_mpts([&] { (void)eng.value().run(h, points); }));
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    };
    const double m1 = median(one), me = median(engine);
    const double b1 = *std::max_element(one.begin(), one.end()), be = *std::max_element(engine.begin(), engine.end());
    nlohmann::json out;
    out["native_one_walker_mpts"] = m1;
    out["native_engine_mpts"] = me;
    out["native_one_walker_best_mpts"] = b1;
    out["native_engine_best_mpts"] = be;
    out["engine_over_one_walker"] = me / m1;
    out["statistic"] = "median of repetitions (after one warm-up run of each), thread CPU time";
    out["ifs"] = "Barnsley fern, 4 maps";
    out["histogram"] = "1024x1024";
    out["points_per_run"] = points;
    out["repetitions"] = reps;
    out["engine_walkers"] = eng.value().options().walkers;
    if (json) {
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    auto d = [](double v) { return display_decimals(v, 1); };
    std::cout << "chaos game, Barnsley fern, 1024x1024 histogram, " << points << " points per run, median of " << reps
              << " runs\n"
              << "  one walker (scalar, double, cumulative table): " << d(m1) << " Mpts/s (best " << d(b1) << ")\n"
              << "  engine (" << eng.value().options().walkers << " walkers, float, branch-free pick):   " << d(me)
              << " Mpts/s (best " << d(be) << ")\n"
              << "  engine / one walker: " << display_decimals(me / m1, 2) << "x\n";
    return 0;
}

// ---- points ------------------------------------------------------------------------------------------------------
int points_cmd(const std::string& path, const std::string& entry, uint64_t n, uint64_t seed, int burn_in, bool engine,
               int walkers, int histogram) {
    Ifs ifs;
    if (!load_entry(path, entry, ifs)) return kBadInput;
    ChaosOptions o;
    o.seed = seed;
    o.burn_in = burn_in;
    o.walkers = walkers;
    auto e = ChaosEngine::create(ifs, o);                 // the lab's engine (used with --engine)
    if (engine && !e) return bad(e.error());
    if (histogram != 0) {   // the engine's run() into a SIZE² histogram framed on the attractor (parity of run())
        if (!engine) return bad("--histogram needs --engine");
        if (ifs.dim != 2) return bad("--histogram: 2D entries only");
        if (n > kMaxHistogramPoints) return bad("--n: at most " + std::to_string(kMaxHistogramPoints) + " points with --histogram");
        auto b = attractor_bounds(ifs, 200000, 1);
        if (!b) return bad(b.error());
        const Bounds2 v = frame_view(b.value(), histogram, histogram, 0.05);
        Histogram h = Histogram::make(histogram, histogram, v);
        e.value().run(h, n);
        nlohmann::json out;
        out["entry"] = ifs.name;
        out["n"] = n;
        out["seed"] = seed;
        out["walkers"] = e.value().options().walkers;
        out["view"] = {v.xmin, v.xmax, v.ymin, v.ymax};
        out["size"] = histogram;
        out["plotted"] = h.plotted;
        out["outside"] = h.outside;
        out["runaway"] = h.runaway;
        out["fingerprint"] = counts_fingerprint(h.counts);
        std::cout << out.dump() << "\n";
        return 0;
    }
    if (n > kMaxPrintedPoints) return bad("--n: at most " + std::to_string(kMaxPrintedPoints) + " points (without --histogram)");
    nlohmann::json out;
    out["entry"] = ifs.name;
    out["dim"] = ifs.dim;
    out["seed"] = seed;
    out["n"] = n;
    out["burn_in"] = burn_in;
    if (engine) {
        std::vector<float> p = e.value().sample(size_t(n));
        out["source"] = "engine";
        out["walkers"] = e.value().options().walkers;
        out["points"] = p;
        out["fingerprint"] = points_fingerprint(p);
    } else {
        auto p = chaos_points(ifs, seed, size_t(n), burn_in);
        if (!p) return bad(p.error());
        out["source"] = "reference";
        out["points"] = p.value();
        out["fingerprint"] = points_fingerprint(p.value());
    }
    std::cout << out.dump() << "\n";
    return 0;
}

}  // namespace

void register_ifs_commands(CLI::App& app) {
    // render
    auto ra = std::make_shared<RenderArgs>();
    CLI::App* r = app.add_subcommand("render", "render an IFS attractor to a PNG (chaos game, --deterministic K or --adaptive)");
    r->add_option("file", ra->file, kIfsFileHelp)->required();
    r->add_option("--entry", ra->entry, "entry name (default: the first entry)");
    r->add_option("--out", ra->out, "output PNG")->required();
    add_whole(r, "--size", ra->size, 1, kMaxRenderSize,
              "image width = height in pixels (default 512; at most 4096 x 4096 = 16.8 Mpx, about 0.5 GB)");
    add_whole(r, "--points", ra->points, uint64_t(1), kMaxRenderPoints, "chaos-game points (default 40 per pixel, at least 1e6)");
    add_whole(r, "--seed", ra->seed, uint64_t(0), UINT64_MAX, "random seed (default 1)");
    add_whole(r, "--burn-in", ra->burn_in, 0, kMaxBurnIn, "unplotted iterations per walker (default 20)");
    add_whole(r, "--walkers", ra->walkers, 1, kMaxWalkers, "independent walkers (default 8)");
    add_whole(r, "--deterministic", ra->deterministic, 0, kMaxDeterministicLevel, "draw level K of the deterministic algorithm instead");
    r->add_flag("--adaptive", ra->adaptive,
                "2D: the adaptive deterministic algorithm instead: subdivide every piece until it is at most "
                "--piece-size pixels across (agrees with the chaos game even where fixed levels stay coarse, e.g. the fern)");
    CLI::Option* piece_size = add_real(r, "--piece-size", ra->piece_size, 0, kMaxPieceSize, true,
                                       "with --adaptive: largest piece size in pixels (default 1)");
    CLI::Option* max_pieces = add_whole(r, "--max-pieces", ra->max_pieces, uint64_t(1), kMaxAdaptivePieces,
                                        "with --adaptive: piece cap, an error beyond it (default 2000000)");
    r->add_option("--start", ra->start, "deterministic/adaptive start shape: box (attractor's bounding box, default), square, triangle");
    r->add_option("--bounds", ra->bounds, "view window xmin,xmax,ymin,ymax (default: frame the attractor)");
    r->add_option("--mode", ra->mode, "probabilities: given (default), equal, det");
    r->add_option("--colour,--color", ra->colour, "color (by map, 2D default), density, ink (black on white), shaded (3D default: depth-buffered, lit)");
    add_real(r, "--gamma", ra->gamma, kMinGamma, kMaxGamma, false, "tone-mapping gamma (default 2.2)");
    add_real(r, "--brightness", ra->brightness, 0, kMaxBrightness, true, "tone-mapping brightness (default 1)");
    add_real(r, "--yaw", ra->yaw, -kMaxYaw, kMaxYaw, false, "3D: view yaw in degrees (default 30)");
    add_real(r, "--pitch", ra->pitch, -kMaxPitch, kMaxPitch, false, "3D: view pitch in degrees (default 20)");
    r->callback([ra, piece_size, max_pieces] {
        ra->piece_size_given = piece_size->count() > 0;
        ra->max_pieces_given = max_pieces->count() > 0;
        render(*ra);
    });

    // ifs-info
    auto ipath = std::make_shared<std::string>();
    auto ijson = std::make_shared<bool>(false);
    CLI::App* i = app.add_subcommand("ifs-info", "entries, maps, probabilities, contraction factors, dimension (exit 2 when an entry has errors)");
    i->add_option("file", *ipath, kIfsFileHelp)->required();
    i->add_flag("--json", *ijson, "print JSON");
    i->callback([ipath, ijson] { ifs_info(*ipath, *ijson); });

    // bench
    struct BenchArgs { bool json = false; uint64_t points = 40000000; int reps = 5; int walkers = 8; };
    auto ba = std::make_shared<BenchArgs>();
    CLI::App* b = app.add_subcommand("bench", "chaos-game throughput (Mpts/s): one-walker baseline vs the engine");
    b->add_flag("--json", ba->json, "print JSON {\"native_one_walker_mpts\": ..., \"native_engine_mpts\": ...}");
    add_whole(b, "--points", ba->points, kMinBenchPoints, kMaxBenchPoints, "points per run (default 4e7; --points x --reps at most 2e9)");
    add_whole(b, "--reps", ba->reps, 1, kMaxBenchReps, "repetitions, the median is reported (default 5)");
    add_whole(b, "--walkers", ba->walkers, 1, kMaxWalkers, "engine walkers (default 8)");
    b->callback([ba] { bench(ba->json, ba->points, ba->reps, ba->walkers); });

    // points
    struct PointsArgs { std::string file, entry; uint64_t n = 10, seed = 1; int burn_in = 20; bool engine = false; int walkers = 8; int histogram = 0; };
    auto pa = std::make_shared<PointsArgs>();
    CLI::App* p = app.add_subcommand("points", "print the first N chaos-game points as JSON (native/wasm parity reference)");
    p->add_option("file", pa->file, kIfsFileHelp)->required();
    p->add_option("--entry", pa->entry, "entry name (default: the first entry)");
    add_whole(p, "--n", pa->n, uint64_t(0), kMaxHistogramPoints,
              "number of points (default 10; at most 1e7 printed, 2e8 with --histogram)");
    add_whole(p, "--seed", pa->seed, uint64_t(0), UINT64_MAX, "random seed (default 1)");
    add_whole(p, "--burn-in", pa->burn_in, 0, kMaxBurnIn, "unplotted iterations first (default 20)");
    p->add_flag("--engine", pa->engine, "the float engine's points (walkers round-robin) instead of the double reference");
    add_whole(p, "--walkers", pa->walkers, 1, kMaxWalkers, "engine walkers (default 8)");
    add_whole(p, "--histogram", pa->histogram, kMinHistogramSize, kMaxHistogramSize,
              "with --engine: run N points into a SIZE x SIZE histogram framed on the attractor and print its fingerprint");
    p->callback([pa] { points_cmd(pa->file, pa->entry, pa->n, pa->seed, pa->burn_in, pa->engine, pa->walkers, pa->histogram); });
}

}  // namespace tl::cli
