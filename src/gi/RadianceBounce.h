// Bounces of indirect light beyond the first (Crassin et al. 2011, section 6): after the
// radiance pool holds the lights' reflected light and the emission (one bounce for the cones
// of a frame), every leaf gathers the frame's diffuse cone set from its centre around its
// mean normal through the pool (shaders/radiance_bounce.comp) into its bounce words of the
// injection sums; RadianceBuilder::run then folds them into the leaf radiance and mipmaps
// again, and the pool holds one bounce more. N bounces for the frame: N - 1 of these.
#pragma once

#include "gi/ConeTracer.h"
#include "gi/RadiancePool.h"
#include "gl/Profiler.h"
#include "gl/ShaderLoader.h"
#include "octree/Octree.h"

namespace svo {

class RadianceBounce {
 public:
  explicit RadianceBounce(const gl::ShaderLibrary& shaders);

  // Gathers into `pool`'s bounce words with `cones` (the frame's diffuse settings). Needs
  // the pool built (RadianceBuilder::run) and the octree's node positions and leaf values.
  void gather(const Octree& octree, RadiancePool& pool, const ConeSettings& cones,
              Profiler& profiler);

 private:
  gl::Program program_;
};

}  // namespace svo
