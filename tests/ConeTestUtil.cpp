#include "ConeTestUtil.h"

#include "GlTestContext.h"
#include "gi/LightInjection.h"
#include "render/ShadowMaps.h"
#include "scene/TriangleSoup.h"
#include "voxelize/Grid.h"

namespace svo::test {

PlaneScene::PlaneScene(int depth, glm::vec3 albedo, glm::vec3 emission) {
  Material m;
  m.name = "wall";
  m.albedo = albedo;
  m.emission = emission;
  scene.materials.push_back(m);
  scene.meshes.push_back({});
  scene.meshes.back().name = "planes";
  const float R = float(1 << depth);
  scene.voxels.depth = depth;
  Bounds b;
  b.extend(glm::vec3(0.0f));
  b.extend(glm::vec3(R));
  scene.voxels.bounds = b;
}

void PlaneScene::plane(int axis, float c, glm::vec2 lo, glm::vec2 hi) {
  Mesh& mesh = scene.meshes.back();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const auto corner = [&](float a, float b) {
    glm::vec3 p;
    p[axis] = c;
    p[u] = a;
    p[v] = b;
    return p;
  };
  const auto base = std::uint32_t(mesh.positions.size());
  mesh.positions.push_back(corner(lo.x, lo.y));
  mesh.positions.push_back(corner(hi.x, lo.y));
  mesh.positions.push_back(corner(hi.x, hi.y));
  mesh.positions.push_back(corner(lo.x, hi.y));
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
  mesh.materials.push_back(0);
  mesh.materials.push_back(0);
}

void PlaneScene::slab(int axis, int from, int to, glm::vec2 lo, glm::vec2 hi) {
  for (int i = from; i < to; ++i) plane(axis, float(i) + 0.5f, lo, hi);
}

Traced traceScene(const Scene& scene) {
  static OctreePipeline pipeline(shaderLibrary());
  static RadianceBuilder builder(shaderLibrary());
  static LightInjection injection(shaderLibrary());
  static ShadowMapPass shadows(shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  Traced t{pipeline.build(geometry, makeGrid(scene, scene.voxels.depth), VoxelMode::Conservative,
                          profiler),
           {}};
  RadianceBuilder::prepare(t.voxels.octree, t.radiance);
  if (!scene.lights.empty()) {
    ShadowSettings settings;
    settings.resolution = 256;
    std::vector<LightView> views;
    shadows.render(geometry, scene.lights, scene.worldBounds(), settings, views, profiler);
    injection.run(t.voxels.octree, t.radiance, views, settings, profiler);
  }
  builder.run(t.voxels.octree, t.radiance, profiler);
  return t;
}

}  // namespace svo::test
