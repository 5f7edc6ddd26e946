#include "gi/GlobalIllumination.h"

#include <chrono>

namespace svo {

GlobalIllumination::GlobalIllumination(const gl::ShaderLibrary& shaders)
    : pipeline_(shaders), radianceBuilder_(shaders), injection_(shaders), cones_(shaders) {}

void GlobalIllumination::build(const Scene& scene, const GpuGeometry& geometry, int depth,
                               Profiler& profiler) {
  auto scope = profiler.scope("octree");
  voxels_ = pipeline_.build(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
  RadianceBuilder::prepare(voxels_.octree, radiance_);
}

void GlobalIllumination::frame(Renderer& renderer, const Scene& scene, const GpuGeometry& geometry,
                               const Camera& camera, const IndirectSettings& settings,
                               Profiler& profiler) {
  renderer.renderShadows(geometry, scene.lights, scene.worldBounds(), profiler);
  injection_.run(voxels_.octree, radiance_, renderer.lightViews(), renderer.settings().shadows,
                 profiler);
  radianceBuilder_.run(voxels_.octree, radiance_, profiler);
  renderer.renderGBuffer(geometry, camera, profiler);
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  const IndirectInputs in = cones_.run(renderer.gbuffer(), voxels_.octree, radiance_, scene.lights,
                                       settings, profiler, &stats_);
  coneMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  renderer.setConeVisibility(settings.softShadows ? cones_.visibility().id() : 0);
  renderer.renderDirect(profiler);
  renderer.setIndirect(in);
  renderer.composite(profiler);
}

double GlobalIllumination::traceOnly(const Renderer& renderer, const Scene& scene,
                                     const IndirectSettings& settings, Profiler& profiler) {
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  (void)cones_.run(renderer.gbuffer(), voxels_.octree, radiance_, scene.lights, settings, profiler,
                   &stats_);
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace svo
