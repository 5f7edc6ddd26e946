// Cones against lit planes with a closed form: a Lambert plane of albedo rho under a
// directional light of irradiance E sends L = rho E / pi, and a cone that crosses the plane
// (an infinite wall) must end opaque. Tested for a floor in the middle of the grid and for a
// floor and a wall two leaves inside the grid's face, as every wall of the Cornell box is.
#include <catch2/catch.hpp>

#include <cstdio>

#include "ConeTestUtil.h"
#include "GlTestContext.h"
#include "gi/ConeTracer.h"

using namespace svo;

namespace {

constexpr float kPi = 3.14159265358979f;

struct PlaneCase {
  const char* name;
  int axis;         // the plane's normal axis
  float position;   // the plane's coordinate on it (a voxel layer's middle)
};

// The plane lit along its normal (from the +axis side), 60-degree cones towards it from
// `heights` (leaves, from the plane to the cone's origin); returns the worst opacity.
float tracePlane(const PlaneCase& c, const std::vector<float>& heights, float* worstRelative,
                 StoreKind store) {
  const int depth = 6;
  const float R = float(1 << depth);
  const float albedo = 0.5f, E = 1.0f;
  test::PlaneScene s(depth, glm::vec3(albedo), glm::vec3(0.0f));
  s.plane(c.axis, c.position, glm::vec2(0.0f), glm::vec2(R));
  glm::vec3 n(0.0f);
  n[c.axis] = 1.0f;
  Light sun;
  sun.type = LightType::Directional;
  sun.intensity = E;
  sun.direction = -n;
  s.scene.lights.push_back(sun);
  const test::Traced t = test::build(s.scene, store);
  ConeSettings settings;
  std::vector<ConeProbe> probes;
  // Off the grid's lattice in the plane, so that no probe sits on a node face.
  glm::vec3 at = glm::vec3(0.5f * R) + glm::vec3(0.37f, 0.29f, 0.21f);
  for (float h : heights) {
    // The cone starts `offsetVoxels` along the probe's normal (here -n, towards the plane).
    at[c.axis] = c.position + h + settings.offsetVoxels;
    probes.push_back({at, -n, -n, kPi / 3.0f});
  }
  const std::vector<ConeProbeResult> r = t.probe(settings, probes);
  const float L = albedo * E / kPi;
  float worst = 1.0f;
  *worstRelative = 0.0f;
  std::printf("[cone %s] %s, L = %.4f:", storeName(store), c.name, double(L));
  for (std::size_t i = 0; i < r.size(); ++i) {
    const float seen = r[i].coneRadiance.x / std::max(r[i].coneOpacity, 1e-6f);
    std::printf(" h %.0f: a %.3f L/a %.4f;", double(heights[i]), double(r[i].coneOpacity), double(seen));
    worst = std::min(worst, r[i].coneOpacity);
    *worstRelative = std::max(*worstRelative, std::abs(seen / L - 1.0f));
  }
  std::printf("\n");
  return worst;
}

}  // namespace

TEST_CASE("60-degree cones towards an infinite lit plane see rho E / pi and end opaque",
          "[gl][cone]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  // Heights from 2 leaves to 24 leaves: every level from the leaves to level 2 is sampled.
  const std::vector<float> heights{2, 3, 4, 6, 8, 12, 16, 24};
  for (const PlaneCase& c : {PlaneCase{"floor in the middle of the grid", 1, 32.5f},
                             PlaneCase{"floor two leaves inside the grid's face", 1, 2.5f},
                             PlaneCase{"wall two leaves inside the grid's face", 0, 2.5f}}) {
    float relative = 0.0f;
    const float opacity = tracePlane(c, heights, &relative, store);
    // Opacity at least 0.8. A one-voxel plane is opaque at the two lattice points of every
    // level whose slabs hold it (shared/slab.h), so a sample between them reads 1; where the
    // cone's fractional level blends in the finer level, whose lattice spacing is below the
    // step, one sample can fall on the ramp beyond them (0.853 measured at 8 leaves, mid-grid).
    // Before the slab composition and the whole-lattice mipmap: 0.15 to 0.64 mid-grid, 0.08
    // to 0.33 at the face.
    if (store == StoreKind::Octree) {
      CHECK(opacity >= 0.8f);
    } else {
      // The dense store's texel holding the plane has directional opacity 1 at every level
      // (seed eq. 3.2), but the trilinear filter blends it with its empty neighbours: a sample
      // half a texel off reads 0.5, and a cone's samples fall anywhere between texel centres.
      // Measured worst 0.50 (0.55-0.90 at most heights): the seed's thin walls let light
      // through (docs/dense.md). A guard on that, not a target.
      CHECK(opacity >= 0.45f);
    }
    // Radiance per opacity within 4%: R11G11B10 (2-3%) and the albedo's 1/255 steps.
    CHECK(relative < 0.04f);
  }
}
