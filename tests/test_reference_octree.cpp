// The CPU reference octree (topology of the top-down build, exact leaf means) and the node pool
// decoder that compares a GPU pool against it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "TestMeshes.h"
#include "octree/NodePool.h"
#include "octree/ReferenceOctree.h"
#include "shared/octree.h"
#include "shared/voxel_fragment.h"
#include "voxelize/ReferenceVoxelizer.h"

namespace {

using svo::NodeRecord;
using svo::ReferenceOctree;
using svo::shared::OctreeNode;
using svo::shared::VoxelFragment;

std::uint32_t pack(unsigned x, unsigned y, unsigned z) {
  return svo::shared::svoPackPosition(glm::uvec3(x, y, z));
}

VoxelFragment fragment(unsigned x, unsigned y, unsigned z,
                       const glm::vec4& albedo = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f),
                       const glm::vec3& normal = glm::vec3(0.0f, 0.0f, 1.0f),
                       const glm::vec3& emission = glm::vec3(0.0f)) {
  return VoxelFragment{pack(x, y, z), svo::shared::packUnorm4x8(albedo),
                       svo::shared::packSnorm4x8(glm::vec4(normal, 0.0f)),
                       svo::shared::svoPackRgb9e5(emission)};
}

std::vector<NodeRecord> nodesAt(const ReferenceOctree& tree, int level) {
  std::vector<NodeRecord> out;
  for (const NodeRecord& n : tree.nodes())
    if (n.level == level) out.push_back(n);
  return out;
}

std::size_t countFlag(const std::vector<NodeRecord>& nodes, std::uint32_t flag) {
  return std::size_t(std::count_if(nodes.begin(), nodes.end(),
                                   [&](const NodeRecord& n) { return (n.flags & flag) != 0u; }));
}

// The checks every tree must pass, whatever its fragments.
void checkInvariants(const ReferenceOctree& tree, const std::vector<VoxelFragment>& fragments) {
  const int D = tree.depth();  // the leaf level; the voxels are one level finer
  CHECK(tree.voxelDepth() == D + 1);
  const std::vector<NodeRecord>& nodes = tree.nodes();
  CHECK(std::is_sorted(nodes.begin(), nodes.end(), svo::nodeRecordLess));
  CHECK(std::adjacent_find(nodes.begin(), nodes.end()) == nodes.end());
  CHECK(tree.nodeCount(1) == 8);
  std::size_t tiles = 1, total = 0;
  for (int l = 1; l <= D; ++l) {
    if (l > 1) CHECK(tree.nodeCount(l) == 8 * tree.occupiedCount(l - 1));
    if (l < D) tiles += tree.occupiedCount(l);
    const std::vector<NodeRecord> level = nodesAt(tree, l);
    CHECK(level.size() == tree.nodeCount(l));
    CHECK(countFlag(level, SVO_NODE_SUBDIVIDE) == (l < D ? tree.occupiedCount(l) : 0u));
    CHECK(countFlag(level, SVO_NODE_LEAF) == (l == D ? tree.occupiedCount(l) : 0u));
    total += level.size();
  }
  CHECK(total == nodes.size());
  CHECK(tree.tileCount() == tiles);
  CHECK(nodes.size() == 8 * tree.tileCount());
  const std::vector<std::size_t> perLevel = tree.tilesPerLevel();
  CHECK(perLevel.size() == std::size_t(D));
  std::size_t perLevelSum = 0;
  for (std::size_t t : perLevel) perLevelSum += t;
  CHECK(perLevelSum == tree.tileCount());

  // Every fragment's leaf exists, no leaf lacks a fragment, the counts add up.
  std::set<std::uint32_t> fragmentVoxels;
  for (const VoxelFragment& f : fragments) {
    fragmentVoxels.insert(f.position);
    const ReferenceOctree::VoxelValue* leaf = tree.findVoxel(f.position);
    REQUIRE(leaf != nullptr);
  }
  CHECK(tree.voxels().size() == fragmentVoxels.size());
  CHECK(tree.occupiedCount(D + 1) == fragmentVoxels.size());
  // A leaf holds 2x2x2 voxels: the occupied leaves are the voxels' parents.
  std::set<std::uint32_t> leafCells;
  for (std::uint32_t v : fragmentVoxels) {
    leafCells.insert(svo::shared::svoPackPosition(svo::shared::svoUnpackPosition(v) >> 1u));
  }
  CHECK(tree.occupiedCount(D) == leafCells.size());
  std::size_t fragmentSum = 0;
  for (const ReferenceOctree::VoxelValue& v : tree.voxels()) {
    CHECK(fragmentVoxels.count(v.position) == 1);
    fragmentSum += v.fragments;
  }
  CHECK(fragmentSum == fragments.size());
  for (const NodeRecord& n : nodesAt(tree, D))
    CHECK(((n.flags & SVO_NODE_LEAF) != 0u) == (leafCells.count(n.position) == 1));

  // The pool built from the tree decodes back to it.
  const std::vector<OctreeNode> pool = svo::makeNodePool(tree);
  CHECK(pool.size() == 8 * tree.tileCount());
  std::string error = "unset";
  svo::PoolCheck check;
  const std::vector<NodeRecord> decoded = svo::enumerateNodePool(pool, D, &error, &check);
  CHECK(error.empty());
  CHECK(svo::describeDifference(decoded, nodes).empty());
  CHECK(check.tilesReached == tree.tileCount());
  CHECK(check.tilesPerLevel == perLevel);
}

// The same pool with tiles 1.. renamed by a random permutation (a GPU allocates them in
// whatever order its threads reach the allocation counter).
std::vector<OctreeNode> shuffleTiles(const std::vector<OctreeNode>& pool, unsigned seed) {
  const std::size_t tiles = pool.size() / 8;
  std::vector<std::uint32_t> rename(tiles);
  for (std::size_t t = 0; t < tiles; ++t) rename[t] = std::uint32_t(t);
  std::mt19937 rng(seed);
  std::shuffle(rename.begin() + 1, rename.end(), rng);
  std::vector<OctreeNode> out(pool.size());
  for (std::size_t t = 0; t < tiles; ++t)
    for (std::size_t c = 0; c < 8; ++c) {
      OctreeNode n = pool[t * 8 + c];
      if ((n.child & SVO_NODE_SUBDIVIDE) != 0u)
        n.child = (n.child & ~SVO_NODE_CHILD_MASK) | rename[n.child & SVO_NODE_CHILD_MASK];
      out[std::size_t(rename[t]) * 8 + c] = n;
    }
  return out;
}

// The nodes of the tree of a depth-D grid computed the slow way: a dense occupancy grid per
// level, the leaves at level D - 1 (2x2x2 voxels each).
std::vector<NodeRecord> denseNodes(const std::vector<VoxelFragment>& fragments, int voxelDepth) {
  const int D = voxelDepth;
  const int L = D - 1;
  std::vector<std::vector<std::uint8_t>> occ(std::size_t(D) + 1);
  for (int l = 0; l <= D; ++l) occ[std::size_t(l)].assign(std::size_t(1) << (3 * l), 0);
  const auto cell = [](unsigned x, unsigned y, unsigned z, int l) {
    return (std::size_t(z) << (2 * l)) | (std::size_t(y) << l) | std::size_t(x);
  };
  for (const VoxelFragment& f : fragments) {
    const glm::uvec3 p = svo::shared::svoUnpackPosition(f.position);
    for (int l = 0; l <= D; ++l) {
      const int s = D - l;
      occ[std::size_t(l)][cell(p.x >> s, p.y >> s, p.z >> s, l)] = 1;
    }
  }
  std::vector<NodeRecord> out;
  for (int l = 1; l <= L; ++l) {
    const unsigned n = 1u << l;
    for (unsigned z = 0; z < n; ++z)
      for (unsigned y = 0; y < n; ++y)
        for (unsigned x = 0; x < n; ++x) {
          if (l > 1 && occ[std::size_t(l) - 1][cell(x >> 1, y >> 1, z >> 1, l - 1)] == 0) continue;
          std::uint32_t flags = 0;
          if (occ[std::size_t(l)][cell(x, y, z, l)] != 0)
            flags = l < L ? SVO_NODE_SUBDIVIDE : SVO_NODE_LEAF;
          out.push_back(NodeRecord{std::uint8_t(l), pack(x, y, z), flags});
        }
  }
  std::sort(out.begin(), out.end(), svo::nodeRecordLess);
  return out;
}

}  // namespace

TEST_CASE("ReferenceOctree: one fragment makes a chain of subdivided nodes", "[cpu][octree]") {
  const glm::uvec3 p(5, 10, 3);
  const std::vector<VoxelFragment> fragments{fragment(p.x, p.y, p.z)};
  const ReferenceOctree tree(fragments, 4);
  // 16^3 voxels: the leaves (2x2x2 voxels each) are at level 3.
  CHECK(tree.depth() == 3);
  CHECK(tree.voxelDepth() == 4);
  CHECK(tree.resolution() == 16);
  CHECK(tree.nodes().size() == 24);
  CHECK(tree.tileCount() == 3);
  CHECK(tree.tilesPerLevel() == std::vector<std::size_t>{1, 1, 1});
  CHECK(tree.nodeCount(0) == 1);
  CHECK(tree.nodeCount(4) == 0);
  CHECK(tree.occupiedCount(0) == 1);
  CHECK(tree.occupiedCount(4) == 1);  // the voxel
  for (int l = 1; l <= 3; ++l) {
    CAPTURE(l);
    const std::vector<NodeRecord> level = nodesAt(tree, l);
    REQUIRE(level.size() == 8);
    CHECK(tree.occupiedCount(l) == 1);
    const glm::uvec3 cellPos = p >> glm::uvec3(unsigned(4 - l));
    const glm::uvec3 parent = cellPos >> glm::uvec3(1u);
    for (const NodeRecord& n : level) {
      const glm::uvec3 q = svo::shared::svoUnpackPosition(n.position);
      CHECK((q >> glm::uvec3(1u)) == parent);
      const std::uint32_t expected =
          q == cellPos ? (l < 3 ? SVO_NODE_SUBDIVIDE : SVO_NODE_LEAF) : 0u;
      CHECK(n.flags == expected);
    }
  }
  checkInvariants(tree, fragments);

  // The same tree written by hand: tile k holds level k + 1; the subdivided node of each tile
  // sits at the child index svoChildIndex names and points to the next tile.
  std::vector<OctreeNode> pool(24, OctreeNode{0u, 0u});
  for (std::uint32_t level = 0; level < 3; ++level) {
    const std::uint32_t c = svo::shared::svoChildIndex(p, 4u, level);
    pool[level * 8 + c].child = level < 2 ? (SVO_NODE_SUBDIVIDE | (level + 1)) : SVO_NODE_LEAF;
  }
  CHECK(pool[2].child == (SVO_NODE_SUBDIVIDE | 1u));  // (5,10,3): root child 2 (y >= 8)
  std::string error;
  const std::vector<NodeRecord> decoded = svo::enumerateNodePool(pool, 3, &error);
  CHECK(error.empty());
  CHECK(decoded == tree.nodes());
  const std::vector<OctreeNode> made = svo::makeNodePool(tree);
  REQUIRE(made.size() == pool.size());
  for (std::size_t i = 0; i < pool.size(); ++i) CHECK(made[i].child == pool[i].child);
}

TEST_CASE("ReferenceOctree: two fragments in opposite corners", "[cpu][octree]") {
  const std::vector<VoxelFragment> fragments{fragment(0, 0, 0), fragment(15, 15, 15)};
  const ReferenceOctree tree(fragments, 4);
  CHECK(tree.tileCount() == 5);
  CHECK(tree.tilesPerLevel() == std::vector<std::size_t>{1, 2, 2});
  const std::vector<NodeRecord> level1 = nodesAt(tree, 1);
  REQUIRE(level1.size() == 8);
  CHECK(level1[0].position == pack(0, 0, 0));
  CHECK(level1[0].flags == SVO_NODE_SUBDIVIDE);
  CHECK(level1[7].position == pack(1, 1, 1));
  CHECK(level1[7].flags == SVO_NODE_SUBDIVIDE);
  CHECK(countFlag(level1, SVO_NODE_SUBDIVIDE) == 2);
  for (int l = 2; l <= 3; ++l) CHECK(tree.nodeCount(l) == 16);
  const std::vector<NodeRecord> leaves = nodesAt(tree, 3);
  CHECK(countFlag(leaves, SVO_NODE_LEAF) == 2);
  CHECK(tree.voxels().size() == 2);
  CHECK(tree.voxels()[0].position == pack(0, 0, 0));
  CHECK(tree.voxels()[1].position == pack(15, 15, 15));
  checkInvariants(tree, fragments);
  CHECK(tree.nodes() == denseNodes(fragments, 4));
}

TEST_CASE("ReferenceOctree: a full 16^3 block", "[cpu][octree]") {
  std::vector<VoxelFragment> fragments;
  for (unsigned z = 0; z < 16; ++z)
    for (unsigned y = 0; y < 16; ++y)
      for (unsigned x = 0; x < 16; ++x) fragments.push_back(fragment(x, y, z));

  SECTION("filling the whole depth-4 grid") {
    const ReferenceOctree tree(fragments, 4);
    for (int l = 1; l <= 3; ++l) {
      CHECK(tree.nodeCount(l) == std::size_t(1) << (3 * l));
      CHECK(tree.occupiedCount(l) == tree.nodeCount(l));
    }
    CHECK(tree.occupiedCount(4) == 4096);  // the voxels
    CHECK(tree.tileCount() == 1 + 8 + 64);
    CHECK(countFlag(tree.nodes(), SVO_NODE_LEAF) == 512);
    checkInvariants(tree, fragments);
  }
  SECTION("at offset 16 in a depth-6 grid") {
    for (VoxelFragment& f : fragments) {
      const glm::uvec3 p = svo::shared::svoUnpackPosition(f.position) + glm::uvec3(16u);
      f.position = pack(p.x, p.y, p.z);
    }
    const ReferenceOctree tree(fragments, 6);
    // Level 1 (cells of 32): only (0,0,0); level 2 (16): only (1,1,1); below all occupied.
    CHECK(tree.occupiedCount(1) == 1);
    CHECK(tree.occupied(1) == std::vector<std::uint32_t>{pack(0, 0, 0)});
    CHECK(tree.occupied(2) == std::vector<std::uint32_t>{pack(1, 1, 1)});
    CHECK(tree.occupiedCount(3) == 8);
    CHECK(tree.occupiedCount(4) == 64);
    CHECK(tree.occupiedCount(5) == 512);
    CHECK(tree.occupiedCount(6) == 4096);  // the voxels; the leaves are level 5
    CHECK(tree.nodeCount(5) == 512);
    CHECK(tree.nodeCount(6) == 0);
    CHECK(tree.tileCount() == 1 + 1 + 1 + 8 + 64);
    checkInvariants(tree, fragments);
    CHECK(tree.nodes() == denseNodes(fragments, 6));
  }
}

TEST_CASE("ReferenceOctree: no fragments leaves tile 0 empty", "[cpu][octree]") {
  const ReferenceOctree tree({}, 5);
  CHECK(tree.nodes().size() == 8);
  CHECK(countFlag(tree.nodes(), SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF) == 0);
  CHECK(tree.occupiedCount(0) == 0);
  CHECK(tree.tileCount() == 1);
  CHECK(tree.voxels().empty());
  CHECK(svo::makeNodePool(tree).size() == 8);
  checkInvariants(tree, {});
}

TEST_CASE("ReferenceOctree: rejects bad depths and positions", "[cpu][octree]") {
  CHECK_THROWS_AS(ReferenceOctree({}, 3), std::invalid_argument);
  CHECK_THROWS_AS(ReferenceOctree({}, 11), std::invalid_argument);
  CHECK_THROWS_AS(ReferenceOctree({fragment(16, 0, 0)}, 4), std::invalid_argument);
  CHECK_THROWS_AS(ReferenceOctree({fragment(0, 0, 600)}, 9), std::invalid_argument);
  VoxelFragment stray = fragment(0, 0, 0);
  stray.position |= 1u << 31u;
  CHECK_THROWS_AS(ReferenceOctree({stray}, 10), std::invalid_argument);
  CHECK_NOTHROW(ReferenceOctree({fragment(1023, 1023, 1023)}, 10));
}

TEST_CASE("ReferenceOctree: leaf values are the coverage-weighted values of the fragments",
          "[cpu][octree]") {
  // A fragment's albedo alpha is its coverage of the voxel (svoVoxelCoverage).
  const glm::vec4 halfRed(1.0f, 0.0f, 0.0f, 0.5f);
  const glm::vec4 halfGreen(0.0f, 1.0f, 0.0f, 0.5f);
  const glm::vec4 red(1.0f, 0.0f, 0.0f, 1.0f);
  const glm::vec4 white(1.0f, 1.0f, 1.0f, 1.0f);
  const std::vector<VoxelFragment> fragments{
      fragment(3, 4, 5, halfRed, glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(1.0f, 2.0f, 4.0f)),
      fragment(3, 4, 5, halfGreen, glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(3.0f, 0.0f, 0.0f)),
      fragment(9, 9, 9, red, glm::vec3(0.0f, 0.0f, 1.0f)),
      fragment(9, 9, 9, red, glm::vec3(0.0f, 0.0f, -1.0f)),
      fragment(1, 1, 1, glm::vec4(0.2f, 0.4f, 0.6f, 0.8f), glm::vec3(0.0f, 0.6f, 0.8f)),
      // A fragment of a triangle that only touches the voxel (coverage 0) and one that covers
      // it: the first adds nothing.
      fragment(5, 1, 1, glm::vec4(0.0f, 0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f), glm::vec3(50.0f)),
      fragment(5, 1, 1, white, glm::vec3(1.0f, 0.0f, 0.0f)),
      // Touched only: present, empty.
      fragment(7, 1, 1, glm::vec4(1.0f, 1.0f, 1.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(8.0f)),
      // An emitter covering a quarter of a voxel, alone and on a ceiling that covers it all.
      fragment(1, 7, 1, glm::vec4(0.0f, 0.0f, 0.0f, 0.25f), glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(8.0f)),
      fragment(3, 7, 1, glm::vec4(0.0f, 0.0f, 0.0f, 0.25f), glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(8.0f)),
      fragment(3, 7, 1, white, glm::vec3(0.0f, -1.0f, 0.0f))};
  const ReferenceOctree tree(fragments, 4);
  REQUIRE(tree.voxels().size() == 7);
  CHECK(tree.voxels()[0].position == pack(1, 1, 1));

  // Half and half: the weighted means; the coverage adds up to the whole voxel (capped at 1).
  // Each weighted value is rounded to an integer step (1/255 of albedo, 1/64 of emission).
  const ReferenceOctree::VoxelValue* mixed = tree.findVoxel(pack(3, 4, 5));
  REQUIRE(mixed != nullptr);
  CHECK(mixed->fragments == 2);
  CHECK(mixed->albedo.x == Approx(0.5f).margin(1.0 / 255.0));
  CHECK(mixed->albedo.y == Approx(0.5f).margin(1.0 / 255.0));
  CHECK(mixed->albedo.z == 0.0f);
  CHECK(mixed->opacity == 1.0f);
  CHECK(mixed->normal.x == Approx(std::sqrt(0.5)).epsilon(1e-6));
  CHECK(mixed->normal.y == Approx(std::sqrt(0.5)).epsilon(1e-6));
  CHECK(mixed->normal.z == 0.0f);
  // (1, 2, 4) / 2 + (3, 0, 0) / 2, over the emitters' coverage (128 + 128) / 255.
  CHECK(mixed->emission.x == Approx(2.0f).epsilon(0.01));
  CHECK(mixed->emission.y == Approx(1.0f).epsilon(0.01));
  CHECK(mixed->emission.z == Approx(2.0f).epsilon(0.01));

  const ReferenceOctree::VoxelValue* cancelled = tree.findVoxel(pack(9, 9, 9));
  REQUIRE(cancelled != nullptr);
  CHECK(cancelled->fragments == 2);
  CHECK(cancelled->normal == glm::vec3(0.0f));
  CHECK(cancelled->albedo == glm::vec3(1.0f, 0.0f, 0.0f));
  CHECK(cancelled->opacity == 1.0f);
  CHECK(cancelled->emission == glm::vec3(0.0f));

  // A single fragment: its decoded value, its coverage as opacity.
  const ReferenceOctree::VoxelValue* single = tree.findVoxel(pack(1, 1, 1));
  REQUIRE(single != nullptr);
  const glm::vec4 a = svo::shared::unpackUnorm4x8(fragments[4].albedo);
  const glm::vec4 n = svo::shared::unpackSnorm4x8(fragments[4].normal);
  CHECK(single->albedo.x == Approx(a.x).margin(1.0 / 255.0));
  CHECK(single->albedo.y == Approx(a.y).margin(1.0 / 255.0));
  CHECK(single->albedo.z == Approx(a.z).margin(1.0 / 255.0));
  CHECK(single->opacity == Approx(a.w).epsilon(1e-6));
  const glm::vec3 expectedNormal(glm::normalize(glm::dvec3(glm::vec3(n))));
  CHECK(single->normal.y == Approx(expectedNormal.y).epsilon(1e-3));
  CHECK(single->normal.z == Approx(expectedNormal.z).epsilon(1e-3));
  CHECK(tree.findVoxel(pack(0, 0, 0)) == nullptr);

  // Touched and covered: the covering fragment's values only.
  const ReferenceOctree::VoxelValue* touched = tree.findVoxel(pack(5, 1, 1));
  REQUIRE(touched != nullptr);
  CHECK(touched->fragments == 2);
  CHECK(touched->albedo == glm::vec3(1.0f));
  CHECK(touched->opacity == 1.0f);
  CHECK(touched->normal == glm::vec3(1.0f, 0.0f, 0.0f));
  CHECK(touched->emission == glm::vec3(0.0f));
  // Touched only: the voxel exists and is empty.
  const ReferenceOctree::VoxelValue* empty = tree.findVoxel(pack(7, 1, 1));
  REQUIRE(empty != nullptr);
  CHECK(empty->opacity == 0.0f);
  CHECK(empty->albedo == glm::vec3(0.0f));
  CHECK(empty->emission == glm::vec3(0.0f));

  // A quarter-covering emitter emits a quarter of its radiance through the voxel (the
  // premultiplied emission, emission * opacity), alone or on a ceiling: the surface's flux.
  const ReferenceOctree::VoxelValue* quarter = tree.findVoxel(pack(1, 7, 1));
  const ReferenceOctree::VoxelValue* onCeiling = tree.findVoxel(pack(3, 7, 1));
  REQUIRE(quarter != nullptr);
  REQUIRE(onCeiling != nullptr);
  CHECK(quarter->opacity == Approx(64.0 / 255.0));
  CHECK(quarter->emission.x * quarter->opacity == Approx(8.0 * 64.0 / 255.0).epsilon(0.01));
  CHECK(onCeiling->opacity == 1.0f);
  CHECK(onCeiling->emission.x == Approx(8.0 * 64.0 / 255.0).epsilon(0.01));
  CHECK(onCeiling->albedo.x == Approx(255.0 / 319.0).margin(1.0 / 255.0));
}

TEST_CASE("ReferenceOctree: a voxelized icosphere keeps the invariants", "[cpu][octree]") {
  const int depth = 6;
  const int resolution = 1 << depth;
  const svo::ReferenceResult voxels =
      svo::voxelizeReference(svo::test::icosphere(3, glm::vec3(31.7f), 25.3f), resolution);
  REQUIRE(voxels.fragments.size() > 1000);
  std::vector<VoxelFragment> fragments;
  for (const svo::ReferenceFragment& f : voxels.fragments) {
    const glm::uvec3 p = svo::shared::svoUnpackPosition(f.position);
    fragments.push_back(fragment(p.x, p.y, p.z, glm::vec4(0.8f, 0.6f, 0.4f, 1.0f)));
  }
  // Order must not matter.
  std::shuffle(fragments.begin(), fragments.end(), std::mt19937(7));
  const ReferenceOctree tree(fragments, depth);
  checkInvariants(tree, fragments);
  CHECK(tree.occupied(depth) == voxels.voxels);
  CHECK(tree.nodes() == denseNodes(fragments, depth));
  for (const ReferenceOctree::VoxelValue& v : tree.voxels()) {
    // The coverage-weighted mean of equal fragments (coverage 1): their albedo.
    CHECK(glm::all(glm::epsilonEqual(v.albedo, glm::vec3(svo::shared::unpackUnorm4x8(fragments[0].albedo)),
                                     1e-6f)));
    CHECK(v.normal == glm::vec3(0.0f, 0.0f, 1.0f));
  }

  // A GPU-like pool (tiles in another order, spare tiles at the end) decodes to the same tree.
  std::vector<OctreeNode> pool = shuffleTiles(svo::makeNodePool(tree), 99);
  pool.resize(pool.size() + 8 * 5, OctreeNode{0u, 0u});
  svo::PoolCheck check;
  std::string error;
  CHECK(svo::describeDifference(svo::enumerateNodePool(pool, tree.depth(), &error, &check),
                                tree.nodes()) == "");
  CHECK(error.empty());
  CHECK(check.tilesInPool == tree.tileCount() + 5);
  CHECK(check.tilesReached == tree.tileCount());
  CHECK(check.nodesReached == 8 * tree.tileCount());
  CHECK(check.utilization() < 1.0);
  CHECK(svo::checkNodePool(pool, tree.depth()).tilesReached == tree.tileCount());
}

TEST_CASE("ReferenceOctree: a 1024^2 plane at depth 10", "[cpu][octree]") {
  std::vector<VoxelFragment> fragments;
  fragments.reserve(1024 * 1024);
  for (unsigned y = 0; y < 1024; ++y)
    for (unsigned x = 0; x < 1024; ++x) fragments.push_back(fragment(x, y, 700));
  const ReferenceOctree tree(fragments, 10);
  std::size_t tiles = 1;
  for (int l = 1; l <= 10; ++l) {
    CAPTURE(l);
    CHECK(tree.occupiedCount(l) == std::size_t(1) << (2 * l));
    CHECK(tree.nodeCount(l) == (l == 1 ? 8u : l == 10 ? 0u : 8 * tree.occupiedCount(l - 1)));
    if (l < 9) tiles += tree.occupiedCount(l);
  }
  CHECK(tree.tileCount() == tiles);
  CHECK(tree.voxels().size() == fragments.size());
  std::string error;
  CHECK(svo::enumerateNodePool(svo::makeNodePool(tree), 9, &error) == tree.nodes());
  CHECK(error.empty());
}

TEST_CASE("enumerateNodePool reports corrupt pools", "[cpu][octree]") {
  // A valid depth-4 chain: tiles 0..3, node 0 of tiles 0..2 subdivided.
  const auto chain = [] {
    std::vector<OctreeNode> pool(32, OctreeNode{0u, 0u});
    for (std::uint32_t t = 0; t < 3; ++t) pool[t * 8].child = SVO_NODE_SUBDIVIDE | (t + 1);
    pool[3 * 8].child = SVO_NODE_LEAF;
    return pool;
  };
  std::string error;
  CHECK(svo::enumerateNodePool(chain(), 4, &error).size() == 32);
  CHECK(error.empty());

  SECTION("child tile out of range") {
    std::vector<OctreeNode> pool = chain();
    pool[8].child = SVO_NODE_SUBDIVIDE | 1000u;
    const std::vector<NodeRecord> nodes = svo::enumerateNodePool(pool, 4, &error);
    CHECK(nodes.size() == 16);
    CHECK_THAT(error, Catch::Contains("node 8") && Catch::Contains("level 2") &&
                          Catch::Contains("out of range"));
  }
  SECTION("a cycle") {
    std::vector<OctreeNode> pool = chain();
    pool[2 * 8 + 5].child = SVO_NODE_SUBDIVIDE | 1u;
    const std::vector<NodeRecord> nodes = svo::enumerateNodePool(pool, 4, &error);
    CHECK(nodes.size() == 32);
    CHECK_THAT(error, Catch::Contains("node 21") && Catch::Contains("level 3") &&
                          Catch::Contains("already reached"));
  }
  SECTION("a tile pointing to itself") {
    std::vector<OctreeNode> pool = chain();
    pool[1 * 8 + 2].child = SVO_NODE_SUBDIVIDE | 1u;
    svo::enumerateNodePool(pool, 10, &error);
    CHECK_THAT(error, Catch::Contains("already reached"));
  }
  SECTION("subdivide at level D") {
    std::vector<OctreeNode> pool = chain();
    pool[3 * 8 + 1].child = SVO_NODE_SUBDIVIDE | 2u;
    const std::vector<NodeRecord> nodes = svo::enumerateNodePool(pool, 4, &error);
    CHECK(nodes.size() == 32);
    CHECK_THAT(error, Catch::Contains("node 25") && Catch::Contains("level 4") &&
                          Catch::Contains("subdivide flag"));
  }
  SECTION("subdivided with child tile 0") {
    std::vector<OctreeNode> pool = chain();
    pool[3].child = SVO_NODE_SUBDIVIDE;
    CHECK(svo::enumerateNodePool(pool, 4, &error).size() == 32);
    CHECK_THAT(error, Catch::Contains("node 3") && Catch::Contains("child tile 0"));
  }
  SECTION("leaf flag above level D") {
    std::vector<OctreeNode> pool = chain();
    pool[9].child = SVO_NODE_LEAF;
    CHECK(svo::enumerateNodePool(pool, 4, &error).size() == 32);
    CHECK_THAT(error, Catch::Contains("node 9") && Catch::Contains("leaf flag"));
  }
  SECTION("a pool with no whole tile, or a partial tile") {
    CHECK(svo::enumerateNodePool({}, 4, &error).empty());
    CHECK_FALSE(error.empty());
    std::vector<OctreeNode> pool = chain();
    pool.resize(36);
    CHECK(svo::enumerateNodePool(pool, 4, &error).size() == 32);
    CHECK_THAT(error, Catch::Contains("whole number of tiles"));
    CHECK_FALSE(svo::checkNodePool(pool, 4).ok());
  }
  SECTION("only the first problem is named, all are counted") {
    std::vector<OctreeNode> pool = chain();
    pool[1].child = SVO_NODE_SUBDIVIDE | 77u;
    pool[2].child = SVO_NODE_SUBDIVIDE | 78u;
    const svo::PoolCheck check = svo::checkNodePool(pool, 4);
    CHECK(check.problems == 2);
    CHECK_THAT(check.error, Catch::Contains("77") && !Catch::Contains("78"));
    CHECK(check.tilesReached == 4);
  }
  SECTION("random words never crash nor loop") {
    std::mt19937 rng(1234);
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<OctreeNode> pool(8 * (1 + rng() % 64));
      for (OctreeNode& n : pool) {
        const std::uint32_t tile = std::uint32_t(rng() % (pool.size() / 8 + 2));
        n.child = (rng() % 2 == 0 ? SVO_NODE_SUBDIVIDE : 0u) |
                  (rng() % 8 == 0 ? SVO_NODE_LEAF : 0u) | tile;
        n.brick = 0;
      }
      const svo::PoolCheck check = svo::checkNodePool(pool, 4 + trial % 7);
      CHECK(check.tilesReached <= check.tilesInPool);
    }
  }
}

TEST_CASE("describeDifference names flipped and missing nodes", "[cpu][octree]") {
  const std::vector<VoxelFragment> fragments{fragment(1, 2, 3), fragment(14, 2, 9)};
  const ReferenceOctree tree(fragments, 4);
  std::vector<NodeRecord> nodes = tree.nodes();
  CHECK(svo::describeDifference(nodes, tree.nodes()).empty());

  // Flip the subdivide flag of the level-2 node holding (1,2,3), i.e. (0,0,0).
  const auto it =
      std::find(nodes.begin(), nodes.end(), NodeRecord{2, pack(0, 0, 0), SVO_NODE_SUBDIVIDE});
  REQUIRE(it != nodes.end());
  it->flags = 0;
  CHECK(svo::describeDifference(tree.nodes(), nodes) ==
        "level 2 node (0,0,0): flags 0x80000000 vs flags 0x0\n");

  // The leaf (level 3, 2x2x2 voxels) holding (1,2,3) is (0,1,1).
  nodes = tree.nodes();
  nodes.erase(std::find(nodes.begin(), nodes.end(), NodeRecord{3, pack(0, 1, 1), SVO_NODE_LEAF}));
  nodes.push_back(NodeRecord{3, pack(7, 7, 7), 0});
  CHECK(svo::describeDifference(tree.nodes(), nodes) ==
        "level 3 node (0,1,1): flags 0x40000000 vs missing\n"
        "level 3 node (7,7,7): missing vs flags 0x0\n");

  const std::string limited = svo::describeDifference(tree.nodes(), {}, 3);
  CHECK_THAT(limited, Catch::Contains("... " + std::to_string(tree.nodes().size() - 3) +
                                      " more differences"));
  CHECK(std::count(limited.begin(), limited.end(), '\n') == 4);
}

TEST_CASE("ReferenceOctree: a leaf's emission is the mean over its emitting fragments only",
          "[cpu][octree]") {
  // A lamp lying on a ceiling: both surfaces' fragments fall in the same voxel. The voxel shows
  // the lamp; a mean over all fragments would halve its emission (docs/octree.md, "Leaf values").
  const std::vector<VoxelFragment> fragments{
      fragment(3, 5, 7, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), glm::vec3(0, -1, 0),
               glm::vec3(4.0f, 2.0f, 1.0f)),
      fragment(3, 5, 7, glm::vec4(0.7f, 0.7f, 0.7f, 1.0f), glm::vec3(0, -1, 0)),
      fragment(3, 5, 7, glm::vec4(0.7f, 0.7f, 0.7f, 1.0f), glm::vec3(0, -1, 0)),
      fragment(9, 5, 7, glm::vec4(0.7f, 0.7f, 0.7f, 1.0f), glm::vec3(0, -1, 0))};
  const ReferenceOctree tree(fragments, 4);
  const ReferenceOctree::VoxelValue* lamp = tree.findVoxel(pack(3, 5, 7));
  REQUIRE(lamp != nullptr);
  CHECK(lamp->fragments == 3);
  CHECK(lamp->emission.x == Approx(4.0f));
  CHECK(lamp->emission.y == Approx(2.0f));
  CHECK(lamp->emission.z == Approx(1.0f));
  CHECK(lamp->albedo.x == Approx((0.5f + 0.7f + 0.7f) / 3.0f).margin(0.01f));  // all fragments
  const ReferenceOctree::VoxelValue* ceiling = tree.findVoxel(pack(9, 5, 7));
  REQUIRE(ceiling != nullptr);
  CHECK(ceiling->emission.x == 0.0f);
}
