#include "vdb/GpuOctreeExport.h"

#include <algorithm>
#include <string>

#include "octree/BrickReadback.h"
#include "octree/NodePool.h"
#include "shared/brick.h"
#include "shared/radiance.h"

#include <glm/gtc/packing.hpp>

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

// The voxels (level D): the 8 voxels of each leaf that have opacity, from the leaf values
// (shared/brick.h), in position order; with `values`, their own values as the centres (the
// values a leaf brick is composed of), and with `radiance` their own radiance (emission plus
// the injected and bounced irradiance reflected, as radiance_leaves.comp computes it).
OctreeLevels::Level voxelLevel(const Octree& octree, const std::vector<IndexedNode>& nodes,
                               bool values, const RadiancePool* radiance) {
  const BrickPool& pool = octree.bricks();
  const int L = octree.depth();
  struct Voxel {
    std::uint32_t position;
    BrickCentre centre;
  };
  std::vector<Voxel> voxels;
  bool anyLeaf = false;
  for (const IndexedNode& n : nodes) anyLeaf = anyLeaf || n.node.level == L;
  if (!anyLeaf) return {};
  if (pool.used == 0 || !pool.leafValues) {
    throw VdbError(
        "the GPU octree has no leaf values, which its voxels (the finest level) come from "
        "(build its values first)");
  }
  const std::vector<glm::uvec2> voxelMap = readVoxelMap(pool);
  const std::size_t words = std::size_t(pool.voxelSlots) * SVO_LEAF_VALUE_WORDS;
  const std::vector<std::uint32_t> leafValues = pool.leafValues.read<std::uint32_t>(words);
  std::vector<float> injection;
  if (radiance != nullptr && radiance->injection && radiance->injectionSlots == pool.voxelSlots) {
    injection = radiance->injection.read<float>(std::size_t(pool.voxelSlots) * SVO_INJECTION_WORDS);
  }
  for (const IndexedNode& n : nodes) {
    if (n.node.level != L || (n.node.flags & SVO_NODE_LEAF) == 0u) continue;
    const glm::uvec3 first = shared::svoUnpackPosition(n.node.position) * 2u;
    const std::uint32_t brick = shared::svoBrickIndex(shared::svoUnpackBrick(n.brick), pool.grid);
    for (std::uint32_t slot = 0; slot < SVO_VOXELS_PER_LEAF; ++slot) {
      const std::uint32_t index = shared::svoVoxelIndex(voxelMap.at(brick), slot);
      if (index == SVO_NO_VOXEL) continue;  // no fragment in this voxel
      const std::size_t voxel = index;
      const std::uint32_t* w = &leafValues[voxel * SVO_LEAF_VALUE_WORDS];
      const glm::vec4 albedo = glm::unpackUnorm4x8(w[0]);
      if (albedo.w <= 0.0f) continue;  // no fragment in this voxel
      Voxel v;
      v.position = shared::svoPackPosition(first + glm::uvec3(slot & 1u, (slot >> 1u) & 1u, (slot >> 2u) & 1u));
      if (values) {
        v.centre.albedo = albedo;
        v.centre.normal = glm::unpackUnorm4x8(w[1]);
        // As the emission texture reads back: rgb, alpha 1.
        v.centre.emission = glm::vec4(shared::svoUnpackR11G11B10F(w[2]), 1.0f);
        if (!injection.empty()) {
          const float* e = &injection[voxel * SVO_INJECTION_WORDS];
          const glm::vec3 irradiance = glm::vec3(e[0], e[1], e[2]) + glm::vec3(e[3], e[4], e[5]);
          v.centre.radiance = glm::vec3(v.centre.emission) +
                              glm::vec3(albedo) / 3.14159265358979f * irradiance;
        }
      }
      voxels.push_back(v);
    }
  }
  std::sort(voxels.begin(), voxels.end(),
            [](const Voxel& a, const Voxel& b) { return a.position < b.position; });
  OctreeLevels::Level level;
  for (const Voxel& v : voxels) {
    level.occupied.push_back(v.position);
    if (values) level.centres.push_back(v.centre);
  }
  return level;
}

}  // namespace

OctreeLevels gpuOctreeLevels(const Octree& octree, bool attributes,
                             const RadiancePool* radiance) {
  // Levels 1..L hold the nodes and their bricks' centres; level D = L + 1 the voxels.
  const int depth = octree.depth();
  const int voxelDepth = octree.voxelDepth();
  OctreeLevels out;
  out.depth = voxelDepth;
  out.attributes = attributes;
  out.source = "gpu";
  out.levels.resize(std::size_t(voxelDepth) + 1);
  const std::vector<IndexedNode> nodes = occupiedNodes(octree);  // sorted by level, position
  for (const IndexedNode& n : nodes) out.levels[n.node.level].occupied.push_back(n.node.position);
  if (!attributes) {
    out.levels[std::size_t(voxelDepth)] = voxelLevel(octree, nodes, false, nullptr);
    return out;
  }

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
    // The subdivided nodes' six directions, in the first layers of the pool.
    for (const gl::Texture& direction : radiance->directions) {
      const BrickTextureImage image(direction, radiance->directionTexels());
      std::vector<std::size_t> next(std::size_t(depth) + 1, 0);
      for (const IndexedNode& n : nodes) {
        BrickCentre& c = out.levels[n.node.level].centres[next[n.node.level]++];
        if (n.node.level == depth) continue;
        c.radiance += glm::vec3(image.brickSample(n.brick, kBrickCentreSample)) / 6.0f;
      }
    }
    // The leaves' colour times their opacity, averaged over the six directions (two per axis):
    // the texture holds the colour times the isotropic opacity (docs/cone-tracing.md).
    {
      const BrickTextureImage colour(radiance->leafColour, radiance->leafTexels());
      const BrickTextureImage opacity(pool.textures.opacity, pool.texels());
      const glm::uvec3 first(0, 0, radiance->leafLayer0 * 3);
      std::vector<std::size_t> next(std::size_t(depth) + 1, 0);
      for (const IndexedNode& n : nodes) {
        BrickCentre& c = out.levels[n.node.level].centres[next[n.node.level]++];
        if (n.node.level != depth) continue;
        const glm::uvec3 centre = shared::svoUnpackBrick(n.brick) * 3u + 1u;
        const glm::vec4 a = opacity.texel(centre);
        c.radiance = a.w > 0.0f ? glm::vec3(colour.texel(centre - first)) * ((a.x + a.y + a.z) / (3.0f * a.w))
                                : glm::vec3(0.0f);
      }
    }
    out.radiance = true;
  }
  out.levels[std::size_t(voxelDepth)] = voxelLevel(octree, nodes, true, out.radiance ? radiance : nullptr);
  return out;
}

std::vector<std::uint32_t> gpuVoxelPositions(const Octree& octree) {
  return voxelLevel(octree, occupiedNodes(octree), false, nullptr).occupied;
}

}  // namespace svo
