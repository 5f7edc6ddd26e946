// The GPU top-down octree build against the CPU reference octree, node for node.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <set>

#include "GlTestContext.h"
#include "SharedScene.h"
#include "OctreeTestUtil.h"
#include "gl/GlError.h"
#include "octree/NodePool.h"
#include "octree/OctreeBuilder.h"
#include "octree/OctreeNeighbours.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

using namespace svo;
using svo::test::buildOnGpu;
using svo::test::Built;
using svo::test::locateNodes;
using svo::test::Location;

namespace {

void checkTopology(const Scene& scene, int depth, const char* name) {
  const Built b = buildOnGpu(scene, depth);
  const ReferenceOctree reference(b.fragments, depth);
  std::string error;
  const std::vector<NodeRecord> gpu = enumerateNodePool(b.octree.downloadNodes(), b.octree.depth(), &error);
  INFO(name << " at " << (1 << depth) << "^3: " << error);
  CHECK(error.empty());
  const std::string diff = describeDifference(gpu, reference.nodes());
  INFO(diff);
  CHECK(diff.empty());
  CHECK(gpu.size() == reference.nodes().size());
  CHECK(b.octree.tilesUsed() == reference.tileCount());
  // The pool is sized exactly from the counting step: every tile is in use.
  CHECK(b.octree.tilesUsed() == b.octree.tileCapacity());
  CHECK(b.octree.nodePoolUtilization() >= 0.95);
  for (int l = 1; l < depth; ++l) {
    CHECK(b.octree.occupied()[std::size_t(l)] == reference.occupiedCount(l));
  }
  std::printf("[octree %s %d^3] %zu nodes, %u tiles (%.1f KiB), utilization %.1f%%\n", name,
              1 << depth, gpu.size(), b.octree.tilesUsed(),
              double(b.octree.nodePoolBytes()) / 1024.0, 100.0 * b.octree.nodePoolUtilization());
}

}  // namespace

TEST_CASE("GPU octree topology equals the reference on the default Cornell box at 64^3",
          "[gl][octree]") {
  checkTopology(loadDefaultScene(), 6, "cornell-box (default)");
}

TEST_CASE("GPU octree topology equals the reference on the bunny at 128^3 and 256^3",
          "[gl][octree]") {
  const auto loaded = test::sharedScene("bunny/stanford-bunny.obj");
  if (!loaded) return;
  const Scene& bunny = *loaded;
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
    CHECK_THAT(e.what(), Catch::Contains("bytes") && Catch::Contains("deepest depth that fits is"));
  }
  CHECK_NOTHROW(gl::checkErrors("after the failed build"));
}

TEST_CASE("neighbour pointers point to the same-level node next door, symmetrically",
          "[gl][octree]") {
  static OctreeNeighbours neighbours(test::shaderLibrary());
  const auto loaded = test::sharedScene("bunny/stanford-bunny.obj");
  if (!loaded) return;
  const Scene& bunny = *loaded;
  for (const auto& [scene, depth] :
       {std::pair<const Scene*, int>{&bunny, 6}, std::pair<const Scene*, int>{nullptr, 6}}) {
    const Scene cornell = loadDefaultScene();
    Built b = buildOnGpu(scene ? *scene : cornell, depth);
    Profiler profiler(false);
    neighbours.run(b.octree, profiler);
    CHECK(b.octree.neighbourPoolBytes() == b.octree.nodeCount() * 6 * 4);
    const auto pool = b.octree.downloadNodes();
    const auto nb = b.octree.neighbourPool().read<std::uint32_t>(pool.size() * 6);
    const std::vector<Location> where = locateNodes(pool);
    const ReferenceOctree reference(b.fragments, depth);
    std::set<std::pair<int, std::uint32_t>> exists;
    for (const NodeRecord& r : reference.nodes()) exists.insert({r.level, r.position});
    const glm::ivec3 step[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    std::size_t wrong = 0, asymmetric = 0, links = 0;
    for (std::size_t n = 0; n < pool.size(); ++n) {
      if (where[n].level < 0) continue;
      for (int d = 0; d < 6; ++d) {
        const glm::ivec3 q = where[n].position + step[d];
        const int side = 1 << where[n].level;
        const bool inside = glm::all(glm::greaterThanEqual(q, glm::ivec3(0))) &&
                            glm::all(glm::lessThan(q, glm::ivec3(side)));
        const bool expected =
            inside && exists.count({where[n].level, shared::svoPackPosition(glm::uvec3(q))}) > 0;
        const std::uint32_t m = nb[n * 6 + std::size_t(d)];
        if (!expected) {
          wrong += m != SVO_NO_NEIGHBOUR;
          continue;
        }
        ++links;
        if (m >= pool.size() || where[m].level != where[n].level || where[m].position != q) {
          ++wrong;
          continue;
        }
        asymmetric += nb[std::size_t(m) * 6 + std::size_t(d ^ 1)] != n;
      }
    }
    std::printf("[octree neighbours %s %d^3] %zu links, %zu wrong, %zu asymmetric\n",
                scene ? "bunny" : "cornell-box (default)", 1 << depth, links, wrong, asymmetric);
    CHECK(links > 1000);
    CHECK(wrong == 0);
    CHECK(asymmetric == 0);
  }
}
