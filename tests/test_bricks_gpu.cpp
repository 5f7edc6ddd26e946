// The brick pool: allocation sized to the scene, the leaf write against the exact mean, and
// the border transfer against a CPU computation of every sample.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include <glm/gtc/packing.hpp>

#include "GlTestContext.h"
#include "SharedScene.h"
#include "OctreeTestUtil.h"
#include "octree/BrickPool.h"
#include "octree/OctreePipeline.h"
#include "octree/ReferenceBricks.h"
#include "octree/OctreeBuilder.h"
#include "octree/OctreeNeighbours.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "shared/brick.h"

using namespace svo;

namespace {

struct BrickTextures {
  glm::uvec3 size{0};
  std::vector<std::uint8_t> albedo;  // RGBA8
  std::vector<std::uint8_t> normal;  // RGBA8
  std::vector<float> emission;       // RGBA (from R11F_G11F_B10F: alpha reads 1)

  [[nodiscard]] std::size_t texel(glm::uvec3 t) const {
    return (std::size_t(t.z) * size.y + t.y) * size.x + t.x;
  }
};

BrickTextures readBricks(const BrickPool& pool) {
  BrickTextures t;
  t.size = pool.texels();
  const std::size_t n = std::size_t(t.size.x) * t.size.y * t.size.z;
  t.albedo.resize(n * 4);
  t.normal.resize(n * 4);
  t.emission.resize(n * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(pool.textures.albedo.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    GLsizei(t.albedo.size()), t.albedo.data());
  glGetTextureImage(pool.textures.normal.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    GLsizei(t.normal.size()), t.normal.data());
  glGetTextureImage(pool.textures.emission.id(), 0, GL_RGBA, GL_FLOAT,
                    GLsizei(t.emission.size() * sizeof(float)), t.emission.data());
  return t;
}

// The value the border transfer must give sample s (0..2 per axis) of the leaf at cell p: the
// point 2p + s (in voxels) is a corner of 2x2x2 voxels, and the sample their average, empty
// voxels counting 0 (computed here from the exact voxel means, not the pool's rounding).
struct Expected {
  glm::vec4 albedo{0.0f};
  glm::vec4 emission{0.0f};
};
Expected expectedSample(const ReferenceOctree& ref, glm::ivec3 p, glm::ivec3 s) {
  Expected e;
  const int side = int(ref.resolution());
  for (int g = 0; g < 8; ++g) {
    const glm::ivec3 q = 2 * p + s - 1 + glm::ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1);
    if (glm::any(glm::lessThan(q, glm::ivec3(0))) ||
        glm::any(glm::greaterThanEqual(q, glm::ivec3(side)))) {
      continue;
    }
    const auto* voxel = ref.findVoxel(shared::svoPackPosition(glm::uvec3(q)));
    if (voxel == nullptr) continue;
    e.albedo += glm::vec4(voxel->albedo * voxel->opacity, voxel->opacity);
    e.emission += glm::vec4(voxel->emission * voxel->opacity, voxel->opacity);
  }
  e.albedo /= 8.0f;
  e.emission /= 8.0f;
  return e;
}

// Crassin & Green's RGBA8 moving average, applied in the given fragment order: the
// order-dependent alternative the integer accumulators replace.
glm::vec3 movingAverage(const std::vector<glm::vec3>& values) {
  glm::vec4 v(0.0f);  // rgb, count
  for (const glm::vec3& c : values) {
    const float n = v.w + 1.0f;
    glm::vec3 rgb = (glm::vec3(v) * v.w + c) / n;
    rgb = glm::round(rgb * 255.0f) / 255.0f;  // stored in RGBA8 after every step
    v = glm::vec4(rgb, n);
  }
  return glm::vec3(v);
}

void checkBricks(const Scene& scene, int depth, const char* name) {
  test::Built b = test::buildOnGpu(scene, depth);
  test::buildBricksOnGpu(b);
  const BrickPool& pool = b.octree.bricks();
  const ReferenceOctree ref(b.fragments, depth);

  // Pool sized to the non-empty nodes; the leaves (2x2x2 voxels each) are at level L = D - 1.
  const int L = ref.depth();
  REQUIRE(L == depth - 1);
  REQUIRE(b.octree.depth() == L);
  std::size_t nonEmpty = 0;
  for (int l = 1; l <= L; ++l) nonEmpty += ref.occupiedCount(l);
  CHECK(pool.used == nonEmpty);
  CHECK(pool.utilization() >= 0.95);

  const auto nodes = b.octree.downloadNodes();
  const auto where = test::locateNodes(nodes);
  const BrickTextures tex = readBricks(pool);
  const std::vector<std::uint32_t> leafValues =
      pool.leafValues.read<std::uint32_t>(pool.leafValues.size() / sizeof(std::uint32_t));
  // A static build's voxel map gives the occupied voxels, and only them, one slot each.
  const std::vector<glm::uvec2> voxelMap = readVoxelMap(pool);
  REQUIRE(voxelMap.size() == pool.capacity());
  CHECK_FALSE(pool.slotsPerBrick);
  CHECK(pool.voxelSlots == ref.occupiedCount(depth));
  CHECK(pool.leafValues.size() == std::uint64_t(pool.voxelSlots) * SVO_LEAF_VALUE_WORDS * 4);
  std::set<std::uint32_t> slotsSeen;
  static const std::uint32_t kNoValues[SVO_LEAF_VALUE_WORDS] = {};
  std::size_t leaves = 0, voxels = 0, mismatched = 0, duplicatesChecked = 0, duplicatesDiffer = 0;
  double albedoErr = 0.0, normalErr = 0.0, emissionErr = 0.0, borderErr = 0.0;
  std::map<std::uint32_t, std::uint32_t> leafBrick;  // packed position -> brick word
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (where[n].level != L || (nodes[n].child & SVO_NODE_LEAF) == 0) continue;
    leafBrick[shared::svoPackPosition(glm::uvec3(where[n].position))] = nodes[n].brick;
  }
  const std::set<std::uint32_t> refLeaves(ref.occupied(L).begin(), ref.occupied(L).end());
  for (const auto& [key, brick] : leafBrick) {
    ++leaves;
    if (refLeaves.count(key) == 0) {
      ++mismatched;
      continue;
    }
    const glm::uvec3 origin = shared::svoUnpackBrick(brick) * 3u;
    const glm::ivec3 p(shared::svoUnpackPosition(key));
    // Each voxel's leaf value: its own exact value, premultiplied by its opacity (the coverage),
    // rounded once.
    const std::uint32_t number = shared::svoBrickIndex(shared::svoUnpackBrick(brick), pool.grid);
    for (std::uint32_t slot = 0; slot < SVO_VOXELS_PER_LEAF; ++slot) {
      const glm::uvec3 q = glm::uvec3(2 * p) + glm::uvec3(slot & 1u, (slot >> 1u) & 1u, slot >> 2u);
      const ReferenceOctree::VoxelValue* voxel = ref.findVoxel(shared::svoPackPosition(q));
      const std::uint32_t index = shared::svoVoxelIndex(voxelMap[number], slot);
      if ((index != SVO_NO_VOXEL) != (voxel != nullptr)) ++mismatched;  // a slot iff occupied
      if (index != SVO_NO_VOXEL && (index >= pool.voxelSlots || !slotsSeen.insert(index).second)) {
        ++mismatched;  // out of range, or a slot given twice
        continue;
      }
      const std::uint32_t* w =
          index == SVO_NO_VOXEL ? kNoValues : &leafValues[std::size_t(index) * SVO_LEAF_VALUE_WORDS];
      const glm::vec4 albedo = glm::unpackUnorm4x8(w[0]);
      if (voxel == nullptr) {
        mismatched += albedo != glm::vec4(0.0f);  // an empty voxel's words are 0
        continue;
      }
      ++voxels;
      const glm::vec3 emission = shared::svoUnpackR11G11B10F(w[2]);
      const double a = double(voxel->opacity);
      albedoErr = std::max(albedoErr, std::abs(double(albedo.w) - a));
      for (int k = 0; k < 3; ++k) {
        albedoErr = std::max(albedoErr, std::abs(double(albedo[k]) - voxel->albedo[k] * a));
        const double e = double(voxel->emission[k]) * a;
        emissionErr = std::max(emissionErr, std::abs(double(emission[k]) - e) / std::max(1.0, e));
      }
      // The encoded normal, (n * 0.5 + 0.5) * opacity, against the reference's, as a distance
      // between unit vectors (times 2).
      const glm::vec3 n(glm::unpackUnorm4x8(w[1]));
      if (glm::length(voxel->normal) > 0.5f) {
        const glm::vec3 expected = (voxel->normal * 0.5f + 0.5f) * float(a);
        normalErr = std::max(normalErr, 2.0 * double(glm::length(n - expected)));
      }
    }
    // Every sample against the composition of its 2x2x2 voxels.
    for (int s = 0; s < 27; ++s) {
      const glm::ivec3 o(s % 3, (s / 3) % 3, s / 9);
      const Expected e = expectedSample(ref, p, o);
      const std::size_t t = tex.texel(origin + glm::uvec3(o)) * 4;
      for (int k = 0; k < 4; ++k) {
        borderErr = std::max(borderErr, std::abs(tex.albedo[t + k] / 255.0 - e.albedo[k]));
      }
    }
    // Duplicated samples on the +x, +y, +z faces equal the neighbour's -x, -y, -z faces.
    for (int axis = 0; axis < 3; ++axis) {
      glm::ivec3 q = p;
      q[axis] += 1;
      auto it = leafBrick.find(shared::svoPackPosition(glm::uvec3(q)));
      if (it == leafBrick.end()) continue;
      const glm::uvec3 other = shared::svoUnpackBrick(it->second) * 3u;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          glm::uvec3 a(0), bb(0);
          a[axis] = 2;
          a[(axis + 1) % 3] = std::uint32_t(i);
          a[(axis + 2) % 3] = std::uint32_t(j);
          bb = a;
          bb[axis] = 0;
          const std::size_t ta = tex.texel(origin + a) * 4, tb = tex.texel(other + bb) * 4;
          ++duplicatesChecked;
          for (int k = 0; k < 4; ++k) {
            duplicatesDiffer += tex.albedo[ta + k] != tex.albedo[tb + k] ||
                                tex.normal[ta + k] != tex.normal[tb + k] ||
                                tex.emission[ta + k] != tex.emission[tb + k];
          }
        }
      }
    }
  }
  // The moving average's error on the same leaves, in the fragments' list order.
  std::map<std::uint32_t, std::vector<glm::vec3>> byLeaf;
  for (const auto& f : b.fragments) {
    byLeaf[f.position].push_back(glm::vec3(glm::unpackUnorm4x8(f.albedo)));
  }
  double movingErr = 0.0;
  for (const auto& [key, values] : byLeaf) {
    const auto* leaf = ref.findVoxel(key);
    const glm::vec3 m = movingAverage(values);
    for (int k = 0; k < 3; ++k)
      movingErr = std::max(movingErr, double(std::abs(m[k] - leaf->albedo[k])));
  }
  std::printf(
      "[bricks %s %d^3] %u bricks in a %ux%ux%u grid (%.1f%% used), %zu leaves of %zu voxels; "
      "max error of the leaf values vs the exact mean: albedo %.5f (moving average %.5f), "
      "normal %.4f, emission %.5f (rel); leaf samples vs the CPU composition %.5f; duplicates "
      "%zu checked, %zu differ\n",
      name, 1 << depth, pool.used, pool.grid.x, pool.grid.y, pool.grid.z,
      100.0 * pool.utilization(), leaves, voxels, albedoErr, movingErr, normalErr, emissionErr,
      borderErr, duplicatesChecked, duplicatesDiffer);
  CHECK(leaves == ref.occupiedCount(L));
  CHECK(voxels == ref.occupiedCount(depth));
  CHECK(mismatched == 0);
  CHECK(albedoErr <= 0.5 / 255.0 + 1e-6);   // one RGBA8 rounding of the exact mean
  CHECK(normalErr <= 0.02);                 // RGBA8 encoding of a unit vector
  // 1/64 fixed point, then the R11F_G11F_B10F texel: at most 2^-6 of the value (blue's 5 bits).
  CHECK(emissionErr <= 1.0 / 64.0 + 1.0 / 64.0);
  // The staged leaf mean is rounded to RGBA8, then the average is rounded again.
  CHECK(borderErr <= 1.0 / 255.0 + 1e-5);
  CHECK(duplicatesChecked > 100);
  CHECK(duplicatesDiffer == 0);
}

}  // namespace

TEST_CASE("brick grids hold the bricks with little waste", "[cpu][bricks]") {
  for (std::uint32_t count : {1u, 7u, 8u, 952u, 1001u, 12345u, 287000u, 1000000u}) {
    const glm::uvec3 g = brickGridFor(count, 682);
    INFO(count);
    REQUIRE(g.x > 0);
    const std::uint64_t cap = std::uint64_t(g.x) * g.y * g.z;
    CHECK(cap >= count);
    CHECK(double(count) / double(cap) >= 0.95);
    CHECK(glm::all(glm::lessThanEqual(g, glm::uvec3(682))));
  }
  CHECK(brickGridFor(683u * 683u * 683u, 682) == glm::uvec3(0));
}

TEST_CASE("leaf bricks hold the exact mean and equal duplicated borders: Cornell box 64^3",
          "[gl][bricks]") {
  checkBricks(loadDefaultScene(), 6, "cornell-box (default)");
}

TEST_CASE("leaf bricks hold the exact mean and equal duplicated borders: bunny 128^3",
          "[gl][bricks]") {
  if (const auto bunny = test::sharedScene("bunny/stanford-bunny.obj")) checkBricks(*bunny, 7, "bunny");
}

TEST_CASE("a brick pool over its limit names the bytes and the deepest depth that fits",
          "[gl][bricks]") {
  test::Built b = test::buildOnGpu(loadDefaultScene(), 6);
  static OctreeNeighbours neighbours(test::shaderLibrary());
  static BrickAllocator bricks(test::shaderLibrary());
  Profiler profiler(false);
  neighbours.run(b.octree, profiler);
  const std::uint64_t limit = 1 << 19;
  std::uint64_t sum = 0;
  int deepest = 0;
  // A tree of leaf level l is depth l + 1 (a leaf holds 2x2x2 voxels).
  for (int l = 1; l <= b.octree.depth(); ++l) {
    sum += b.octree.occupied()[std::size_t(l)];
    if (sum * BrickAllocator::kBytesPerBrick <= limit) deepest = l + 1;
  }
  REQUIRE(deepest < 6);
  try {
    bricks.run(b.octree, profiler, limit);
    FAIL("no exception");
  } catch (const OctreeAllocationError& e) {
    CHECK_THAT(e.what(), Catch::Contains("bytes") && Catch::Contains("deepest depth that fits is " +
                                                                     std::to_string(deepest)));
  }
  CHECK(b.octree.bricks().capacity() == 0);  // nothing was allocated
}

TEST_CASE("a frame's octree holds opacity bricks and leaf values only; attribute bricks on demand",
          "[gl][bricks]") {
  const Scene scene = loadDefaultScene();
  const int depth = 5;
  const TriangleSoup soup = flatten(scene);
  Profiler profiler(false);
  SparseVoxels v = test::buildPipeline(scene, soup, makeGrid(scene, depth));
  const BrickPool& pool = v.octree.bricks();
  REQUIRE(pool.used > 0);
  // No albedo, normal or emission brick after a build: no frame reads them.
  CHECK_FALSE(pool.textures.hasAttributes());
  CHECK_FALSE(bool(pool.textures.albedo));
  CHECK_FALSE(bool(pool.textures.normal));
  CHECK_FALSE(bool(pool.textures.emission));
  std::map<std::string, std::uint64_t> before;
  for (const PoolFigure& f : poolFigures(v)) before[f.name] = f.allocatedBytes;
  CHECK(before.count("brick albedo") == 0);
  CHECK(before.at("leaf values") == std::uint64_t(v.octree.voxelCount()) * 12);
  CHECK(before.at("voxel map") == std::uint64_t(pool.capacity()) * 8);
  CHECK(before.at("brick opacity") == std::uint64_t(pool.capacity()) * 27 * 4);

  const auto readOpacity = [&] {
    std::vector<std::uint8_t> texels(std::size_t(pool.texelCount()) * 4);
    glGetTextureImage(pool.textures.opacity.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      GLsizei(texels.size()), texels.data());
    return texels;
  };
  const std::vector<std::uint8_t> opacity = readOpacity();
  // Made on demand from the leaf values: the opacity bricks stay bit for bit what they were,
  // and the attribute bricks are the CPU reference's (the [bricks] and [mipmap] checks).
  test::pipeline().attributes(v.octree, profiler);
  CHECK(pool.textures.hasAttributes());
  CHECK(readOpacity() == opacity);
  std::map<std::string, std::uint64_t> after;
  for (const PoolFigure& f : poolFigures(v)) after[f.name] = f.allocatedBytes;
  CHECK(after.count("brick albedo") == 1);
  // Every level's attribute bricks, made from the leaf values, against the CPU reference of
  // the same fragments, with the mipmap test's bounds (one RGBA8 unit where a sum lands on a
  // rounding tie).
  const test::Built fragments = test::buildOnGpu(scene, depth);
  const ReferenceBricks cpu(ReferenceOctree(fragments.fragments, depth));
  const test::BrickComparison c = test::compareBricks(v.octree, cpu);
  INFO("albedo " << c.maxErr[0] << " normal " << c.maxErr[1] << " emission " << c.maxErr[2]
                 << " opacity " << c.maxErr[3] << ", " << c.missing << " missing, " << c.differing
                 << " differing of " << c.compared * 16);
  CHECK(c.missing == 0);
  CHECK(c.compared == 27 * std::size_t(pool.used));
  CHECK(c.maxErr[0] <= 1.0 / 255.0 + 1e-6);
  CHECK(c.maxErr[1] <= 1.0 / 255.0 + 1e-6);
  CHECK(c.maxErr[2] <= 4e-3);
  CHECK(c.maxErr[3] <= 1.0 / 255.0 + 1e-6);
  CHECK(double(c.differing) <= 1e-3 * double(c.compared * 16));
}
