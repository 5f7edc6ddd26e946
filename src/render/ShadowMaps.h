// Shadow maps and reflective-shadow-map targets, one LightView per scene light, rendered
// from the light: a cube map for a point light, a perspective map for a spot light, an
// orthographic map fitted to the scene bounds for a directional light.
//
// Light injection runs one thread per texel of a LightView: `position` holds the world
// position of the surface the texel sees (a = 1 where a surface was hit, 0 where none),
// `normal` its normal turned towards the light, `albedo` its linear albedo. The light's
// irradiance at that point follows from `params` (docs/rendering.md, "Light views").
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "render/RenderSettings.h"
#include "gl/Profiler.h"
#include "scene/Scene.h"
#include "shared/light_params.h"
#include "geometry/GpuGeometry.h"

namespace svo {

struct LightView {
  Light light;
  int resolution = 0;               // texels per side (of each cube face)
  int faces = 1;                    // 6 for a point light, in GL cube-map order +X -X +Y -Y +Z -Z
  std::array<glm::mat4, 6> view{};  // world to light view, per face ([0] for 1 face)
  std::array<glm::mat4, 6> projection{};  // light view to clip, per face
  float nearPlane = 0.0f;                 // perspective depth range (point, spot)
  float farPlane = 0.0f;
  float texelSize = 0.0f;  // world size of a texel: at unit distance (perspective), or the
                           // size itself (orthographic)

  // GL_TEXTURE_2D for spot and directional lights, GL_TEXTURE_CUBE_MAP for point lights.
  gl::Texture depth;     // DEPTH_COMPONENT32F, compare mode LEQUAL, linear (sampler*Shadow)
  gl::Texture position;  // RGBA32F: world position, a = 1 where a surface was hit
  gl::Texture normal;    // RGBA16F: world normal facing the light, a = 0
  gl::Texture albedo;    // RGBA16F: linear albedo (material x texture), a = 1 where hit

  [[nodiscard]] glm::mat4 viewProjection(int face = 0) const {
    return projection[std::size_t(face)] * view[std::size_t(face)];
  }
  [[nodiscard]] GLenum target() const { return faces == 6 ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D; }
  [[nodiscard]] std::size_t bytes() const;  // of the four textures
  // The block the direct-lighting pass reads (shared/light_params.h).
  [[nodiscard]] shared::LightParams params(const ShadowSettings& shadows) const;
};

// Matrices and depth range of the view of `light` over a scene with bounds `scene`; no GL.
LightView makeLightViewGeometry(const Light& light, const Bounds& scene, int resolution);

class ShadowMapPass {
 public:
  explicit ShadowMapPass(const gl::ShaderLibrary& shaders);

  // Makes `views` one LightView per light and renders them (pass "shadow.maps"; steps
  // "shadow.maps.allocate" and "shadow.maps.draw"). Textures of the views passed in are kept
  // where a light's map has the same shape, so a frame loop allocates only once. With
  // shadows disabled the views have their matrices but no textures.
  void render(const GpuGeometry& geometry, const std::vector<Light>& lights,
              const Bounds& sceneBounds, const ShadowSettings& settings,
              std::vector<LightView>& views, Profiler& profiler);

 private:
  void draw(const GpuGeometry& geometry, const LightView& view, int face,
            const ShadowSettings& settings);
  gl::Program program_;
  gl::Framebuffer framebuffer_;
};

}  // namespace svo
