// A tiny self-contained raster chart writer: grouped bars on a log10 y axis, with axis ticks, a
// legend and text labels in a built-in 5x7 bitmap font. Used by the memory report; no GL.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace svo {

using Rgb = std::array<std::uint8_t, 3>;

struct ChartSeries {
  std::string name;
  Rgb colour{0, 0, 0};
};

struct ChartBar {
  double value = 0.0;    // in the chart's y unit; values <= 0 draw no bar
  bool hatched = false;  // drawn lighter with diagonal hatching (e.g. "computed, not measured")
};

struct ChartGroup {
  std::string label;           // printed under the group
  std::vector<ChartBar> bars;  // one per series, in series order; missing bars are not drawn
};

struct BarChart {
  std::string title;
  std::string yLabel;    // unit of the y axis, printed above it
  std::string footnote;  // printed under the legend, e.g. what hatching means
  std::vector<ChartSeries> series;
  std::vector<ChartGroup> groups;
  int width = 1000;
  int height = 500;
};

// 8-bit RGB pixels, rows top to bottom, width * height * 3 bytes.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

// Text in the built-in 5x7 font (lowercase drawn as uppercase; unknown characters as '?').
// `scale` multiplies the glyph size; each character advances 6 * scale pixels.
void drawText(RgbImage& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);
[[nodiscard]] int textWidth(const std::string& text, int scale = 1);

[[nodiscard]] RgbImage renderBarChart(const BarChart& chart);

// Renders and writes the chart through writePng (atomic; throws OutputError naming the path).
void writeBarChart(const std::filesystem::path& png, const BarChart& chart);

}  // namespace svo
