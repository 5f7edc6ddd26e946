// The GPU top-down octree build against the CPU reference octree, node for node.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>

#include "GlTestContext.h"
#include "gl/GlError.h"
#include "octree/NodePool.h"
#include "octree/OctreeBuilder.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "voxelize/GpuGeometry.h"

using namespace svo;

namespace {

struct Built {
  FragmentList list;
  std::vector<shared::VoxelFragment> fragments;
  Octree octree;
};

Built buildOnGpu(const Scene& scene, int depth, const OctreeBuildOptions& options = {}) {
  static VoxelizePass voxelize(test::shaderLibrary());
  static OctreeBuilder builder(test::shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(test::glContext().info().timerQueries);
  Built b;
  b.list = voxelize.run(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
  b.fragments = b.list.download();
  b.octree = builder.build(b.list, profiler, options);
  return b;
}

void checkTopology(const Scene& scene, int depth, const char* name) {
  const Built b = buildOnGpu(scene, depth);
  const ReferenceOctree reference(b.fragments, depth);
  std::string error;
  const std::vector<NodeRecord> gpu = enumerateNodePool(b.octree.downloadNodes(), depth, &error);
  INFO(name << " at " << (1 << depth) << "^3: " << error);
  CHECK(error.empty());
  const std::string diff = describeDifference(gpu, reference.nodes());
  INFO(diff);
  CHECK(diff.empty());
  CHECK(gpu.size() == reference.nodes().size());
  CHECK(b.octree.tilesUsed == reference.tileCount());
  // The pool is sized exactly from the counting step: every tile is in use.
  CHECK(b.octree.tilesUsed == b.octree.tileCapacity);
  CHECK(b.octree.nodePoolUtilization() >= 0.95);
  for (int l = 1; l < depth; ++l) {
    CHECK(b.octree.occupied[std::size_t(l)] == reference.occupiedCount(l));
  }
  std::printf("[octree %s %d^3] %zu nodes, %u tiles (%.1f KiB), utilization %.1f%%\n", name,
              1 << depth, gpu.size(), b.octree.tilesUsed, double(b.octree.nodePoolBytes()) / 1024.0,
              100.0 * b.octree.nodePoolUtilization());
}

}  // namespace

TEST_CASE("GPU octree topology equals the reference on the default Cornell box at 64^3",
          "[gl][octree]") {
  checkTopology(loadDefaultScene(), 6, "cornell-box (default)");
}

TEST_CASE("GPU octree topology equals the reference on the bunny at 128^3 and 256^3",
          "[gl][octree]") {
  const Scene bunny =
      loadScene(std::filesystem::path(SVO_SHARED_SCENES_DIR) / "bunny" / "stanford-bunny.obj");
  checkTopology(bunny, 7, "bunny");
  checkTopology(bunny, 8, "bunny");
}

TEST_CASE("GPU octree on small meshes and single triangles", "[gl][octree]") {
  checkTopology(
      test::sceneFromTriangles({{1.2f, 1.3f, 3.5f}, {12.7f, 1.4f, 3.5f}, {2.1f, 10.9f, 3.5f}}), 4,
      "triangle");
}

TEST_CASE("a node pool that does not fit names the bytes and the deepest level that fits",
          "[gl][octree]") {
  OctreeBuildOptions options;
  options.nodePoolLimitBytes = 4096;
  try {
    (void)buildOnGpu(loadDefaultScene(), 6, options);
    FAIL("no exception");
  } catch (const OctreeAllocationError& e) {
    CHECK_THAT(e.what(), Catch::Contains("bytes") && Catch::Contains("deepest level that fits is"));
  }
  CHECK_NOTHROW(gl::checkErrors("after the failed build"));
}
