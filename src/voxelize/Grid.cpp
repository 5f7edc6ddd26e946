#include "voxelize/Grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "scene/SceneError.h"

namespace svo {

Grid fitGrid(const Bounds& bounds, int depth, float margin) {
  if (depth < kMinDepth || depth > kMaxDepth) {
    throw SceneError("voxel depth " + std::to_string(depth) + " is out of range, expected " +
                     std::to_string(kMinDepth) + " to " + std::to_string(kMaxDepth));
  }
  if (bounds.empty()) throw SceneError("the grid bounds are empty");
  const glm::vec3 size = bounds.size();
  float side = std::max({size.x, size.y, size.z});
  const auto finite = [](const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  if (!finite(bounds.min) || !finite(bounds.max) || !std::isfinite(side) ||
      !std::isfinite(side * (1.0f + 2.0f * margin))) {
    // E.g. bounds of -3.4e38 to 3.4e38: each corner is a float, the size is not.
    throw SceneError("the grid bounds (" + std::to_string(bounds.min.x) + ", " +
                     std::to_string(bounds.min.y) + ", " + std::to_string(bounds.min.z) +
                     ") to (" + std::to_string(bounds.max.x) + ", " +
                     std::to_string(bounds.max.y) + ", " + std::to_string(bounds.max.z) +
                     ") have no finite size, expected a finite box");
  }
  if (!(side > 0.0f)) {
    // A flat or point-like scene still gets a usable cube.
    side = std::max(1e-3f, std::abs(bounds.center().x) * 1e-3f);
  }
  const float extent = side * (1.0f + 2.0f * margin);
  Grid g;
  g.depth = depth;
  g.extent = extent;
  g.origin = bounds.center() - glm::vec3(0.5f * extent);
  return g;
}

Grid makeGrid(const Scene& scene, int depth) {
  if (scene.voxels.bounds) return fitGrid(*scene.voxels.bounds, depth, 0.0f);
  const Bounds b = scene.worldBounds();
  if (b.empty()) throw SceneError(scene.source + ": the scene has no geometry to fit a grid to");
  return fitGrid(b, depth, kGridMargin);
}

std::vector<glm::vec3> toGridSpace(const std::vector<glm::vec3>& world, const Grid& grid) {
  std::vector<glm::vec3> out(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) out[i] = grid.toGrid(world[i]);
  return out;
}

}  // namespace svo
