// Light injection from the lights' views (Crassin et al. 2011): per light, one thread per
// texel of its LightView adds the light's irradiance at the surface the texel sees to the
// octree leaf there (shaders/light_injection.comp); then one thread per leaf adds the mean
// over its texels to the leaf's irradiance, or, for a leaf no texel reached, the light
// evaluated at the leaf with a shadow-map test (light_injection_resolve.comp). The lights'
// irradiances add up. RadianceBuilder::run turns the irradiance into leaf radiance and
// filters it. Run it whenever a light or the geometry changes.
#pragma once

#include <vector>

#include "gi/RadiancePool.h"
#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/Octree.h"
#include "render/ShadowMaps.h"
#include "gl/Profiler.h"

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
  gl::Program resolve_[3];  // by light type: point (cube map), spot, directional
  gl::Buffer params_;
};

}  // namespace svo
