// Dynamic geometry: a block of the Cornell box moves through several steps; after each
// update the octree equals one built from scratch with the block where it is now.
#include <catch2/catch.hpp>

#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "GlTestContext.h"
#include "OctreeTestUtil.h"
#include "octree/OctreePipeline.h"
#include "octree/ReferenceBricks.h"
#include "octree/DynamicOctree.h"
#include "octree/DynamicValues.h"
#include "octree/NodePool.h"
#include "octree/OctreeBuilder.h"
#include "octree/OctreeNeighbours.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

using namespace svo;

namespace {

std::vector<shared::VoxelFragment> voxelize(const Scene& scene, MeshFilter filter, const Grid& grid,
                                            FragmentList* keep = nullptr) {
  static VoxelizePass pass(test::shaderLibrary());
  Scene part = scene;
  part.meshes.clear();
  for (const Mesh& m : scene.meshes) {
    if ((filter == MeshFilter::Dynamic) == m.dynamic) part.meshes.push_back(m);
  }
  const TriangleSoup soup = flatten(part);
  const GpuGeometry geometry(part, soup);
  Profiler profiler(false);
  FragmentList list = pass.run(geometry, grid, VoxelMode::Conservative, profiler);
  std::vector<shared::VoxelFragment> out = list.download();
  if (keep != nullptr) *keep = std::move(list);
  return out;
}

}  // namespace

TEST_CASE(
    "dynamic updates equal a build from scratch at every step, topology and values, and leave no "
    "trace",
    "[gl][dynamic]") {
  static OctreeBuilder builder(test::shaderLibrary());
  static OctreePipeline pipeline(test::shaderLibrary());
  Scene scene = loadDefaultScene();
  Mesh* block = nullptr;
  for (Mesh& m : scene.meshes) {
    if (m.name == "short_block") block = &m;
  }
  REQUIRE(block != nullptr);
  block->dynamic = true;
  const glm::mat4 rest = block->transform;
  const int depth = 6;
  const Grid grid = makeGrid(scene, depth);

  FragmentList staticList;
  const std::vector<shared::VoxelFragment> staticFragments =
      voxelize(scene, MeshFilter::Static, grid, &staticList);
  Profiler profiler(false);
  Octree octree = builder.build(staticList, profiler);
  // The static values, built once; every update then brings only what it touches up to date.
  pipeline.buildValues(octree, {&staticList}, profiler, VoxelSlots::PerBrick);
  DynamicOctree dynamic(test::shaderLibrary(), builder);
  dynamic.setStatic(octree);
  const std::uint32_t staticTiles = octree.tilesUsed();

  // The block slides across the floor and up, in steps smaller and larger than a voxel.
  const std::vector<glm::vec3> path{{0.0f, 0.0f, 0.0f},   {0.003f, 0.0f, 0.0f},
                                    {0.05f, 0.0f, 0.02f}, {0.12f, 0.05f, 0.1f},
                                    {0.2f, 0.2f, 0.15f},  {-0.05f, 0.3f, 0.0f}};
  std::uint32_t maxTouched = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    block->transform = glm::translate(glm::mat4(1.0f), path[k]) * rest;
    FragmentList dynList;
    const std::vector<shared::VoxelFragment> dynFragments =
        voxelize(scene, MeshFilter::Dynamic, grid, &dynList);
    const DynamicUpdateStats stats = dynamic.update(octree, dynList, profiler);
    maxTouched = std::max(maxTouched, stats.touched);

    std::vector<shared::VoxelFragment> all = staticFragments;
    all.insert(all.end(), dynFragments.begin(), dynFragments.end());
    const ReferenceOctree reference(all, depth);
    std::string error;
    const auto nodes = enumerateNodePool(octree.downloadNodes(), octree.depth(), &error);
    const std::string diff = describeDifference(nodes, reference.nodes());
    INFO("step " << k << ": " << error << diff);
    CHECK(error.empty());
    CHECK(diff.empty());
    CHECK(octree.tilesUsed() == reference.tileCount());
    // Neighbours, updated incrementally: as the full top-down pass computes them.
    {
      static OctreeNeighbours neighbours(test::shaderLibrary());
      const std::size_t words = std::size_t(octree.tilesUsed()) * 8 * 6;
      const auto incremental = octree.neighbourPool().read<std::uint32_t>(words);
      gl::Buffer kept;
      octree.edit("the test", [&](Octree::Contents& c) { kept = std::move(c.neighbourPool); });
      neighbours.run(octree, profiler);
      const auto full = octree.neighbourPool().read<std::uint32_t>(words);
      octree.edit("the test", [&](Octree::Contents& c) { c.neighbourPool = std::move(kept); });
      std::size_t differ = 0;
      for (std::size_t w = 0; w < words; ++w) differ += incremental[w] != full[w] ? 1 : 0;
      INFO("step " << k << ": " << differ << " of " << words << " neighbour pointers differ");
      CHECK(differ == 0);
    }
    // Values, updated incrementally: as a build from scratch of the static and dynamic
    // fragments together would have them.
    REQUIRE(stats.values);
    const test::BrickComparison values = test::compareBricks(octree, ReferenceBricks(reference));
    INFO("values: albedo " << values.maxErr[0] << " opacity " << values.maxErr[3] << ", "
                           << values.missing << " missing");
    CHECK(values.missing == 0);
    CHECK(values.compared == 27 * std::size_t(octree.bricks().used));
    CHECK(values.maxErr[0] <= 1.0 / 255.0 + 1e-6);
    CHECK(values.maxErr[1] <= 1.0 / 255.0 + 1e-6);
    CHECK(values.maxErr[2] <= 4e-3);
    CHECK(values.maxErr[3] <= 1.0 / 255.0 + 1e-6);
    CHECK(double(values.differing) <= 1e-3 * double(values.compared * 16));
    std::uint64_t recomputed = 0, bordered = 0, levelNodes = 0;
    for (int l = 1; l <= octree.depth(); ++l) {  // the tree's levels (the leaves at depth - 1)
      recomputed += stats.valueStats.recomputed[std::size_t(l)];
      bordered += stats.valueStats.bordered[std::size_t(l)];
      levelNodes += stats.valueStats.levelNodes[std::size_t(l)];
    }
    std::printf(
        "[dynamic step %zu] %u dynamic fragments, %u new tiles, %u static nodes changed, "
        "%u restored%s; values: %llu nodes filtered, %llu border-transferred of %llu%s\n",
        k, stats.fragments, stats.newTiles, stats.touched, stats.restored,
        stats.grew ? ", pool grew" : "", static_cast<unsigned long long>(recomputed),
        static_cast<unsigned long long>(bordered), static_cast<unsigned long long>(levelNodes),
        stats.valueStats.brickPoolGrew ? ", brick pool grew" : "");
    CHECK(bordered < levelNodes / 2);  // the update touches a part of the tree, not all of it
  }
  // The block gone: the octree is the static one again, exactly.
  FragmentList empty;
  empty.grid = grid;
  empty.buffer = gl::Buffer("test.empty", 16);
  const DynamicUpdateStats stats = dynamic.update(octree, empty, profiler);
  CHECK(stats.newTiles == 0);
  CHECK(octree.tilesUsed() == staticTiles);
  const ReferenceOctree staticOnly(staticFragments, depth);
  CHECK(describeDifference(enumerateNodePool(octree.downloadNodes(), octree.depth()), staticOnly.nodes())
            .empty());
  // And its values are the static ones again.
  REQUIRE(stats.values);
  const test::BrickComparison values = test::compareBricks(octree, ReferenceBricks(staticOnly));
  INFO("values: albedo " << values.maxErr[0] << " opacity " << values.maxErr[3] << ", "
                         << values.missing << " missing");
  CHECK(values.missing == 0);
  CHECK(values.compared == 27 * std::size_t(octree.bricks().used));
  CHECK(values.maxErr[0] <= 1.0 / 255.0 + 1e-6);
  CHECK(values.maxErr[3] <= 1.0 / 255.0 + 1e-6);
  CHECK(double(values.differing) <= 1e-3 * double(values.compared * 16));
  CHECK(maxTouched > 0);  // the block shares nodes with the floor
}

// A static build gives slots to the occupied voxels only (VoxelSlots::Occupied): a voxel that a
// dynamic update fills later would have none, so the dynamic values and the pool's growth
// refuse such an octree by name instead of writing past its leaf values.
TEST_CASE("dynamic updates refuse an octree whose voxel slots are the occupied voxels only",
          "[gl][dynamic]") {
  static OctreeBuilder builder(test::shaderLibrary());
  static OctreePipeline pipeline(test::shaderLibrary());
  const Scene scene = loadDefaultScene();
  const Grid grid = makeGrid(scene, 5);
  FragmentList list;
  (void)voxelize(scene, MeshFilter::Static, grid, &list);
  Profiler profiler(false);
  Octree octree = builder.build(list, profiler);
  pipeline.buildValues(octree, {&list}, profiler, VoxelSlots::Occupied);
  REQUIRE_FALSE(octree.bricks().slotsPerBrick);
  DynamicValues values(test::shaderLibrary());
  CHECK_THROWS_AS(values.setStatic(octree, octree.tilesUsed()), std::logic_error);
  CHECK_THROWS_WITH(values.setStatic(octree, octree.tilesUsed()),
                    Catch::Contains("VoxelSlots::PerBrick"));

  BrickPool compact;
  compact.grid = glm::uvec3(4, 4, 1);
  CHECK_FALSE(growBrickPool(compact, 8));  // no growth asked for: nothing to refuse
  CHECK_THROWS_WITH(growBrickPool(compact, 64), Catch::Contains("VoxelSlots::PerBrick"));
  CHECK(compact.capacity() == 16);  // refused before anything was made
}
