#include "geometry/GpuGeometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace svo {
namespace {

gl::Texture makeTexture(const Texture& t, const std::string& label) {
  gl::Texture tex(label, GL_TEXTURE_2D);
  const int levels = 1 + int(std::floor(std::log2(std::max(1, std::max(t.width, t.height)))));
  glTextureStorage2D(tex.id(), levels, GL_SRGB8_ALPHA8, t.width, t.height);
  // Rows go up as stored (top row first), so v = 0 addresses the image's top row: the
  // glTF convention. The OBJ loader flips v into it.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(tex.id(), 0, 0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      t.rgba.data());
  glGenerateTextureMipmap(tex.id());
  glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  return tex;
}

}  // namespace

GpuGeometry::GpuGeometry(const Scene& scene, const TriangleSoup& soup)
    : materials_(scene.materials), triangles_(soup.size()) {
  if (materials_.empty()) materials_.push_back(Material{});
  // Sort triangles by material so each material is one draw.
  std::vector<std::uint32_t> order(soup.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return soup.materials[a] < soup.materials[b];
  });
  std::vector<GpuVertex> data;
  data.reserve(soup.size() * 3);
  for (std::uint32_t t : order) {
    const std::uint32_t m =
        std::min<std::uint32_t>(soup.materials[t], std::uint32_t(materials_.size() - 1));
    if (ranges_.empty() || ranges_.back().material != m) {
      ranges_.push_back(DrawRange{m, std::uint32_t(data.size()), 0});
    }
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = std::size_t(t) * 3 + std::size_t(k);
      data.push_back(GpuVertex{soup.positions[i], soup.normals[i], soup.uvs[i]});
    }
    ranges_.back().vertexCount += 3;
  }
  vertices_ = gl::Buffer("scene.vertices", data.size() * sizeof(GpuVertex), data.data());
  vao_ = gl::VertexArray("scene.vao");
  glVertexArrayVertexBuffer(vao_.id(), 0, vertices_.id(), 0, sizeof(GpuVertex));
  const GLuint offsets[3] = {offsetof(GpuVertex, position), offsetof(GpuVertex, normal),
                             offsetof(GpuVertex, uv)};
  const GLint sizes[3] = {3, 3, 2};
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(vao_.id(), a);
    glVertexArrayAttribFormat(vao_.id(), a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
    glVertexArrayAttribBinding(vao_.id(), a, 0);
  }

  white_ = gl::Texture("texture.white", GL_TEXTURE_2D);
  glTextureStorage2D(white_.id(), 1, GL_RGBA8, 1, 1);
  const std::uint8_t px[4] = {255, 255, 255, 255};
  glTextureSubImage2D(white_.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    if (t.width > 0 && t.height > 0 &&
        t.rgba.size() == std::size_t(t.width) * std::size_t(t.height) * 4) {
      textures_.push_back(makeTexture(t, "texture." + std::to_string(i)));
    } else {
      textures_.emplace_back();
    }
  }
}

bool GpuGeometry::hasTexture(std::uint32_t material) const {
  if (material >= materials_.size()) return false;
  const int t = materials_[material].texture;
  return t >= 0 && std::size_t(t) < textures_.size() && bool(textures_[std::size_t(t)]);
}

const gl::Texture& GpuGeometry::albedoTexture(std::uint32_t material) const {
  return hasTexture(material) ? textures_[std::size_t(materials_[material].texture)] : white_;
}

}  // namespace svo
