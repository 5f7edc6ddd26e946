#include "octree/BrickPool.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "octree/Octree.h"
#include "octree/OctreeBuilder.h"
#include "shared/bindings.h"
#include "shared/brick.h"

namespace svo {

glm::uvec3 brickGridFor(std::uint32_t count, std::uint32_t maxPerAxis) {
  if (count == 0) return glm::uvec3(1);
  glm::uvec3 best(0);
  std::uint64_t bestWaste = ~std::uint64_t(0);
  std::uint32_t bestSide = ~0u;
  const auto side = std::uint32_t(std::ceil(std::cbrt(double(count))));
  // Waste up to 1/256 of the count (0.4%) counts as none, so that a near-cubic grid wins over
  // an exact sliver (3,470 bricks fit 347 x 5 x 2 exactly: a pool 1,041 texels wide and 15
  // high, which the demo's slice view cannot show).
  const std::uint64_t tolerated = count / 256;
  for (std::uint32_t z = 1; z <= maxPerAxis; ++z) {
    for (std::uint32_t y = z; y <= maxPerAxis; ++y) {
      const std::uint64_t plane = std::uint64_t(y) * z;
      const std::uint64_t x = (count + plane - 1) / plane;
      if (x > maxPerAxis) continue;
      if (x < y) break;  // x >= y >= z: each shape once; larger y only shrinks x further
      const std::uint64_t exactWaste = x * plane - count;
      const std::uint64_t waste = exactWaste <= tolerated ? 0 : exactWaste;
      const std::uint32_t longest = std::uint32_t(x);
      if (waste < bestWaste || (waste == bestWaste && longest < bestSide)) {
        best = glm::uvec3(std::uint32_t(x), y, z);
        bestWaste = waste;
        bestSide = longest;
      }
      if (waste == 0 && longest <= side) return best;
    }
  }
  return best;
}

RadianceLayers radianceLayers(glm::uvec3 grid, std::uint32_t interiorBricks,
                              std::uint32_t mixedFrom) {
  const std::uint64_t layer = std::uint64_t(grid.x) * grid.y;
  RadianceLayers r;
  if (layer == 0) return r;
  const std::uint64_t capacity = layer * grid.z;
  // The layers that hold a subdivided node's brick, and those that hold a leaf's.
  const std::uint64_t interiorEnd = std::min<std::uint64_t>(
      mixedFrom < capacity ? capacity : interiorBricks, capacity);
  r.directions = std::uint32_t(std::max<std::uint64_t>(1, (interiorEnd + layer - 1) / layer));
  r.leafLayer0 = std::uint32_t(std::min<std::uint64_t>(
      std::min<std::uint64_t>(interiorBricks, mixedFrom) / layer, grid.z - 1));
  return r;
}

gl::Texture makePoolTexture(const char* label, GLenum format, glm::uvec3 size) {
  gl::Texture t(label, GL_TEXTURE_3D);
  glTextureStorage3D(t.id(), 1, format, GLsizei(size.x), GLsizei(size.y), GLsizei(size.z));
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    glTextureParameteri(t.id(), wrap, GL_CLAMP_TO_EDGE);
  }
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(t.id(), 0, GL_RGBA, GL_FLOAT, zero);
  return t;
}

BrickAllocator::BrickAllocator(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("brick.allocate", {"brick_allocate.comp"})) {}

namespace {

void makeAttributes(BrickTextures& t, const std::string& prefix, glm::uvec3 size) {
  t.albedo = makePoolTexture((prefix + ".albedo").c_str(), GL_RGBA8, size);
  t.normal = makePoolTexture((prefix + ".normal").c_str(), GL_RGBA8, size);
  t.emission = makePoolTexture((prefix + ".emission").c_str(), GL_R11F_G11F_B10F, size);
}

BrickTextures makeTextures(const std::string& prefix, glm::uvec3 size) {
  BrickTextures t;
  t.opacity = makePoolTexture((prefix + ".opacity").c_str(), GL_RGBA8, size);
  return t;
}

}  // namespace

gl::Buffer makeLeafValues(std::uint64_t slots) {
  gl::Buffer b("bricks.leaf_values",
               std::size_t(std::max<std::uint64_t>(slots, 1)) * SVO_LEAF_VALUE_WORDS * 4);
  b.clearToZero();
  return b;
}

gl::Buffer makePerBrickVoxelMap(std::uint32_t capacity) {
  std::vector<glm::uvec2> map(std::max<std::uint32_t>(capacity, 1));
  for (std::uint32_t b = 0; b < capacity; ++b) map[b] = glm::uvec2(b * SVO_VOXELS_PER_LEAF, 0xFFu);
  return gl::Buffer("bricks.voxel_map", map.size() * sizeof(glm::uvec2), map.data());
}

std::vector<glm::uvec2> readVoxelMap(const BrickPool& pool) {
  if (!pool.voxelMap || pool.capacity() == 0) return {};
  const std::vector<std::uint32_t> words =
      pool.voxelMap.read<std::uint32_t>(std::size_t(pool.capacity()) * SVO_VOXEL_MAP_WORDS);
  std::vector<glm::uvec2> map(pool.capacity());
  for (std::size_t b = 0; b < map.size(); ++b) map[b] = glm::uvec2(words[2 * b], words[2 * b + 1]);
  return map;
}

void makeAttributeTextures(BrickPool& pool) {
  if (pool.textures.hasAttributes()) return;
  makeAttributes(pool.textures, "bricks", pool.texels());
  if (glGetError() == GL_OUT_OF_MEMORY) {
    dropAttributeTextures(pool);
    throw OctreeAllocationError("octree: out of GPU memory making the attribute bricks (" +
                                std::to_string(pool.capacity() *
                                               BrickAllocator::kAttributeBytesPerBrick) +
                                " bytes)");
  }
}

void dropAttributeTextures(BrickPool& pool) {
  pool.textures.albedo = {};
  pool.textures.normal = {};
  pool.textures.emission = {};
}

void BrickTextures::bindSamplers(GLuint firstUnit) const {
  if (hasAttributes()) {
    glBindTextureUnit(firstUnit + 0, albedo.id());
    glBindTextureUnit(firstUnit + 1, normal.id());
    glBindTextureUnit(firstUnit + 2, emission.id());
  }
  glBindTextureUnit(firstUnit + 3, opacity.id());
}

void BrickTextures::bindImages(GLuint firstUnit, GLenum access) const {
  if (hasAttributes()) {
    glBindImageTexture(firstUnit + 0, albedo.id(), 0, GL_TRUE, 0, access, GL_RGBA8);
    glBindImageTexture(firstUnit + 1, normal.id(), 0, GL_TRUE, 0, access, GL_RGBA8);
    glBindImageTexture(firstUnit + 2, emission.id(), 0, GL_TRUE, 0, access, GL_R11F_G11F_B10F);
  }
  glBindImageTexture(firstUnit + 3, opacity.id(), 0, GL_TRUE, 0, access, GL_RGBA8);
}

std::uint32_t maxBricksPerAxis() {
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  return std::min<std::uint32_t>(1023, std::uint32_t(max3d) / 3);
}

std::uint64_t maxStorageBufferBytes() {
  GLint64 maxSsbo = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxSsbo);
  return std::uint64_t(maxSsbo);
}

namespace {

void copyTextures(const BrickTextures& from, const BrickTextures& to, glm::uvec3 texels) {
  const auto copy = [&](const gl::Texture& a, const gl::Texture& b) {
    glCopyImageSubData(a.id(), GL_TEXTURE_3D, 0, 0, 0, 0, b.id(), GL_TEXTURE_3D, 0, 0, 0, 0,
                       GLsizei(texels.x), GLsizei(texels.y), GLsizei(texels.z));
  };
  if (from.hasAttributes() && to.hasAttributes()) {
    copy(from.albedo, to.albedo);
    copy(from.normal, to.normal);
    copy(from.emission, to.emission);
  }
  copy(from.opacity, to.opacity);
}

}  // namespace

bool growBrickPool(BrickPool& pool, std::uint64_t capacity) {
  if (capacity <= pool.capacity()) return false;
  if (!pool.slotsPerBrick) {
    throw std::logic_error(
        "growBrickPool: the pool keeps slots for its occupied voxels only; an octree that "
        "dynamic updates change needs VoxelSlots::PerBrick");
  }
  const std::uint64_t plane = std::uint64_t(pool.grid.x) * pool.grid.y;
  const std::uint64_t z = (capacity + plane - 1) / plane;
  const std::uint32_t maxPerAxis = maxBricksPerAxis();
  if (z > maxPerAxis) {
    throw OctreeAllocationError("octree: the dynamic update needs a brick pool of " +
                                std::to_string(capacity) + " bricks (" +
                                std::to_string(capacity * BrickAllocator::kBytesPerBrick) +
                                " bytes) but a " + std::to_string(pool.grid.x) + "x" +
                                std::to_string(pool.grid.y) + " brick grid holds at most " +
                                std::to_string(plane * maxPerAxis) + "; use a smaller depth");
  }
  const glm::uvec3 oldTexels = pool.texels();
  const glm::uvec3 grid(pool.grid.x, pool.grid.y, std::uint32_t(z));
  BrickTextures textures = makeTextures("bricks", grid * 3u);
  // Attribute bricks are not grown: they would be stale after the update that grows the pool.
  const std::uint32_t newCapacity = grid.x * grid.y * grid.z;
  gl::Buffer leafValues = makeLeafValues(std::uint64_t(newCapacity) * SVO_VOXELS_PER_LEAF);
  gl::Buffer voxelMap = makePerBrickVoxelMap(newCapacity);
  if (glGetError() == GL_OUT_OF_MEMORY) {
    throw OctreeAllocationError("octree: out of GPU memory growing the brick pool to " +
                                std::to_string(capacity * BrickAllocator::kBytesPerBrick) +
                                " bytes");
  }
  copyTextures(pool.textures, textures, oldTexels);
  glCopyNamedBufferSubData(pool.leafValues.id(), leafValues.id(), 0, 0,
                           GLsizeiptr(pool.leafValueBytes()));
  pool.textures = std::move(textures);
  pool.leafValues = std::move(leafValues);
  pool.voxelMap = std::move(voxelMap);
  pool.voxelSlots = newCapacity * SVO_VOXELS_PER_LEAF;
  pool.grid = grid;
  return true;
}

void BrickAllocator::run(Octree& octree, Profiler& profiler, std::uint64_t limitBytes) {
  std::uint64_t count = 0;
  for (std::size_t l = 1; l < octree.occupied().size(); ++l) count += octree.occupied()[l];
  const bool exact = octree.brickBound() <= count;  // a dynamic update gives a bound instead
  count = std::max(count, octree.brickBound());
  if (limitBytes > 0 && count * kBytesPerBrick > limitBytes) {
    // Shallower trees keep the same levels above, so their brick counts are partial sums.
    std::uint64_t partial = 0;
    int deepest = 0;
    for (std::size_t l = 1; l < octree.occupied().size(); ++l) {
      partial += octree.occupied()[l];
      if (partial * kBytesPerBrick > limitBytes) break;
      deepest = int(l) + int(SVO_LEAF_VOXEL_SHIFT);  // the depth whose leaves are level l
    }
    throw OctreeAllocationError(
        "octree: the brick pool needs " + std::to_string(count * kBytesPerBrick) + " bytes (" +
        std::to_string(count) +
        " bricks) "
        "but the limit is " +
        std::to_string(limitBytes) + " bytes; the deepest depth that fits is " +
        std::to_string(deepest));
  }
  const std::uint32_t maxPerAxis = maxBricksPerAxis();
  const glm::uvec3 grid =
      count > 0xFFFFFFFFull ? glm::uvec3(0) : brickGridFor(std::uint32_t(count), maxPerAxis);
  if (grid.x == 0) {
    throw OctreeAllocationError("octree: the brick pool needs " + std::to_string(count) +
                                " bricks (" + std::to_string(count * kBytesPerBrick) +
                                " bytes) but a 3D texture holds "
                                "at most " +
                                std::to_string(maxPerAxis) + "^3 bricks; use a smaller depth");
  }
  // The old pool (a rebuild's) goes before the new one is made.
  if (octree.bricks().textures.opacity) {
    octree.edit("the brick pool's release", [](Octree::Contents& c) { c.bricks = BrickPool{}; });
  }
  BrickPool pool;
  pool.grid = grid;
  pool.textures = makeTextures("bricks", pool.texels());
  // The leaf values and the voxel map come with the leaf write (BrickWriter), which knows the
  // occupied voxels.
  if (glGetError() == GL_OUT_OF_MEMORY) {
    throw OctreeAllocationError("octree: out of GPU memory allocating the brick pool of " +
                                std::to_string(pool.opacityBytes()) + " bytes");
  }
  const std::uint32_t zero[2] = {0, 0};
  gl::Buffer counter("bricks.counter", sizeof zero, zero);
  std::uint32_t interior[2] = {0, 0};
  {
    auto scope = profiler.scope("brick.allocate");
    program_.use();
    // Only the tiles in use: above them lie stale tiles of an earlier dynamic update.
    const std::uint64_t nodesInUse = std::uint64_t(octree.tilesUsed()) * 8;
    glUniform1ui(program_.uniform("nodeCount"), GLuint(nodesInUse));
    glUniform1ui(program_.uniform("firstNode"), 0u);
    glUniform1ui(program_.uniform("useTouched"), 0u);
    glUniform3ui(program_.uniform("brickGrid"), grid.x, grid.y, grid.z);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_BRICK_COUNTER, counter.id());
    // The subdivided nodes first, then the leaves: their bricks follow in the pool.
    glUniform1ui(program_.uniform("kinds"), SVO_NODE_SUBDIVIDE);
    gl::dispatchThreads(nodesInUse);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    counter.download(interior, sizeof interior);
    glUniform1ui(program_.uniform("kinds"), SVO_NODE_LEAF);
    gl::dispatchThreads(nodesInUse);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  }
  gl::checkErrors("brick.allocate");
  std::uint32_t result[2] = {0, 0};
  counter.download(result, sizeof result);
  if (result[1] != 0 || (exact && result[0] != count) || result[0] > count) {
    throw OctreeAllocationError("octree: " + std::to_string(result[0]) +
                                " nodes asked for bricks but the counts promised " +
                                std::to_string(count));
  }
  pool.used = result[0];
  pool.interiorBricks = interior[0];
  octree.edit("the brick allocation", [&](Octree::Contents& c) { c.bricks = std::move(pool); });
}

}  // namespace svo
