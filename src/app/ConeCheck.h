// The measurement behind `svo cone-check` (src/app/ConeCheckCommand.cpp), shared with
// `svo stability`: per mesh, the one-bounce E/pi of the hemisphere and of the cone model by
// ray casting, and of the cone tracer, at the surface points the camera sees.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/Commands.h"
#include "gi/ConeTracer.h"
#include "scene/Scene.h"

namespace svo::app {

// Sums over points (luminance); divide by `points` for means.
struct ConeCheckSums {
  int points = 0;
  double hemisphere = 0.0, coneModel = 0.0, tracer = 0.0;
  // Sums of |x - hemisphere| / (hemisphere + f), f = 1% of the mean hemisphere over all
  // points (the study's mean relative error, docs/accuracy.md): per point, the cone model's
  // and the tracer's error against the hemisphere.
  double coneModelRelError = 0.0, tracerRelError = 0.0;
  bool relErrorDefined = true;  // false where the hemisphere's mean is 0 (no light at all)
  std::vector<double> truthL, truthHit, tracerL, tracerOpacity;  // per cone of the set

  [[nodiscard]] double mean(double sum) const { return points > 0 ? sum / points : 0.0; }
};

struct ConeCheckResult {
  int depth = 0;
  std::uint64_t voxels = 0;  // occupied voxels of the store the cones traced
  std::vector<Cone> cones;
  std::map<std::string, ConeCheckSums> byMesh;  // by mesh name
  ConeCheckSums all;
};

// Measures `scene` (lights added as `svo render` adds them) from `camera` with the settings in
// `args` (depth, size, stride, rays, cone set, aperture, store, seed). Needs no GL context of
// the caller's: it makes its own.
ConeCheckResult measureConeCheck(Scene scene, Camera camera, const ConeCheckArgs& args);

}  // namespace svo::app
