// Bottom-up mipmapping of the brick pool (shaders/mipmap.comp): for each level from D - 1 to
// 1, every subdivided node filters its brick from its children's lattice, extended by one
// point into its neighbours' children, with the [1 2 1]/4 Gaussian (and composes directional
// opacity in series along each axis, shared/slab.h), straight into the pool: every sample,
// shared ones included, sees its whole kernel, so no border transfer follows.
#pragma once

#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "gl/Profiler.h"

namespace svo {

class Mipmapper {
 public:
  explicit Mipmapper(const gl::ShaderLibrary& shaders);

  // Needs the leaf level's bricks final in the pool (leaf write, then its border transfer),
  // the neighbour pool and the node positions. Filters the opacity bricks; with `attributes`
  // the albedo, normal and emission bricks too (they must exist: makeAttributeTextures).
  void run(Octree& octree, Profiler& profiler, bool attributes = false);
  // Filters the nodes of a work list of `level` (shared/work_list.h; indirect dispatch); the
  // level below must be final.
  void filterList(Octree& octree, int level, const gl::Buffer& list, Profiler& profiler);

 private:
  void bind(const gl::Program& program, Octree& octree, int level);
  gl::Program program_;
  gl::Program listProgram_;
  gl::Program attributes_;  // all four kinds
};

}  // namespace svo
