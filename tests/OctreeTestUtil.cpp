#include "OctreeTestUtil.h"

#include "GlTestContext.h"
#include "octree/BorderTransfer.h"
#include "octree/BrickWriter.h"
#include "octree/Mipmapper.h"
#include "octree/OctreeNeighbours.h"
#include "scene/TriangleSoup.h"
#include "voxelize/GpuGeometry.h"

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
  writer.run(b.octree, b.list, profiler);
  border.run(b.octree, b.octree.depth(), profiler);
  mipmapper.run(b.octree, border, profiler);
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

}  // namespace svo::test
