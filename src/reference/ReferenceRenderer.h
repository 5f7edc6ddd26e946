// `svo reference`'s engine: the ground-truth images of a scene from a camera, path traced on
// the CPU with Embree (docs/reference.md). The parts are the renderer's (docs/rendering.md):
//   direct            punctual lights only, f E cos(theta), shadowed by ray casting
//   indirect-diffuse  indirect irradiance at the primary hit / pi (the composite's diffuse
//                     input, which it multiplies by the albedo)
//   glossy            indirect light reflected by the specular lobe (D V F cos), the
//                     composite's glossy input
//   ao                1 - (1/pi) integral cos occ 1/(1 + k t), t in grid units
//   total             emission + direct + (1 - F0) albedo indirect-diffuse + glossy: the
//                     physically based image, no AO
//   emission          Material::emission at the primary hit
// "Indirect" has `bounces` bounces (PathTracer.h says exactly which paths). Samples go in
// rounds until every noisy part's relative standard error is at most `targetRse`, or
// `maxSpp` samples per pixel are reached.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/Image.h"
#include "scene/Scene.h"

namespace svo {

enum class ReferenceStrategy { Mis, BsdfOnly, LightOnly };

struct ReferenceSettings {
  int width = 256;
  int height = 256;
  int gridDepth = 0;           // makeGrid's depth for the AO cube; 0: the scene's voxel depth
  int bounces = 1;             // indirect bounces, 1..64
  int maxSpp = 65536;          // samples per pixel at most
  int firstRoundSpp = 16;      // the first round's samples per pixel
  double targetRse = 0.01;     // stop when every noisy part is at or below it; 0: run maxSpp
  float aoFalloff = 2.0f;      // k, per grid unit (the renderer's --ao-falloff)
  float aoMaxDistance = 1.0f;  // grid units (the renderer's ConeSettings::maxDistance)
  float ambient = 0.0f;        // radiance of a uniform sky escaping rays see (0: black)
  int lightRays = 4;           // light rays per sample for the punctual lights' reflections
  int aoRays = 2;              // AO rays per sample
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every hardware thread; never changes the result
  // Tests: which strategies find emitters and the punctual lights' reflected light.
  ReferenceStrategy emitterSampling = ReferenceStrategy::Mis;
  ReferenceStrategy lightPathSampling = ReferenceStrategy::Mis;
};

// The noise and level one part reached.
struct ReferencePart {
  std::string name;
  glm::dvec3 mean{0.0};       // over the pixels with a primary hit
  std::size_t litPixels = 0;  // hit pixels whose value is above 1% of the part's mean
  // sqrt(mean over lit pixels of SE_p^2) / (mean over lit pixels of the value), SE_p the
  // standard error of pixel p's mean of the channel average: the per-pixel noise level.
  double rse = 0.0;
  // The standard error of the mean over the lit pixels, relative to that mean.
  double imageMeanRse = 0.0;
  bool noisy = false;  // false: deterministic (direct, emission), rse exactly 0
};

struct ReferenceImages {
  int width = 0;
  int height = 0;
  // rgba, rows top to bottom (ImageF); a = 1 where the primary ray hit, 0 elsewhere.
  ImageF direct, indirectDiffuse, glossy, ao, total, emission;
  // Per-pixel standard error of the channel average's mean, in rgb.
  ImageF indirectDiffuseError, glossyError, aoError, totalError;
  ImageF meshId;  // index into meshNames in rgb, -1 where no surface was hit
  std::vector<std::string> meshNames;
  int spp = 0;
  double seconds = 0.0;
  std::uint64_t nonFiniteSamples = 0;  // samples that came out NaN or infinite, counted as 0
  std::vector<ReferencePart> parts;    // direct, indirect-diffuse, glossy, ao, total, emission
  std::string key;                     // the cache key (ReferenceCache.h)

  [[nodiscard]] const ReferencePart* part(const std::string& name) const;
  [[nodiscard]] const ImageF* image(const std::string& name) const;
};

struct ReferenceProgress {
  int sppDone = 0;       // samples per pixel finished
  int sppRoundEnd = 0;   // the current round runs up to this
  int sppPredicted = 0;  // samples per pixel the target is predicted to need (<= maxSpp)
  double roundFraction = 0.0;
  double elapsedSeconds = 0.0;
  double etaSeconds = 0.0;  // to sppPredicted
  bool roundFinished = false;
  std::vector<ReferencePart> parts;  // as of the last finished round
};
using ReferenceProgressFn = std::function<void(const ReferenceProgress&)>;

// Throws std::invalid_argument naming the setting when one is out of range.
void validate(const ReferenceSettings& settings);

// Renders every part. `scene` must have its lights (add the default light before, as the
// renderer does). Throws SceneError for a scene without geometry.
ReferenceImages renderReference(const Scene& scene, const Camera& camera,
                                const ReferenceSettings& settings,
                                const ReferenceProgressFn& progress = {});

// The part names in file order, and the noisy ones.
const std::vector<std::string>& referencePartNames();

}  // namespace svo
