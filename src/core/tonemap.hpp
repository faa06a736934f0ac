// tonemap.hpp — histogram to RGBA8 image: flame-style log-density with gamma and brightness, colour by
// map, and a plain ink-on-paper mode.
//
// Per pixel with count c and the histogram's largest count M:
//   v = log(1 + c) / log(1 + M)                 (log-density, 0..1)
//   v = clamp(brightness · v^(1/gamma), 0, 1)
//   Density:    rgb = v · colour (white-hot default), on `background`
//   ColorByMap: colour = Σₖ cₖ·palette[k] / c (needs per-map planes; else falls back to Density), · v
//   Ink:        paper where c = 0, else mix(paper, ink, ink_floor + (1 - ink_floor)·v): every visited
//               pixel is visibly inked, denser pixels darker.
// Output rows top first (row 0 = ymax), 4 bytes per pixel, alpha 255.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "chaos.hpp"
#include "result.hpp"

namespace tl {

enum class ToneMode { Density, ColorByMap, Ink };
std::string tone_mode_name(ToneMode m);                  // "density", "color", "ink"
Result<ToneMode> parse_tone_mode(const std::string& s);  // inverse ("colour", "map" accepted too)

using Rgb8 = std::array<uint8_t, 3>;

struct ToneOptions {
    ToneMode mode = ToneMode::ColorByMap;
    double gamma = 2.2;                                  // > 0; larger lifts faint regions
    double brightness = 1.0;                             // >= 0; multiplies v after gamma
    Rgb8 background{0, 0, 0};                            // Density / ColorByMap background
    Rgb8 colour{255, 255, 255};                          // Density ink colour
    Rgb8 paper{255, 255, 255};                           // Ink mode
    Rgb8 ink{0, 0, 0};                                   // Ink mode
    double ink_floor = 0.55;                             // Ink mode: lightest shade of a visited pixel
    std::vector<Rgb8> palette;                           // ColorByMap; empty = map_palette(planes)
};

std::vector<Rgb8> map_palette(int n);                    // n distinct colours (the lab's map colours)
Rgb8 map_colour(int index);                              // colour of map `index` (0-based), same as the palette
// RGBA8, width·height·4 bytes. Bad options (gamma <= 0, NaN) are clamped to the defaults, never NaN.
std::vector<uint8_t> tonemap(const Histogram& h, const ToneOptions& options = {});
// The same picture as tonemap(), about 10x cheaper (what keeps the drag preview interactive): v(c) comes
// from a lookup table over the counts (kept in `lut` between calls) and in float, so a channel may differ
// from tonemap()'s by 1 (rounding). `out` is resized to width·height·4.
void fast_tonemap(const Histogram& h, const ToneOptions& options, std::vector<uint8_t>& out, std::vector<float>& lut);
// The normalized log-density v (before colouring) per pixel, for GPU-side tone mapping.
std::vector<float> log_density(const Histogram& h, double gamma = 2.2, double brightness = 1.0);

}  // namespace tl
