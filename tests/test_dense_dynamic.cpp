// Dynamic geometry in the dense store, the seed thesis's way (DenseDynamic): after every
// update the store equals one filled from scratch with the static and the dynamic fragments
// together, texel for texel (voxel maps, index occupancy, occupancy pyramid); with the dynamic
// object gone it is the static store again.
#include <catch2/catch.hpp>

#include <cstdio>

#include "DenseTestUtil.h"
#include "demo/DemoScene.h"
#include "dense/DenseDynamic.h"
#include "dense/DenseReadback.h"
#include "scene/SceneLoader.h"

using namespace svo;

namespace {

FragmentList voxelizePart(const Scene& scene, const Grid& grid, MeshFilter filter) {
  static VoxelizePass voxelize(test::shaderLibrary());
  const TriangleSoup soup = flatten(scene, filter);
  Profiler profiler(false);
  if (soup.size() == 0) {
    FragmentList empty;
    empty.grid = grid;
    return empty;
  }
  const GpuGeometry geometry(scene, soup);
  return voxelize.run(geometry, grid, VoxelMode::Conservative, profiler);
}

// Texels that differ between two stores of the same grid (every level of the occupancy).
std::size_t differences(const DenseStore& a, const DenseStore& b) {
  const int n = a.resolution();
  std::size_t d = 0;
  for (const auto member : {&DenseStore::albedo, &DenseStore::normal, &DenseStore::emission}) {
    const DenseLevel x = readDenseLevel(a.*member, n, 0), y = readDenseLevel(b.*member, n, 0);
    for (std::size_t i = 0; i < x.texels.size(); ++i) d += x.texels[i] != y.texels[i] ? 1 : 0;
  }
  const std::vector<std::uint32_t> ia = readDenseIntegers(a.index, n, 0),
                                   ib = readDenseIntegers(b.index, n, 0);
  for (std::size_t i = 0; i < ia.size(); ++i) d += (ia[i] != 0u) != (ib[i] != 0u) ? 1 : 0;
  for (int level = 0; level <= a.depth(); ++level) {
    const auto oa = readDenseIntegers(a.occupancy, n >> level, level),
               ob = readDenseIntegers(b.occupancy, n >> level, level);
    for (std::size_t i = 0; i < oa.size(); ++i) d += oa[i] != ob[i] ? 1 : 0;
  }
  return d;
}

}  // namespace

TEST_CASE("a dense update equals a fresh fill of the static and dynamic fragments",
          "[gl][dense][dynamic]") {
  demo::DemoScene demo = demo::prepareDemoScene(loadDefaultScene());
  REQUIRE_FALSE(demo.dynamicMeshes.empty());
  const Grid grid = makeGrid(demo.scene, 5);
  const FragmentList staticList = voxelizePart(demo.scene, grid, MeshFilter::Static);
  Profiler profiler(false);
  DenseBuildOptions options;
  options.dynamic = true;
  options.extraSlots = 16;  // small, so that the first update grows the slot buffers
  DenseStore store = test::denseBuilder().build(grid, {&staticList}, profiler, options);
  const std::uint32_t staticVoxels = store.voxelCount;
  DenseDynamic dynamic(test::denseBuilder());
  dynamic.setStatic(store);
  // Below a voxel, about one, and several; then the object gone.
  for (float step : {0.0f, 0.003f, 0.02f, 0.3f, -1.0f}) {
    FragmentList dynamicList;
    if (step >= 0.0f) {
      demo.place(demo.towards * step);
      dynamicList = voxelizePart(demo.scene, grid, MeshFilter::Dynamic);
    } else {
      dynamicList.grid = grid;
    }
    const DenseUpdateStats stats = dynamic.update(store, dynamicList, profiler);
    const DenseStore fresh =
        test::denseBuilder().build(grid, {&staticList, &dynamicList}, profiler);
    const std::size_t d = differences(store, fresh);
    std::printf(
        "[dense dynamic] offset %.3f: %u dynamic fragments, %u new voxels, %u voxels "
        "(fresh fill %u)%s, %zu texels differ\n",
        double(step), stats.dynamicFragments, stats.newVoxels, stats.voxels, fresh.voxelCount,
        stats.grew ? ", slots grew" : "", d);
    CHECK(stats.voxels == fresh.voxelCount);
    // Exact: the same integer sums per voxel (the static ones restored, the dynamic ones
    // added), divided and rounded by the same code.
    CHECK(d == 0);
  }
  CHECK(store.voxelCount == staticVoxels);
  // A list of another grid is refused by name.
  FragmentList other;
  other.grid = makeGrid(demo.scene, 4);
  CHECK_THROWS_WITH(dynamic.update(store, other, profiler),
                    Catch::Contains("voxelized on another grid (depth 4"));
}
