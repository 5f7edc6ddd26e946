#include "octree/OctreeInvariants.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shared/brick.h"

namespace svo {
namespace {

[[noreturn]] void broken(const char* after, const std::string& what) {
  throw std::logic_error(std::string("octree after ") + after + ": " + what);
}

std::string n(std::uint64_t v) {
  return std::to_string(v);
}

}  // namespace

void Octree::check(const char* pass) const {
  checkOctree(*this, pass);
}

void checkOctree(const Octree& o, const char* after) {
  const int D = o.depth();
  if (D < 1 || D > kMaxDepth)
    broken(after, "depth " + std::to_string(D) + " is outside 1.." + std::to_string(kMaxDepth));
  if (o.tileCapacity() == 0) broken(after, "the node pool holds no tile");
  if (o.tilesUsed() > o.tileCapacity()) {
    broken(after, n(o.tilesUsed()) + " tiles used but the pool holds " + n(o.tileCapacity()));
  }
  if (o.nodePool().size() < o.nodePoolBytes()) {
    broken(after, "the node pool buffer has " + n(o.nodePool().size()) + " bytes, " +
                      n(o.nodePoolBytes()) + " needed for " + n(o.tileCapacity()) + " tiles");
  }
  const std::size_t levels = std::size_t(D) + 1;
  if (o.occupied().size() != levels || o.levelTiles().size() != levels ||
      o.levelStart().size() != levels || o.levelRanges().size() != levels) {
    broken(after, "per-level lists of " + n(o.occupied().size()) + "/" + n(o.levelTiles().size()) +
                      "/" + n(o.levelStart().size()) + "/" + n(o.levelRanges().size()) +
                      " entries (occupied/levelTiles/levelStart/levelRanges), " + n(levels) +
                      " expected");
  }
  if (!o.levelRanges()[0].empty()) broken(after, "level 0 (the root) has tile ranges");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;  // [start, end)
  std::uint64_t covered = 0;
  for (std::size_t l = 1; l < levels; ++l) {
    const std::vector<Octree::TileRange>& r = o.levelRanges()[l];
    if (r.empty() || r.front().start != o.levelStart()[l] || r.front().count != o.levelTiles()[l]) {
      broken(after, "level " + n(l) + "'s first tile range is not the static build's (" +
                        n(o.levelStart()[l]) + ", " + n(o.levelTiles()[l]) + " tiles)");
    }
    for (const Octree::TileRange& t : r) {
      if (std::uint64_t(t.start) + t.count > o.tilesUsed()) {
        broken(after, "level " + n(l) + " has tiles " + n(t.start) + ".." +
                          n(std::uint64_t(t.start) + t.count) + " past the " + n(o.tilesUsed()) +
                          " used");
      }
      if (t.count > 0) ranges.emplace_back(t.start, t.start + t.count);
      covered += t.count;
    }
  }
  std::sort(ranges.begin(), ranges.end());
  for (std::size_t i = 1; i < ranges.size(); ++i) {
    if (ranges[i].first < ranges[i - 1].second) {
      broken(after, "tile " + n(ranges[i].first) + " belongs to two levels' ranges");
    }
  }
  if (covered != o.tilesUsed()) {
    broken(after,
           "the levels' ranges cover " + n(covered) + " tiles, " + n(o.tilesUsed()) + " are used");
  }
  const std::uint64_t nodes = o.nodeCount();
  if (o.nodePositions() && o.nodePositions().size() < nodes * 4) {
    broken(after, "node positions for " + n(o.nodePositions().size() / 4) +
                      " nodes, the pool has " + n(nodes));
  }
  if (o.neighbourPool() && o.neighbourPool().size() < nodes * 6 * 4) {
    broken(after, "neighbour pointers for " + n(o.neighbourPool().size() / 24) +
                      " nodes, the pool has " + n(nodes));
  }
  if (o.bricks().used > o.bricks().capacity()) {
    broken(after, n(o.bricks().used) + " bricks handed out, the brick grid holds " +
                      n(o.bricks().capacity()));
  }
  if (o.leafAccumulators() && o.leafAccumulators().size() < std::uint64_t(o.bricks().capacity()) *
                                                                SVO_VOXELS_PER_LEAF *
                                                                SVO_ACCUMULATOR_WORDS * 4) {
    broken(after, "leaf accumulators for fewer bricks than the grid's " + n(o.bricks().capacity()));
  }
  const BrickPool& b = o.bricks();
  if (b.voxelMap && b.voxelMap.size() < b.voxelMapBytes()) {
    broken(after, "a voxel map for fewer bricks than the grid's " + n(b.capacity()));
  }
  if (b.leafValues && b.leafValues.size() < b.leafValueBytes()) {
    broken(after, "leaf values for " + n(b.leafValues.size() / (SVO_LEAF_VALUE_WORDS * 4)) +
                      " voxels, the voxel map gives out " + n(b.voxelSlots));
  }
  if (b.slotsPerBrick && b.voxelSlots != std::uint64_t(b.capacity()) * SVO_VOXELS_PER_LEAF) {
    broken(after, n(b.voxelSlots) + " voxel slots in a pool of 8 per brick for " +
                      n(b.capacity()) + " bricks");
  }
}

}  // namespace svo
