// Writes the leaf bricks (shaders/border_transfer.comp): each leaf's centre sample is its
// own mean, and each boundary sample, duplicated in the bricks of the nodes that share it,
// is the average over those nodes (2 on a face, 4 on an edge, 8 at a corner, empty ones
// counting 0), found along the neighbour pointers. Every duplicate gets the same value.
#pragma once

#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "report/Profiler.h"

namespace svo {

class BorderTransfer {
 public:
  explicit BorderTransfer(const gl::ShaderLibrary& shaders);

  // Needs the neighbour pool and the leaf accumulators (BrickWriter).
  void run(Octree& octree, Profiler& profiler);

 private:
  gl::Program program_;
};

}  // namespace svo
