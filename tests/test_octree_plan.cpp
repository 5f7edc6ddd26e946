// The memory plan (src/octree/OctreePlan.h, src/app/DepthPlan.h): counts made on the CPU
// before any GPU work must size every pool exactly as the GPU build does, and a depth that
// does not fit the budget must be refused by name before anything is built.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "GlTestContext.h"
#include "TestMeshes.h"
#include "gi/StorePlan.h"
#include "gi/RadiancePool.h"
#include "octree/BrickPool.h"
#include "octree/OctreePipeline.h"
#include "octree/OctreePlan.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"
#include "voxelize/Grid.h"

namespace svo {
namespace {

// Builds `scene` at `depth` as `svo memory` does and compares every pool with the plan.
void checkPlanAgainstBuild(const Scene& scene, int depth) {
  test::glContext();
  const TriangleSoup soup = flatten(scene);
  const Grid grid = makeGrid(scene, depth);
  const SceneCounts counts = countScene(toGridSpace(soup.positions, grid), depth);
  const OctreePlan plan = planOctree(counts, maxBricksPerAxis(), maxStorageBufferBytes());

  OctreePipeline pipeline(test::shaderLibrary());
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  const SparseVoxels voxels = pipeline.build(geometry, grid, VoxelMode::Conservative, profiler);
  RadiancePool radiance;
  RadianceBuilder::prepare(voxels.octree, radiance);
  std::vector<PoolFigure> built = poolFigures(voxels);
  for (PoolFigure& f : radiancePoolFigures(radiance, voxels.octree.bricks()))
    built.push_back(f);

  INFO("depth " << depth);
  // The tree's levels 0..L, then the voxels (level D; a leaf holds 2x2x2).
  REQUIRE(voxels.octree.occupied().size() + 1 == counts.occupied.size());
  for (std::size_t l = 1; l < voxels.octree.occupied().size(); ++l) {
    INFO("level " << l);
    CHECK(voxels.octree.occupied()[l] == counts.occupied[l]);
  }
  CHECK(voxels.octree.voxelCount() == counts.occupied.back());
  CHECK(voxels.fragmentCount == counts.fragments);
  REQUIRE(built.size() == plan.frame.size());
  for (const PoolFigure& p : plan.frame) {
    INFO("pool " << p.name);
    const auto it = std::find_if(built.begin(), built.end(),
                                 [&](const PoolFigure& b) { return b.name == p.name; });
    REQUIRE(it != built.end());
    CHECK(it->allocatedBytes == p.allocatedBytes);
    CHECK(it->usedBytes == p.usedBytes);
    CHECK(p.allocatedBytes > 0);
  }
  CHECK(plan.bricks == voxels.octree.bricks().used);
  CHECK(plan.brickGrid == voxels.octree.bricks().grid);
  // The peak holds at least a frame.
  CHECK(plan.peakBytes >= plan.frameBytes());
}

}  // namespace

TEST_CASE("the memory plan sizes every pool as the GPU build does", "[gl][memory]") {
  SECTION("the default Cornell box at 16^3 to 64^3") {
    for (int depth : {4, 5, 6}) checkPlanAgainstBuild(loadDefaultScene(), depth);
  }
  SECTION("a sphere and a torus off the grid's axes at 32^3") {
    std::vector<glm::vec3> tris = test::icosphere(3, glm::vec3(0.3f, 0.1f, -0.2f), 1.0f);
    const std::vector<glm::vec3> ring = test::transformed(
        test::torus(1.4f, 0.3f, 24, 12),
        glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 0.5f))));
    tris.insert(tris.end(), ring.begin(), ring.end());
    checkPlanAgainstBuild(test::sceneFromTriangles(tris), 5);
  }
}

TEST_CASE("the count of a plane across the grid is known in closed form", "[cpu][memory]") {
  // Two triangles covering z = 8.5 over the whole 16^3 grid: one layer of 16 x 16 voxels,
  // 8 x 8 cells at level 3, 4 x 4 at level 2, 2 x 2 at level 1.
  const std::vector<glm::vec3> plane = {{0, 0, 8.5f},   {16, 0, 8.5f}, {16, 16, 8.5f},
                                        {0, 0, 8.5f},   {16, 16, 8.5f}, {0, 16, 8.5f}};
  const SceneCounts c = countScene(plane, 4);
  REQUIRE(c.occupied.size() == 5);
  CHECK(c.occupied[0] == 1);
  CHECK(c.occupied[1] == 4);
  CHECK(c.occupied[2] == 16);
  CHECK(c.occupied[3] == 64);
  CHECK(c.occupied[4] == 256);
  // Each voxel of the layer holds one triangle or both (those the diagonal touches).
  CHECK(c.fragments > 256);
  CHECK(c.fragments < 2 * 256);

  // Its pools: the leaves (2x2x2 voxels) are the 64 cells of level 3, so 1 + 4 + 16 tiles and
  // 4 + 16 + 64 = 84 bricks; the leaf values and injection sums are per occupied voxel (256),
  // the voxel map 8 bytes per brick.
  const OctreePlan plan = planOctree(c, 1023, std::uint64_t(1) << 30);
  CHECK(plan.bricks == 4 + 16 + 64);
  const auto pool = [&](const std::string& name) {
    for (const std::vector<PoolFigure>* part : {&plan.frame, &plan.buildOnly}) {
      for (const PoolFigure& f : *part) {
        if (f.name == name) return f;
      }
    }
    FAIL("no pool " << name);
    return PoolFigure{};
  };
  CHECK(pool("node pool").allocatedBytes == 21u * 8 * 8);
  CHECK(pool("neighbour pool").allocatedBytes == 21u * 8 * 24);
  CHECK(pool("fragment list").allocatedBytes == c.fragments * 16);
  // The fragment list lives for the build only: no frame keeps it.
  for (const PoolFigure& f : plan.frame) CHECK(f.name != "fragment list");
  CHECK(pool("brick opacity").usedBytes == 84u * 27 * 4);
  CHECK(pool("leaf values").usedBytes == 256u * 12);
  CHECK(pool("leaf values").allocatedBytes == 256u * 12);
  CHECK(pool("radiance injection").allocatedBytes == 256u * 7 * 4);
  CHECK(pool("voxel map").allocatedBytes == 84u * 8);
  // The build's accumulators stay 8 per brick (a voxel's found from its brick number alone).
  CHECK(pool("leaf accumulators").allocatedBytes == 84u * 8 * 13 * 4);
  // Six directions for the 20 subdivided nodes, one colour for the 64 leaves.
  CHECK(pool("radiance (6 directions)").usedBytes == 20u * 27 * 24);
  CHECK(pool("radiance leaf colour").usedBytes == 64u * 27 * 4);
  // A brick grid of 84 bricks wastes none: 7 x 4 x 3, or another exact shape.
  CHECK(std::uint64_t(plan.brickGrid.x) * plan.brickGrid.y * plan.brickGrid.z == 84u);
}

TEST_CASE("a pool past a driver limit is refused by name", "[cpu][memory]") {
  const std::vector<glm::vec3> plane = {{0, 0, 8.5f}, {16, 0, 8.5f}, {16, 16, 8.5f}};
  const SceneCounts c = countScene(plane, 4);
  CHECK_THROWS_WITH(planOctree(c, 2, std::uint64_t(1) << 30),
                    Catch::Contains("the brick pool needs") && Catch::Contains("2^3"));
  CHECK_THROWS_WITH(planOctree(c, 1023, 64),
                    Catch::Contains("the fragment list needs") && Catch::Contains("at most 64"));
  // A speck at 256^3: a fragment list of a voxel or two, a node pool of a chain of tiles.
  const std::vector<glm::vec3> speck = {{0.1f, 0.1f, 0.5f}, {0.3f, 0.1f, 0.5f}, {0.1f, 0.3f, 0.5f}};
  const SceneCounts s = countScene(speck, 8);
  REQUIRE(s.fragments * 16 < 7 * 64);
  CHECK_THROWS_WITH(planOctree(s, 1023, s.fragments * 16),
                    Catch::Contains("the node pool needs"));
}

TEST_CASE("planDepth keeps a depth that fits, refuses one that does not, picks with auto",
          "[gl][memory]") {
  test::glContext();
  const Scene scene = loadDefaultScene();
  const TriangleSoup soup = flatten(scene);
  const std::uint64_t peak5 = plannedPeakBytes(scene, soup, 5, StoreKind::Octree);
  const std::uint64_t peak6 = plannedPeakBytes(scene, soup, 6, StoreKind::Octree);
  REQUIRE(peak5 < peak6);
  // A budget that holds depth 5 and not depth 6.
  DepthRequest request;
  request.budgetMiB = int((peak5 >> 20) + 1);
  REQUIRE((std::uint64_t(request.budgetMiB) << 20) < peak6);

  request.depth = "5";
  CHECK(planDepth("test", scene, soup, request, StoreKind::Octree) == 5);
  request.depth = "auto";
  CHECK(planDepth("test", scene, soup, request, StoreKind::Octree) == 5);
  request.depth = "7";
  CHECK_THROWS_WITH(planDepth("test", scene, soup, request, StoreKind::Octree),
                    Catch::Contains("at depth 7 (128^3) needs a peak of") &&
                        Catch::Contains("the largest pool: radiance (6 directions)") &&
                        Catch::Contains("the deepest depth that fits is 5 (32^3") &&
                        Catch::Contains("--budget-mib"));
  // The Cornell box fits 1 MiB at 16^3 (0.44 MiB). A scene whose fragment list alone passes it
  // at every depth: a sphere of 81,920 triangles, each making at least one 16-byte fragment.
  const Scene fine = test::sceneFromTriangles(test::icosphere(6, glm::vec3(0.0f), 1.0f));
  const TriangleSoup fineSoup = flatten(fine);
  REQUIRE(plannedPeakBytes(fine, fineSoup, 4, StoreKind::Octree) > (std::uint64_t(1) << 20));
  request.budgetMiB = 1;  // below any depth
  request.depth = "auto";
  CHECK_THROWS_WITH(planDepth("test", fine, fineSoup, request, StoreKind::Octree),
                    Catch::Contains("no depth fits"));
  request.depth = "";  // the scene's depth, checked the same way
  CHECK_THROWS_WITH(planDepth("test", fine, fineSoup, request, StoreKind::Octree),
                    Catch::Contains("the scene's") && Catch::Contains("no depth from 4 fits"));
  // The dense store is planned with its own formulas.
  request.budgetMiB = 0;
  request.depth = "5";
  CHECK(planDepth("test", scene, soup, request, StoreKind::Dense) == 5);
  CHECK(plannedPeakBytes(scene, soup, 5, StoreKind::Dense) > 0);
}

}  // namespace svo
