// Texture files for materials: decoded to RGBA8 with stb_image, shared between materials
// that name the same file. Internal to src/scene.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/Scene.h"

namespace svo::detail {

// Decodes an image file to RGBA8; std::nullopt, with the reason in `error`, when it cannot.
std::optional<Texture> decodeImageFile(const std::filesystem::path& path, std::string& error);

// Converts decoded pixels with 1-4 channels of 8 or 16 bits to RGBA8; false on a size mismatch.
bool toRgba8(const unsigned char* pixels, std::size_t byteCount, int width, int height,
             int channels, int bits, std::vector<std::uint8_t>& rgba);

// The index in scene.textures of the image at `path`, loading it the first time. When it is
// missing or cannot be decoded, returns -1 and adds a warning to scene.stats naming the
// texture and `owner` (e.g. `scene.mtl: material "wood"`): the material keeps its albedo.
int addTextureFile(Scene& scene, const std::filesystem::path& path, const std::string& owner);

}  // namespace svo::detail
