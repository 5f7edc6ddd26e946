// The border transfer of one level (shaders/border_transfer.comp): reads the level's staged
// bricks (each node's own values) and writes the pool, where every boundary sample, which
// the bricks of the nodes sharing that point duplicate, holds the average over those nodes
// (2 on a face, 4 on an edge, 8 at a corner; nodes without a brick count as 0). The nodes are
// found along the neighbour pointers. Every duplicate gets exactly the same value.
#pragma once

#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "report/Profiler.h"

namespace svo {

class BorderTransfer {
 public:
  explicit BorderTransfer(const gl::ShaderLibrary& shaders);

  // Needs the neighbour pool, the node positions and the level's staged bricks.
  void run(Octree& octree, int level, Profiler& profiler);
  // The same over the nodes of a work list (shared/work_list.h; indirect dispatch), whose
  // count and dispatch arguments are on the GPU.
  void runList(Octree& octree, int level, const gl::Buffer& list, Profiler& profiler);

 private:
  void bind(const gl::Program& program, Octree& octree, int level);
  gl::Program program_;
  gl::Program listProgram_;
};

}  // namespace svo
