// The dense store (src/dense) against CPU computations: its voxels are the octree's leaves
// (the same fragments and sums), its mip levels the CPU pre-integration of the GPU's own level
// below, its occupancy pyramid the CPU's; its measured allocations equal the formulas; bad
// input is refused by name or ignored without a write outside the grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include <glm/gtc/packing.hpp>

#include "ConeTestUtil.h"
#include "DenseTestUtil.h"
#include "OctreeTestUtil.h"
#include "dense/DenseReadback.h"
#include "octree/BrickReadback.h"
#include "octree/NodePool.h"
#include "scene/SceneLoader.h"
#include "shared/brick.h"
#include "shared/dense.h"

using namespace svo;

namespace {

Scene cornell(int depth) {
  Scene s = loadDefaultScene();
  s.voxels.depth = depth;
  return s;
}

// One half-float step of v (10 mantissa bits), at least the smallest normal's.
float halfStep(float v) {
  return std::max(std::abs(v), 6.1e-5f) / 1024.0f;
}

}  // namespace

TEST_CASE("the dense store's voxels are the octree's voxels", "[gl][dense]") {
  const int depth = 5;
  test::Built b = test::buildOnGpu(cornell(depth), depth);
  test::buildBricksOnGpu(b);
  Profiler profiler(false);
  const DenseStore d = test::denseBuilder().build(b.list.grid, {&b.list}, profiler);
  const int n = 1 << depth;
  const DenseLevel albedo = readDenseLevel(d.albedo, n, 0), normal = readDenseLevel(d.normal, n, 0),
                   emission = readDenseLevel(d.emission, n, 0);
  const std::vector<std::uint32_t> index = readDenseIntegers(d.index, n, 0);
  const BrickPool& bricks = b.octree.bricks();
  // The octree keeps each voxel's own value in its leaf values (a leaf holds 2x2x2 voxels).
  const std::vector<std::uint32_t> values =
      bricks.leafValues.read<std::uint32_t>(bricks.leafValues.size() / sizeof(std::uint32_t));
  const std::vector<glm::uvec2> voxelMap = readVoxelMap(bricks);
  static const std::uint32_t kNoValues[SVO_LEAF_VALUE_WORDS] = {};
  std::size_t voxels = 0, leaves = 0, differing = 0;
  for (const IndexedNode& node : enumerateNodePoolIndexed(b.octree.downloadNodes(), b.octree.depth())) {
    if ((node.node.flags & SVO_NODE_LEAF) == 0) continue;
    ++leaves;
    const glm::uvec3 leaf = shared::svoUnpackPosition(node.node.position);
    const std::uint32_t brick = shared::svoBrickIndex(shared::svoUnpackBrick(node.brick), bricks.grid);
    for (std::uint32_t slot = 0; slot < SVO_VOXELS_PER_LEAF; ++slot) {
      const glm::uvec3 p = 2u * leaf + glm::uvec3(slot & 1u, (slot >> 1u) & 1u, slot >> 2u);
      const int x = int(p.x), y = int(p.y), z = int(p.z);
      const std::uint32_t slotIndex = shared::svoVoxelIndex(voxelMap.at(brick), slot);
      const std::uint32_t* w = slotIndex == SVO_NO_VOXEL
                                   ? kNoValues
                                   : &values[std::size_t(slotIndex) * SVO_LEAF_VALUE_WORDS];
      const glm::vec4 own[3] = {glm::unpackUnorm4x8(w[0]), glm::unpackUnorm4x8(w[1]),
                                glm::vec4(shared::svoUnpackR11G11B10F(w[2]), 1.0f)};
      const bool occupied = index[std::size_t(x + n * (y + n * z))] != 0u;
      // A voxel with fragments has a slot (a static build's voxel map), even one whose
      // fragments only touch it (coverage 0: its values are 0).
      if (slotIndex == SVO_NO_VOXEL) {
        differing += occupied ? 1 : 0;  // an empty voxel of a leaf is empty in the dense store
        continue;
      }
      ++voxels;
      CHECK(occupied);
      glm::vec4 got[3] = {albedo.at(x, y, z), normal.at(x, y, z), emission.at(x, y, z)};
      // The dense emission's alpha is the opacity in half floats, the octree's is albedo's.
      differing += std::abs(got[2].w - own[0].w) > 1e-3f ? 1 : 0;
      got[2].w = 1.0f;
      for (int a = 0; a < 3; ++a) differing += glm::any(glm::notEqual(got[a], own[a])) ? 1 : 0;
    }
  }
  std::size_t occupied = 0;
  for (std::uint32_t i : index) occupied += i != 0u ? 1 : 0;
  std::printf("[dense] Cornell box 32^3: %zu voxels, the octree's %zu voxels in %zu leaves, %zu values differ\n",
              occupied, voxels, leaves, differing);
  CHECK(d.voxelCount == voxels);
  CHECK(occupied == voxels);
  CHECK(b.octree.voxelCount() == voxels);
  // Exact: the same integer sums, divided and rounded by the same code (lib/brick_leaf.glsl).
  CHECK(differing == 0);
}

TEST_CASE("the dense mip levels equal the CPU pre-integration of the level below",
          "[gl][dense][mipmap]") {
  const int depth = 5, n = 1 << depth;
  const test::DenseBuilt b = test::buildDense(cornell(depth), depth);
  const DenseStore& d = b.store;
  std::size_t compared = 0, outside = 0;
  double worst = 0.0;
  for (int dir = 0; dir < 6; ++dir) {
    DenseLevel below = readDenseLevel(d.radiance[std::size_t(dir)], n, 0);
    for (int level = 1; level <= depth; ++level) {
      const DenseLevel got = readDenseLevel(d.radiance[std::size_t(dir)], n >> level, level);
      const DenseLevel want = preIntegrate(below, dir);
      for (std::size_t i = 0; i < got.texels.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
          // The GPU stores half floats: one half-float step of the value.
          const float e =
              std::abs(got.texels[i][c] - want.texels[i][c]) / halfStep(want.texels[i][c]);
          worst = std::max(worst, double(e));
          outside += e > 1.0f ? 1 : 0;
          ++compared;
        }
      }
      below = got;
    }
  }
  std::printf(
      "[dense] mip levels 1..5, six directions: %zu values, %zu beyond one half-float "
      "step (worst %.2f steps)\n",
      compared, outside, worst);
  CHECK(compared > 0);
  CHECK(outside == 0);
}

TEST_CASE("the dense occupancy pyramid equals the CPU's", "[gl][dense]") {
  const int depth = 5, n = 1 << depth;
  const test::DenseBuilt b = test::buildDense(cornell(depth), depth, false);
  std::vector<std::uint32_t> index = readDenseIntegers(b.store.index, n, 0);
  // A voxel with a slot is occupied where it has opacity: one the surface only touches
  // (coverage 0) is empty.
  const DenseLevel albedo = readDenseLevel(b.store.albedo, n, 0);
  std::size_t touchedOnly = 0;
  for (std::size_t i = 0; i < index.size(); ++i) {
    if (index[i] != 0u && albedo.texels[i].w <= 0.0f) {
      index[i] = 0u;
      ++touchedOnly;
    }
  }
  const auto want = occupancyPyramid(index, depth);
  std::size_t differing = 0, near = 0, occupied = 0;
  for (int level = 0; level <= depth; ++level) {
    const std::vector<std::uint32_t> got = readDenseIntegers(b.store.occupancy, n >> level, level);
    for (std::size_t i = 0; i < got.size(); ++i) {
      differing += got[i] != want[std::size_t(level)][i] ? 1 : 0;
      near += (got[i] & SVO_DENSE_NEAR) != 0u ? 1 : 0;
      occupied += (got[i] & SVO_DENSE_OCCUPIED) != 0u ? 1 : 0;
    }
  }
  std::printf("[dense] occupancy 32^3..1^3: %zu occupied, %zu near texels, %zu differ; %zu voxels "
              "only touched\n", occupied, near, differing, touchedOnly);
  CHECK(occupied > 0);
  CHECK(near > occupied);
  CHECK(touchedOnly > 0);  // the scene has such voxels, so the rule above is exercised
  CHECK(differing == 0);  // exact: bits
}

TEST_CASE("the dense store's measured allocations equal its formulas", "[gl][dense][memory]") {
  for (bool dynamic : {false, true}) {
    const int depth = 5;
    DenseBuildOptions options;
    options.dynamic = dynamic;
    options.extraSlots = dynamic ? 100 : 0;
    const test::DenseBuilt b = test::buildDense(cornell(depth), depth, false, options);
    const DenseStore& d = b.store;
    const std::vector<PoolFigure> measured = denseMeasuredFigures(d);
    const std::vector<PoolFigure> formula =
        denseFormulaFigures(depth, d.slotCapacity, d.voxelCount, dynamic, 0);
    REQUIRE(measured.size() == formula.size());
    for (std::size_t i = 0; i < measured.size(); ++i) {
      INFO(measured[i].name);
      CHECK(measured[i].name == formula[i].name);
      CHECK(measured[i].allocatedBytes == formula[i].allocatedBytes);
      CHECK(measured[i].usedBytes == formula[i].usedBytes);
    }
    // Six RGBA16F chains at 32^3: 6 * 8 * (8^6 - 1) / 7 bytes.
    CHECK(measured[0].allocatedBytes * 6 == 6ull * 8 * 37449);
  }
}

TEST_CASE("the dense store refuses what does not fit and ignores fragments outside its grid",
          "[gl][dense]") {
  Profiler profiler(false);
  Grid grid;
  grid.depth = 6;
  // A byte limit below the store: an error naming the bytes and the level that fits.
  FragmentList empty;
  empty.grid = grid;
  DenseBuildOptions tight;
  tight.limitBytes = 1 << 20;
  CHECK_THROWS_WITH(test::denseBuilder().build(grid, {&empty}, profiler, tight),
                    Catch::Contains("dense store at 64^3 needs") &&
                        Catch::Contains("the deepest level that fits is 4 (16^3)"));
  // A list of another grid: named.
  FragmentList other;
  other.grid.depth = 5;
  CHECK_THROWS_WITH(test::denseBuilder().build(grid, {&other}, profiler),
                    Catch::Contains("fragment list 0 was voxelized on another grid (depth 5"));
  // Fragments whose positions lie outside a 16^3 grid (a corrupt list): no slot, no write.
  Grid small;
  small.depth = 4;
  std::vector<shared::VoxelFragment> bad{
      {shared::svoPackPosition(glm::uvec3(16, 0, 0)), 0xFFFFFFFFu, 0u, 0u},
      {shared::svoPackPosition(glm::uvec3(3, 1000, 2)), 0xFFFFFFFFu, 0u, 0u},
      {shared::svoPackPosition(glm::uvec3(2, 2, 2)), 0xFF0000FFu, 0u, 0u}};
  FragmentList list;
  list.grid = small;
  list.count = std::uint32_t(bad.size());
  list.buffer =
      gl::Buffer("test.bad.fragments", bad.size() * sizeof(shared::VoxelFragment), bad.data());
  const DenseStore d = test::denseBuilder().build(small, {&list}, profiler);
  CHECK(d.voxelCount == 1);
  const DenseLevel albedo = readDenseLevel(d.albedo, 16, 0);
  CHECK(albedo.at(2, 2, 2).x == Approx(1.0f));
  std::size_t written = 0;
  for (const glm::vec4& t : albedo.texels) written += t.w > 0.0f ? 1 : 0;
  CHECK(written == 1);
  CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE(
    "the seed's plain dense lookup reads neighbours into empty cells: an open floor "
    "occludes itself",
    "[gl][dense][cone]") {
  // The floor y < 12 of a 32^3 grid, a point on it: AO 1 (test_cone_gpu.cpp). With empty
  // cells reading 0 the dense store gets it; the plain trilinear lookup of the seed thesis
  // carries the floor's coarse texels half a texel into the empty space above, where the
  // ring cones at 60 degrees from the normal sample them (docs/dense.md).
  test::PlaneScene floorOnly(5, glm::vec3(0.5f), glm::vec3(0.0f));
  floorOnly.slab(1, 0, 12, glm::vec2(0.0f), glm::vec2(32.0f));
  const test::Traced t = test::build(floorOnly.scene, StoreKind::Dense);
  const glm::vec3 up(0, 1, 0);
  const std::vector<ConeProbe> open{{glm::vec3(20.0f, 12.0f, 16.0f), up, up, 0.3f}};
  ConeSettings gated, plain;
  gated.aoFalloff = plain.aoFalloff = 0.0f;
  plain.densePlain = true;
  plain.skipEmpty = false;
  const float aoGated = t.probe(gated, open)[0].ao, aoPlain = t.probe(plain, open)[0].ao;
  plain.skipEmpty = true;
  const float aoPlainSkip = t.probe(plain, open)[0].ao;
  std::printf(
      "[dense] open floor AO (expected 1): empty cells read 0 %.3f, plain textureLod "
      "%.3f (with skipping %.3f)\n",
      double(aoGated), double(aoPlain), double(aoPlainSkip));
  CHECK(aoGated > 0.97f);
  // As measured: 0.943 (0.81 before the tracer lifted a surface cone's samples one node above
  // its surface, docs/cone-tracing.md "Self-illumination"; the lift leaves less of the floor's
  // smeared texels in the ring cones' way).
  CHECK(aoPlain < aoGated - 0.03f);
  // The plain variant's skipping (the near bit) leaves out only samples that read 0.
  CHECK(std::abs(aoPlainSkip - aoPlain) < 1e-5f);
}
