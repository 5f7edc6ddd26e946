#include "OctreeTestUtil.h"

#include "octree/OctreePipeline.h"

#include <algorithm>
#include <cmath>

#include "GlTestContext.h"
#include "shared/brick.h"
#include "octree/BrickReadback.h"
#include "octree/NodePool.h"
#include "octree/BorderTransfer.h"
#include "octree/BrickWriter.h"
#include "octree/Mipmapper.h"
#include "octree/OctreeNeighbours.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

namespace svo::test {

Built buildOnGpu(const Scene& scene, int depth, const OctreeBuildOptions& options) {
  static VoxelizePass voxelize(shaderLibrary());
  static OctreeBuilder builder(shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(glContext().info().timerQueries);
  Built b;
  b.list = voxelize.run(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
  b.fragments = b.list.download();
  b.octree = builder.build(b.list, profiler, options);
  return b;
}

void buildBricksOnGpu(Built& b) {
  static OctreeNeighbours neighbours(shaderLibrary());
  static BrickAllocator bricks(shaderLibrary());
  static BrickWriter writer(shaderLibrary());
  static BorderTransfer border(shaderLibrary());
  static Mipmapper mipmapper(shaderLibrary());
  Profiler profiler(glContext().info().timerQueries);
  neighbours.run(b.octree, profiler);
  bricks.run(b.octree, profiler);
  writer.run(b.octree, {&b.list}, profiler);
  border.run(b.octree, b.octree.depth(), profiler);
  mipmapper.run(b.octree, profiler);
  makeBrickAttributes(b.octree);
}

void makeBrickAttributes(Octree& octree) {
  Profiler profiler(false);
  pipeline().attributes(octree, profiler);
}

OctreePipeline& pipeline() {
  static OctreePipeline p(shaderLibrary());
  return p;
}

SparseVoxels buildPipeline(const Scene& scene, const TriangleSoup& soup, const Grid& grid,
                           bool attributes) {
  Profiler profiler(glContext().info().timerQueries);
  const GpuGeometry geometry(scene, soup);
  SparseVoxels v = pipeline().build(geometry, grid, VoxelMode::Conservative, profiler);
  if (attributes) pipeline().attributes(v.octree, profiler);
  return v;
}

std::vector<Location> locateNodes(const std::vector<shared::OctreeNode>& pool) {
  std::vector<Location> where(pool.size());
  std::vector<std::uint32_t> queue;
  for (std::uint32_t c = 0; c < 8 && c < pool.size(); ++c) {
    where[c] = {1, glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1)};
    queue.push_back(c);
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const std::uint32_t n = queue[q];
    if ((pool[n].child & SVO_NODE_SUBDIVIDE) == 0) continue;
    const std::uint32_t tile = pool[n].child & SVO_NODE_CHILD_MASK;
    for (std::uint32_t c = 0; c < 8 && std::size_t(tile) * 8 + c < pool.size(); ++c) {
      const std::uint32_t m = tile * 8 + c;
      where[m] = {where[n].level + 1,
                  where[n].position * 2 + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1)};
      queue.push_back(m);
    }
  }
  return where;
}

BrickComparison compareBricks(Octree& octree, const ReferenceBricks& cpu) {
  makeBrickAttributes(octree);
  BrickComparison r;
  const BrickPool& pool = octree.bricks();
  const glm::uvec3 size = pool.texels();
  const BrickTextureImage gpu[4] = {BrickTextureImage(pool.textures.albedo, size),
                                    BrickTextureImage(pool.textures.normal, size),
                                    BrickTextureImage(pool.textures.emission, size),
                                    BrickTextureImage(pool.textures.opacity, size)};
  const int depth = octree.depth();
  for (const IndexedNode& n : enumerateNodePoolIndexed(octree.downloadNodes(), depth)) {
    const int l = n.node.level;
    if ((n.node.flags & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) == 0) continue;
    const ReferenceBrickLevel& level = cpu.level(l);
    const std::uint32_t k = n.node.position;
    const ReferenceBrick* expected[4] = {nullptr, nullptr, nullptr, nullptr};
    const std::unordered_map<std::uint32_t, ReferenceBrick>* maps[4] = {
        &level.albedo, &level.normal, &level.emission, &level.opacity};
    bool found = true;
    for (int a = 0; a < 4; ++a) {
      auto it = maps[a]->find(k);
      found = found && it != maps[a]->end();
      if (it != maps[a]->end()) expected[a] = &it->second;
    }
    if (!found) {
      ++r.missing;
      continue;
    }
    for (int t = 0; t < 27; ++t) {
      glm::vec4 got[4];
      for (int a = 0; a < 4; ++a) got[a] = gpu[a].brickSample(n.brick, t);
      for (int a = 0; a < 4; ++a) {
        for (int c = 0; c < 4; ++c) {
          const double g = double(got[a][c]);
          const double e = (*expected[a])[std::size_t(t)][c];
          // RGBA8 values differ by whole units; emission (R11G11B10F) relative to its size.
          const double err =
              a == 2 ? std::abs(g - e) / std::max(1.0, std::abs(e)) : std::abs(g - e);
          r.maxErr[a] = std::max(r.maxErr[a], err);
          r.differing += err > (a == 2 ? 1e-3 : 0.5 / 255.0);
        }
      }
      if (l < depth && std::abs(got[3].x - got[3].y) > 8.0f / 255.0f) ++r.anisotropic;
      ++r.compared;
    }
  }
  return r;
}

}  // namespace svo::test
