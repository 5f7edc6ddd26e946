// Anti-aliasing of the display image (shaders/shared/fxaa.h, after the idea of FXAA): the pass
// on the GPU and its CPU reference. It works on the sRGB-encoded RGBA8 image only; the linear
// radiance (the PFM, every accuracy figure) is not changed.
#pragma once

#include "gl/Handles.h"
#include "gl/Profiler.h"
#include "gl/ShaderLoader.h"
#include "render/Image.h"

namespace svo {

class FxaaPass {
 public:
  explicit FxaaPass(const gl::ShaderLibrary& shaders);

  // Reads `source` (RGBA8, width x height) and writes `target` (RGBA8, the same size), pass
  // "fxaa". Throws std::invalid_argument when either is missing or they are one texture.
  void run(const gl::Texture& source, const gl::Texture& target, int width, int height,
           Profiler& profiler) const;

 private:
  gl::Program program_;
};

// The same filter on the CPU, on an image whose rows run top to bottom (as readTextureRgb8
// returns them), neighbours past the border clamped.
ImageRgb8 fxaaReference(const ImageRgb8& image);

}  // namespace svo
