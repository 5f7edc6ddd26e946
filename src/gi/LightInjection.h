// Light injection from the lights' views (shaders/light_injection.comp): one thread per texel of each
// LightView adds the light's irradiance at the surface the texel sees to the sums of the
// octree leaf there (RadiancePool::injection). RadianceBuilder::run then turns the sums into
// leaf radiance and filters it. Run it whenever a light or the geometry changes.
#pragma once

#include <vector>

#include "gi/RadiancePool.h"
#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "render/ShadowMaps.h"
#include "report/Profiler.h"

namespace svo {

struct InjectionStats {
  std::uint64_t texels = 0;  // light-view texels processed
};

class LightInjection {
 public:
  explicit LightInjection(const gl::ShaderLibrary& shaders);

  // Clears the injection sums and adds every view's texels. The views need their position
  // and normal targets (shadows enabled).
  InjectionStats run(const Octree& octree, RadiancePool& radiance,
                     const std::vector<LightView>& views, const ShadowSettings& shadows,
                     Profiler& profiler);

 private:
  gl::Program flat_;
  gl::Program cube_;
  gl::Buffer params_;
};

}  // namespace svo
