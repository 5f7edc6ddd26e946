// The values side of a dynamic update (Crassin et al. 2011): after DynamicOctree has
// rebuilt the node pool's dynamic part, the neighbours, bricks and filtered values are
// brought up to date at a cost that follows the dynamic content, not the scene.
//
// - Neighbours: only the nodes of the update's new tiles get pointers (top-down, from their
//   parents'), plus the pointers back from the static nodes next to them, which are listed
//   and set back to none at the start of the next update.
// - Bricks: the static nodes keep theirs; new content gets bricks above the static bricks'
//   watermark. The pool grows in z layers, so no brick moves.
// - Leaf values: the integer accumulators keep the static sums; last frame's dynamic
//   fragments are subtracted (exactly: integers) before this frame's are added.
// - Filtered values: per level, bottom-up, a list R of the nodes whose value may have
//   changed. At the leaves R holds the leaves of this frame's fragments, and a list B of the
//   leaves whose final (border-transferred) value may have changed holds R and its 26
//   neighbours. Above, R holds every node whose mipmap reads a changed node of the level
//   below (B at the leaves, R above): its parent and the parent's neighbours on its side;
//   an interior node's mipmap writes its final value, so no B follows. The lists also keep
//   the static nodes of last frame's lists, whose values last frame's content changed. Only
//   those nodes are resolved, filtered and border-transferred. See docs/octree.md,
//   "Dynamic values".
#pragma once

#include <cstdint>
#include <vector>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/BorderTransfer.h"
#include "octree/BrickWriter.h"
#include "octree/Mipmapper.h"
#include "octree/Octree.h"
#include "gl/Profiler.h"
#include "voxelize/VoxelizePass.h"

namespace svo {

struct DynamicValueStats {
  std::vector<std::uint32_t> recomputed;  // per level (index 1..D): nodes resolved or filtered
  std::vector<std::uint32_t> bordered;    // per level: nodes whose final values were rewritten
                                          // (leaves: border-transferred; above: mipmapped)
  std::vector<std::uint32_t> levelNodes;  // per level: nodes in the level's tiles
  std::uint32_t bricksUsed = 0;           // bricks handed out, static and dynamic
  std::uint32_t neighbourPointers = 0;    // static pointers pointed at new nodes
  bool brickPoolGrew = false;
};

class DynamicValues {
 public:
  explicit DynamicValues(const gl::ShaderLibrary& shaders);

  // `octree` has its values built from its static fragments (OctreePipeline::buildValues,
  // which keeps the node positions and the accumulators).
  void setStatic(const Octree& octree, std::uint32_t staticTiles);

  // Before DynamicOctree restores the node pool: takes last frame's dynamic fragments out of
  // the accumulators (they are found through the old tree) and sets the static pointers to
  // last frame's new nodes back to none.
  void beginUpdate(Octree& octree, Profiler& profiler);

  // After the node pool's update: neighbours, bricks, leaf write and filtering of what the
  // dynamic fragments touch. `touched` lists the `touchedCount` static nodes the update
  // changed; `newTiles` are the update's tiles per level (index 1..D; start, count).
  DynamicValueStats finishUpdate(Octree& octree, const FragmentList& dynamic,
                                 const gl::Buffer& touched, std::uint32_t touchedCount,
                                 const std::vector<Octree::TileRange>& newTiles,
                                 Profiler& profiler);

  // The node pool grew: keep the neighbour pool and the marks in step with it.
  void nodePoolGrew(Octree& octree);

 private:
  struct WorkList {
    gl::Buffer buffer;
    std::uint32_t capacity = 0;
    std::uint32_t count = 0;  // read back after the update
  };
  void resetList(WorkList& list, std::uint32_t capacity, const char* label);
  // One step of work_list.comp into `target`; `threads` for the per-fragment mode.
  void buildStep(std::uint32_t mode, int level, const WorkList& target, const WorkList* source,
                 std::uint32_t threads = 0);

  BrickWriter writer_;
  BorderTransfer border_;
  Mipmapper mipmapper_;
  gl::Program lists_;
  gl::Program neighbours_;
  gl::Program allocate_;

  std::uint32_t staticTiles_ = 0;
  std::uint32_t staticBricks_ = 0;
  gl::Buffer marks_;    // one bit per node: in the list being built
  gl::Buffer changed_;  // static neighbour pointers set to new nodes (header + word indices)
  std::uint32_t changedCapacity_ = 0;
  FragmentList previousList_;
  std::vector<WorkList> r_, b_, prevR_, prevB_;  // per level
  bool havePrevious_ = false;
};

}  // namespace svo
