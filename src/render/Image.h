// Float images read back from textures, and the files they go to: linear PFM (written and
// read here) and 8-bit PNG (read here for the golden-image tests; written by report/).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

#include "gl/Handles.h"

namespace svo {

// RGBA floats, four per pixel, rows top to bottom.
struct ImageF {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;

  [[nodiscard]] glm::vec4 at(int x, int y) const {
    const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

// 8-bit RGB, rows top to bottom.
struct ImageRgb8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

// Level 0 of a 2D texture as RGBA floats (any size; GL's bottom-up rows flipped).
ImageF readTexture(const gl::Texture& texture);
// Level 0 of a 2D texture as 8-bit RGB, flipped to rows top to bottom.
ImageRgb8 readTextureRgb8(const gl::Texture& texture);

// Portable float map, colour ("PF"), little-endian (scale -1), rows bottom to top as the
// format says; written atomically (writeFileAtomic). Throws OutputError naming the path.
void writePfm(const std::filesystem::path& path, const ImageF& image);
// Reads a colour or grey PFM of either byte order; alpha comes back 1. Throws OutputError
// naming the path and what was wrong.
ImageF readPfm(const std::filesystem::path& path);

// Reads a PNG as 8-bit RGB. Throws OutputError naming the path.
ImageRgb8 readPng(const std::filesystem::path& path);

// Applies `f` (linear RGB -> display RGB in [0, 1]) per pixel and quantizes to 8 bits.
template <class F>
ImageRgb8 toRgb8(const ImageF& image, F&& f) {
  ImageRgb8 out{image.width, image.height, {}};
  out.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
  for (std::size_t p = 0; p < std::size_t(image.width) * std::size_t(image.height); ++p) {
    const glm::vec3 c =
        f(glm::vec3(image.rgba[4 * p], image.rgba[4 * p + 1], image.rgba[4 * p + 2]));
    for (int k = 0; k < 3; ++k) {
      const float v = c[k] < 0.0f ? 0.0f : (c[k] > 1.0f ? 1.0f : c[k]);
      out.rgb[3 * p + std::size_t(k)] = std::uint8_t(v * 255.0f + 0.5f);
    }
  }
  return out;
}

}  // namespace svo
