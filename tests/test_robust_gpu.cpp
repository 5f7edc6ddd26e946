// GPU faults (issue 17): a node pool too small for the build, and a fragment list too small for
// the voxelization, are detected on the GPU, reported with the numbers, and nothing is written
// past them (guards after them keep their pattern).
#include <catch2/catch.hpp>

#include "GlTestContext.h"
#include "OctreeTestUtil.h"
#include "gl/GlError.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"
#include "voxelize/Grid.h"
#include "voxelize/VoxelizePass.h"

using namespace svo;

TEST_CASE("robust: a node pool that overflows on the GPU is reported, not overrun",
          "[gl][octree][robust]") {
  OctreeBuildOptions options;
  options.tileCapacityForTest = 3;  // the default scene at depth 5 needs hundreds of tiles
  try {
    (void)test::buildOnGpu(loadDefaultScene(), 5, options);
    FAIL("no exception");
  } catch (const OctreeAllocationError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Catch::Contains("the node pool of 3 tiles overflowed: the build asked for "));
    CHECK_THAT(m, Catch::Contains("no node past the pool was written"));
    CHECK_THAT(m, !Catch::Contains("wrote past"));
  }
  CHECK_NOTHROW(gl::checkErrors("after the overflowing build"));
  // The same build with the counted pool succeeds, and its guard-free pool is exact.
  const test::Built ok = test::buildOnGpu(loadDefaultScene(), 5);
  CHECK(ok.octree.tilesUsed() == ok.octree.tileCapacity());
}

// The fragment list: the counting pass sizes it exactly, so the writing pass can only overflow
// it if the two passes disagree. A test hook makes the list a tenth of what the counting pass
// found, with a guard after it: run must throw with both counts, the shader's bound check must
// keep the guard intact, and the same pass with the counted list must then succeed.
TEST_CASE("robust: a fragment list that overflows on the GPU is reported, not overrun",
          "[gl][voxelize][robust]") {
  test::glContext();
  const Scene scene = loadDefaultScene();
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  const Grid grid = makeGrid(scene, 5);
  VoxelizePass pass(test::shaderLibrary());
  Profiler profiler(false);
  const FragmentList full = pass.run(geometry, grid, VoxelMode::Conservative, profiler);
  REQUIRE(full.count > 100u);
  pass.capacityForTest = full.count / 10;
  try {
    (void)pass.run(geometry, grid, VoxelMode::Conservative, profiler);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Catch::Contains("more than the " + std::to_string(full.count / 10) +
                                  " the list holds (the counting pass found " +
                                  std::to_string(full.count) + ")"));
    CHECK_THAT(m, !Catch::Contains("wrote past"));
  }
  CHECK_NOTHROW(gl::checkErrors("after the overflowing voxelization"));
  pass.capacityForTest = 0;
  const FragmentList again = pass.run(geometry, grid, VoxelMode::Conservative, profiler);
  CHECK(again.count == full.count);
}
