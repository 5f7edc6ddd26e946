// The mipmap and the border transfer of every level against the CPU reference bricks
// (ReferenceBricks): leaf means, border averages over the nodes sharing a sample, the
// [1 2 1]/4 Gaussian over the children's 5x5x5 lattice, directional opacity composed front
// to back. Every attribute, every sample of every brick.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "GlTestContext.h"
#include "SharedScene.h"
#include "OctreeTestUtil.h"
#include "octree/ReferenceBricks.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "shared/brick.h"

using namespace svo;

namespace {

void checkMipmap(const Scene& scene, int depth, const char* name) {
  test::Built b = test::buildOnGpu(scene, depth);
  test::buildBricksOnGpu(b);
  const ReferenceOctree ref(b.fragments, depth);
  const ReferenceBricks cpu(ref);

  const test::BrickComparison c = test::compareBricks(b.octree, cpu);
  const double* maxErr = c.maxErr;
  const std::size_t compared = c.compared, missing = c.missing, differing = c.differing,
                    anisotropic = c.anisotropic;
  const char* names[4] = {"albedo", "normal", "emission", "opacity"};
  std::printf("[mipmap %s %d^3] %zu samples x 4 attributes compared over %d levels; max error:",
              name, 1 << depth, compared, depth);
  for (int a = 0; a < 4; ++a) std::printf(" %s %.5f", names[a], maxErr[a]);
  std::printf(
      "; %zu of %zu values differ; %zu interior samples with direction-dependent "
      "opacity\n",
      differing, compared * 16, anisotropic);
  CHECK(missing == 0);
  CHECK(compared > 1000);
  // Both sides round to the pool's formats after every step; a sum that lands on a rounding
  // tie may round one unit differently (and, at most, carry into the next level).
  CHECK(maxErr[0] <= 1.0 / 255.0 + 1e-6);
  CHECK(maxErr[1] <= 1.0 / 255.0 + 1e-6);
  CHECK(maxErr[2] <= 4e-3);  // a few half-float steps (2^-11 each), compounded over levels
  CHECK(maxErr[3] <= 1.0 / 255.0 + 1e-6);
  CHECK(double(differing) <= 1e-3 * double(compared * 16));
  CHECK(anisotropic > 0);  // walls block more light across than along them
}

}  // namespace

TEST_CASE("mipmapped bricks equal the CPU reference on every level: Cornell box 32^3",
          "[gl][mipmap]") {
  checkMipmap(loadDefaultScene(), 5, "cornell-box (default)");
}

TEST_CASE("mipmapped bricks equal the CPU reference on every level: bunny 64^3", "[gl][mipmap]") {
  if (const auto bunny = test::sharedScene("bunny/stanford-bunny.obj")) checkMipmap(*bunny, 6, "bunny");
}
