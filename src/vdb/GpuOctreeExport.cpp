#include "vdb/GpuOctreeExport.h"

#include <string>

#include "octree/BrickReadback.h"
#include "octree/NodePool.h"
#include "shared/brick.h"

namespace svo {

namespace {

std::vector<IndexedNode> occupiedNodes(const Octree& octree) {
  std::string error;
  PoolCheck check;
  std::vector<IndexedNode> nodes =
      enumerateNodePoolIndexed(octree.downloadNodes(), octree.depth(), &error, &check);
  if (!error.empty()) {
    throw VdbError("the GPU node pool is corrupt (" + std::to_string(check.problems) +
                   " problems), first: " + error);
  }
  std::erase_if(nodes, [](const IndexedNode& n) {
    return (n.node.flags & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) == 0u;
  });
  return nodes;
}

}  // namespace

OctreeLevels gpuOctreeLevels(const Octree& octree, bool attributes,
                             const RadiancePool* radiance) {
  const int depth = octree.depth();
  OctreeLevels out;
  out.depth = depth;
  out.attributes = attributes;
  out.source = "gpu";
  out.levels.resize(std::size_t(depth) + 1);
  const std::vector<IndexedNode> nodes = occupiedNodes(octree);  // sorted by level, position
  for (const IndexedNode& n : nodes) out.levels[n.node.level].occupied.push_back(n.node.position);
  if (!attributes) return out;

  const BrickPool& pool = octree.bricks();
  if (pool.used == 0 && !nodes.empty()) {
    throw VdbError("the GPU octree has no bricks to export (build its values first)");
  }
  if (!pool.textures.hasAttributes() && !nodes.empty()) {
    throw VdbError(
        "the GPU octree's albedo, normal and emission bricks were not made "
        "(OctreePipeline::attributes makes them for an export)");
  }
  for (const IndexedNode& n : nodes) {
    const glm::uvec3 b = shared::svoUnpackBrick(n.brick);
    if (b.x >= pool.grid.x || b.y >= pool.grid.y || b.z >= pool.grid.z) {
      throw VdbError("node " + std::to_string(n.index) + " at level " +
                     std::to_string(n.node.level) + ": brick (" + std::to_string(b.x) + "," +
                     std::to_string(b.y) + "," + std::to_string(b.z) +
                     ") outside the brick pool of " + std::to_string(pool.grid.x) + "x" +
                     std::to_string(pool.grid.y) + "x" + std::to_string(pool.grid.z));
    }
  }
  for (int l = 1; l <= depth; ++l) {
    OctreeLevels::Level& level = out.levels[std::size_t(l)];
    level.centres.resize(level.occupied.size());
  }
  // One texture at a time, so that only one float copy of the pool is held.
  const auto fill = [&](const gl::Texture& texture, glm::vec4 BrickCentre::*field) {
    const BrickTextureImage image(texture, pool.texels());
    std::vector<std::size_t> next(std::size_t(depth) + 1, 0);
    for (const IndexedNode& n : nodes) {
      BrickCentre& c = out.levels[n.node.level].centres[next[n.node.level]++];
      c.*field = image.brickSample(n.brick, kBrickCentreSample);
    }
  };
  fill(pool.textures.albedo, &BrickCentre::albedo);
  fill(pool.textures.normal, &BrickCentre::normal);
  fill(pool.textures.emission, &BrickCentre::emission);
  if (radiance != nullptr && radiance->directions[0]) {
    if (radiance->grid != pool.grid) {
      throw VdbError("the radiance pool does not match the brick pool (prepare it again)");
    }
    for (const gl::Texture& direction : radiance->directions) {
      const BrickTextureImage image(direction, pool.texels());
      std::vector<std::size_t> next(std::size_t(depth) + 1, 0);
      for (const IndexedNode& n : nodes) {
        BrickCentre& c = out.levels[n.node.level].centres[next[n.node.level]++];
        c.radiance += glm::vec3(image.brickSample(n.brick, kBrickCentreSample)) / 6.0f;
      }
    }
    out.radiance = true;
  }
  return out;
}

std::vector<std::uint32_t> gpuLeafPositions(const Octree& octree) {
  std::vector<std::uint32_t> leaves;
  for (const IndexedNode& n : occupiedNodes(octree)) {
    if (n.node.level == octree.depth() && (n.node.flags & SVO_NODE_LEAF) != 0u) {
      leaves.push_back(n.node.position);
    }
  }
  return leaves;
}

}  // namespace svo
