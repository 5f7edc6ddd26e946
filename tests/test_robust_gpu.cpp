// GPU faults (issue 17): a node pool too small for the build is detected on the GPU, reported
// with the numbers, and nothing is written past it (guard tiles after the pool keep their
// pattern).
#include <catch2/catch.hpp>

#include "GlTestContext.h"
#include "OctreeTestUtil.h"
#include "gl/GlError.h"
#include "scene/SceneLoader.h"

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
  CHECK(ok.octree.tilesUsed == ok.octree.tileCapacity);
}
