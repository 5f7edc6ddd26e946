#include "gi/GlobalIllumination.h"

#include <chrono>
#include <stdexcept>

#include "scene/TriangleSoup.h"

namespace svo {

GlobalIllumination::GlobalIllumination(const gl::ShaderLibrary& shaders)
    : shaders_(&shaders),
      pipeline_(shaders),
      radianceBuilder_(shaders),
      injection_(shaders),
      cones_(shaders) {}

GlobalIllumination::~GlobalIllumination() = default;

void GlobalIllumination::build(const Scene& scene, const GpuGeometry& geometry, int depth,
                               Profiler& profiler) {
  auto scope = profiler.scope("octree");
  dynamic_.reset();
  dynamicList_ = FragmentList{};
  voxels_ = pipeline_.build(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
  RadianceBuilder::prepare(voxels_.octree, radiance_);
}

void GlobalIllumination::buildDynamic(const Scene& scene, int depth, Profiler& profiler) {
  {
    auto scope = profiler.scope("octree");
    if (!voxelize_) voxelize_ = std::make_unique<VoxelizePass>(*shaders_);
    if (!builder_) builder_ = std::make_unique<OctreeBuilder>(*shaders_);
    dynamic_.reset();
    const Grid grid = makeGrid(scene, depth);
    voxels_ = SparseVoxels{};
    const TriangleSoup staticSoup = flatten(scene, MeshFilter::Static);
    if (staticSoup.size() > 0) {
      const GpuGeometry staticGeometry(scene, staticSoup);
      voxels_.fragments = voxelize_->run(staticGeometry, grid, VoxelMode::Conservative, profiler);
    } else {
      voxels_.fragments.grid = grid;
    }
    voxels_.octree = builder_->build(voxels_.fragments, profiler);
    pipeline_.buildValues(voxels_.octree, {&voxels_.fragments}, profiler);
    dynamic_ = std::make_unique<DynamicOctree>(*shaders_, *builder_);
    dynamic_->setStatic(voxels_.octree);
  }
  updateDynamic(scene, profiler);
}

DynamicUpdateStats GlobalIllumination::updateDynamic(const Scene& scene, Profiler& profiler) {
  if (!dynamic_) throw std::logic_error("GlobalIllumination::updateDynamic before buildDynamic");
  const Grid& grid = voxels_.octree.grid;
  const TriangleSoup soup = flatten(scene, MeshFilter::Dynamic);
  if (soup.size() > 0) {
    const GpuGeometry geometry(scene, soup);
    dynamicList_ = voxelize_->run(geometry, grid, VoxelMode::Conservative, profiler);
  } else {
    dynamicList_ = FragmentList{};
    dynamicList_.grid = grid;
  }
  const DynamicUpdateStats stats = dynamic_->update(voxels_.octree, dynamicList_, profiler);
  RadianceBuilder::prepare(voxels_.octree, radiance_);
  return stats;
}

Bounds GlobalIllumination::dynamicFragmentBounds() const {
  Bounds b;
  if (dynamicList_.count == 0) return b;
  const Grid& grid = dynamicList_.grid;
  for (const shared::VoxelFragment& f : dynamicList_.download()) {
    const glm::vec3 p(shared::svoUnpackPosition(f.position));
    b.extend(grid.toWorld(p));
    b.extend(grid.toWorld(p + glm::vec3(1.0f)));
  }
  return b;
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
  coneMs_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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

void GlobalIllumination::reloadShaders(const gl::ShaderLibrary& shaders) {
  // Compile everything first; assign only when all succeeded.
  RadianceBuilder radianceBuilder(shaders);
  LightInjection injection(shaders);
  ConeTracePass cones(shaders);
  radianceBuilder_ = std::move(radianceBuilder);
  injection_ = std::move(injection);
  cones_ = std::move(cones);
  shaders_ = &shaders;
}

}  // namespace svo
