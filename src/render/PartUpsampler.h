// The cone tracer's parts as the frame shows them. Where the cones were traced at a lower
// resolution (--indirect-scale), the composite upsamples their textures (edge-aware, or
// bilinear); PartUpsampler runs that same composite once per part, with every other input 0,
// a unit albedo and the part's weight alone, so that `render --parts-dir` and `study` measure
// each part exactly as it enters the total. partsSumError checks that they do: the parts of a
// frame composited without AO add up to its total.
#pragma once

#include <string>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "render/CompositePass.h"
#include "render/GBufferPass.h"
#include "render/Image.h"
#include "render/RenderSettings.h"

namespace svo {

class PartUpsampler {
 public:
  // Textures of the frame's size (width x height), made once.
  PartUpsampler(const gl::ShaderLibrary& shaders, int width, int height);

  // "indirect-diffuse", "glossy" or "ao" of `in` (the renderer's resolved inputs) at the
  // frame's size, upsampled as `frame` (the frame's composite settings) says; any other name
  // throws std::invalid_argument. An input already of the frame's size comes back unchanged.
  [[nodiscard]] ImageF part(const std::string& name, const IndirectInputs& in, const GBuffer& g,
                            const CompositeSettings& frame);

 private:
  CompositePass pass_;
  gl::Texture black_, white_, linear_, display_;
  int width_, height_;
};

// The largest relative difference, over every pixel and colour channel (alpha left out), between
// emission + direct + albedo x diffuse + glossy and the total: |sum - total| / (|sum| + 1e-3).
// Every image must have the total's size, else std::invalid_argument naming the part.
[[nodiscard]] double partsSumError(const ImageF& emission, const ImageF& direct,
                                   const ImageF& albedo, const ImageF& diffuse,
                                   const ImageF& glossy, const ImageF& total);

}  // namespace svo
