// The brick pool: 3D textures holding one 3x3x3 brick per non-empty node (see
// shaders/shared/brick.h), sized to the octree's count of non-empty nodes, and the pass that
// hands the bricks out (shaders/brick_allocate.comp).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "gl/Profiler.h"
#include "shared/brick.h"

namespace svo {

class Octree;

// One set of brick textures, all of the same size (3 texels per brick per axis). A frame
// reads only the opacity (the cone tracer, with the radiance pool's six directions); albedo,
// normal and emission bricks exist only where something asks for them
// (OctreePipeline::attributes: the VDB export, the demo's voxel view, the tests), made from
// the pool's leaf values. Unmade ones are 0 (`hasAttributes()` false).
struct BrickTextures {
  gl::Texture albedo;    // RGBA8: albedo * opacity, opacity (on demand)
  gl::Texture normal;    // RGBA8: (normal * 0.5 + 0.5) * opacity, opacity (on demand)
  gl::Texture emission;  // R11F_G11F_B10F: emitted radiance * opacity (on demand; the opacity is albedo's alpha)
  gl::Texture opacity;   // RGBA8: directional opacity along x, y, z; isotropic opacity
  // Radiance (six directions at interior levels) joins with light injection.

  [[nodiscard]] bool hasAttributes() const { return bool(albedo); }
  // Units firstUnit .. firstUnit + 3 (albedo, normal, emission, opacity); the attributes'
  // units only where they exist.
  void bindSamplers(GLuint firstUnit) const;
  void bindImages(GLuint firstUnit, GLenum access) const;
};

struct BrickPool {
  glm::uvec3 grid{0};      // bricks per axis
  std::uint32_t used = 0;  // bricks handed out
  // The subdivided nodes' bricks come first: bricks [0, interiorBricks) are theirs, the leaves'
  // follow, up to `mixedFrom`, from where a dynamic update hands out bricks of both kinds
  // (capacity() when none did). RadianceBuilder::prepare sizes the six direction textures for
  // the subdivided nodes' layers and the leaf colour texture for the leaves'.
  std::uint32_t interiorBricks = 0;
  std::uint32_t mixedFrom = 0xFFFFFFFFu;
  BrickTextures textures;  // the pool the cone tracer samples
  // Each leaf voxel's own values, SVO_LEAF_VALUE_WORDS uints per voxel slot (shared/brick.h):
  // what the radiance passes and the attribute bricks are made from. Made by the leaf write
  // (BrickWriter), with the voxel map.
  gl::Buffer leafValues;
  // Per brick, SVO_VOXEL_MAP_WORDS uints (base, mask): where its voxels' slots are
  // (shared/brick.h, svoVoxelIndex). A static build gives slots to the occupied voxels only;
  // one that dynamic updates change (`slotsPerBrick`) gives every brick 8.
  gl::Buffer voxelMap;
  std::uint32_t voxelSlots = 0;  // slots in the leaf values (and the radiance injection sums)
  bool slotsPerBrick = false;

  [[nodiscard]] std::uint32_t capacity() const { return grid.x * grid.y * grid.z; }
  [[nodiscard]] glm::uvec3 texels() const { return grid * 3u; }
  [[nodiscard]] std::uint64_t texelCount() const { return std::uint64_t(capacity()) * 27; }
  // Bytes of each texture: allocated (whole grid) and used (bricks handed out).
  [[nodiscard]] std::uint64_t albedoBytes() const { return texelCount() * 4; }
  [[nodiscard]] std::uint64_t normalBytes() const { return texelCount() * 4; }
  [[nodiscard]] std::uint64_t emissionBytes() const { return texelCount() * 4; }
  [[nodiscard]] std::uint64_t opacityBytes() const { return texelCount() * 4; }
  [[nodiscard]] std::uint64_t leafValueBytes() const {
    return std::uint64_t(voxelSlots) * SVO_LEAF_VALUE_WORDS * 4;
  }
  [[nodiscard]] std::uint64_t voxelMapBytes() const {
    return std::uint64_t(capacity()) * SVO_VOXEL_MAP_WORDS * 4;
  }
  [[nodiscard]] std::uint64_t usedTexels() const { return std::uint64_t(used) * 27; }
  [[nodiscard]] double utilization() const {
    return capacity() == 0 ? 0.0 : double(used) / double(capacity());
  }
};

// How the leaf write gives the voxels their slots (BrickPool::voxelMap): the occupied voxels
// only (a static octree), or 8 per brick (an octree that dynamic updates change: a voxel they
// fill later needs its slot).
enum class VoxelSlots { Occupied, PerBrick };

// A leaf values buffer of `slots` voxel slots (at least one), zero.
gl::Buffer makeLeafValues(std::uint64_t slots);
// The voxel map of a pool of `capacity` bricks with 8 slots per brick: brick b's are 8b..8b+7.
gl::Buffer makePerBrickVoxelMap(std::uint32_t capacity);
// The pool's voxel map, read back (one (base, mask) per brick).
std::vector<glm::uvec2> readVoxelMap(const BrickPool& pool);

// The smallest brick grid (each side at most `maxPerAxis`) that holds `count` bricks:
// fewest wasted bricks (a waste of up to count / 256 counting as none), then the most cubic.
// Returns (0,0,0) when none fits.
glm::uvec3 brickGridFor(std::uint32_t count, std::uint32_t maxPerAxis);

// The most bricks a pool texture holds per axis (GL_MAX_3D_TEXTURE_SIZE / 3, and the 10 bits
// of a brick word), and the largest shader storage buffer, as the current context says.
std::uint32_t maxBricksPerAxis();
std::uint64_t maxStorageBufferBytes();

// The brick layers (z) each part of the radiance pool (src/gi/RadiancePool.h) needs for a brick grid: the direction
// textures [0, directions), the colour texture [leafLayer0, grid.z). Before a dynamic update
// the subdivided nodes' bricks fill the first layers; from `mixedFrom` on, both kinds.
struct RadianceLayers {
  std::uint32_t directions = 0;
  std::uint32_t leafLayer0 = 0;
};
RadianceLayers radianceLayers(glm::uvec3 grid, std::uint32_t interiorBricks,
                              std::uint32_t mixedFrom);

// A 3D texture of the pool's kind: `format`, one level, linear filtering clamped to its edge,
// cleared to zero (the brick textures and the radiance pool's, src/gi/RadiancePool.h).
gl::Texture makePoolTexture(const char* label, GLenum format, glm::uvec3 size);

// Makes the pool's albedo, normal and emission textures (zero) where it has none.
void makeAttributeTextures(BrickPool& pool);
// Releases them (a change of the leaf values makes them stale).
void dropAttributeTextures(BrickPool& pool);

// Grows `pool` to hold at least `capacity` bricks while every brick
// keeps its coordinates and number: the grid gains z layers only, and the old texels are
// copied. Returns false when the pool already holds that many. Throws OctreeAllocationError
// naming the bytes when the grid would pass the 3D texture size.
bool growBrickPool(BrickPool& pool, std::uint64_t capacity);

class BrickAllocator {
 public:
  explicit BrickAllocator(const gl::ShaderLibrary& shaders);

  // Sizes the pool to the octree's non-empty nodes (occupied cells of every level), makes
  // the textures and fills every non-empty node's brick word. Throws OctreeAllocationError
  // naming the bytes when the pool does not fit the driver's 3D texture size.
  void run(Octree& octree, Profiler& profiler, std::uint64_t limitBytes = 0);

  // Bytes of one brick as a frame holds it: its opacity texture's 27 samples and its voxel
  // map entry (the leaf values are per occupied voxel, 12 bytes each; the attribute textures,
  // 27 * (4 + 4 + 4) more, only on demand).
  static constexpr std::uint64_t kBytesPerBrick = 27 * 4 + SVO_VOXEL_MAP_WORDS * 4;
  static constexpr std::uint64_t kAttributeBytesPerBrick = 27 * (4 + 4 + 4);

 private:
  gl::Program program_;
};

}  // namespace svo
