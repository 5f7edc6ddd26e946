#include "reference/Surface.h"

#include <algorithm>
#include <cmath>

namespace svo::reference {

double srgbToLinear(std::uint8_t value) {
  const double c = double(value) / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Surfaces::Surfaces(const Scene& scene) : materials_(scene.materials) {
  if (materials_.empty()) materials_.push_back(Material{});
  double table[256];
  for (int i = 0; i < 256; ++i) table[i] = srgbToLinear(std::uint8_t(i));
  textures_.resize(scene.textures.size());
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    if (t.width <= 0 || t.height <= 0 ||
        t.rgba.size() != std::size_t(t.width) * std::size_t(t.height) * 4) {
      continue;  // the renderer draws such a material with its albedo alone (white texture)
    }
    LinearTexture& out = textures_[i];
    out.width = t.width;
    out.height = t.height;
    out.rgb.resize(std::size_t(t.width) * std::size_t(t.height));
    for (std::size_t p = 0; p < out.rgb.size(); ++p) {
      out.rgb[p] = glm::vec3(float(table[t.rgba[4 * p]]), float(table[t.rgba[4 * p + 1]]),
                             float(table[t.rgba[4 * p + 2]]));
    }
  }
}

const Material& Surfaces::material(std::uint32_t index) const {
  return materials_[std::min<std::size_t>(index, materials_.size() - 1)];
}

glm::dvec3 Surfaces::albedo(std::uint32_t index, const glm::dvec2& uv) const {
  const Material& m = material(index);
  const glm::dvec3 base(m.albedo);
  if (m.texture < 0 || std::size_t(m.texture) >= textures_.size()) return base;
  const LinearTexture& t = textures_[std::size_t(m.texture)];
  if (t.rgb.empty()) return base;
  // GL_LINEAR with GL_REPEAT on level 0: texel centres at (i + 0.5) / size, sRGB decoded
  // before filtering (as GL filters an SRGB8_ALPHA8 texture).
  const double x = uv.x * double(t.width) - 0.5;
  const double y = uv.y * double(t.height) - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  const auto wrap = [](long long i, int n) { return int(((i % n) + n) % n); };
  const auto texel = [&](long long i, long long j) {
    const glm::vec3& c = t.rgb[std::size_t(wrap(j, t.height)) * std::size_t(t.width) +
                               std::size_t(wrap(i, t.width))];
    return glm::dvec3(c);
  };
  const long long i0 = (long long)fx, j0 = (long long)fy;
  const glm::dvec3 c = (1.0 - ay) * ((1.0 - ax) * texel(i0, j0) + ax * texel(i0 + 1, j0)) +
                       ay * ((1.0 - ax) * texel(i0, j0 + 1) + ax * texel(i0 + 1, j0 + 1));
  return base * c;
}

Shading Surfaces::shade(const SurfaceHit& hit, const glm::dvec3& towardsViewer) const {
  Shading s;
  s.hit = hit;
  s.position = hit.position;
  s.triangle = hit.triangle;
  s.faceNormal = glm::dot(hit.faceNormal, towardsViewer) < 0.0 ? -hit.faceNormal : hit.faceNormal;
  s.normal = glm::dot(hit.normal, towardsViewer) < 0.0 ? -hit.normal : hit.normal;
  const Material& m = material(hit.material);
  s.albedo = albedo(hit.material, hit.uv);
  s.emission = glm::dvec3(m.emission);
  s.f0 = double(m.specular);
  s.roughness = double(m.roughness);
  return s;
}

}  // namespace svo::reference
