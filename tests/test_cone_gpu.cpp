// The cone tracer against closed-form values: a closed box whose walls all emit the same
// radiance gives irradiance pi * L at every inner point; solid half-spaces give known ambient
// occlusion; empty-space skipping changes nothing but the work done. Every test on the GPU
// runs for both voxel stores, the octree and the dense grid (docs/dense.md), with the same
// tolerances.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "ConeTestUtil.h"
#include "gi/ConeTracer.h"
#include "scene/SceneLoader.h"

using namespace svo;

namespace {

constexpr float kPi = 3.14159265358979f;
using test::Injected;
using test::PlaneScene;
using test::Traced;

}  // namespace

TEST_CASE("diffuse cone weights sum to pi and favour the normal", "[cpu][cone]") {
  for (ConeSet set : {ConeSet::NormalPlusSix, ConeSet::Icosahedron}) {
    const std::vector<Cone> cones = diffuseCones(set);
    float sum = 0.0f;
    for (const Cone& c : cones) sum += c.weight;
    CHECK(sum == Approx(kPi).epsilon(1e-5));
    CHECK(cones.size() == (set == ConeSet::NormalPlusSix ? 7u : 6u));
    for (std::size_t i = 1; i < cones.size(); ++i) {
      CHECK(cones[0].weight > cones[i].weight);  // the normal cone sees the most cosine
      CHECK(cones[i].weight == Approx(cones[1].weight).epsilon(1e-3));  // the ring is symmetric
    }
  }
  // The 19-cone set's weights come from a grid over the hemisphere: they sum to pi, each ring
  // is symmetric, and nearer the normal means more cosine (normal > ring of 6 > ring of 12).
  {
    const std::vector<Cone> cones = diffuseCones(ConeSet::Nineteen);
    REQUIRE(cones.size() == 19u);
    float sum = 0.0f;
    for (const Cone& c : cones) sum += c.weight;
    CHECK(sum == Approx(kPi).epsilon(1e-5));
    for (std::size_t i = 1; i < 7; ++i) CHECK(cones[i].weight == Approx(cones[1].weight).epsilon(1e-3));
    for (std::size_t i = 7; i < 19; ++i) CHECK(cones[i].weight == Approx(cones[7].weight).epsilon(1e-3));
    CHECK(cones[0].weight > cones[1].weight);
    CHECK(cones[1].weight > cones[7].weight);
    CHECK(parseConeSet("19") == ConeSet::Nineteen);
  }
  CHECK_THROWS_WITH(parseConeSet("5"), Catch::Contains("cone set \"5\""));
  CHECK(glossyApertureRadians(0.0f) == Approx(kPi / 180.0f));
  CHECK(glossyApertureRadians(1.0f) == Approx(kPi / 2.0f));
}

TEST_CASE("inside a closed box of uniform emission the cones gather pi times the radiance",
          "[gl][cone]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  // A 32^3 grid, solid everywhere but the cavity [12, 20)^3; every wall emits L. The walls
  // are thick next to the cones' footprint (a 60-degree cone is 9 voxels wide 8 voxels out),
  // as voxel cone tracing needs for a wall to be opaque at the level the cone samples.
  const int depth = 5;
  const glm::vec3 L(0.5f, 0.25f, 1.0f);
  PlaneScene s(depth, glm::vec3(0.5f), L);
  const glm::vec2 lo(0.0f), hi(32.0f);
  for (int axis = 0; axis < 3; ++axis) {
    s.slab(axis, 0, 12, lo, hi);
    s.slab(axis, 20, 32, lo, hi);
  }
  const Traced t = test::build(s.scene, store);
  std::vector<ConeProbe> probes;
  // The centre, and points near a wall and in a corner, facing every way.
  for (glm::vec3 p : {glm::vec3(16.0f), glm::vec3(13.0f, 16.0f, 16.0f), glm::vec3(13.0f, 13.0f, 18.5f)}) {
    for (glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                        glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)}) {
      probes.push_back({p, n, n, 0.3f});
    }
  }
  for (ConeSet set : {ConeSet::NormalPlusSix, ConeSet::Icosahedron}) {
    ConeSettings settings;
    settings.set = set;
    settings.aoFalloff = 0.0f;
    const std::vector<ConeProbeResult> r = t.probe(settings, probes);
    double worst = 0.0;
    for (const ConeProbeResult& p : r) {
      const glm::vec3 ratio = p.irradiance / (kPi * L);
      worst = std::max(worst, double(glm::max(glm::abs(ratio.x - 1.0f), glm::max(glm::abs(ratio.y - 1.0f), glm::abs(ratio.z - 1.0f)))));
      CHECK(p.ao < 0.1f);  // enclosed: what the cones do not see is the same shortfall
      CHECK(p.coneOpacity > 0.95f);
    }
    std::printf("[cone %s] closed box, %zu cones: irradiance within %.1f%% of pi L at %zu probes\n",
                storeName(store), diffuseCones(set).size(), 100.0 * worst, r.size());
    // Tolerance: 10%. The R11G11B10 radiance costs up to 3%; the rest is the opacity the wide
    // cones do not reach before they leave the grid (light leaking, 6-7% measured here).
    CHECK(worst < 0.10);
  }
}

TEST_CASE("solid half-spaces give the expected ambient occlusion", "[gl][cone]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  const int depth = 5;
  ConeSettings settings;
  settings.aoFalloff = 0.0f;  // plain visibility, for the closed form
  const glm::vec2 lo(0.0f), hi(32.0f);
  // A floor: the solid y < 12. A point on it sees the whole upper hemisphere: AO 1 (the
  // offset along the normal keeps the floor's own voxels out).
  PlaneScene floorOnly(depth, glm::vec3(0.5f), glm::vec3(0.0f));
  floorOnly.slab(1, 0, 12, lo, hi);
  const Traced a = test::build(floorOnly.scene, store);
  // A floor and a wall, the solid x < 12 as well: a point on the floor at the wall's foot has
  // half of its cosine-weighted hemisphere blocked: AO 1/2.
  PlaneScene corner(depth, glm::vec3(0.5f), glm::vec3(0.0f));
  corner.slab(1, 0, 12, lo, hi);
  corner.slab(0, 0, 12, glm::vec2(12.0f, 0.0f), glm::vec2(32.0f, 32.0f));
  const Traced b = test::build(corner.scene, store);
  const glm::vec3 up(0, 1, 0);
  const std::vector<ConeProbe> open{{glm::vec3(20.0f, 12.0f, 16.0f), up, up, 0.3f}};
  const std::vector<ConeProbe> foot{{glm::vec3(12.0f, 12.0f, 16.0f), up, up, 0.3f}};
  for (ConeSet set : {ConeSet::NormalPlusSix, ConeSet::Icosahedron}) {
    settings.set = set;
    const ConeProbeResult rOpen = a.probe(settings, open)[0];
    const ConeProbeResult rFoot = b.probe(settings, foot)[0];
    std::printf(
        "[cone %s] half-space AO, %zu cones: open floor %.3f (expected 1), wall foot %.3f "
        "(expected 0.5)\n",
        storeName(store), diffuseCones(set).size(), double(rOpen.ao), double(rFoot.ao));
    CHECK(rOpen.ao > 0.97f);
    // Tolerance 0.12: the cones partition the hemisphere coarsely (the icosahedron's five ring
    // cones put three on the wall's side), and the wall's edge is filtered over a voxel.
    CHECK(std::abs(rFoot.ao - 0.5f) < 0.12f);
  }
}

TEST_CASE("empty-space skipping gives the same light with fewer samples", "[gl][cone]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  const Scene scene = [] {
    Scene s = loadDefaultScene();
    s.voxels.depth = 6;
    return s;
  }();
  const Traced t = test::build(scene, store);
  const Grid& g = store == StoreKind::Dense ? t.dense.grid : t.voxels.octree.grid();
  std::vector<ConeProbe> probes;
  // Points on the floor and the walls of the box, with a glossy cone each.
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const glm::vec3 u((float(i) + 0.5f) / 8.0f, 0.02f, (float(j) + 0.5f) / 8.0f);
      probes.push_back({g.origin + u * g.extent, glm::vec3(0, 1, 0), glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)), 0.15f});
    }
  }
  ConeSettings on, off;
  off.skipEmpty = false;
  const std::vector<ConeProbeResult> a = t.probe(on, probes);
  const std::vector<ConeProbeResult> b = t.probe(off, probes);
  double diffuseDiff = 0.0, diffuseMax = 0.0, coneDiff = 0.0, coneMax = 0.0, aoDiff = 0.0;
  std::uint64_t samplesOn = 0, samplesOff = 0, skips = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diffuseDiff = std::max(diffuseDiff, double(glm::length(a[i].irradiance - b[i].irradiance)));
    diffuseMax = std::max(diffuseMax, double(glm::length(b[i].irradiance)));
    coneDiff = std::max(coneDiff, double(glm::length(a[i].coneRadiance - b[i].coneRadiance)));
    coneMax = std::max(coneMax, double(glm::length(b[i].coneRadiance)));
    aoDiff = std::max(aoDiff, double(std::abs(a[i].ao - b[i].ao)));
    samplesOn += a[i].samples;
    samplesOff += b[i].samples;
    skips += a[i].skips;
  }
  std::printf(
      "[cone %s] skipping on/off: largest difference diffuse %.5f of %.5f, glossy %.4f of "
      "%.4f, AO %.4f; samples %llu vs %llu, %llu empty nodes skipped\n",
      storeName(store), diffuseDiff, diffuseMax, coneDiff, coneMax, aoDiff,
      static_cast<unsigned long long>(samplesOn), static_cast<unsigned long long>(samplesOff),
      static_cast<unsigned long long>(skips));
  CHECK(diffuseMax > 0.0);
  CHECK(coneMax > 0.0);
  CHECK(skips > 0);
  CHECK(samplesOn < samplesOff);
  // Skipping leaves out only samples of empty nodes, which read 0, and keeps the positions of
  // the others: the results agree to float rounding (tolerance 1e-5 relative, 1e-5 AO).
  CHECK(diffuseDiff <= 1e-5 * diffuseMax);
  CHECK(coneDiff <= 1e-5 * coneMax);
  CHECK(aoDiff <= 1e-5);
}

TEST_CASE("light injection: a directional light gives the floor E cos(theta), reflected as albedo/pi",
          "[gl][cone][inject]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  const int depth = 5;
  PlaneScene s(depth, glm::vec3(0.5f, 0.25f, 0.75f), glm::vec3(0.0f));
  s.slab(1, 0, 8, glm::vec2(0.0f), glm::vec2(32.0f));  // the solid y < 8
  Light sun;
  sun.type = LightType::Directional;
  sun.intensity = 2.0f;  // W/m^2 at normal incidence
  sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  s.scene.lights.push_back(sun);
  const Traced t = test::build(s.scene, store);
  const std::vector<Injected> leaves = injectedPerLeaf(t);
  const float expected = 2.0f * -sun.direction.y;  // E cos(theta) on the floor's top
  const int R = 1 << depth;
  int lit = 0, worse = 0;
  for (int x = 2; x < R - 2; ++x) {
    for (int z = 2; z < R - 2; ++z) {
      const Injected& top = leaves[std::size_t(x + R * (7 + R * z))];
      if (!top.lit) continue;
      ++lit;
      worse += std::abs(top.irradiance.x - expected) > 0.01f * expected ? 1 : 0;
      // Below the top layer the light sees nothing.
      CHECK_FALSE(leaves[std::size_t(x + R * (5 + R * z))].lit);
    }
  }
  std::printf(
      "[inject %s] directional light: %d of %d top leaves lit, %d off E cos = %.3f by over 1%%\n",
      storeName(store), lit, (R - 4) * (R - 4), worse, double(expected));
  CHECK(lit == (R - 4) * (R - 4));  // every top leaf: texels, or the gathered light
  CHECK(worse == 0);
}

TEST_CASE("a lit surface's voxels reflect albedo / pi of the injected irradiance",
          "[gl][cone][inject]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  // One plane (a surface, not a solid: nothing unlit behind it), lit from straight above.
  const int depth = 5;
  const glm::vec3 albedo(0.5f, 0.25f, 0.75f);
  PlaneScene s(depth, albedo, glm::vec3(0.0f));
  s.plane(1, 7.5f, glm::vec2(0.0f), glm::vec2(32.0f));
  Light sun;
  sun.type = LightType::Directional;
  sun.intensity = 2.0f;
  sun.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  s.scene.lights.push_back(sun);
  const Traced t = test::build(s.scene, store);
  const glm::vec3 up(0, 1, 0);
  ConeSettings settings;
  const std::vector<ConeProbe> probe{{glm::vec3(16.0f, 12.0f, 16.0f), up, -up, 0.05f}};
  const ConeProbeResult r = t.probe(settings, probe)[0];
  // Premultiplied: what the cone gathers is L times the opacity it met.
  const glm::vec3 L = albedo / kPi * 2.0f;
  const glm::vec3 seen = r.coneRadiance / std::max(r.coneOpacity, 1e-6f);
  std::printf(
      "[inject %s] a narrow cone down at the lit plane sees %.4f %.4f %.4f (opacity %.3f), "
      "expected %.4f %.4f %.4f\n",
      storeName(store), double(seen.x), double(seen.y), double(seen.z), double(r.coneOpacity),
      double(L.x), double(L.y), double(L.z));
  CHECK(r.coneOpacity > 0.5f);
  // Tolerance 4%: R11G11B10 radiance (2-3%) and the albedo's 1/255 steps.
  CHECK(glm::all(glm::lessThan(glm::abs(seen - L), 0.04f * L)));
}

TEST_CASE("a light outside a closed box injects nothing inside it", "[gl][cone][inject]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  // Walls of 2 and 5 voxels around the cavity [11, 21)^3, a point light outside.
  const int depth = 5;
  std::vector<float> leaks;
  for (int wall : {2, 5}) {
    PlaneScene s(depth, glm::vec3(0.8f), glm::vec3(0.0f));
    const int lo = 11 - wall, hi = 21 + wall;
    for (int axis = 0; axis < 3; ++axis) {
      s.slab(axis, lo, 11, glm::vec2(float(lo)), glm::vec2(float(hi)));
      s.slab(axis, 21, hi, glm::vec2(float(lo)), glm::vec2(float(hi)));
    }
    Light lamp;
    lamp.type = LightType::Point;
    lamp.intensity = 50.0f;
    lamp.position = glm::vec3(29.0f, 30.0f, 28.5f);
    s.scene.lights.push_back(lamp);
    const Traced t = test::build(s.scene, store);
    const std::vector<Injected> leaves = injectedPerLeaf(t);
    const int R = 1 << depth;
    int outside = 0, inside = 0;
    for (int z = 0; z < R; ++z) {
      for (int y = 0; y < R; ++y) {
        for (int x = 0; x < R; ++x) {
          const Injected& i = leaves[std::size_t(x + R * (y + R * z))];
          if (!i.lit) continue;
          const bool interior = x > lo && x < hi - 1 && y > lo && y < hi - 1 && z > lo && z < hi - 1;
          (interior ? inside : outside) += 1;
        }
      }
    }
    // What the cones gather inside is light leaking through the walls' coarse levels (voxel
    // cone tracing's known failure), measured against what they gather outside the lit top
    // wall, facing it.
    ConeSettings settings;
    const glm::vec3 up(0, 1, 0);
    const std::vector<ConeProbe> probes{{glm::vec3(16.0f), up, up, 0.3f},
                                        {glm::vec3(16.0f, float(hi) + 1.5f, 16.0f), -up, -up, 0.3f}};
    const std::vector<ConeProbeResult> r = t.probe(settings, probes);
    const float leak = glm::length(r[0].irradiance) / std::max(glm::length(r[1].irradiance), 1e-9f);
    std::printf(
        "[inject %s] %d-voxel walls, point light outside: %d lit leaves outside, %d inside the "
        "outer layer; gathered at the centre: %.1f%% of outside (leaking)\n",
        storeName(store), wall, outside, inside, 100.0 * double(leak));
    CHECK(outside > 0);
    CHECK(inside == 0);  // exact: no texel reaches inside, and the shadow map hides the inside
    CHECK(glm::length(r[1].irradiance) > 0.0f);
    leaks.push_back(leak);
  }
  // Stated bounds on the leaking, as measured (docs/cone-tracing.md): thicker walls leak less.
  CHECK(leaks[1] < leaks[0]);
  CHECK(leaks[1] < 0.25f);
}

TEST_CASE("a glossy cone on a mirror-like floor shows the reflected box", "[gl][cone]") {
  const StoreKind store = GENERATE(StoreKind::Octree, StoreKind::Dense);
  INFO(storeName(store));
  const int depth = 5;
  PlaneScene s(depth, glm::vec3(0.5f), glm::vec3(0.0f));
  s.slab(1, 0, 4, glm::vec2(0.0f), glm::vec2(32.0f));  // the floor, y < 4
  // An emissive box [12, 20) x [10, 18) x [12, 20) above it.
  Material glow;
  glow.name = "glow";
  glow.albedo = glm::vec3(0.0f);
  glow.emission = glm::vec3(2.0f, 1.0f, 0.5f);
  s.scene.materials.push_back(glow);
  const std::size_t before = s.scene.meshes.back().materials.size();
  for (int axis = 0; axis < 3; ++axis) {
    const float lo = axis == 1 ? 10.0f : 12.0f, hi = axis == 1 ? 18.0f : 20.0f;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const glm::vec2 a(u == 1 ? 10.0f : 12.0f, v == 1 ? 10.0f : 12.0f);
    const glm::vec2 b(u == 1 ? 18.0f : 20.0f, v == 1 ? 18.0f : 20.0f);
    for (float c = lo + 0.5f; c < hi; c += 1.0f) s.plane(axis, c, a, b);
  }
  std::vector<std::uint32_t>& mats = s.scene.meshes.back().materials;
  for (std::size_t i = before; i < mats.size(); ++i) mats[i] = 1;
  const Traced t = test::build(s.scene, store);
  ConeSettings settings;
  const glm::vec3 up(0, 1, 0);
  const float aperture = glossyApertureRadians(0.1f);
  // Seen from (4, 12, 16) the floor point (10, 4, 16) reflects towards (16, 12, 16): the box.
  // The point (10, 4, 4) reflects towards (16, 12, -4): past it.
  const glm::vec3 eye(4.0f, 12.0f, 16.0f);
  const auto reflected = [&](glm::vec3 p) { return glm::reflect(glm::normalize(p - eye), up); };
  const glm::vec3 hitPoint(10.0f, 4.0f, 16.0f), missPoint(10.0f, 4.0f, 4.0f);
  const std::vector<ConeProbe> probes{{hitPoint, up, reflected(hitPoint), aperture},
                                      {missPoint, up, reflected(missPoint), aperture}};
  const std::vector<ConeProbeResult> r = t.probe(settings, probes);
  std::printf(
      "[cone %s] mirror floor: towards the box %.3f %.3f %.3f (emission 2, 1, 0.5), past it "
      "%.4f\n",
      storeName(store), double(r[0].coneRadiance.x), double(r[0].coneRadiance.y),
      double(r[0].coneRadiance.z), double(glm::length(r[1].coneRadiance)));
  // The narrow cone reaches the box's near face and stops there: its emission within 10%
  // (R11G11B10, the face's filtered edge); the other sees nothing.
  CHECK(glm::all(glm::lessThan(glm::abs(r[0].coneRadiance - glow.emission), 0.1f * glow.emission)));
  CHECK(glm::length(r[1].coneRadiance) < 0.01f);
}
