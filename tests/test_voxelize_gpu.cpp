// The GPU voxelization pass against the CPU reference, fragment for fragment.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "GlTestContext.h"
#include "SharedScene.h"
#include "TestMeshes.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "voxelize/Grid.h"
#include "voxelize/ReferenceValues.h"
#include "voxelize/VoxelCompare.h"
#include "voxelize/VoxelSet.h"

using namespace svo;

namespace {

// Voxelizes on both sides and checks that the GPU fragment list is the reference's: the same
// voxels, the same number of fragments in every voxel (so the same total), and mean values per
// voxel within one step of their packed formats (RGBA8 albedo and normal, RGB9E5 emission).
// Nothing is excused as a boundary case; the ties the case exercised are printed.
VoxelComparison compareScene(const Scene& scene, const Grid& grid, VoxelMode mode,
                             const char* name) {
  const test::GpuVoxels gpu = test::voxelizeOnGpu(scene, grid, mode);
  const TriangleSoup soup = flatten(scene);
  const std::vector<glm::vec3> tris = toGridSpace(soup.positions, grid);
  ReferenceOptions options;
  options.mode = mode;
  const ReferenceResult cpu = voxelizeReference(tris, grid.resolution(), options);
  const ReferenceValues values = referenceValues(scene, soup, tris, cpu, mode);
  const VoxelComparison cmp = compareWithReference(gpu.fragments, cpu, &values, tris, mode);
  std::printf("[voxelize %s %d^3 %s] %s\n", name, grid.resolution(),
              mode == VoxelMode::Conservative ? "conservative" : "thin", cmp.summary().c_str());
  INFO(name << ": " << cmp.summary());
  CHECK(gpu.counted == gpu.fragments.size());
  if (mode == VoxelMode::Conservative) CHECK(cmp.gpuVoxels > 0);
  CHECK(cmp.onlyGpu == 0);
  CHECK(cmp.onlyCpu == 0);
  CHECK(cmp.gpuFragments == cmp.cpuFragments);
  CHECK(cmp.countVoxels == 0);
  CHECK(cmp.valueVoxels == cmp.cpuVoxels);
  CHECK(cmp.valueOver == 0);
  return cmp;
}

std::vector<glm::vec3> randomTriangles(int count, float minSize, float maxSize, float range,
                                       unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(1.0f, range - 1.0f);
  std::uniform_real_distribution<float> size(minSize, maxSize);
  std::normal_distribution<float> dir(0.0f, 1.0f);
  std::vector<glm::vec3> out;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 c(pos(rng), pos(rng), pos(rng));
    for (int k = 0; k < 3; ++k) {
      out.push_back(c + glm::normalize(glm::vec3(dir(rng), dir(rng), dir(rng))) * size(rng));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("GPU conservative voxelization equals the reference on single triangles",
          "[gl][voxelize]") {
  const Grid grid = test::identityGrid(4);
  for (VoxelMode mode : {VoxelMode::Conservative, VoxelMode::Thin}) {
    SECTION(mode == VoxelMode::Conservative ? "conservative" : "thin") {
      // Axis-aligned, in the middle of a voxel layer and exactly on a voxel face.
      compareScene(
          test::sceneFromTriangles({{1.2f, 1.3f, 3.5f}, {12.7f, 1.4f, 3.5f}, {2.1f, 10.9f, 3.5f}}),
          grid, mode, "axis-aligned");
      compareScene(
          test::sceneFromTriangles({{1.2f, 1.3f, 4.0f}, {12.7f, 1.4f, 4.0f}, {2.1f, 10.9f, 4.0f}}),
          grid, mode, "on a face");
      // At 45 degrees to two axes.
      compareScene(
          test::sceneFromTriangles({{1.0f, 1.0f, 1.0f}, {14.0f, 1.0f, 14.0f}, {1.0f, 14.0f, 1.0f}}),
          grid, mode, "45 degrees");
      // A general orientation.
      compareScene(
          test::sceneFromTriangles({{0.3f, 2.2f, 9.1f}, {13.9f, 5.4f, 1.7f}, {6.6f, 14.8f, 12.2f}}),
          grid, mode, "oblique");
    }
  }
}

TEST_CASE("GPU voxelization equals the reference on tiny triangles and slivers", "[gl][voxelize]") {
  const Grid grid = test::identityGrid(5);
  // Smaller than a voxel.
  const auto tiny = randomTriangles(400, 0.02f, 0.4f, 32.0f, 11);
  // Slivers: long and very thin, in random orientations.
  std::vector<glm::vec3> slivers;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(2.0f, 30.0f);
  std::normal_distribution<float> dir(0.0f, 1.0f);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 a(pos(rng), pos(rng), pos(rng));
    const glm::vec3 d = glm::normalize(glm::vec3(dir(rng), dir(rng), dir(rng)));
    const glm::vec3 side = glm::normalize(glm::cross(d, glm::vec3(dir(rng), dir(rng), dir(rng))));
    const float width = i % 2 == 0 ? 1e-3f : 0.05f;
    slivers.push_back(a);
    slivers.push_back(glm::clamp(a + d * 12.0f, glm::vec3(0.5f), glm::vec3(31.5f)));
    slivers.push_back(a + d * 6.0f + side * width);
  }
  // A corner point shared by eight voxels, and a sub-voxel triangle inside one voxel.
  const std::vector<glm::vec3> corner{{8.0f, 8.0f, 8.0f}, {8.2f, 8.0f, 8.0f}, {8.0f, 8.2f, 8.0f}};
  const std::vector<glm::vec3> inside{{3.2f, 3.2f, 3.3f}, {3.7f, 3.3f, 3.6f}, {3.4f, 3.8f, 3.5f}};
  for (VoxelMode mode : {VoxelMode::Conservative, VoxelMode::Thin}) {
    compareScene(test::sceneFromTriangles(tiny), grid, mode, "tiny");
    compareScene(test::sceneFromTriangles(slivers), grid, mode, "slivers");
    compareScene(test::sceneFromTriangles(corner), grid, mode, "corner");
  }
  const VoxelComparison one = compareScene(test::sceneFromTriangles(inside), grid,
                                           VoxelMode::Conservative, "inside one voxel");
  CHECK(one.gpuVoxels == 1);
}

TEST_CASE("GPU voxelization equals the reference on the default Cornell box at 64^3",
          "[gl][voxelize]") {
  const Scene scene = loadDefaultScene();
  const Grid grid = makeGrid(scene, 6);
  compareScene(scene, grid, VoxelMode::Conservative, "cornell-box (default)");
  compareScene(scene, grid, VoxelMode::Thin, "cornell-box (default)");
}

TEST_CASE("GPU voxelization equals the reference on the Stanford bunny at 128^3",
          "[gl][voxelize]") {
  const auto loaded = test::sharedScene("bunny/stanford-bunny.obj");
  if (!loaded) return;
  const Scene& scene = *loaded;
  const Grid grid = makeGrid(scene, 7);
  compareScene(scene, grid, VoxelMode::Conservative, "bunny");
}

TEST_CASE("GPU thin voxelization leaves no 6-connected hole in closed meshes", "[gl][voxelize]") {
  const Grid grid = test::identityGrid(5);
  const std::vector<std::vector<glm::vec3>> meshes{
      test::icosphere(3, glm::vec3(16.1f, 15.7f, 16.3f), 10.3f),
      test::torus(9.0f, 4.0f, 48, 24, glm::vec3(16.2f, 16.1f, 15.8f))};
  for (const auto& mesh : meshes) {
    const test::GpuVoxels gpu =
        test::voxelizeOnGpu(test::sceneFromTriangles(mesh), grid, VoxelMode::Thin);
    const DenseOccupancy occupancy(grid.resolution(), distinctPositions(gpu.fragments));
    const std::size_t enclosed = countEnclosedEmpty6(occupancy);
    std::printf("[voxelize thin closed mesh] %zu voxels, %zu enclosed empty cells\n",
                occupancy.count(), enclosed);
    CHECK(enclosed > 100);
  }
  // The check can fail: with a cap of triangles missing, the inside leaks.
  const glm::vec3 centre(16.1f, 15.7f, 16.3f);
  const auto sphere = test::icosphere(3, centre, 10.3f);
  std::vector<glm::vec3> open;
  for (std::size_t t = 0; t < sphere.size(); t += 3) {
    const glm::vec3 c = (sphere[t] + sphere[t + 1] + sphere[t + 2]) / 3.0f;
    if (c.z - centre.z > 8.5f) continue;  // a hole a few voxels wide at the top
    open.insert(open.end(), {sphere[t], sphere[t + 1], sphere[t + 2]});
  }
  REQUIRE(open.size() < sphere.size());
  const test::GpuVoxels leaky =
      test::voxelizeOnGpu(test::sceneFromTriangles(open), grid, VoxelMode::Thin);
  CHECK(countEnclosedEmpty6(
            DenseOccupancy(grid.resolution(), distinctPositions(leaky.fragments))) == 0);
}

TEST_CASE("voxel fragments carry the material's albedo, emission and the normal",
          "[gl][voxelize]") {
  const Grid grid = test::identityGrid(4);
  Material m;
  m.albedo = glm::vec3(0.2f, 0.4f, 0.6f);
  m.emission = glm::vec3(17.0f, 12.0f, 4.0f);
  const std::vector<glm::vec3> tri{{1.0f, 2.0f, 3.0f}, {14.0f, 3.0f, 5.0f}, {4.0f, 13.0f, 9.0f}};
  Scene scene = test::sceneFromTriangles(tri, m);
  const glm::vec3 n = glm::normalize(glm::cross(tri[1] - tri[0], tri[2] - tri[0]));
  const test::GpuVoxels gpu = test::voxelizeOnGpu(scene, grid, VoxelMode::Conservative);
  REQUIRE(gpu.fragments.size() > 50);
  // The albedo's rgb is the material's; its alpha is the voxel's coverage by the triangle
  // (svoVoxelCoverage): over all fragments, the triangle's area projected along its dominant
  // axis (z here), in voxel faces, within the 8-bit rounding of each fragment's.
  const glm::vec3 cr = glm::cross(tri[1] - tri[0], tri[2] - tri[0]);
  const double projected = 0.5 * double(std::fabs(cr.z));
  REQUIRE(std::fabs(cr.z) >= std::max(std::fabs(cr.x), std::fabs(cr.y)));
  double coverage = 0.0;
  for (const auto& f : gpu.fragments) {
    CHECK((f.albedo & 0xFFFFFFu) == (shared::packUnorm4x8(glm::vec4(m.albedo, 1.0f)) & 0xFFFFFFu));
    coverage += double(f.albedo >> 24u) / 255.0;
    const glm::vec3 e = shared::svoUnpackRgb9e5(f.emission);
    CHECK(glm::length(e - m.emission) < 17.0f / 256.0f);  // 9-bit mantissa
    const glm::vec3 fn(shared::unpackSnorm4x8(f.normal));
    CHECK(glm::length(fn - n) < 0.02f);  // 8-bit snorm
    const glm::uvec3 p = shared::svoUnpackPosition(f.position);
    CHECK(glm::all(glm::lessThan(p, glm::uvec3(16))));
  }
  CHECK(std::fabs(coverage - projected) <= 0.5 / 255.0 * double(gpu.fragments.size()) + 1e-4);
  // A texture multiplies the albedo: a one-texel pure red texture keeps only the red part.
  scene.textures.push_back(Texture{"red", 1, 1, {255, 0, 0, 255}});
  scene.materials[0].texture = 0;
  const test::GpuVoxels red = test::voxelizeOnGpu(scene, grid, VoxelMode::Conservative);
  REQUIRE(!red.fragments.empty());
  for (const auto& f : red.fragments) {
    CHECK((f.albedo & 0xFFFFFFu) ==
          (shared::packUnorm4x8(glm::vec4(m.albedo.x, 0.0f, 0.0f, 1.0f)) & 0xFFFFFFu));
  }
}

TEST_CASE("the fragment list is sized by the counting pass", "[gl][voxelize]") {
  const auto tris = randomTriangles(300, 0.5f, 6.0f, 64.0f, 3);
  const test::GpuVoxels gpu = test::voxelizeOnGpu(test::sceneFromTriangles(tris),
                                                  test::identityGrid(6), VoxelMode::Conservative);
  CHECK(gpu.counted == gpu.fragments.size());
  CHECK(gpu.counted > 1000);
  // Nothing outside the grid is written even when geometry pokes out of it.
  std::vector<glm::vec3> big{{-5.0f, -5.0f, 8.2f}, {70.0f, -3.0f, 8.4f}, {-2.0f, 75.0f, 8.1f}};
  const test::GpuVoxels clipped = test::voxelizeOnGpu(
      test::sceneFromTriangles(big), test::identityGrid(5), VoxelMode::Conservative);
  CHECK(clipped.counted == clipped.fragments.size());
  for (const auto& f : clipped.fragments) {
    CHECK(glm::all(glm::lessThan(shared::svoUnpackPosition(f.position), glm::uvec3(32))));
  }
  // The triangle covers the whole 32 x 32 layer z = 8.
  CHECK(distinctPositions(clipped.fragments).size() == 32 * 32);
  compareScene(test::sceneFromTriangles(big), test::identityGrid(5), VoxelMode::Conservative,
               "partly outside");
}

TEST_CASE("grid depth outside 4..10 is rejected with a clear error", "[cpu][voxelize]") {
  Scene scene = test::sceneFromTriangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  CHECK_THROWS_WITH(makeGrid(scene, 3), Catch::Contains("depth 3") && Catch::Contains("4 to 10"));
  CHECK_THROWS_WITH(makeGrid(scene, 11), Catch::Contains("depth 11"));
  const Grid g = makeGrid(scene, 5);
  CHECK(g.resolution() == 32);
  CHECK(g.origin.x < 0.0f);  // the margin
  CHECK(g.extent > 1.0f);
  CHECK(g.toGrid(g.origin + glm::vec3(g.extent)).x == Approx(32.0f));
}
