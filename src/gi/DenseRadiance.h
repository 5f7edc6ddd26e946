// Light and radiance in the dense store: light injection from the lights' views, the same
// shader as the octree's (shaders/light_injection.comp compiled with SVO_DENSE_STORE: the
// voxel's slot comes from the index image instead of a descent) and, per light, the same
// resolve (light_injection_resolve.comp with SVO_DENSE_STORE: one thread per slot), then every
// frame's radiance: level 0 of the six direction textures (dense_radiance.comp: emission plus
// albedo / pi times the injected irradiance, as the octree's leaves), and the directional mipmap of
// every level (dense_mipmap.comp, seed thesis eq. 3.1 and 3.2). The pass names are the octree's
// ("inject", "radiance"), so that timings of the two stores line up.
#pragma once

#include <vector>

#include "dense/DenseStore.h"
#include "gi/LightInjection.h"
#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "render/ShadowMaps.h"
#include "gl/Profiler.h"

namespace svo {

class DenseRadiance {
 public:
  explicit DenseRadiance(const gl::ShaderLibrary& shaders);

  // Clears the store's injection sums, then per view adds its texels and resolves them into
  // each voxel's irradiance (the mean, or the light gathered where no texel landed; pass
  // "inject").
  InjectionStats inject(DenseStore& store, const std::vector<LightView>& views,
                        const ShadowSettings& shadows, Profiler& profiler);

  // Level 0 from the voxels and the injection, then levels 1..D (pass "radiance").
  void run(DenseStore& store, Profiler& profiler) const;

 private:
  gl::Program flat_, cube_, leaves_, mipmap_;
  gl::Program resolve_[3];  // by light type: point (cube map), spot, directional
  gl::Buffer params_;
};

}  // namespace svo
