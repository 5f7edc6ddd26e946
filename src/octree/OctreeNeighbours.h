// The neighbour pool: six same-level neighbour indices per node (X+, X-, Y+, Y-, Z+, Z-),
// computed on the GPU top-down after the build (shaders/octree_neighbours.comp). The border
// transfer and the cone tracer walk these pointers.
#pragma once

#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "gl/Profiler.h"

namespace svo {

class OctreeNeighbours {
 public:
  explicit OctreeNeighbours(const gl::ShaderLibrary& shaders);

  // Allocates octree.neighbourPool (exactly 6 words per node) and fills it.
  void run(Octree& octree, Profiler& profiler);

 private:
  gl::Program program_;
};

}  // namespace svo
