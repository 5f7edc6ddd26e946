// Helpers for the cone tracer's tests (test_cone_gpu.cpp), for both voxel stores: scenes of
// axis-aligned planes on a grid whose voxels are unit cubes, the store of a scene with its
// light injected and its radiance filtered, probes through either store, and the injected
// irradiance per leaf voxel.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "dense/DenseStore.h"
#include "gi/ConeTracer.h"
#include "gi/RadiancePool.h"
#include "gi/StoreKind.h"
#include "octree/OctreePipeline.h"
#include "scene/Scene.h"

namespace svo::test {

// A mesh of axis-aligned planes (one quad each), in a scene whose grid is the cube [0, R]^3
// of `depth`: voxel (i, j, k) is the unit cube at (i, j, k).
struct PlaneScene {
  Scene scene;
  PlaneScene(int depth, glm::vec3 albedo, glm::vec3 emission);
  // The plane at coordinate c of `axis`, over [lo, hi] on the other two axes, facing +axis
  // (its winding's normal), or -axis when `flip`.
  void plane(int axis, float c, glm::vec2 lo, glm::vec2 hi, bool flip = false);
  // Solid slab [from, to) of `axis`: a plane through the middle of every voxel layer.
  void slab(int axis, int from, int to, glm::vec2 lo, glm::vec2 hi);
};

// A scene's voxels in one store, lit: with lights, injected from their views (256^2) first.
struct Traced {
  StoreKind store = StoreKind::Octree;
  SparseVoxels voxels;  // the octree's
  RadiancePool radiance;
  DenseStore dense;  // the dense store's

  [[nodiscard]] std::vector<ConeProbeResult> probe(const ConeSettings& settings,
                                                   const std::vector<ConeProbe>& probes) const;
};
Traced build(const Scene& scene, StoreKind store);

// Per leaf position (x + R (y + R z)): the injected irradiance (the sum over the lights of
// the mean over each light's texels, or the light gathered at a leaf no texel reached).
struct Injected {
  glm::vec3 irradiance{0.0f};
  bool lit = false;  // irradiance > 0
};
std::vector<Injected> injectedPerLeaf(const Traced& traced);

}  // namespace svo::test
