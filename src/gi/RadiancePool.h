// The radiance pool (shaders/shared/radiance.h): six direction textures beside the brick
// pool, filled from the leaves' emission and the injected light, border-transferred and
// mipmapped with front-to-back pre-integration per direction. RadianceBuilder runs those
// passes over the whole octree, each time the light or the geometry changes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "report/MemoryReport.h"
#include "gl/Profiler.h"

namespace svo {

// The subdivided nodes' bricks hold six directions; a leaf's brick one colour per sample, its
// radiance per opacity, which a reader multiplies by the leaf's directional opacity along the
// axis of the direction (the leaf's six directions are that product: docs/cone-tracing.md,
// "One colour per leaf sample"). The brick pool gives the subdivided nodes the first bricks
// (BrickPool::interiorBricks), so the direction textures cover the brick grid's z layers
// [0, directionLayers) and the colour texture the layers [leafLayer0, grid.z), each at the
// pool's own texel coordinates less its first layer.
struct RadiancePool {
  std::array<gl::Texture, 6> directions;  // R11F_G11F_B10F, X+, X-, Y+, Y-, Z+, Z-
  gl::Texture leafColour;                 // R11F_G11F_B10F: the leaves' radiance per opacity
  gl::Buffer injection;                   // SVO_INJECTION_WORDS ints per voxel slot (BrickPool::voxelMap)
  std::uint32_t injectionSlots = 0;       // the voxel slots the injection sums were made for
  glm::uvec3 grid{0};                     // bricks per axis (the brick pool's)
  std::uint32_t directionLayers = 0;      // brick layers (z) the direction textures hold
  std::uint32_t leafLayer0 = 0;           // the first brick layer the colour texture holds

  [[nodiscard]] glm::uvec3 texels() const { return grid * 3u; }
  [[nodiscard]] glm::uvec3 directionTexels() const {
    return glm::uvec3(grid.x, grid.y, directionLayers) * 3u;
  }
  [[nodiscard]] glm::uvec3 leafTexels() const {
    return glm::uvec3(grid.x, grid.y, grid.z - leafLayer0) * 3u;
  }
  [[nodiscard]] std::uint64_t textureBytes() const {
    const glm::uvec3 d = directionTexels(), l = leafTexels();
    return 6ull * 4 * std::uint64_t(d.x) * d.y * d.z + 4ull * std::uint64_t(l.x) * l.y * l.z;
  }
  [[nodiscard]] std::uint64_t injectionBytes() const { return injection.size(); }
  void bindSamplers(GLuint firstUnit) const;
  void bindImages(GLuint firstUnit, GLenum access) const;
};

// The pool's figures for the memory report, named as planOctree (src/octree/OctreePlan.h)
// names them: the textures as the driver reports them, the injection buffer's size; used:
// the bricks' share (the subdivided nodes' in the directions, the leaves' in the colour).
std::vector<PoolFigure> radiancePoolFigures(const RadiancePool& pool, const BrickPool& bricks);

class RadianceBuilder {
 public:
  explicit RadianceBuilder(const gl::ShaderLibrary& shaders);

  // Sizes `pool` to the octree's brick pool, allocating only when the brick grid changed.
  // Clears the injection sums.
  static void prepare(const Octree& octree, RadiancePool& pool);

  // Leaf radiance (emission plus the injected irradiance reflected by the albedo) with the
  // leaves' border transfer in one pass, then bottom-up the directional mipmap of every
  // interior level (over each node's whole lattice: no transfer follows). Needs the octree's
  // neighbour pool and node positions.
  void run(const Octree& octree, RadiancePool& pool, Profiler& profiler);

 private:
  gl::Program leaves_;
  gl::Program mipmap_;
  gl::Program mipmapAboveLeaves_;  // the level above the leaves (SVO_CHILDREN_ARE_LEAVES)
};

}  // namespace svo
