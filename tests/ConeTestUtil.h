// Scenes of axis-aligned planes for the cone tracer's analytic tests, and their octree and
// radiance (lit from the scene's lights, through the light views, when it has any).
#pragma once

#include <glm/glm.hpp>

#include "gi/RadiancePool.h"
#include "octree/OctreePipeline.h"
#include "scene/Scene.h"

namespace svo::test {

// A mesh of axis-aligned planes (one quad each), in a scene whose grid is the cube [0, R]^3
// of `depth`: voxel (i, j, k) is the unit cube at (i, j, k).
struct PlaneScene {
  Scene scene;
  PlaneScene(int depth, glm::vec3 albedo, glm::vec3 emission);
  // The plane at coordinate c of `axis`, over [lo, hi] on the other two axes.
  void plane(int axis, float c, glm::vec2 lo, glm::vec2 hi);
  // Solid slab [from, to) of `axis`: a plane through the middle of every voxel layer.
  void slab(int axis, int from, int to, glm::vec2 lo, glm::vec2 hi);
};

struct Traced {
  SparseVoxels voxels;
  RadiancePool radiance;
};

// The scene's octree and radiance; with lights, injected from their views first (256^2).
Traced traceScene(const Scene& scene);

}  // namespace svo::test
