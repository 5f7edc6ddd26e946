// One frame of global illumination with the deferred renderer, in order: shadow maps (the
// light views), light injection into the octree, the radiance mipmap, the G-buffer, the cone
// tracing pass, direct light (with cone soft shadows when asked) and the composite. The
// octree of the static geometry is built once, by build().
#pragma once

#include <memory>

#include "gi/ConeTracePass.h"
#include "gi/LightInjection.h"
#include "gi/RadiancePool.h"
#include "gl/ShaderLoader.h"
#include "octree/OctreePipeline.h"
#include "render/Renderer.h"
#include "report/Profiler.h"
#include "scene/Scene.h"
#include "voxelize/GpuGeometry.h"

namespace svo {

class GlobalIllumination {
 public:
  explicit GlobalIllumination(const gl::ShaderLibrary& shaders);

  // Voxelizes `geometry` and builds the octree at `depth`, and sizes the radiance pool.
  void build(const Scene& scene, const GpuGeometry& geometry, int depth, Profiler& profiler);

  // Renders one frame into `renderer` (its display() and linear() hold the result).
  void frame(Renderer& renderer, const Scene& scene, const GpuGeometry& geometry,
             const Camera& camera, const IndirectSettings& settings, Profiler& profiler);

  // The cone-tracing pass alone, on the G-buffer of the last frame (benchmarks): returns its
  // wall time in ms after glFinish; its statistics replace coneStats().
  double traceOnly(const Renderer& renderer, const Scene& scene, const IndirectSettings& settings,
                   Profiler& profiler);

  [[nodiscard]] const SparseVoxels& voxels() const { return voxels_; }
  [[nodiscard]] const RadiancePool& radiance() const { return radiance_; }
  [[nodiscard]] const ConeTracePass& cones() const { return cones_; }
  [[nodiscard]] const IndirectStats& coneStats() const { return stats_; }
  [[nodiscard]] double coneMilliseconds() const { return coneMs_; }  // wall time, last frame

 private:
  OctreePipeline pipeline_;
  RadianceBuilder radianceBuilder_;
  LightInjection injection_;
  ConeTracePass cones_;
  SparseVoxels voxels_;
  RadiancePool radiance_;
  IndirectStats stats_;
  double coneMs_ = 0.0;
};

}  // namespace svo
