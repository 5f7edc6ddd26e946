#include "gi/GlobalIllumination.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "scene/TriangleSoup.h"

namespace svo {

GlobalIllumination::GlobalIllumination(const gl::ShaderLibrary& shaders)
    : shaders_(&shaders),
      pipeline_(shaders),
      radianceBuilder_(shaders),
      bounce_(shaders),
      injection_(shaders),
      cones_(shaders) {}

GlobalIllumination::~GlobalIllumination() = default;

void GlobalIllumination::makeDensePasses() {
  if (!voxelize_) voxelize_ = std::make_unique<VoxelizePass>(*shaders_);
  if (!denseBuilder_) denseBuilder_ = std::make_unique<DenseBuilder>(*shaders_);
  if (!denseRadiance_) denseRadiance_ = std::make_unique<DenseRadiance>(*shaders_);
}

void GlobalIllumination::build(const Scene& scene, const GpuGeometry& geometry, int depth,
                               Profiler& profiler, StoreKind store) {
  ++contents_;
  dynamic_.reset();
  denseDynamic_.reset();
  dynamicList_ = FragmentList{};
  if (store == StoreKind::Dense) {
    buildDense(scene, &geometry, depth, profiler, false);
    return;
  }
  auto scope = profiler.scope("octree");
  dense_ = DenseStore{};
  store_ = StoreKind::Octree;
  voxels_ = pipeline_.build(geometry, makeGrid(scene, depth), voxelMode_, profiler);
  RadianceBuilder::prepare(voxels_.octree, radiance_);
}

void GlobalIllumination::buildDense(const Scene& scene, const GpuGeometry* geometry, int depth,
                                    Profiler& profiler, bool dynamic) {
  ++contents_;
  auto scope = profiler.scope("dense");
  makeDensePasses();
  voxels_ = SparseVoxels{};
  radiance_ = RadiancePool{};
  dense_ = DenseStore{};
  store_ = StoreKind::Dense;
  const Grid grid = makeGrid(scene, depth);
  FragmentList fragments;
  DenseBuildOptions options;
  if (!dynamic) {
    fragments = voxelize_->run(*geometry, grid, voxelMode_, profiler);
  } else {
    const TriangleSoup staticSoup = flatten(scene, MeshFilter::Static);
    if (staticSoup.size() > 0) {
      const GpuGeometry staticGeometry(scene, staticSoup);
      fragments = voxelize_->run(staticGeometry, grid, voxelMode_, profiler);
    } else {
      fragments.grid = grid;
    }
    options.dynamic = true;
    options.extraSlots = 4096;  // grows on the first update that needs more
  }
  dense_ = denseBuilder_->build(grid, {&fragments}, profiler, options);
  if (dynamic) {
    denseDynamic_ = std::make_unique<DenseDynamic>(*denseBuilder_);
    denseDynamic_->setStatic(dense_);
  }
}

void GlobalIllumination::buildDynamic(const Scene& scene, int depth, Profiler& profiler,
                                      StoreKind store) {
  ++contents_;
  if (store == StoreKind::Dense) {
    dynamic_.reset();
    buildDense(scene, nullptr, depth, profiler, true);
    updateDynamic(scene, profiler);
    return;
  }
  {
    auto scope = profiler.scope("octree");
    denseDynamic_.reset();
    dense_ = DenseStore{};
    store_ = StoreKind::Octree;
    if (!voxelize_) voxelize_ = std::make_unique<VoxelizePass>(*shaders_);
    if (!builder_) builder_ = std::make_unique<OctreeBuilder>(*shaders_);
    dynamic_.reset();
    const Grid grid = makeGrid(scene, depth);
    voxels_ = SparseVoxels{};
    FragmentList fragments;  // the static fragments; no update reads them again
    const TriangleSoup staticSoup = flatten(scene, MeshFilter::Static);
    if (staticSoup.size() > 0) {
      const GpuGeometry staticGeometry(scene, staticSoup);
      fragments = voxelize_->run(staticGeometry, grid, voxelMode_, profiler);
    } else {
      fragments.grid = grid;
    }
    voxels_.fragmentCount = fragments.count;
    voxels_.octree = builder_->build(fragments, profiler);
    pipeline_.buildValues(voxels_.octree, {&fragments}, profiler, VoxelSlots::PerBrick);
    dynamic_ = std::make_unique<DynamicOctree>(*shaders_, *builder_);
    dynamic_->setStatic(voxels_.octree);
  }
  updateDynamic(scene, profiler);
}

DynamicUpdateStats GlobalIllumination::updateDynamic(const Scene& scene, Profiler& profiler) {
  if (!dynamic()) throw std::logic_error("GlobalIllumination::updateDynamic before buildDynamic");
  ++contents_;
  const Grid& grid = store_ == StoreKind::Dense ? dense_.grid : voxels_.octree.grid();
  const TriangleSoup soup = flatten(scene, MeshFilter::Dynamic);
  if (soup.size() > 0) {
    const GpuGeometry geometry(scene, soup);
    dynamicList_ = voxelize_->run(geometry, grid, voxelMode_, profiler);
  } else {
    dynamicList_ = FragmentList{};
    dynamicList_.grid = grid;
  }
  if (store_ == StoreKind::Dense) {
    denseUpdate_ = denseDynamic_->update(dense_, dynamicList_, profiler);
    DynamicUpdateStats stats;
    stats.fragments = dynamicList_.count;
    stats.grew = denseUpdate_.grew;
    stats.values = true;
    return stats;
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

IndirectInputs GlobalIllumination::traceCones(const Renderer& renderer, const Scene& scene,
                                              const IndirectSettings& settings,
                                              Profiler& profiler, IndirectStats* stats) {
  if (store_ == StoreKind::Dense) {
    return cones_.run(renderer.gbuffer(), dense_, scene.lights, settings, profiler, stats);
  }
  return cones_.run(renderer.gbuffer(), voxels_.octree, radiance_, scene.lights, settings, profiler,
                    stats);
}

void GlobalIllumination::frame(Renderer& renderer, const Scene& scene, const GpuGeometry& geometry,
                               const Camera& camera, const IndirectSettings& settings,
                               Profiler& profiler, RadianceUpdate update) {
  renderer.renderShadows(geometry, scene.lights, scene.worldBounds(), profiler);
  if (settings.bounces < 1) {
    throw std::invalid_argument("indirect light: " + std::to_string(settings.bounces) +
                                " bounces, expected at least 1");
  }
  // The dense store has one bounce (its own radiance pass; the commands refuse more for it).
  const int bounces = store_ == StoreKind::Dense ? 1 : settings.bounces;
  RadianceInputs inputs{contents_, store_, scene.lights, renderer.settings().shadows, bounces,
                        bounces > 1 ? settings.cones : ConeSettings{}};
  radianceKept_ = update == RadianceUpdate::WhenChanged && radianceInputs_ == inputs;
  if (!radianceKept_) {
    radianceInputs_.reset();  // until this update has finished
    if (store_ == StoreKind::Dense) {
      denseRadiance_->inject(dense_, renderer.lightViews(), renderer.settings().shadows, profiler);
      denseRadiance_->run(dense_, profiler);
    } else {
      injection_.run(voxels_.octree, radiance_, renderer.lightViews(),
                     renderer.settings().shadows, profiler);
      radianceBuilder_.run(voxels_.octree, radiance_, profiler);
      for (int b = 1; b < bounces; ++b) {
        bounce_.gather(voxels_.octree, radiance_, settings.cones, profiler);
        radianceBuilder_.run(voxels_.octree, radiance_, profiler);
      }
    }
    radianceInputs_ = std::move(inputs);
  }
  renderer.renderGBuffer(geometry, camera, profiler);
  IndirectInputs in;
  if (statistics_) {
    glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    in = traceCones(renderer, scene, settings, profiler, &stats_);
    coneMs_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  } else {
    in = traceCones(renderer, scene, settings, profiler, nullptr);
  }
  renderer.setConeVisibility(settings.softShadows ? &cones_.visibility() : nullptr);
  renderer.renderDirect(profiler);
  renderer.setIndirect(in);
  renderer.composite(profiler);
}

double GlobalIllumination::traceOnly(const Renderer& renderer, const Scene& scene,
                                     const IndirectSettings& settings, Profiler& profiler) {
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  (void)traceCones(renderer, scene, settings, profiler, &stats_);
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void GlobalIllumination::reloadShaders(const gl::ShaderLibrary& shaders) {
  // Compile everything first; assign only when all succeeded.
  RadianceBuilder radianceBuilder(shaders);
  RadianceBounce bounce(shaders);
  LightInjection injection(shaders);
  ConeTracePass cones(shaders);
  std::unique_ptr<DenseRadiance> denseRadiance =
      denseRadiance_ ? std::make_unique<DenseRadiance>(shaders) : nullptr;
  radianceBuilder_ = std::move(radianceBuilder);
  bounce_ = std::move(bounce);
  injection_ = std::move(injection);
  cones_ = std::move(cones);
  if (denseRadiance) denseRadiance_ = std::move(denseRadiance);
  shaders_ = &shaders;
  ++contents_;  // the new programs may compute another radiance
}

}  // namespace svo
