// The voxel grid: a cube in world space split into R = 2^D voxels per axis.
// Convention shared by every pass: voxel (i, j, k) is the closed box
// [origin + (i, j, k) * voxelSize, origin + (i + 1, j + 1, k + 1) * voxelSize], and grid space
// is world space mapped so that this box is [i, i + 1] x [j, j + 1] x [k, k + 1].
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/Scene.h"

namespace svo {

inline constexpr int kMinDepth = 4;   // 16^3
inline constexpr int kMaxDepth = 10;  // 1024^3 (10 bits per axis in a packed position)

struct Grid {
  glm::vec3 origin{0.0f};  // world-space minimum corner
  float extent = 1.0f;     // world-space edge length of the cube
  int depth = 6;

  [[nodiscard]] int resolution() const { return 1 << depth; }
  [[nodiscard]] float voxelSize() const { return extent / float(resolution()); }
  // World to grid space; the GPU pass computes exactly (p - origin) * scale() as well.
  [[nodiscard]] float scale() const { return float(resolution()) / extent; }
  [[nodiscard]] glm::vec3 toGrid(const glm::vec3& world) const {
    return (world - origin) * scale();
  }
  [[nodiscard]] glm::vec3 toWorld(const glm::vec3& grid) const { return origin + grid / scale(); }
};

// Relative margin added on every side when the grid is fitted to a bounding box.
inline constexpr float kGridMargin = 0.01f;

// The grid for `scene` at `depth`: the scene's voxel bounds if it names them, else its
// world bounding box; in both cases made cubic around its centre. Throws SceneError for a
// depth outside [kMinDepth, kMaxDepth] or for a scene with no geometry and no bounds.
Grid makeGrid(const Scene& scene, int depth);
// The cube around `bounds` (its largest side plus `margin` of it on every side).
Grid fitGrid(const Bounds& bounds, int depth, float margin);

// Grid::toGrid of every point: world-space triangles to the grid space the voxelizers use.
std::vector<glm::vec3> toGridSpace(const std::vector<glm::vec3>& world, const Grid& grid);

}  // namespace svo
