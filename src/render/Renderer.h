// The passes of one frame of the deferred renderer, and the targets in between. renderFrame
// runs them in this order, with an optional indirect stage:
//   shadow maps -> G-buffer -> direct light -> [indirect stage: setIndirect] -> composite
// The steps are public so that other orders can be built from them. GlobalIllumination::frame
// runs: shadow maps -> light injection and radiance update (they read lightViews()) ->
// G-buffer -> cone tracer (reads gbuffer(); its soft-shadow visibility feeds the direct light
// through setConeVisibility) -> direct light -> setIndirect -> composite.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "render/CompositePass.h"
#include "render/Fxaa.h"
#include "render/DirectLightPass.h"
#include "render/GBufferPass.h"
#include "render/RenderSettings.h"
#include "render/ShadowMaps.h"
#include "gl/Profiler.h"
#include "scene/Scene.h"
#include "geometry/GpuGeometry.h"

namespace svo {

class Renderer {
 public:
  // Allocates the targets at settings.width x settings.height. Throws std::invalid_argument
  // naming the setting when a size is not positive or exceeds the driver's limit.
  Renderer(const gl::ShaderLibrary& shaders, const RenderSettings& settings);

  [[nodiscard]] const RenderSettings& settings() const { return settings_; }
  // Changes every setting but the size (shadows, ambient, composite, cones) from the next
  // pass on. Throws std::invalid_argument when the width or height differ (the targets are
  // sized at construction: make a new Renderer) or a value is out of range.
  void setSettings(const RenderSettings& settings);

  // 1. One LightView per light (pass "shadow.maps").
  void renderShadows(const GpuGeometry& geometry, const std::vector<Light>& lights,
                     const Bounds& sceneBounds, Profiler& profiler);
  // 2. The G-buffer from `camera` (pass "gbuffer").
  void renderGBuffer(const GpuGeometry& geometry, const Camera& camera, Profiler& profiler);
  // 3. Ambient and the lights of step 1 into direct() (pass "direct").
  void renderDirect(Profiler& profiler);
  // Cone soft shadows for step 3: the visibility texture of ConeTracePass (0: shadow maps).
  void setConeVisibility(const gl::Texture* texture) { coneVisibility_ = texture; }
  // The cone tracer's results for step 4; zero ids fall back to the defaults (0, 0, 1).
  void setIndirect(const IndirectInputs& inputs) { indirect_ = inputs; }
  // 4. linear() and display() (pass "composite"; with settings.composite.fxaa, the display
  // image anti-aliased after it, pass "fxaa").
  void composite(Profiler& profiler);

  // Runs between renderDirect and composite and returns what it traced.
  using IndirectStage = std::function<IndirectInputs(const Renderer&, Profiler&)>;
  void renderFrame(const GpuGeometry& geometry, const Camera& camera,
                   const std::vector<Light>& lights, const Bounds& sceneBounds, Profiler& profiler,
                   const IndirectStage& indirect = {});

  [[nodiscard]] const GBuffer& gbuffer() const { return gbuffer_; }
  [[nodiscard]] const std::vector<LightView>& lightViews() const { return lights_; }
  [[nodiscard]] const gl::Texture& direct() const { return direct_; }    // RGBA32F radiance
  [[nodiscard]] const gl::Texture& linear() const { return linear_; }    // RGBA32F final radiance
  [[nodiscard]] const gl::Texture& display() const { return display_; }  // RGBA8 sRGB
  // The indirect textures composite() used, with the defaults filled in.
  [[nodiscard]] IndirectInputs resolvedIndirect() const;

  [[nodiscard]] std::size_t targetBytes() const;     // G-buffer, direct, linear, display (2)
  [[nodiscard]] std::size_t lightViewBytes() const;  // all shadow and RSM maps

 private:
  RenderSettings settings_;
  ShadowMapPass shadowPass_;
  GBufferPass gbufferPass_;
  DirectLightPass directPass_;
  CompositePass compositePass_;
  FxaaPass fxaaPass_;
  GBuffer gbuffer_;
  std::vector<LightView> lights_;
  gl::Texture direct_;
  gl::Texture linear_;
  gl::Texture display_;
  gl::Texture composited_;  // the composite's display image before the anti-aliasing
  IndirectInputs indirect_;
  const gl::Texture* coneVisibility_ = nullptr;
};

}  // namespace svo
