// What the path tracer shades with at a surface point, as the renderer's G-buffer defines
// it (shaders/render/gbuffer.frag): the interpolated vertex normal turned towards the viewer
// (surfaces are two-sided), albedo = material albedo x the sRGB-decoded base colour texture
// (bilinear, level 0, repeat), F0 = Material::specular, perceptual roughness, emission.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reference/RayScene.h"
#include "scene/Scene.h"

namespace svo::reference {

struct Shading {
  glm::dvec3 position{0.0};
  glm::dvec3 faceNormal{0.0, 1.0, 0.0};  // unit, on the viewer's side
  glm::dvec3 normal{0.0, 1.0, 0.0};      // unit shading normal, on the viewer's side
  glm::dvec3 albedo{0.8};
  glm::dvec3 emission{0.0};  // radiance, the same on both sides
  double f0 = 0.0;           // Material::specular
  double roughness = 1.0;    // perceptual, as stored (the BRDF clamps it)
  std::uint32_t triangle = 0;
  SurfaceHit hit;
};

class Surfaces {
 public:
  // Copies the materials and decodes every texture to linear RGB once.
  explicit Surfaces(const Scene& scene);

  // The surface at `hit` seen from the side `towardsViewer` points to (any length).
  [[nodiscard]] Shading shade(const SurfaceHit& hit, const glm::dvec3& towardsViewer) const;

  // Albedo x texture at uv, as the G-buffer samples it.
  [[nodiscard]] glm::dvec3 albedo(std::uint32_t material, const glm::dvec2& uv) const;
  [[nodiscard]] const Material& material(std::uint32_t index) const;

 private:
  struct LinearTexture {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> rgb;  // linear, rows top to bottom (v = 0 is the top row)
  };
  std::vector<Material> materials_;
  std::vector<LinearTexture> textures_;
};

// IEC 61966-2-1 decoding of one 8-bit sRGB value.
double srgbToLinear(std::uint8_t value);

}  // namespace svo::reference
