// ifs_file_fuzz.cpp — libFuzzer target for the .ifs reader: any bytes must give either entries or an
// error with a sane position, never a crash, hang or sanitizer report. Inputs up to just past the
// reader's byte limit (kMaxIfsFileBytes) are read; beyond the limit the error must be the Budget one.
// Valid entries go further: validate (with its limits and the growth rate), probabilities,
// contraction, dimension, write + re-read (same numbers), the JSON the page reads, and with small
// point budgets the chaos engine, the one-walker reference points, the attractor bounds and a small
// deterministic level. Work per input stays small: the deep checks run for the first 16 entries.
// Built with /usr/bin/clang++ -fsanitize=fuzzer,address by tests/fuzz/CMakeLists.txt.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "chaos.hpp"
#include "hutchinson.hpp"
#include "ifs_file.hpp"
#include "ifs_json.hpp"
#include "ifs_limits.hpp"

namespace {
bool finite_bounds(const tl::Bounds2& b) {
    return std::isfinite(b.xmin) && std::isfinite(b.xmax) && std::isfinite(b.ymin) && std::isfinite(b.ymax) &&
           b.xmin <= b.xmax && b.ymin <= b.ymax;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > tl::kMaxIfsFileBytes + 4096) return 0;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    tl::IfsReadOutcome o = tl::read_ifs_detailed(text);
    if (size > tl::kMaxIfsFileBytes && (o.ok || o.error.code != tl::Errc::Budget)) std::abort();
    if (o.ok && o.file.entries.size() > tl::kMaxIfsEntries) std::abort();
    (void)tl::json_text(tl::ifs_read_json(o));           // the page's JSON: never throws
    if (!o.ok) {
        if (o.error.line < 1 || o.error.column < 1 || o.error.message().empty()) std::abort();
        if (o.error.code != tl::Errc::Syntax && o.error.code != tl::Errc::Budget) std::abort();
        return 0;
    }
    size_t deep = 0;
    for (const tl::Ifs& e : o.file.entries) {
        if (e.maps.empty() || (e.dim != 2 && e.dim != 3) || e.maps.size() > tl::kMaxIfsMaps) std::abort();
        if (++deep > 16) break;
        tl::Validation v = tl::validate(e);
        if (!v.ok() && v.error().message.empty()) std::abort();
        (void)tl::contraction_factors(e);
        auto d = tl::similarity_dimension(e);
        if (d && !std::isfinite(*d)) std::abort();
        auto p = tl::probabilities(e);
        if (p) {
            double s = 0;
            for (double x : p.value()) s += x;
            if (!(std::fabs(s - 1) < 1e-9)) std::abort();
        }
        auto g = tl::growth(e);
        if (g && (g->steps < 0 || g->steps > tl::kGrowthSteps || std::isnan(g->rate))) std::abort();
        (void)tl::json_text(tl::ifs_info_json(e));
        // the writer's text reads back to the same numbers
        auto back = tl::read_ifs(tl::write_ifs_entry(e));
        if (!back.ok() || back->entries.size() != 1) std::abort();
        const tl::Ifs& b = back->entries[0];
        if (b.maps.size() != e.maps.size() || b.dim != e.dim) std::abort();
        for (size_t i = 0; i < e.maps.size(); ++i)
            if (b.maps[i].m != e.maps[i].m || b.maps[i].t != e.maps[i].t || b.maps[i].p != e.maps[i].p) std::abort();
        if (!v.ok()) {
            // refused: every path that draws says so instead of running
            if (tl::chaos_points(e, 1, 16, 5).ok() || tl::attractor_bounds(e, 1000).ok()) std::abort();
            continue;
        }
        auto eng = tl::ChaosEngine::create(e, tl::ChaosOptions{1, 4, 5});
        if (!eng.ok()) std::abort();                     // validate() said it is renderable
        tl::Histogram h = tl::Histogram::make(16, 16, tl::Bounds2{-2, 2, -2, 2}, 2);
        eng.value().run(h, 2000);
        if (h.points() + h.runaway != 2000) std::abort();
        if (eng.value().work() > 2000 + 2000 * tl::kRestartWorkPerPoint + tl::kRestartWorkFloor) std::abort();
        for (float x : eng.value().sample(64))
            if (!std::isfinite(x)) std::abort();
        auto pts = tl::chaos_points(e, 1, 64, 5);        // the reference: points or the budget error
        if (pts.ok()) {
            if (pts->size() != 64 * size_t(e.dim)) std::abort();
            for (double x : pts.value())
                if (!std::isfinite(x)) std::abort();
        } else if (pts.code() != tl::Errc::Budget) {
            std::abort();
        }
        auto bb = tl::attractor_bounds(e, 1000, 1, e.dim == 3 ? tl::oblique_projection() : glm::dmat4(1.0));
        if (bb.ok() && !finite_bounds(bb.value())) std::abort();
        if (!bb.ok() && bb.code() != tl::Errc::Degenerate) std::abort();
        if (e.dim == 3) {
            auto b3 = tl::attractor_bounds3(e, 1000, 1);
            if (b3.ok() && !b3->valid()) std::abort();
        }
        auto lvl = tl::hutchinson_level(e, tl::unit_square(), 2, 4096);
        if (lvl.ok()) tl::rasterize_level(lvl.value(), h);
    }
    return 0;
}
