// Compositing: direct light, the cone tracer's indirect diffuse, glossy and ambient occlusion
// (defaults 0, 0 and 1 until it supplies them), emission; then exposure, the tone map and
// sRGB. Writes the linear result (RGBA32F) and the display image (RGBA8, sRGB-encoded).
#pragma once

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "render/GBufferPass.h"
#include "render/RenderSettings.h"
#include "gl/Profiler.h"

namespace svo {

struct CompositeInputs {
  // Required (run throws std::invalid_argument naming the one missing):
  const gl::Texture* direct = nullptr;    // RGBA32F, the output size: direct radiance
  const gl::Texture* emission = nullptr;  // RGBA16F, the output size: the G-buffer's emission
  const gl::Texture* albedo = nullptr;    // RGBA16F, the output size: the G-buffer's albedo
  // The G-buffer's position and normal (the output size): where an indirect input is smaller
  // than the frame, they weight its texels by how well each one's surface matches the
  // pixel's (CompositeSettings::edgeAwareUpsample). Null: plain bilinear.
  const gl::Texture* position = nullptr;
  const gl::Texture* normal = nullptr;
  IndirectInputs indirect;
};

class CompositePass {
 public:
  explicit CompositePass(const gl::ShaderLibrary& shaders);

  // Writes `linear` (RGBA32F) and `display` (RGBA8), both width x height (pass "composite").
  void run(const CompositeInputs& inputs, const CompositeSettings& settings,
           const gl::Texture& linear, const gl::Texture& display, int width, int height,
           Profiler& profiler);

  // The 1x1 textures that stand in for missing indirect inputs: 0 (diffuse, glossy), 1 (ao).
  [[nodiscard]] const gl::Texture& black() const { return black_; }
  [[nodiscard]] const gl::Texture& white() const { return white_; }

 private:
  gl::Program program_;
  gl::Sampler bilinear_;
  gl::Texture black_;
  gl::Texture white_;
};

}  // namespace svo
