// The G-buffer: the scene drawn once from the camera into depth and four colour targets
// (docs/rendering.md, "G-buffer layout"). Every later pass reads its surfaces from here.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "gl/Profiler.h"
#include "scene/Scene.h"
#include "geometry/GpuGeometry.h"

namespace svo {

// Texture units the G-buffer is bound to by passes that read it (CompositePass, DirectLightPass;
// the cone tracer can keep to the same).
struct GBuffer {
  int width = 0;
  int height = 0;
  gl::Texture position;  // RGBA32F: world position, a = 1 where a surface was hit, 0 background
  gl::Texture normal;    // RGBA16F: unit world normal facing the camera, a = roughness
  gl::Texture albedo;    // RGBA16F: linear albedo (material x texture), a = specular F0
  gl::Texture emission;  // RGBA16F: emitted radiance W/(m^2 sr), a = 0
  gl::Texture depth;     // DEPTH_COMPONENT32F, window depth of the camera projection
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 cameraPosition{0.0f};

  [[nodiscard]] std::size_t bytes() const {
    return std::size_t(width) * std::size_t(height) * (16 + 8 + 8 + 8 + 4);
  }
};

GBuffer makeGBuffer(int width, int height);

// The camera's view and projection for an image of `aspect` = width / height.
glm::mat4 cameraView(const Camera& camera);
glm::mat4 cameraProjection(const Camera& camera, float aspect);

class GBufferPass {
 public:
  explicit GBufferPass(const gl::ShaderLibrary& shaders);

  // Draws `geometry` from `camera` into `target` (pass "gbuffer").
  void run(const GpuGeometry& geometry, const Camera& camera, GBuffer& target, Profiler& profiler);

 private:
  gl::Program program_;
  gl::Framebuffer framebuffer_;
};

}  // namespace svo
