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

struct RadiancePool {
  std::array<gl::Texture, 6> directions;  // R11F_G11F_B10F, X+, X-, Y+, Y-, Z+, Z-
  gl::Buffer injection;                   // SVO_INJECTION_WORDS ints per voxel (8 per brick)
  glm::uvec3 grid{0};                     // bricks per axis (the brick pool's)

  [[nodiscard]] glm::uvec3 texels() const { return grid * 3u; }
  [[nodiscard]] std::uint64_t textureBytes() const {
    return 6ull * 4 * std::uint64_t(texels().x) * texels().y * texels().z;
  }
  [[nodiscard]] std::uint64_t injectionBytes() const { return injection.size(); }
  void bindSamplers(GLuint firstUnit) const;
  void bindImages(GLuint firstUnit, GLenum access) const;
};

// The pool's figures for the memory report, named as planOctree (src/octree/OctreePlan.h)
// names them: the textures as the driver reports them, the injection buffer's size; used:
// the `bricksUsed` bricks' share.
std::vector<PoolFigure> radiancePoolFigures(const RadiancePool& pool, std::uint64_t bricksUsed);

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
};

}  // namespace svo
