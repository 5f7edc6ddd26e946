// The deferred renderer's cone-tracing stage (shaders/cone_trace.comp): indirect diffuse light,
// glossy reflections, ambient occlusion and, optionally, cone soft shadows, traced through
// the octree from the G-buffer into textures that Renderer::setIndirect hands to the
// composite (and the visibility to the direct-light pass). The same pass runs over the dense
// store (docs/dense.md) with its program compiled with SVO_DENSE_STORE.
#pragma once

#include <cstdint>
#include <vector>

#include "gi/ConeTracer.h"
#include "gi/RadiancePool.h"
#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "render/GBufferPass.h"
#include "render/RenderSettings.h"
#include "gl/Profiler.h"
#include "scene/Scene.h"

namespace svo {

struct IndirectSettings {
  ConeSettings cones;
  bool diffuse = true;                 // diffuse cones (indirect diffuse and AO)
  bool glossy = true;                  // the reflected cone
  bool softShadows = false;            // shadow cones towards the first four lights
  float shadowApertureDegrees = 6.0f;  // full angle of a shadow cone
  int scale = 1;                       // the indirect targets are the frame / scale per axis
  float glossyRoughness = -1.0f;       // >= 0: this roughness for every glossy cone (benchmarks)
  // Bounces of indirect light the frame's cones see: 1, the radiance pool holds the lights'
  // reflected light and the emission; N, N - 1 gathers into the pool first
  // (RadianceBounce, with `cones`). The octree store only.
  int bounces = 1;
};

struct IndirectStats {
  std::uint64_t coneSamples = 0;  // over all pixels and cones
  std::uint64_t skips = 0;        // empty nodes jumped over
};

class ConeTracePass {
 public:
  explicit ConeTracePass(const gl::ShaderLibrary& shaders);

  // Traces at every pixel of the G-buffer (pass "cones"); returns the textures for the
  // composite. `lights` gives the shadow cones' targets.
  IndirectInputs run(const GBuffer& gbuffer, const Octree& octree, const RadiancePool& radiance,
                     const std::vector<Light>& lights, const IndirectSettings& settings,
                     Profiler& profiler, IndirectStats* stats = nullptr);
  // The same through the dense store.
  IndirectInputs run(const GBuffer& gbuffer, const DenseStore& dense,
                     const std::vector<Light>& lights, const IndirectSettings& settings,
                     Profiler& profiler, IndirectStats* stats = nullptr);

  [[nodiscard]] const gl::Texture& visibility() const { return visibility_; }
  [[nodiscard]] std::size_t bytes() const;

 private:
  void prepareTargets(const GBuffer& gbuffer, const IndirectSettings& settings);
  // The pass itself, once `program` is bound to a store.
  IndirectInputs trace(const gl::Program& program, const GBuffer& gbuffer,
                       const std::vector<Light>& lights, const IndirectSettings& settings,
                       IndirectStats* stats);
  gl::Program program_;
  gl::Program dense_;
  gl::Texture diffuse_, glossy_, ao_, visibility_;
  gl::Buffer counters_;  // the cone samples and skips, made once and cleared every frame
  int width_ = 0, height_ = 0;
};

}  // namespace svo
