#include "render/Image.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <stb_image.h>

#include "report/OutputFiles.h"

namespace svo {
namespace fs = std::filesystem;

namespace {

glm::ivec2 textureSize(GLuint texture) {
  GLint w = 0, h = 0;
  glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_WIDTH, &w);
  glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_HEIGHT, &h);
  return {w, h};
}

template <class T>
void flipRows(std::vector<T>& data, int width, int height, int channels) {
  const std::size_t row = std::size_t(width) * std::size_t(channels);
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(data.begin() + std::ptrdiff_t(std::size_t(y) * row),
                     data.begin() + std::ptrdiff_t(std::size_t(y + 1) * row),
                     data.begin() + std::ptrdiff_t(std::size_t(height - 1 - y) * row));
  }
}

}  // namespace

ImageF readTexture(const gl::Texture& t) {
  const GLuint texture = t.id();
  const glm::ivec2 size = textureSize(texture);
  ImageF image{size.x, size.y, {}};
  image.rgba.resize(std::size_t(size.x) * std::size_t(size.y) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(image.rgba.size() * sizeof(float)),
                    image.rgba.data());
  flipRows(image.rgba, size.x, size.y, 4);
  return image;
}

ImageRgb8 readTextureRgb8(const gl::Texture& t) {
  const GLuint texture = t.id();
  const glm::ivec2 size = textureSize(texture);
  ImageRgb8 image{size.x, size.y, {}};
  image.rgb.resize(std::size_t(size.x) * std::size_t(size.y) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(texture, 0, GL_RGB, GL_UNSIGNED_BYTE, GLsizei(image.rgb.size()),
                    image.rgb.data());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  flipRows(image.rgb, size.x, size.y, 3);
  return image;
}

void writePfm(const fs::path& path, const ImageF& image) {
  static_assert(std::endian::native == std::endian::little, "PFM writer assumes little endian");
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4) {
    throw OutputError(path.string() + ": bad image dimensions for PFM");
  }
  std::string bytes =
      "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
  const std::size_t header = bytes.size();
  bytes.resize(header + std::size_t(image.width) * std::size_t(image.height) * 12);
  char* out = bytes.data() + header;
  for (int y = image.height - 1; y >= 0; --y) {  // PFM rows go bottom to top
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4;
      std::memcpy(out, &image.rgba[i], 12);
      out += 12;
    }
  }
  writeFileAtomic(path, bytes);
}

ImageF readPfm(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OutputError(path.string() + ": cannot open the PFM file");
  std::string magic;
  int width = 0, height = 0;
  double scale = 0.0;
  in >> magic >> width >> height >> scale;
  if (!in || (magic != "PF" && magic != "Pf") || width <= 0 || height <= 0 || scale == 0.0) {
    throw OutputError(path.string() +
                      ": not a PFM file (expected 'PF' or 'Pf', width, height, "
                      "scale)");
  }
  in.get();  // the single whitespace character after the scale
  const int channels = magic == "PF" ? 3 : 1;
  std::vector<float> data(std::size_t(width) * std::size_t(height) * std::size_t(channels));
  in.read(reinterpret_cast<char*>(data.data()), std::streamsize(data.size() * sizeof(float)));
  if (!in) throw OutputError(path.string() + ": the PFM file is truncated");
  if ((scale > 0.0) != (std::endian::native == std::endian::big)) {
    for (float& f : data) {
      const auto u = std::bit_cast<std::uint32_t>(f);
      f = std::bit_cast<float>((u >> 24) | ((u >> 8) & 0xFF00u) | ((u << 8) & 0xFF0000u) |
                               (u << 24));
    }
  }
  ImageF image{width, height, {}};
  image.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
  for (int y = 0; y < height; ++y) {
    const int row = height - 1 - y;
    for (int x = 0; x < width; ++x) {
      const std::size_t s =
          (std::size_t(row) * std::size_t(width) + std::size_t(x)) * std::size_t(channels);
      const std::size_t d = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
      for (int k = 0; k < 3; ++k)
        image.rgba[d + std::size_t(k)] = data[s + (channels == 3 ? std::size_t(k) : 0)];
      image.rgba[d + 3] = 1.0f;
    }
  }
  return image;
}

ImageRgb8 readPng(const fs::path& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.string().c_str(), &w, &h, &channels, 3);
  if (pixels == nullptr) {
    const char* reason = stbi_failure_reason();
    throw OutputError(path.string() + ": cannot read the PNG: " + (reason ? reason : "unknown"));
  }
  ImageRgb8 image{w, h,
                  std::vector<std::uint8_t>(pixels, pixels + std::size_t(w) * std::size_t(h) * 3)};
  stbi_image_free(pixels);
  return image;
}

}  // namespace svo
