// OpenVDB's mesh-to-volume conversion as an independent check of the leaves.
#include "vdb/BoundCheck.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>

#include "shared/voxel_fragment.h"

namespace svo {

BoundCheck checkLeafBounds(const std::vector<glm::vec3>& worldTriangles, const Grid& grid,
                           const ReferenceOctree& octree, double tolerance) {
  if (octree.voxelDepth() != grid.depth) {
    throw std::invalid_argument("bound check: the octree's depth " +
                                std::to_string(octree.voxelDepth()) + " is not the grid's " +
                                std::to_string(grid.depth));
  }
  // The voxels (each leaf holds 2x2x2).
  return checkLeafBounds(worldTriangles, grid, octree.occupied(octree.voxelDepth()), tolerance);
}

BoundCheck checkLeafBounds(const std::vector<glm::vec3>& worldTriangles, const Grid& grid,
                           std::vector<std::uint32_t> leaves, double tolerance) {
  std::sort(leaves.begin(), leaves.end());
  leaves.erase(std::unique(leaves.begin(), leaves.end()), leaves.end());
  const int r = grid.resolution();
  for (std::uint32_t p : leaves) {
    const glm::uvec3 v = shared::svoUnpackPosition(p);
    if (v.x >= unsigned(r) || v.y >= unsigned(r) || v.z >= unsigned(r)) {
      throw std::invalid_argument("bound check: leaf (" + std::to_string(v.x) + "," +
                                  std::to_string(v.y) + "," + std::to_string(v.z) +
                                  ") outside the " + std::to_string(r) + "^3 grid");
    }
  }
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
  const double s = double(grid.voxelSize());
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(s);
  xform->postTranslate(openvdb::Vec3d(double(grid.origin.x) + 0.5 * s,
                                      double(grid.origin.y) + 0.5 * s,
                                      double(grid.origin.z) + 0.5 * s));
  std::vector<openvdb::Vec3s> points;
  points.reserve(worldTriangles.size());
  for (const glm::vec3& p : worldTriangles) points.emplace_back(p.x, p.y, p.z);
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(worldTriangles.size() / 3);
  for (std::size_t t = 0; t + 2 < worldTriangles.size(); t += 3) {
    triangles.emplace_back(openvdb::Index32(t), openvdb::Index32(t + 1), openvdb::Index32(t + 2));
  }
  constexpr float kBand = 2.0f;  // voxels: more than sqrt(3)/2
  const openvdb::FloatGrid::Ptr udf =
      openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(*xform, points, triangles, {},
                                                                      kBand);

  BoundCheck out;
  out.tolerance = tolerance;
  const double innerBound = 0.5 - tolerance;
  const double leafBound = std::sqrt(3.0) / 2.0 + tolerance;
  for (auto it = udf->cbeginValueOn(); it; ++it) {
    const openvdb::Coord c = it.getCoord();
    if (c.x() < 0 || c.y() < 0 || c.z() < 0 || c.x() >= r || c.y() >= r || c.z() >= r) continue;
    if (double(*it) / s > innerBound) continue;
    ++out.inner;
    const std::uint32_t p =
        shared::svoPackPosition(glm::uvec3(unsigned(c.x()), unsigned(c.y()), unsigned(c.z())));
    if (!std::binary_search(leaves.begin(), leaves.end(), p)) ++out.missingInner;
  }
  const auto acc = udf->getConstAccessor();
  for (std::uint32_t p : leaves) {
    const glm::uvec3 v = shared::svoUnpackPosition(p);
    const double d = double(acc.getValue(openvdb::Coord(int(v.x), int(v.y), int(v.z)))) / s;
    ++out.leaves;
    out.maxLeafDistance = std::max(out.maxLeafDistance, d);
    if (d > leafBound) ++out.farLeaves;
  }
  return out;
}

}  // namespace svo
