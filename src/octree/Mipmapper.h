// Bottom-up mipmapping of the brick pool (shaders/mipmap.comp): for each level from D - 1 to
// 1, every subdivided node filters its brick from its children's bricks with the [1 2 1]/4
// Gaussian (and composes directional opacity front to back along each axis), into the
// staging textures; the level's border transfer then writes the pool.
#pragma once

#include "gl/ShaderLoader.h"
#include "octree/BorderTransfer.h"
#include "octree/Octree.h"
#include "report/Profiler.h"

namespace svo {

class Mipmapper {
 public:
  explicit Mipmapper(const gl::ShaderLibrary& shaders);

  // Needs the leaf level's bricks final in the pool (leaf write, then its border transfer).
  void run(Octree& octree, BorderTransfer& border, Profiler& profiler);
  // Filters the nodes of a work list of `level` (shared/work_list.h; indirect dispatch) into
  // the staging textures; the caller runs that level's border transfer.
  void filterList(Octree& octree, int level, const gl::Buffer& list, Profiler& profiler);

 private:
  void bind(const gl::Program& program, Octree& octree);
  gl::Program program_;
  gl::Program listProgram_;
};

}  // namespace svo
