// The GPU voxelization against the CPU reference fragment for fragment, on geometry whose
// faces, edges and vertices lie exactly on voxel faces: what a mirror-symmetric mesh hits at
// every depth, because the grid is centred on its bounds. Before the rasterizer's margin and
// the `precise` arithmetic (docs/voxelization.md, "Ties"), the GPU lost thousands of such
// (triangle, voxel) pairs here while the voxel sets still agreed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <random>

#include "GlTestContext.h"
#include "SharedScene.h"
#include "TestMeshes.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "voxelize/Grid.h"
#include "voxelize/ReferenceValues.h"
#include "voxelize/VoxelCompare.h"

using namespace svo;

namespace {

// One material per triangle whose albedo holds the triangle's index in its three RGB bytes,
// so that a GPU fragment names its triangle.
Scene taggedScene(const std::vector<glm::vec3>& positions) {
  Scene scene = test::sceneFromTriangles(positions);
  const std::uint32_t n = std::uint32_t(positions.size() / 3);
  REQUIRE(n < (1u << 24));
  scene.materials.clear();
  for (std::uint32_t t = 0; t < n; ++t) {
    Material m;
    m.albedo = glm::vec3(float(t & 255u), float((t >> 8) & 255u), float(t >> 16)) / 255.0f;
    scene.materials.push_back(m);
    scene.meshes[0].materials[t] = t;
  }
  return scene;
}

struct PairComparison {
  std::size_t gpu = 0, cpu = 0, onlyGpu = 0, onlyCpu = 0;
  std::size_t ties = 0;            // reference pairs that touch only within 1e-5 of a voxel
  std::size_t normalsEqual = 0;    // matched pairs with bit-identical packed normals
  int maxNormalSteps = 0;          // largest snorm difference of a matched pair, in steps
  std::size_t emissionDiffer = 0;  // matched pairs whose packed emission differs
};

std::uint64_t pairKey(std::uint32_t position, std::uint32_t triangle) {
  return std::uint64_t(position) << 32 | triangle;
}

// The GPU's (triangle, voxel) pairs, decoded from the tagged albedo, against the reference's,
// and the packed normal and emission of every pair found on both sides.
PairComparison comparePairs(const std::vector<glm::vec3>& positions, const Grid& grid,
                            VoxelMode mode, const Material& material = Material{}) {
  Scene scene = taggedScene(positions);
  for (Material& m : scene.materials) m.emission = material.emission;
  const test::GpuVoxels gpu = test::voxelizeOnGpu(scene, grid, mode);
  const TriangleSoup soup = flatten(scene);
  const std::vector<glm::vec3> tris = toGridSpace(soup.positions, grid);
  ReferenceOptions options;
  options.mode = mode;
  const ReferenceResult cpu = voxelizeReference(tris, grid.resolution(), options);
  const ReferenceValues values = referenceValues(scene, soup, tris, cpu, mode);

  std::vector<std::pair<std::uint64_t, shared::VoxelFragment>> g, c;
  for (const auto& f : gpu.fragments) g.emplace_back(pairKey(f.position, f.albedo & 0xffffffu), f);
  for (std::size_t i = 0; i < cpu.fragments.size(); ++i) {
    c.emplace_back(pairKey(cpu.fragments[i].position, cpu.fragments[i].triangle),
                   values.fragments[i]);
  }
  const auto less = [](const auto& a, const auto& b) { return a.first < b.first; };
  std::sort(g.begin(), g.end(), less);
  std::sort(c.begin(), c.end(), less);
  PairComparison out;
  out.gpu = g.size();
  out.cpu = c.size();
  std::size_t i = 0, j = 0;
  while (i < g.size() || j < c.size()) {
    if (j == c.size() || (i < g.size() && g[i].first < c[j].first)) {
      ++out.onlyGpu, ++i;
    } else if (i == g.size() || c[j].first < g[i].first) {
      ++out.onlyCpu, ++j;
    } else {
      const glm::vec4 a = shared::unpackSnorm4x8(g[i].second.normal);
      const glm::vec4 b = shared::unpackSnorm4x8(c[j].second.normal);
      const glm::vec4 steps = glm::round(glm::abs(a - b) * 127.0f);
      out.maxNormalSteps = std::max({out.maxNormalSteps, int(steps.x), int(steps.y), int(steps.z)});
      out.normalsEqual += g[i].second.normal == c[j].second.normal ? 1 : 0;
      out.emissionDiffer += g[i].second.emission != c[j].second.emission ? 1 : 0;
      ++i, ++j;
    }
  }
  for (const ReferenceFragment& f : cpu.fragments) {
    const glm::vec3* t = &tris[3 * std::size_t(f.triangle)];
    const glm::ivec3 v(shared::svoUnpackPosition(f.position));
    if (!triangleTouchesVoxel(t[0], t[1], t[2], v, mode, -1e-5f)) ++out.ties;
  }
  return out;
}

void checkPairs(const PairComparison& p, const char* name, const Grid& grid, VoxelMode mode) {
  std::printf(
      "[voxelize pairs %s %d^3 %s] gpu %zu cpu %zu | only gpu %zu only cpu %zu | ties %zu "
      "| normals bit-equal %zu, max %d snorm steps | emission differs %zu\n",
      name, grid.resolution(), mode == VoxelMode::Conservative ? "conservative" : "thin", p.gpu,
      p.cpu, p.onlyGpu, p.onlyCpu, p.ties, p.normalsEqual, p.maxNormalSteps, p.emissionDiffer);
  INFO(name << " at " << grid.resolution() << "^3: GPU and reference (triangle, voxel) pairs");
  CHECK(p.cpu > 0);
  CHECK(p.onlyGpu == 0);
  CHECK(p.onlyCpu == 0);
  CHECK(p.gpu == p.cpu);
  // One step of RGBA8 snorm: the rounding of packSnorm4x8 ties is the driver's choice.
  CHECK(p.maxNormalSteps <= 1);
  CHECK(p.emissionDiffer == 0);
}

// Random triangles with vertices on the lattice of multiples of 1/16 of [0, 1]^3: in a unit
// grid of 16^3 or more, every vertex is a voxel corner and edges and faces run through voxel
// edges and corners.
std::vector<glm::vec3> latticeTriangles(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pos(1, 15);
  std::uniform_int_distribution<int> step(-4, 4);
  std::vector<glm::vec3> out;
  while (out.size() < 3 * std::size_t(count)) {
    const glm::ivec3 a(pos(rng), pos(rng), pos(rng));
    const glm::ivec3 b = glm::clamp(a + glm::ivec3(step(rng), step(rng), step(rng)), 0, 16);
    const glm::ivec3 c = glm::clamp(a + glm::ivec3(step(rng), step(rng), step(rng)), 0, 16);
    if (glm::cross(glm::vec3(b - a), glm::vec3(c - a)) == glm::vec3(0.0f)) continue;
    for (const glm::ivec3& v : {a, b, c}) out.push_back(glm::vec3(v) / 16.0f);
  }
  return out;
}

Grid unitGrid(int depth) {
  Grid g;
  g.depth = depth;
  g.origin = glm::vec3(0.0f);
  g.extent = 1.0f;
  return g;
}

// The Stanford bunny made mirror-symmetric about x = 0 as a modelled symmetric mesh is: moved
// so that its bounds are centred on x = 0, vertices within 1 % of the width of the plane put
// on it, and the mirror image added. The fitted grid is centred on x = 0, so those vertices
// and their edges lie on the voxel face x = R / 2 at every depth.
// Empty where the shared scene is missing (after a warning).
std::vector<glm::vec3> symmetricBunny() {
  const auto bunny = test::sharedScene("bunny/stanford-bunny.obj");
  if (!bunny) return {};
  const TriangleSoup soup = flatten(*bunny);
  Bounds b;
  for (const glm::vec3& p : soup.positions) b.extend(p);
  const float cx = b.center().x, snap = 0.01f * b.size().x;
  std::vector<glm::vec3> out;
  for (glm::vec3 p : soup.positions) {
    p.x -= cx;
    if (std::abs(p.x) < snap) p.x = 0.0f;
    out.push_back(p);
  }
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; i += 3) {
    for (std::size_t k : {0, 2, 1})
      out.push_back(glm::vec3(-out[i + k].x, out[i + k].y, out[i + k].z));
  }
  return out;
}

}  // namespace

TEST_CASE("GPU fragments are the reference's pairs on voxel-face-aligned geometry, 16^3 to 128^3",
          "[gl][voxelize]") {
  const auto lattice = latticeTriangles(300, 1);
  const auto sphere = test::icosphere(3, glm::vec3(0.5f), 0.4f);  // centred: symmetric
  const auto cube = test::box(glm::vec3(0.25f), glm::vec3(0.75f));
  std::size_t ties = 0;
  for (int depth : {4, 5, 6, 7}) {
    const Grid grid = unitGrid(depth);
    for (VoxelMode mode : {VoxelMode::Conservative, VoxelMode::Thin}) {
      const PairComparison a = comparePairs(lattice, grid, mode);
      checkPairs(a, "lattice", grid, mode);
      const PairComparison b = comparePairs(sphere, grid, mode);
      checkPairs(b, "centred icosphere", grid, mode);
      const PairComparison c = comparePairs(cube, grid, mode);
      checkPairs(c, "box on voxel faces", grid, mode);
      ties += a.ties + b.ties + c.ties;
    }
  }
  // The geometry does hit ties: pairs that touch only at a face, edge or corner.
  CHECK(ties > 10000);
}

TEST_CASE("GPU fragments are the reference's pairs on a symmetric mesh in its fitted grid",
          "[gl][voxelize]") {
  // An icosphere around the origin: its vertices on the planes x, y, z = 0 map to the grid's
  // centre planes (exactly R / 2 here, after the world-to-grid rounding).
  const auto sphere = test::icosphere(3, glm::vec3(0.0f), 1.0f);
  Material glowing;
  glowing.emission = glm::vec3(3.0f, 1.5f, 0.25f);
  for (int depth : {5, 6, 7}) {
    const Grid grid = makeGrid(test::sceneFromTriangles(sphere), depth);
    for (VoxelMode mode : {VoxelMode::Conservative, VoxelMode::Thin}) {
      checkPairs(comparePairs(sphere, grid, mode, glowing), "icosphere (fitted grid)", grid, mode);
    }
  }
}

TEST_CASE("GPU fragment counts and values per voxel equal the reference's on a symmetric bunny",
          "[gl][voxelize]") {
  const std::vector<glm::vec3> triangles = symmetricBunny();
  if (triangles.empty()) return;
  const Scene scene = test::sceneFromTriangles(triangles);
  const TriangleSoup soup = flatten(scene);
  for (int depth : {5, 6, 7}) {
    const Grid grid = makeGrid(scene, depth);
    const std::vector<glm::vec3> tris = toGridSpace(soup.positions, grid);
    std::size_t onPlane = 0;
    const float centre = grid.toGrid(glm::vec3(0.0f)).x;
    for (const glm::vec3& p : tris) onPlane += p.x == centre ? 1 : 0;
    const test::GpuVoxels gpu = test::voxelizeOnGpu(scene, grid, VoxelMode::Conservative);
    const ReferenceResult cpu = voxelizeReference(tris, grid.resolution(), {});
    const ReferenceValues values = referenceValues(scene, soup, tris, cpu);
    const VoxelComparison cmp =
        compareWithReference(gpu.fragments, cpu, &values, tris, VoxelMode::Conservative);
    std::printf("[voxelize symmetric bunny %d^3] %zu vertices on the centre plane x = %.9g | %s\n",
                grid.resolution(), onPlane, double(centre), cmp.summary().c_str());
    INFO("symmetric bunny at " << grid.resolution() << "^3: " << cmp.summary());
    CHECK(onPlane > 1000);
    CHECK(cmp.valueVoxels == cmp.cpuVoxels);
    CHECK(cmp.countVoxels == 0);
    CHECK(cmp.gpuFragments == cmp.cpuFragments);
    CHECK(cmp.valueOver == 0);
    CHECK(cmp.exact());
  }
}

TEST_CASE("compareWithReference counts fragments per voxel and holds values to one step",
          "[cpu][voxelize]") {
  const std::vector<glm::vec3> tris{{1.0f, 1.0f, 4.0f}, {9.0f, 1.5f, 4.0f}, {2.0f, 8.0f, 4.0f},
                                    {1.0f, 1.0f, 4.0f}, {2.0f, 8.0f, 4.0f}, {1.0f, 8.0f, 7.0f}};
  const Scene scene = test::sceneFromTriangles(tris);
  const TriangleSoup soup = flatten(scene);
  const ReferenceResult cpu = voxelizeReference(tris, 16);
  const ReferenceValues values = referenceValues(scene, soup, tris, cpu);
  const auto compare = [&](const std::vector<shared::VoxelFragment>& gpu) {
    return compareWithReference(gpu, cpu, &values, tris, VoxelMode::Conservative);
  };
  // The reference against itself, in another order: equal.
  std::vector<shared::VoxelFragment> same = values.fragments;
  std::reverse(same.begin(), same.end());
  const VoxelComparison equal = compare(same);
  INFO(equal.summary());
  CHECK(equal.exact());
  CHECK(equal.valueVoxels == cpu.voxels.size());
  CHECK(equal.maxNormal == 0.0f);

  // A voxel with two fragments (on the shared edge) that loses one: the voxel sets still
  // agree, the counts do not.
  std::size_t shared = 0;
  while (shared + 1 < cpu.fragments.size() &&
         cpu.fragments[shared].position != cpu.fragments[shared + 1].position) {
    ++shared;
  }
  REQUIRE(shared + 1 < cpu.fragments.size());
  std::vector<shared::VoxelFragment> lost = values.fragments;
  lost.erase(lost.begin() + std::ptrdiff_t(shared));
  const VoxelComparison l = compare(lost);
  CHECK(l.onlyGpu + l.onlyCpu == 0);
  CHECK(l.countVoxels == 1);
  CHECK(l.countFragments == 1);
  CHECK_FALSE(l.exact());
  std::vector<shared::VoxelFragment> extra = values.fragments;
  extra.push_back(extra.front());
  CHECK(compare(extra).countVoxels == 1);
  CHECK_FALSE(compare(extra).exact());

  // Values of a voxel with one fragment: one step of a format is within the tolerance, two
  // are not.
  std::size_t single = 0;
  const auto count = [&](std::uint32_t p) {
    return std::count_if(cpu.fragments.begin(), cpu.fragments.end(),
                         [&](const ReferenceFragment& f) { return f.position == p; });
  };
  while (single < cpu.fragments.size() && count(cpu.fragments[single].position) != 1) ++single;
  REQUIRE(single < cpu.fragments.size());
  const auto nudged = [&](int albedoSteps, int normalSteps) {
    std::vector<shared::VoxelFragment> v = values.fragments;
    glm::vec4 a = shared::unpackUnorm4x8(v[single].albedo);
    a.x += float(albedoSteps) / 255.0f;
    v[single].albedo = shared::packUnorm4x8(a);
    glm::vec4 n = shared::unpackSnorm4x8(v[single].normal);
    n.x += float(normalSteps) / 127.0f;
    v[single].normal = shared::packSnorm4x8(n);
    return compare(v);
  };
  CHECK(nudged(1, 0).valueOver == 0);
  CHECK(nudged(1, 0).maxAlbedo > 0.0f);
  CHECK(nudged(0, 1).valueOver == 0);
  CHECK(nudged(2, 0).valueOver == 1);
  CHECK_FALSE(nudged(0, 2).exact());
  CHECK(nudged(0, 2).countVoxels == 0);
}
