// tonemap.cpp — see tonemap.hpp for the formulas.
#include "tonemap.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace tl {

std::string tone_mode_name(ToneMode m) {
    switch (m) {
        case ToneMode::Density: return "density";
        case ToneMode::ColorByMap: return "color";
        case ToneMode::Ink: return "ink";
    }
    return "color";
}

Result<ToneMode> parse_tone_mode(const std::string& s) {
    std::string l;
    for (char c : s) l += char(std::tolower(static_cast<unsigned char>(c)));
    if (l == "density" || l == "flame" || l == "log") return ToneMode::Density;
    if (l == "color" || l == "colour" || l == "map" || l == "bymap") return ToneMode::ColorByMap;
    if (l == "ink" || l == "paper") return ToneMode::Ink;
    return Result<ToneMode>::fail("unknown colour mode '" + s + "': expected density, color or ink");
}

Rgb8 map_colour(int index) {
    // A hand-picked set for the first maps (distinct on black and on white), then golden-angle hues.
    static const Rgb8 base[] = {{230, 80, 60},  {60, 170, 90},  {70, 130, 230}, {240, 190, 40},
                                {180, 90, 210}, {40, 190, 200}, {240, 130, 40}, {200, 200, 200}};
    if (index < 0) index = 0;
    if (index < 8) return base[index];
    const double h = std::fmod(index * 137.50776405, 360.0) / 60.0;
    const double s = 0.65, v = 0.9;
    const int i = int(h) % 6;
    const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double r = v, g = t, b = p;
    switch (i) {
        case 0: r = v; g = t; b = p; break;
        case 1: r = q; g = v; b = p; break;
        case 2: r = p; g = v; b = t; break;
        case 3: r = p; g = q; b = v; break;
        case 4: r = t; g = p; b = v; break;
        default: r = v; g = p; b = q; break;
    }
    return {uint8_t(r * 255 + 0.5), uint8_t(g * 255 + 0.5), uint8_t(b * 255 + 0.5)};
}

std::vector<Rgb8> map_palette(int n) {
    std::vector<Rgb8> p;
    for (int i = 0; i < n; ++i) p.push_back(map_colour(i));
    return p;
}

std::vector<float> log_density(const Histogram& h, double gamma, double brightness) {
    if (!(gamma > 0) || !std::isfinite(gamma)) gamma = 2.2;
    if (!(brightness >= 0) || !std::isfinite(brightness)) brightness = 1.0;
    std::vector<float> v(h.counts.size(), 0.0f);
    const uint32_t m = h.max_count();
    if (m == 0) return v;
    const double inv = 1.0 / std::log1p(double(m));
    const double g = 1.0 / gamma;
    for (size_t i = 0; i < v.size(); ++i) {
        const uint32_t c = h.counts[i];
        if (c == 0) continue;
        const double d = std::pow(std::log1p(double(c)) * inv, g) * brightness;
        v[i] = float(std::clamp(d, 0.0, 1.0));
    }
    return v;
}

std::vector<uint8_t> tonemap(const Histogram& h, const ToneOptions& o) {
    const size_t n = h.counts.size();
    std::vector<uint8_t> out(n * 4, 255);
    const std::vector<float> v = log_density(h, o.gamma, o.brightness);
    ToneMode mode = o.mode;
    if (mode == ToneMode::ColorByMap && h.planes == 0) mode = ToneMode::Density;
    const std::vector<Rgb8> pal = o.palette.empty() ? map_palette(std::max(1, h.planes)) : o.palette;
    const double floor = std::isfinite(o.ink_floor) ? std::clamp(o.ink_floor, 0.0, 1.0) : 0.55;
    auto mix = [](uint8_t a, uint8_t b, double t) { return uint8_t(std::lround(a + (double(b) - a) * t)); };
    for (size_t i = 0; i < n; ++i) {
        uint8_t* px = &out[i * 4];
        const uint32_t c = h.counts[i];
        if (mode == ToneMode::Ink) {
            if (c == 0) { px[0] = o.paper[0]; px[1] = o.paper[1]; px[2] = o.paper[2]; continue; }
            const double t = floor + (1 - floor) * v[i];
            for (int k = 0; k < 3; ++k) px[k] = mix(o.paper[size_t(k)], o.ink[size_t(k)], t);
            continue;
        }
        double col[3] = {double(o.colour[0]), double(o.colour[1]), double(o.colour[2])};
        if (mode == ToneMode::ColorByMap && c > 0) {
            double acc[3] = {0, 0, 0}, tot = 0;
            for (int k = 0; k < h.planes; ++k) {
                const double w = h.map_counts[size_t(k) * n + i];
                if (w == 0) continue;
                const Rgb8& pc = pal[size_t(k) % pal.size()];
                for (int j = 0; j < 3; ++j) acc[j] += w * pc[size_t(j)];
                tot += w;
            }
            if (tot > 0)
                for (int j = 0; j < 3; ++j) col[j] = acc[j] / tot;
        }
        const double t = c == 0 ? 0.0 : v[i];
        for (int k = 0; k < 3; ++k) px[k] = uint8_t(std::lround(std::clamp(o.background[size_t(k)] + (col[k] - o.background[size_t(k)]) * t, 0.0, 255.0)));
    }
    return out;
}

// ---- Fast tone mapping (the live preview) ----------------------------------------------------------------
// v(c) from a lookup table over the distinct counts (log1p and pow once per count value up to 65,536,
// not once per pixel), per-map colour mix only on visited pixels.
void fast_tonemap(const Histogram& h, const ToneOptions& o, std::vector<uint8_t>& out, std::vector<float>& lut) {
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
    ToneMode mode = o.mode;
    if (mode == ToneMode::ColorByMap && h.planes == 0) mode = ToneMode::Density;
    const std::vector<Rgb8> pal = o.palette.empty() ? map_palette(std::max(1, h.planes)) : o.palette;
    const double floor = std::isfinite(o.ink_floor) ? std::clamp(o.ink_floor, 0.0, 1.0) : 0.55;
    const uint8_t bg[3] = {o.background[0], o.background[1], o.background[2]};
    const uint8_t paper[3] = {o.paper[0], o.paper[1], o.paper[2]};
    auto round8 = [](double x) { return uint8_t(std::lround(std::clamp(x, 0.0, 255.0))); };
    for (size_t i = 0; i < n; ++i) {
        uint8_t* px = &out[i * 4];
        px[3] = 255;
        const uint32_t c = h.counts[i];
        if (c == 0) {
            const uint8_t* b = mode == ToneMode::Ink ? paper : bg;
            px[0] = b[0]; px[1] = b[1]; px[2] = b[2];
            continue;
        }
        const double v = c <= lut_n ? lut[c] : vof(c);
        if (mode == ToneMode::Ink) {
            const double t = floor + (1 - floor) * v;
            for (int k = 0; k < 3; ++k) px[k] = uint8_t(std::lround(o.paper[size_t(k)] + (double(o.ink[size_t(k)]) - o.paper[size_t(k)]) * t));
            continue;
        }
        double col[3] = {double(o.colour[0]), double(o.colour[1]), double(o.colour[2])};
        if (mode == ToneMode::ColorByMap) {
            double acc[3] = {0, 0, 0}, tot = 0;
            for (int k = 0; k < h.planes; ++k) {
                const double w = h.map_counts[size_t(k) * n + i];
                if (w == 0) continue;
                const Rgb8& pc = pal[size_t(k) % pal.size()];
                acc[0] += w * pc[0]; acc[1] += w * pc[1]; acc[2] += w * pc[2];
                tot += w;
            }
            if (tot > 0) { col[0] = acc[0] / tot; col[1] = acc[1] / tot; col[2] = acc[2] / tot; }
        }
        for (int k = 0; k < 3; ++k) px[k] = round8(bg[k] + (col[k] - bg[k]) * v);
    }
}


}  // namespace tl
