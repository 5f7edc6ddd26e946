// Helpers for the dense store's tests: the store of a scene built from its GPU fragment list,
// optionally with the light injected and the radiance filtered.
#pragma once

#include "GlTestContext.h"
#include "dense/DenseBuilder.h"
#include "gi/DenseRadiance.h"
#include "render/ShadowMaps.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

namespace svo::test {

struct DenseBuilt {
  FragmentList list;
  DenseStore store;
};

inline const DenseBuilder& denseBuilder() {
  static DenseBuilder builder(shaderLibrary());
  return builder;
}

// Voxelizes (conservative) and fills the store; with `radiance`, renders the scene's light
// views (256^2), injects and filters the radiance.
inline DenseBuilt buildDense(const Scene& scene, int depth, bool radiance = true,
                             const DenseBuildOptions& options = {}) {
  static VoxelizePass voxelize(shaderLibrary());
  static DenseRadiance light(shaderLibrary());
  static ShadowMapPass shadows(shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  DenseBuilt b;
  b.list = voxelize.run(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
  b.store = denseBuilder().build(b.list.grid, {&b.list}, profiler, options);
  if (radiance) {
    if (!scene.lights.empty()) {
      ShadowSettings settings;
      settings.resolution = 256;
      std::vector<LightView> views;
      shadows.render(geometry, scene.lights, scene.worldBounds(), settings, views, profiler);
      light.inject(b.store, views, settings, profiler);
    }
    light.run(b.store, profiler);
  }
  return b;
}

}  // namespace svo::test
