// Helpers for the cone tracer's tests, for both voxel stores (ConeTestUtil.h).
#include "ConeTestUtil.h"

#include <catch2/catch.hpp>

#include <cstring>

#include "GlTestContext.h"
#include "dense/DenseBuilder.h"
#include "gi/DenseRadiance.h"
#include "dense/DenseReadback.h"
#include "gi/LightInjection.h"
#include "octree/NodePool.h"
#include "OctreeTestUtil.h"
#include "render/ShadowMaps.h"
#include "scene/TriangleSoup.h"
#include "shared/brick.h"
#include "shared/radiance.h"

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

void PlaneScene::plane(int axis, float c, glm::vec2 lo, glm::vec2 hi, bool flip) {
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
  const std::uint32_t order[2][6] = {{0u, 1u, 2u, 0u, 2u, 3u}, {0u, 2u, 1u, 0u, 3u, 2u}};
  for (std::uint32_t i : order[flip ? 1 : 0]) mesh.indices.push_back(base + i);
  mesh.materials.push_back(0);
  mesh.materials.push_back(0);
}

void PlaneScene::slab(int axis, int from, int to, glm::vec2 lo, glm::vec2 hi) {
  for (int i = from; i < to; ++i) plane(axis, float(i) + 0.5f, lo, hi);
}

std::vector<ConeProbeResult> Traced::probe(const ConeSettings& settings,
                                           const std::vector<ConeProbe>& probes) const {
  static ConeTracer tracer(shaderLibrary());
  return store == StoreKind::Dense ? tracer.probe(dense, settings, probes)
                                   : tracer.probe(voxels.octree, radiance, settings, probes);
}

Traced build(const Scene& scene, StoreKind store) {
  static OctreePipeline pipeline(shaderLibrary());
  static RadianceBuilder builder(shaderLibrary());
  static LightInjection injection(shaderLibrary());
  static ShadowMapPass shadows(shaderLibrary());
  static VoxelizePass voxelize(shaderLibrary());
  static DenseBuilder denseBuilder(shaderLibrary());
  static DenseRadiance denseRadiance(shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  const Grid grid = makeGrid(scene, scene.voxels.depth);
  Traced t;
  t.store = store;
  if (store == StoreKind::Dense) {
    const FragmentList list = voxelize.run(geometry, grid, VoxelMode::Conservative, profiler);
    t.dense = denseBuilder.build(grid, {&list}, profiler);
  } else {
    t.voxels = pipeline.build(geometry, grid, VoxelMode::Conservative, profiler);
    RadianceBuilder::prepare(t.voxels.octree, t.radiance);
  }
  if (!scene.lights.empty()) {
    ShadowSettings settings;
    settings.resolution = 256;
    std::vector<LightView> views;
    shadows.render(geometry, scene.lights, scene.worldBounds(), settings, views, profiler);
    if (store == StoreKind::Dense) {
      denseRadiance.inject(t.dense, views, settings, profiler);
    } else {
      injection.run(t.voxels.octree, t.radiance, views, settings, profiler);
    }
  }
  if (store == StoreKind::Dense) {
    denseRadiance.run(t.dense, profiler);
  } else {
    builder.run(t.voxels.octree, t.radiance, profiler);
  }
  return t;
}

namespace {

float asFloat(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

Injected fromSums(const std::vector<std::uint32_t>& sums, std::size_t b) {
  Injected i;
  i.irradiance = glm::vec3(asFloat(sums[b]), asFloat(sums[b + 1]), asFloat(sums[b + 2]));
  i.lit = glm::length(i.irradiance) > 0.0f;
  CHECK(sums[b + 6] == 0u);  // the resolve cleared each light's texel count
  return i;
}

}  // namespace

std::vector<Injected> injectedPerLeaf(const Traced& t) {
  const int depth = t.store == StoreKind::Dense ? t.dense.depth() : t.voxels.octree.voxelDepth();
  const int R = 1 << depth;
  std::vector<Injected> out(std::size_t(R) * R * R);
  const auto at = [&](glm::ivec3 p) -> Injected& {
    return out[std::size_t(p.x + R * (p.y + R * p.z))];
  };
  if (t.store == StoreKind::Dense) {
    const std::vector<std::uint32_t> sums = t.dense.injection.read<std::uint32_t>(
        std::size_t(t.dense.voxelCount) * SVO_INJECTION_WORDS);
    const std::vector<std::uint32_t> voxels = readDenseVoxels(t.dense);
    for (std::size_t s = 0; s < voxels.size(); ++s) {
      at(glm::ivec3(shared::svoUnpackPosition(voxels[s]))) =
          fromSums(sums, s * SVO_INJECTION_WORDS);
    }
    return out;
  }
  const std::vector<shared::OctreeNode> nodes = t.voxels.octree.downloadNodes();
  const std::vector<Location> where = locateNodes(nodes);
  const glm::uvec3 grid = t.voxels.octree.bricks().grid;
  const std::vector<glm::uvec2> voxelMap = readVoxelMap(t.voxels.octree.bricks());
  const std::vector<std::uint32_t> sums =
      t.radiance.injection.read<std::uint32_t>(t.radiance.injection.size() / sizeof(std::uint32_t));
  // Each leaf's 2x2x2 voxels, by voxel position.
  const int L = t.voxels.octree.depth();
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (where[n].level != L || (nodes[n].child & SVO_NODE_LEAF) == 0u) continue;
    const std::size_t brick = shared::svoBrickIndex(shared::svoUnpackBrick(nodes[n].brick), grid);
    for (std::uint32_t slot = 0; slot < SVO_VOXELS_PER_LEAF; ++slot) {
      const glm::ivec3 v = 2 * where[n].position +
                           glm::ivec3(int(slot & 1u), int((slot >> 1u) & 1u), int((slot >> 2u) & 1u));
      const std::uint32_t index = shared::svoVoxelIndex(voxelMap.at(brick), slot);
      if (index == SVO_NO_VOXEL) continue;  // an empty voxel has no sums
      at(v) = fromSums(sums, std::size_t(index) * SVO_INJECTION_WORDS);
    }
  }
  return out;
}

}  // namespace svo::test
