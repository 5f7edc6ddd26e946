#include "octree/DynamicOctree.h"

#include <algorithm>
#include <string>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/octree_build.h"

namespace svo {

DynamicOctree::DynamicOctree(const gl::ShaderLibrary& shaders, OctreeBuilder& builder)
    : builder_(builder), values_(shaders), restore_(shaders.build("octree.restore", {"octree_restore.comp"})) {}

void DynamicOctree::setStatic(const Octree& octree) {
  staticTiles_ = octree.tilesUsed();
  const std::size_t bytes = std::size_t(staticTiles_) * 8 * sizeof(shared::OctreeNode);
  staticNodes_ = gl::Buffer("octree.static.nodes", bytes);
  glCopyNamedBufferSubData(octree.nodePool().id(), staticNodes_.id(), 0, 0, GLsizeiptr(bytes));
  touchedCount_ = 0;
  staticRanges_ = octree.levelRanges();
  withValues_ = octree.bricks().used > 0 && octree.leafAccumulators() && octree.neighbourPool() &&
                octree.nodePositions();
  if (withValues_) values_.setStatic(octree, staticTiles_);
}

DynamicUpdateStats DynamicOctree::update(Octree& octree, const FragmentList& dynamic,
                                         Profiler& profiler) {
  const int D = octree.depth();
  DynamicUpdateStats stats;
  stats.fragments = dynamic.count;
  auto scope = profiler.scope("dynamic.update");

  if (withValues_) values_.beginUpdate(octree, profiler);
  // Restore the static nodes the last update changed.
  if (touchedCount_ > 0) {
    auto s = profiler.scope("dynamic.restore");
    restore_.use();
    glUniform1ui(restore_.uniform("touchedCount"), touchedCount_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TOUCHED_NODES, touched_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_STATIC_NODES, staticNodes_.id());
    gl::dispatchThreads(touchedCount_);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    stats.restored = touchedCount_;
    touchedCount_ = 0;
  }

  // Bounds from the dynamic fragments alone: each occupied cell needs at most one new tile
  // and changes at most one static node; each fragment at most one leaf.
  std::vector<std::uint32_t> cells;
  {
    auto s = profiler.scope("dynamic.count");
    cells = builder_.countCells(dynamic, &bits_);
  }
  std::uint64_t bound = 0;
  std::uint32_t widest = 1;
  for (int l = 1; l < D; ++l) {
    bound += cells[std::size_t(l)];
    widest = std::max(widest, cells[std::size_t(l)]);
  }
  const std::uint64_t needed = std::uint64_t(staticTiles_) + bound;
  if (needed > octree.tileCapacity()) {
    // Grow with headroom, keeping the static part; the dynamic part is rebuilt anyway.
    const std::uint64_t tiles = std::max<std::uint64_t>(needed, needed * 5 / 4);
    GLint64 maxSsbo = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxSsbo);
    const std::uint64_t bytes = tiles * 8 * sizeof(shared::OctreeNode);
    if (bytes > std::uint64_t(maxSsbo)) {
      throw OctreeAllocationError("octree: the dynamic update needs a node pool of " +
                                  std::to_string(bytes) + " bytes, over the " +
                                  std::to_string(maxSsbo) + "-byte shader storage limit");
    }
    gl::Buffer nodes("octree.nodes", std::size_t(bytes));
    gl::Buffer positions("octree.positions", std::size_t(tiles) * 8 * sizeof(std::uint32_t));
    const std::size_t staticBytes = std::size_t(staticTiles_) * 8 * sizeof(shared::OctreeNode);
    glCopyNamedBufferSubData(staticNodes_.id(), nodes.id(), 0, 0, GLsizeiptr(staticBytes));
    if (octree.nodePositions()) {
      glCopyNamedBufferSubData(
          octree.nodePositions().id(), positions.id(), 0, 0,
          GLsizeiptr(std::min(octree.nodePositions().size(), positions.size())));
    }
    octree.edit("the node pool's growth", [&](Octree::Contents& c) {
      c.nodePool = std::move(nodes);
      c.nodePositions = std::move(positions);
      c.tileCapacity = std::uint32_t(tiles);
      if (withValues_) values_.nodePoolGrew(octree);
    });
    stats.grew = true;
  }
  if (!octree.nodePositions()) {
    octree.edit("the node positions' allocation", [&](Octree::Contents& c) {
      c.nodePositions =
          gl::Buffer("octree.positions", std::size_t(c.tileCapacity) * 8 * sizeof(std::uint32_t));
    });
  }

  const std::uint64_t touchedCapacity = bound + dynamic.count + 1;
  if (touched_.size() < touchedCapacity * sizeof(std::uint32_t)) {
    touched_ = gl::Buffer("octree.dynamic.touched", std::size_t(touchedCapacity) * 4);
  }
  shared::OctreeBuildState initial{};
  initial.tileCounter = staticTiles_;
  initial.tileCapacity = octree.tileCapacity();
  initial.flaggedCapacity = widest;
  initial.touchedCapacity = std::uint32_t(touchedCapacity);
  gl::Buffer state("octree.dynamic.state", sizeof initial, &initial);
  gl::Buffer flagged("octree.dynamic.flagged", std::size_t(widest) * sizeof(std::uint32_t));
  {
    auto s = profiler.scope("dynamic.levels");
    OctreeBuilder::bindLevelBuffers(dynamic, octree.contents(), state, flagged, touched_);
    builder_.runLevels(dynamic, D, staticTiles_ * 8, profiler);
  }
  gl::checkErrors("dynamic.update");

  shared::OctreeBuildState final{};
  state.download(&final, sizeof final);
  if (final.overflow != 0) {
    throw OctreeAllocationError("octree: the dynamic update overflowed its bounds (" +
                                std::to_string(octree.tileCapacity()) + " tiles)");
  }
  touchedCount_ = final.touchedCount;
  std::vector<Octree::TileRange> newTiles(std::size_t(D) + 1);
  octree.edit("the dynamic update", [&](Octree::Contents& c) {
    c.tilesUsed = final.tileCounter;
    // Each level's tiles: the static range, then this update's new tiles.
    c.levelRanges = staticRanges_;
    for (int l = 2; l <= D; ++l) {
      const std::uint32_t count = final.levelEnd[l] - final.levelStart[l];
      newTiles[std::size_t(l)] = {final.levelStart[l], count};
      if (count > 0) c.levelRanges[std::size_t(l)].push_back({final.levelStart[l], count});
    }
    // Bricks: the static ones, plus at most one per dynamic cell and per new leaf.
    std::uint64_t staticBricks = 0;
    for (std::size_t l = 1; l < c.occupied.size(); ++l) staticBricks += c.occupied[l];
    c.brickBound = staticBricks + bound + final.leafCount;
  });
  stats.newTiles = final.tileCounter - staticTiles_;
  stats.touched = final.touchedCount;
  if (withValues_) {
    stats.valueStats =
        values_.finishUpdate(octree, dynamic, touched_, touchedCount_, newTiles, profiler);
    stats.values = true;
  }
  return stats;
}

}  // namespace svo
