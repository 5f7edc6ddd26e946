// Direct lighting: the ambient term, then one compute dispatch per light adding its
// shadowed reflected radiance, into an RGBA32F target the size of the G-buffer.
#pragma once

#include <vector>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "render/GBufferPass.h"
#include "render/RenderSettings.h"
#include "render/ShadowMaps.h"
#include "gl/Profiler.h"

namespace svo {

class DirectLightPass {
 public:
  explicit DirectLightPass(const gl::ShaderLibrary& shaders);

  // Writes the direct radiance of every pixel of `g` into `target` (RGBA32F, g's size):
  // ambient (when settings.ambient) plus each light of `lights` (pass "direct").
  // With `coneVisibility` (ConeTracePass::visibility(), one channel per light for the first
  // four), those lights' visibility comes from it instead of their shadow maps.
  void run(const GBuffer& g, const std::vector<LightView>& lights, const RenderSettings& settings,
           const gl::Texture& target, Profiler& profiler,
           const gl::Texture* coneVisibility = nullptr);

 private:
  gl::Program init_;
  gl::Program perType_[3];  // point, spot, directional
  gl::Buffer params_;
};

}  // namespace svo
