// The border transfer of the leaves (shaders/border_transfer.comp), two dispatches: each leaf's
// own values from the leaf write's accumulators into the pool's leaf values, then, from
// those, every sample of the leaf bricks, where every boundary sample, which
// the bricks of the leaves sharing that point duplicate, holds the average over those leaves (2 on
// a face, 4 on an edge, 8 at a corner; leaves without a brick count as 0), except the directional
// opacity across a face, which composes the two voxels' halves of the sample's slab
// (shared/slab.h). The leaves are found along the neighbour pointers. Every duplicate gets exactly
// the same value. Interior levels need no transfer (Mipmapper).
#pragma once

#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "gl/Profiler.h"

namespace svo {

class BorderTransfer {
 public:
  explicit BorderTransfer(const gl::ShaderLibrary& shaders);

  // Needs the neighbour pool, the node positions and the leaf accumulators (BrickWriter).
  // Writes the leaf values and the opacity bricks.
  void run(Octree& octree, int level, Profiler& profiler);
  // The same over the nodes of a work list (shared/work_list.h; indirect dispatch), whose
  // count and dispatch arguments are on the GPU.
  void runList(Octree& octree, int level, const gl::Buffer& list, Profiler& profiler);
  // Step 2 alone, with the albedo, normal and emission bricks: from the leaf values the
  // octree keeps (no accumulators needed); the attribute textures must exist.
  void attributes(Octree& octree, int level, Profiler& profiler);

 private:
  void bind(const gl::Program& program, Octree& octree, int level, bool accumulators);
  gl::Program centres_;      // step 1: each leaf's own values into the leaf values
  gl::Program centresList_;
  gl::Program program_;      // step 2: every sample from the leaf values around
  gl::Program listProgram_;
  gl::Program attributes_;   // step 2 with the attribute bricks
};

}  // namespace svo
