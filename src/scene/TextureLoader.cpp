#include "scene/TextureLoader.h"

#include <system_error>

#include <stb_image.h>

namespace svo::detail {

namespace fs = std::filesystem;

bool toRgba8(const unsigned char* pixels, std::size_t byteCount, int width, int height,
             int channels, int bits, std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || (bits != 8 && bits != 16)) {
    return false;
  }
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t bytesPerChannel = bits == 16 ? 2 : 1;
  if (pixels == nullptr ||
      byteCount < count * static_cast<std::size_t>(channels) * bytesPerChannel) {
    return false;
  }
  rgba.assign(4 * count, 255);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint8_t c[4] = {0, 0, 0, 255};
    for (int k = 0; k < channels; ++k) {
      const std::size_t at =
          (i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(k)) * bytesPerChannel;
      // 16-bit samples are little endian in tinygltf's buffers; keep the high byte.
      c[k] = bits == 16 ? pixels[at + 1] : pixels[at];
    }
    if (channels <= 2) {  // grey or grey + alpha
      c[3] = channels == 2 ? c[1] : 255;
      c[1] = c[0];
      c[2] = c[0];
    }
    for (int k = 0; k < 4; ++k) rgba[4 * i + static_cast<std::size_t>(k)] = c[k];
  }
  return true;
}

std::optional<Texture> decodeImageFile(const fs::path& path, std::string& error) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    error = "not found";
    return std::nullopt;
  }
  int width = 0;
  int height = 0;
  int channels = 0;
  stbi_uc* pixels = stbi_load(path.string().c_str(), &width, &height, &channels, 4);
  if (pixels == nullptr) {
    const char* reason = stbi_failure_reason();
    error = std::string("cannot be decoded (") + (reason ? reason : "unknown reason") + ")";
    return std::nullopt;
  }
  Texture texture;
  texture.path = path.string();
  texture.width = width;
  texture.height = height;
  const std::size_t bytes = 4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  texture.rgba.assign(pixels, pixels + bytes);
  stbi_image_free(pixels);
  return texture;
}

int addTextureFile(Scene& scene, const fs::path& path, const std::string& owner) {
  const std::string key = path.lexically_normal().string();
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    if (scene.textures[i].path == key) return static_cast<int>(i);
  }
  std::string error;
  std::optional<Texture> texture = decodeImageFile(key, error);
  if (!texture) {
    scene.stats.warnings.push_back(owner + ": texture \"" + key + "\" " + error +
                                   ", using the albedo instead");
    return -1;
  }
  texture->path = key;
  scene.textures.push_back(std::move(*texture));
  return static_cast<int>(scene.textures.size() - 1);
}

}  // namespace svo::detail
