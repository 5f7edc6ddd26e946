// The cone tracer against closed-form values: a closed box whose walls all emit the same
// radiance gives irradiance pi * L at every inner point; solid half-spaces give known ambient
// occlusion; empty-space skipping changes nothing but the work done.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "GlTestContext.h"
#include "gi/ConeTracer.h"
#include "gi/RadiancePool.h"
#include "octree/OctreePipeline.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

using namespace svo;

namespace {

constexpr float kPi = 3.14159265358979f;

// A mesh of axis-aligned planes (one quad each), in a scene whose grid is the cube [0, R]^3
// of `depth`: voxel (i, j, k) is the unit cube at (i, j, k).
struct PlaneScene {
  Scene scene;
  explicit PlaneScene(int depth, glm::vec3 albedo, glm::vec3 emission) {
    Material m;
    m.name = "wall";
    m.albedo = albedo;
    m.emission = emission;
    scene.materials.push_back(m);
    scene.meshes.push_back({});
    scene.meshes.back().name = "planes";
    const float R = float(1 << depth);
    scene.voxels.depth = depth;
    Bounds b;
    b.extend(glm::vec3(0.0f));
    b.extend(glm::vec3(R));
    scene.voxels.bounds = b;
  }
  // The plane at coordinate c of `axis`, over [lo, hi] on the other two axes.
  void plane(int axis, float c, glm::vec2 lo, glm::vec2 hi) {
    Mesh& mesh = scene.meshes.back();
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const auto corner = [&](float a, float b) {
      glm::vec3 p;
      p[axis] = c;
      p[u] = a;
      p[v] = b;
      return p;
    };
    const auto base = std::uint32_t(mesh.positions.size());
    mesh.positions.push_back(corner(lo.x, lo.y));
    mesh.positions.push_back(corner(hi.x, lo.y));
    mesh.positions.push_back(corner(hi.x, hi.y));
    mesh.positions.push_back(corner(lo.x, hi.y));
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    mesh.materials.push_back(0);
    mesh.materials.push_back(0);
  }
  // Solid slab [from, to) of `axis`: a plane through the middle of every voxel layer.
  void slab(int axis, int from, int to, glm::vec2 lo, glm::vec2 hi) {
    for (int i = from; i < to; ++i) plane(axis, float(i) + 0.5f, lo, hi);
  }
};

struct Traced {
  SparseVoxels voxels;
  RadiancePool radiance;
};

Traced build(const Scene& scene) {
  static OctreePipeline pipeline(test::shaderLibrary());
  static RadianceBuilder builder(test::shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  Traced t{pipeline.build(geometry, makeGrid(scene, scene.voxels.depth), VoxelMode::Conservative,
                          profiler),
           {}};
  RadianceBuilder::prepare(t.voxels.octree, t.radiance);
  builder.run(t.voxels.octree, t.radiance, profiler);
  return t;
}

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
  CHECK_THROWS_WITH(parseConeSet("5"), Catch::Contains("cone set \"5\""));
  CHECK(glossyApertureRadians(0.0f) == Approx(kPi / 180.0f));
  CHECK(glossyApertureRadians(1.0f) == Approx(kPi / 2.0f));
}

TEST_CASE("inside a closed box of uniform emission the cones gather pi times the radiance",
          "[gl][cone]") {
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
  const Traced t = build(s.scene);
  ConeTracer tracer(test::shaderLibrary());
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
    const std::vector<ConeProbeResult> r = tracer.probe(t.voxels.octree, t.radiance, settings, probes);
    double worst = 0.0;
    for (const ConeProbeResult& p : r) {
      const glm::vec3 ratio = p.irradiance / (kPi * L);
      worst = std::max(worst, double(glm::max(glm::abs(ratio.x - 1.0f), glm::max(glm::abs(ratio.y - 1.0f), glm::abs(ratio.z - 1.0f)))));
      CHECK(p.ao < 0.1f);  // enclosed: what the cones do not see is the same shortfall
      CHECK(p.coneOpacity > 0.95f);
    }
    std::printf("[cone] closed box, %zu cones: irradiance within %.1f%% of pi L at %zu probes\n",
                diffuseCones(set).size(), 100.0 * worst, r.size());
    // Tolerance: 10%. The R11G11B10 radiance costs up to 3%; the rest is the opacity the wide
    // cones do not reach before they leave the grid (light leaking, 6-7% measured here).
    CHECK(worst < 0.10);
  }
}

TEST_CASE("solid half-spaces give the expected ambient occlusion", "[gl][cone]") {
  const int depth = 5;
  ConeTracer tracer(test::shaderLibrary());
  ConeSettings settings;
  settings.aoFalloff = 0.0f;  // plain visibility, for the closed form
  const glm::vec2 lo(0.0f), hi(32.0f);
  // A floor: the solid y < 12. A point on it sees the whole upper hemisphere: AO 1 (the
  // offset along the normal keeps the floor's own voxels out).
  PlaneScene floorOnly(depth, glm::vec3(0.5f), glm::vec3(0.0f));
  floorOnly.slab(1, 0, 12, lo, hi);
  const Traced a = build(floorOnly.scene);
  // A floor and a wall, the solid x < 12 as well: a point on the floor at the wall's foot has
  // half of its cosine-weighted hemisphere blocked: AO 1/2.
  PlaneScene corner(depth, glm::vec3(0.5f), glm::vec3(0.0f));
  corner.slab(1, 0, 12, lo, hi);
  corner.slab(0, 0, 12, glm::vec2(12.0f, 0.0f), glm::vec2(32.0f, 32.0f));
  const Traced b = build(corner.scene);
  const glm::vec3 up(0, 1, 0);
  const std::vector<ConeProbe> open{{glm::vec3(20.0f, 12.0f, 16.0f), up, up, 0.3f}};
  const std::vector<ConeProbe> foot{{glm::vec3(12.0f, 12.0f, 16.0f), up, up, 0.3f}};
  for (ConeSet set : {ConeSet::NormalPlusSix, ConeSet::Icosahedron}) {
    settings.set = set;
    const ConeProbeResult rOpen = tracer.probe(a.voxels.octree, a.radiance, settings, open)[0];
    const ConeProbeResult rFoot = tracer.probe(b.voxels.octree, b.radiance, settings, foot)[0];
    std::printf("[cone] half-space AO, %zu cones: open floor %.3f (expected 1), wall foot %.3f "
                "(expected 0.5)\n",
                diffuseCones(set).size(), double(rOpen.ao), double(rFoot.ao));
    CHECK(rOpen.ao > 0.97f);
    // Tolerance 0.12: the cones partition the hemisphere coarsely (the icosahedron's five ring
    // cones put three on the wall's side), and the wall's edge is filtered over a voxel.
    CHECK(std::abs(rFoot.ao - 0.5f) < 0.12f);
  }
}

TEST_CASE("empty-space skipping gives the same light with fewer samples", "[gl][cone]") {
  const Scene scene = [] {
    Scene s = loadDefaultScene();
    s.voxels.depth = 6;
    return s;
  }();
  const Traced t = build(scene);
  ConeTracer tracer(test::shaderLibrary());
  const Grid& g = t.voxels.octree.grid;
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
  const std::vector<ConeProbeResult> a = tracer.probe(t.voxels.octree, t.radiance, on, probes);
  const std::vector<ConeProbeResult> b = tracer.probe(t.voxels.octree, t.radiance, off, probes);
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
  std::printf("[cone] skipping on/off: largest difference diffuse %.5f of %.5f, glossy %.4f of "
              "%.4f, AO %.4f; samples %llu vs %llu, %llu empty nodes skipped\n",
              diffuseDiff, diffuseMax, coneDiff, coneMax, aoDiff,
              static_cast<unsigned long long>(samplesOn),
              static_cast<unsigned long long>(samplesOff), static_cast<unsigned long long>(skips));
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
