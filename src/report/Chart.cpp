#include "report/Chart.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

#include "report/OutputFiles.h"

namespace svo {
namespace {

// 5x7 glyphs, one byte per row from top to bottom, bit 4 = leftmost column.
constexpr const char* kGlyphChars = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.-^/()%*:=+,_?";
constexpr std::uint8_t kGlyphs[][7] = {
    {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E},  // 0
    {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},  // 1
    {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F},  // 2
    {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},  // 3
    {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02},  // 4
    {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},  // 5
    {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E},  // 6
    {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},  // 7
    {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E},  // 8
    {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C},  // 9
    {0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11},  // A
    {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E},  // B
    {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E},  // C
    {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C},  // D
    {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F},  // E
    {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10},  // F
    {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F},  // G
    {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},  // H
    {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E},  // I
    {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C},  // J
    {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11},  // K
    {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F},  // L
    {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11},  // M
    {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11},  // N
    {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E},  // O
    {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10},  // P
    {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D},  // Q
    {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11},  // R
    {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E},  // S
    {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04},  // T
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E},  // U
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04},  // V
    {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A},  // W
    {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11},  // X
    {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04},  // Y
    {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F},  // Z
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C},  // .
    {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00},  // -
    {0x04, 0x0A, 0x11, 0x00, 0x00, 0x00, 0x00},  // ^
    {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00},  // /
    {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02},  // (
    {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08},  // )
    {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03},  // %
    {0x00, 0x04, 0x15, 0x0E, 0x15, 0x04, 0x00},  // *
    {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00},  // :
    {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00},  // =
    {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00},  // +
    {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08},  // ,
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F},  // _
    {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04},  // ?
};
static_assert(sizeof(kGlyphs) / sizeof(kGlyphs[0]) == std::char_traits<char>::length(kGlyphChars));

const std::uint8_t* glyph(char c) {
  const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const char* hit = std::strchr(kGlyphChars, upper);
  if (upper == '\0' || hit == nullptr) hit = std::strchr(kGlyphChars, '?');
  return kGlyphs[hit - kGlyphChars];
}

void setPixel(RgbImage& image, int x, int y, Rgb colour) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  const std::size_t at = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3;
  image.pixels[at] = colour[0];
  image.pixels[at + 1] = colour[1];
  image.pixels[at + 2] = colour[2];
}

void fillRect(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y) {
    for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) setPixel(image, x, y, colour);
  }
}

void outlineRect(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  fillRect(image, x0, y0, x1, y0 + 1, colour);
  fillRect(image, x0, y1 - 1, x1, y1, colour);
  fillRect(image, x0, y0, x0 + 1, y1, colour);
  fillRect(image, x1 - 1, y0, x1, y1, colour);
}

Rgb lighter(Rgb c) {
  Rgb out{};
  for (std::size_t i = 0; i < 3; ++i) out[i] = static_cast<std::uint8_t>((c[i] + 2 * 255) / 3);
  return out;
}

// Bar with hatching: a light fill crossed by diagonal stripes of the full colour.
void hatchedRect(RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  const Rgb light = lighter(colour);
  for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y) {
    for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) {
      setPixel(image, x, y, (x + y) % 6 < 2 ? colour : light);
    }
  }
  outlineRect(image, x0, y0, x1, y1, colour);
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty()) lines.emplace_back();
  return lines;
}

// Label of the decade 10^k: plain decimals near 1, "10^k" beyond.
std::string decadeLabel(int k) {
  if (k >= 0 && k <= 5) return "1" + std::string(std::size_t(k), '0');
  if (k < 0 && k >= -3) return "0." + std::string(std::size_t(-k - 1), '0') + "1";
  return "10^" + std::to_string(k);
}

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kGrid{225, 225, 225};
constexpr Rgb kAxis{60, 60, 60};

}  // namespace

int textWidth(const std::string& text, int scale) {
  return text.empty() ? 0 : (int(text.size()) * 6 - 1) * scale;
}

void drawText(RgbImage& image, int x, int y, const std::string& text, Rgb colour, int scale) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int cx = x + int(i) * 6 * scale;
    if (text[i] == ' ') continue;
    const std::uint8_t* rows = glyph(text[i]);
    for (int row = 0; row < 7; ++row) {
      for (int col = 0; col < 5; ++col) {
        if ((rows[row] >> (4 - col) & 1) == 0) continue;
        fillRect(image, cx + col * scale, y + row * scale, cx + (col + 1) * scale,
                 y + (row + 1) * scale, colour);
      }
    }
  }
}

RgbImage renderBarChart(const BarChart& chart) {
  RgbImage image;
  image.width = std::max(chart.width, 200);
  image.height = std::max(chart.height, 150);
  image.pixels.assign(std::size_t(image.width) * std::size_t(image.height) * 3, 255);

  // Layout: title on top, tick labels on the left, group labels and legend at the bottom.
  int maxLabelLines = 1;
  for (const ChartGroup& group : chart.groups) {
    maxLabelLines = std::max(maxLabelLines, int(splitLines(group.label).size()));
  }
  const int legendHeight = chart.footnote.empty() ? 20 : 32;
  const int left = 70;
  const int right = image.width - 20;
  const int top = 40;
  const int bottom = image.height - (12 + 10 * maxLabelLines + legendHeight);
  const int plotHeight = std::max(bottom - top, 10);

  drawText(image, (image.width - textWidth(chart.title, 2)) / 2, 10, chart.title, kBlack, 2);
  drawText(image, 8, top - 14, chart.yLabel, kBlack);

  // The log10 range: whole decades around every positive value.
  double lo = 0.0;
  double hi = 1.0;
  bool any = false;
  for (const ChartGroup& group : chart.groups) {
    for (const ChartBar& bar : group.bars) {
      if (!(bar.value > 0.0) || !std::isfinite(bar.value)) continue;
      const double l = std::log10(bar.value);
      lo = any ? std::min(lo, l) : l;
      hi = any ? std::max(hi, l) : l;
      any = true;
    }
  }
  int loDecade = any ? int(std::floor(lo)) : 0;
  int hiDecade = any ? int(std::ceil(hi)) : 1;
  if (hiDecade <= loDecade) hiDecade = loDecade + 1;
  const auto yOf = [&](double log10Value) {
    const double t = (log10Value - loDecade) / double(hiDecade - loDecade);
    return bottom - int(std::lround(t * plotHeight));
  };

  // Grid lines and ticks: a labelled line per decade, short ticks at 2..9 times a decade.
  const int decadeStep = std::max(1, (hiDecade - loDecade + 11) / 12);
  for (int k = loDecade; k <= hiDecade; ++k) {
    const int y = yOf(double(k));
    if ((k - loDecade) % decadeStep == 0) {
      fillRect(image, left, y, right, y + 1, kGrid);
      fillRect(image, left - 6, y, left, y + 1, kAxis);
      const std::string label = decadeLabel(k);
      drawText(image, left - 9 - textWidth(label), y - 3, label, kBlack);
    }
    if (k == hiDecade || decadeStep > 1) continue;
    for (int m = 2; m <= 9; ++m) {
      const int ym = yOf(k + std::log10(double(m)));
      fillRect(image, left - 3, ym, left, ym + 1, kAxis);
    }
  }

  // Bars.
  const int groupCount = std::max(int(chart.groups.size()), 1);
  const int seriesCount = std::max(int(chart.series.size()), 1);
  const double groupWidth = double(right - left) / groupCount;
  const double barWidth = groupWidth * 0.8 / seriesCount;
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const ChartGroup& group = chart.groups[g];
    const double groupX = left + groupWidth * double(g);
    for (std::size_t s = 0; s < group.bars.size() && s < chart.series.size(); ++s) {
      const ChartBar& bar = group.bars[s];
      if (!(bar.value > 0.0) || !std::isfinite(bar.value)) continue;
      const int x0 = int(std::lround(groupX + groupWidth * 0.1 + barWidth * double(s)));
      const int x1 = std::max(
          int(std::lround(groupX + groupWidth * 0.1 + barWidth * double(s + 1))) - 1, x0 + 1);
      const int y0 = std::min(yOf(std::log10(bar.value)), bottom - 1);
      if (bar.hatched) {
        hatchedRect(image, x0, y0, x1, bottom, chart.series[s].colour);
      } else {
        fillRect(image, x0, y0, x1, bottom, chart.series[s].colour);
      }
    }
    // Group label, centred, one row per line, cut to the group's width.
    const std::vector<std::string> lines = splitLines(group.label);
    const int maxChars = std::max(int(groupWidth) / 6, 1);
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const std::string line = lines[l].substr(0, std::size_t(maxChars));
      const int cx = int(groupX + groupWidth / 2) - textWidth(line) / 2;
      drawText(image, cx, bottom + 8 + 10 * int(l), line, kBlack);
    }
  }

  // Axes over the bars.
  fillRect(image, left, top, left + 1, bottom + 1, kAxis);
  fillRect(image, left, bottom, right, bottom + 1, kAxis);

  // Legend: a swatch and the name of every series, in one row.
  const int legendY = image.height - legendHeight;
  int x = left;
  for (const ChartSeries& series : chart.series) {
    fillRect(image, x, legendY, x + 12, legendY + 9, series.colour);
    drawText(image, x + 16, legendY + 1, series.name, kBlack);
    x += 16 + textWidth(series.name) + 24;
  }
  if (!chart.footnote.empty()) {
    hatchedRect(image, left, legendY + 13, left + 12, legendY + 22, kAxis);
    drawText(image, left + 16, legendY + 14, chart.footnote, kBlack);
  }
  return image;
}

void writeBarChart(const std::filesystem::path& png, const BarChart& chart) {
  const RgbImage image = renderBarChart(chart);
  writePng(png, image.width, image.height, 3, image.pixels);
}

}  // namespace svo
