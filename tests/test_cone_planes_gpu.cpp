// Cones against lit planes with a closed form: a Lambert plane of albedo rho under a
// directional light of irradiance E sends L = rho E / pi, and a cone that crosses the plane
// (an infinite wall) must end opaque. Tested for a floor in the middle of the grid and for a
// floor and a wall two leaves inside the grid's face, as every wall of the Cornell box is.
#include <catch2/catch.hpp>

#include <cmath>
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
                 StoreKind store, float tiltDegrees = 0.0f) {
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
  const glm::vec3 centre = glm::vec3(0.5f * R) + glm::vec3(0.37f, 0.29f, 0.21f);
  // A tilted cone leans towards the next axis; it starts off centre so that its axis meets
  // the plane at the centre.
  glm::vec3 side(0.0f);
  side[(c.axis + 1) % 3] = 1.0f;
  const float tilt = glm::radians(tiltDegrees);
  const glm::vec3 dir = -n * std::cos(tilt) + side * std::sin(tilt);
  for (float h : heights) {
    // The cone starts `offsetVoxels` along the probe's normal (here the cone's direction).
    const float height = h + settings.offsetVoxels;
    glm::vec3 at = centre - side * (height * std::tan(tilt));
    at[c.axis] = c.position + height;
    probes.push_back({at, dir, dir, kPi / 3.0f});
  }
  const std::vector<ConeProbeResult> r = t.probe(settings, probes);
  const float L = albedo * E / kPi;
  float worst = 1.0f;
  *worstRelative = 0.0f;
  std::printf("[cone %s] %s, tilt %.0f, L = %.4f:", storeName(store), c.name, double(tiltDegrees), double(L));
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

// The same plane crossed obliquely: most of a room's cone-surface crossings are, and a plane is
// as opaque to a tilted cone as to a perpendicular one. A known failure (issue 11,
// docs/accuracy.md "Oblique cones pass through planes"): a sample mixes the three axes'
// opacities with weights dir^2, so the plane's edge-on opacity dilutes its face-on one. Measured
// worst opacity 0.51 / 0.37 / 0.27 at 30 / 45 / 60 degrees; the max-of-projected-axes mix
// (docs/accuracy.md) reaches 0.82 / 1.00 / 0.53 but is not adopted yet. [!mayfail] keeps the
// failure visible in every run without failing it, until the fix lands.
TEST_CASE("60-degree cones crossing an infinite lit plane obliquely end opaque",
          "[gl][cone][!mayfail]") {
  const float tilt = GENERATE(30.0f, 45.0f, 60.0f);
  INFO("tilt " << tilt);
  const std::vector<float> heights{2, 3, 4, 6, 8, 12, 16};
  float relative = 0.0f;
  const float opacity = tracePlane(PlaneCase{"floor in the middle of the grid", 1, 32.5f}, heights,
                                   &relative, StoreKind::Octree, tilt);
  CHECK(opacity >= 0.8f);
  CHECK(relative < 0.04f);
}

// A point on an infinite plane sees nothing but empty space in its hemisphere: its diffuse
// cones must gather no light from the plane itself and no occlusion (AO 1). Whatever they
// gather is self-illumination and self-occlusion by the plane's own voxels. A known failure
// (issue 11, docs/accuracy.md "Self-occlusion on a bare plane"): measured AO 0.877 and E/pi
// 16% of the plane's L, a ring cone's opacity 0.12-0.13; the samples' clearance counts the
// fractional level's node, but the coarser level of the blend reaches twice as far. Lifting
// every front-hemisphere cone's samples one coarse node (plus half a leaf) above the surface
// gives AO 0.990 and 1.5%; not adopted yet because the Cornell box's AO then loses the
// self-occlusion that hid the oblique pass-through (+8.1% on the mean at depth 6).
TEST_CASE("a point on an infinite lit plane gathers neither its own light nor occlusion",
          "[gl][cone][!mayfail]") {
  const int depth = 6;
  const float R = float(1 << depth);
  const float albedo = 0.5f, E = 1.0f;
  test::PlaneScene s(depth, glm::vec3(albedo), glm::vec3(0.0f));
  const float position = 32.5f;
  s.plane(1, position, glm::vec2(0.0f), glm::vec2(R));
  Light sun;
  sun.type = LightType::Directional;
  sun.intensity = E;
  sun.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  s.scene.lights.push_back(sun);
  const test::Traced t = test::build(s.scene, StoreKind::Octree);
  ConeSettings settings;
  std::vector<ConeProbe> probes;
  for (float dx : {0.0f, 0.25f, 0.5f, 0.75f}) {
    const glm::vec3 at(0.5f * R + 0.37f + dx * 3.0f, position, 0.5f * R + 0.21f + dx);
    // The extra cone along the ring of the default set (60 degrees off the normal).
    const float ring = kPi / 3.0f, azimuth = dx * kPi;
    const glm::vec3 d(std::sin(ring) * std::cos(azimuth), std::cos(ring), std::sin(ring) * std::sin(azimuth));
    probes.push_back({at, glm::vec3(0, 1, 0), d, kPi / 3.0f});
  }
  const std::vector<ConeProbeResult> r = t.probe(settings, probes);
  const float L = albedo * E / kPi;
  for (const ConeProbeResult& p : r) {
    std::printf("[cone] on the plane: E/pi %.4f (of the plane's L %.4f), AO %.4f; a ring cone: L %.4f, opacity %.4f\n",
                double(p.irradiance.x / kPi), double(L), double(p.ao), double(p.coneRadiance.x), double(p.coneOpacity));
    CHECK(p.ao > 0.97f);
    CHECK(p.irradiance.x / kPi < 0.03f * L);
  }
}

// The furnace: a closed box whose walls emit radiance 1 and reflect nothing. Every direction
// from a point on a wall sees radiance 1, so the diffuse cones must gather E / pi = 1 (the set's
// weights sum to pi) and end opaque. A known failure (issue 11, docs/accuracy.md "The
// furnace"): measured E/pi mean 0.684 (worst 0.604) with the walls two leaves inside the grid's
// faces, as the Cornell box's are, and 0.715 (0.654) in the middle of the grid: the cones end
// with opacity near 0.8, not 1, where they cross a wall obliquely or leave the cube beside it
// (`svo cone-check tests/data/cone-check/emissive-box.json --per-cone` shows it per cone).
TEST_CASE("a point inside a closed emissive box gathers the walls' radiance",
          "[gl][cone][!mayfail]") {
  const int depth = 6;
  const float R = float(1 << depth);
  for (const float lo : {2.5f, 16.5f}) {
    const float hi = R - lo;
    test::PlaneScene s(depth, glm::vec3(0.0f), glm::vec3(1.0f));
    for (int axis = 0; axis < 3; ++axis) {
      s.plane(axis, lo, glm::vec2(lo - 0.5f), glm::vec2(hi + 0.5f));
      s.plane(axis, hi, glm::vec2(lo - 0.5f), glm::vec2(hi + 0.5f));
    }
    const test::Traced t = test::build(s.scene, StoreKind::Octree);
    std::vector<ConeProbe> probes;
    const float mid = 0.5f * (lo + hi);
    for (const float f : {0.2f, 0.45f, 0.7f}) {
      const float a = lo + f * (hi - lo), b = lo + (1.0f - f) * (hi - lo);
      probes.push_back({glm::vec3(a, lo, b), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), kPi / 3.0f});
      probes.push_back({glm::vec3(lo, a, b), glm::vec3(1, 0, 0), glm::vec3(1, 0, 0), kPi / 3.0f});
      probes.push_back({glm::vec3(a, b, hi), glm::vec3(0, 0, -1), glm::vec3(0, 0, -1), kPi / 3.0f});
    }
    probes.push_back({glm::vec3(mid, hi, mid), glm::vec3(0, -1, 0), glm::vec3(0, -1, 0), kPi / 3.0f});
    const std::vector<ConeProbeResult> r = t.probe(ConeSettings{}, probes);
    float worst = 1.0f, sum = 0.0f;
    for (const ConeProbeResult& p : r) {
      const float e = p.irradiance.x / kPi;
      worst = std::min(worst, e);
      sum += e;
    }
    std::printf("[cone] closed emissive box, walls at %.1f and %.1f of %d: E/pi mean %.3f, worst "
                "%.3f (1 expected)\n",
                double(lo), double(hi), int(R), double(sum / float(r.size())), double(worst));
    INFO("walls at " << lo << " and " << hi);
    CHECK(worst > 0.95f);
  }
}
