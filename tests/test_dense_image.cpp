// The two voxel stores' images of the default Cornell box at the same resolution: the same
// fragments, light views, cone sets, step rule and compositing, only the sample lookup
// differs, so what differs between the images is the structure (docs/dense.md, "The two
// stores' images"). Compared per part over the covered pixels, the octree as the reference.
#include <catch2/catch.hpp>

#include <cstdio>

#include "GlTestContext.h"
#include "RenderTestUtil.h"
#include "gi/GlobalIllumination.h"
#include "reference/ErrorMetrics.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

using namespace svo;

namespace {

struct Parts {
  ImageF indirect, glossy, ao, total, position;
};

Parts render(GlobalIllumination& gi, const Scene& scene, const GpuGeometry& geometry, int depth,
             StoreKind store, float aperture, float maxVoxels) {
  Profiler profiler(false);
  gi.build(scene, geometry, depth, profiler, store);
  RenderSettings settings = test::testSettings(64, 64);
  settings.shadows.resolution = 256;
  settings.composite.ao = 0.0f;
  Renderer renderer(test::shaderLibrary(), settings);
  IndirectSettings cones;
  cones.cones.apertureDegrees = aperture;
  if (maxVoxels > 0.0f) cones.cones.maxDistance = maxVoxels / float(1 << depth);
  gi.frame(renderer, scene, geometry, *scene.camera, cones, profiler);
  const IndirectInputs in = renderer.resolvedIndirect();
  return {readTexture(*in.diffuse), readTexture(*in.glossy), readTexture(*in.ao),
          readTexture(renderer.linear()), readTexture(renderer.gbuffer().position)};
}

// Covered pixels (the G-buffer's alpha).
PixelMask covered(const ImageF& position) {
  PixelMask m = fullMask(position.width, position.height);
  for (std::size_t i = 0; i < m.in.size(); ++i) m.in[i] = position.rgba[i * 4 + 3] > 0.5f ? 1 : 0;
  return m;
}

}  // namespace

TEST_CASE("the octree and the dense store render the Cornell box alike at the same resolution",
          "[gl][dense][image]") {
  const Scene scene = loadDefaultScene();
  REQUIRE(scene.camera);
  GlobalIllumination gi(test::shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  const int depth = 6;
  // 3: cones end after 3 leaf voxels, so they sample only levels D and D - 1, where the two
  // stores hold the same values (the leaves exactly, level D - 1 within an RGBA8 unit:
  // test_dense_vdb.cpp); 0: the whole cone.
  const float maxVoxels = GENERATE(3.0f, 0.0f);
  const Parts octree = render(gi, scene, geometry, depth, StoreKind::Octree, 60.0f, maxVoxels);
  const Parts dense = render(gi, scene, geometry, depth, StoreKind::Dense, 60.0f, maxVoxels);
  const PixelMask mask = covered(octree.position);
  const ErrorStats indirect =
      compareImages(dense.indirect, octree.indirect, litMask(octree.indirect, mask));
  const ErrorStats glossy =
      compareImages(dense.glossy, octree.glossy, litMask(octree.glossy, mask));
  const ErrorStats ao = compareImages(dense.ao, octree.ao, mask);
  const ErrorStats total = compareImages(dense.total, octree.total, litMask(octree.total, mask));
  std::printf(
      "[dense image] Cornell box %d^3, 64x64, cones %s, dense against octree:\n"
      "  indirect %s\n  glossy   %s\n  ao       %s\n  total    %s\n",
      1 << depth, maxVoxels > 0.0f ? "to 3 leaf voxels" : "whole", describe(indirect).c_str(),
      describe(glossy).c_str(), describe(ao).c_str(), describe(total).c_str());
  if (maxVoxels > 0.0f) {
    // Where the structures coincide the images do: AO and the final image within 1% and 3%
    // MRE (measured 0.5% and 0.9%; the rest is R11G11B10 against RGBA16F radiance and the
    // brick's border-transferred face samples against the texels' trilinear filter at D - 1).
    CHECK(ao.meanRelativeError < 0.01);
    CHECK(total.meanRelativeError < 0.03);
    CHECK(std::abs(total.relativeErrorOfMean) < 0.02);
  } else {
    // The whole cones reach levels D - 2 and coarser, where the stores' filters differ: the
    // octree's [1 2 1]/4 Gaussian on the brick lattice (empty space and the outside read as 0)
    // holds less opacity and radiance than the dense grid's 2x2x2 box, which conserves the
    // mean (levels 1..3: octree 0.07-0.20, dense 0.19-0.30 mean opacity, test_dense_vdb.cpp).
    // Measured: dense indirect +35%, AO -18%, total +18% of the octree's (+134%, -44%, +30%
    // before the octree's slab composition and surface-cone lift, docs/dense.md). These bounds
    // guard that sign and size; they are not agreement.
    CHECK(indirect.relativeErrorOfMean > 0.1);
    CHECK(indirect.relativeErrorOfMean < 0.7);
    CHECK(ao.relativeErrorOfMean < -0.1);
    CHECK(ao.relativeErrorOfMean > -0.4);
    CHECK(std::abs(total.relativeErrorOfMean) < 0.35);
  }
}
