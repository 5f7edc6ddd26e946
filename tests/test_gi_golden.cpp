// Golden images of the global illumination of the default Cornell box at 128x128, one per
// effect: the final frame, indirect diffuse, glossy and AO parts, and the frame with cone
// soft shadows. Regenerate with SVO_UPDATE_GOLDEN=1 build/tests/svo_tests "[image][gi]" after
// an intended change, and look at the new PNGs before committing them.
#include <catch2/catch.hpp>

#include "GlTestContext.h"
#include "GoldenImage.h"
#include "RenderTestUtil.h"
#include "gi/GlobalIllumination.h"
#include "render/ToneMap.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

using namespace svo;

namespace {

ImageRgb8 encoded(const gl::Texture& texture, bool visibility) {
  const ImageF f = readTexture(texture);
  return toRgb8(f, [&](const glm::vec3& c) {
    if (visibility) return glm::vec3(c.x);
    return glm::vec3(srgbEncode(toneMap(c.x, ToneMap::AcesFitted)),
                     srgbEncode(toneMap(c.y, ToneMap::AcesFitted)),
                     srgbEncode(toneMap(c.z, ToneMap::AcesFitted)));
  });
}

void check(const std::string& name, const ImageRgb8& image, const test::GoldenThresholds& t) {
  const test::GoldenResult r = test::compareWithGolden(name, image, t);
  if (r.updated) WARN(r.message);
  INFO(name << ": " << r.message);
  CHECK(r.passed);
}

}  // namespace

TEST_CASE("global illumination of the default Cornell box matches its golden images, per effect",
          "[gl][gi][image]") {
  const Scene scene = loadDefaultScene();
  REQUIRE(scene.camera);
  GlobalIllumination gi(test::shaderLibrary());  // makes the GL context first
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  gi.build(scene, geometry, 6, profiler);
  RenderSettings settings = test::testSettings(128, 128);
  settings.shadows.resolution = 256;
  Renderer renderer(test::shaderLibrary(), settings);
  IndirectSettings cones;
  gi.frame(renderer, scene, geometry, *scene.camera, cones, profiler);
  // Max 40 steps: edges (silhouettes, shadow borders) may move by a pixel when another driver
  // rasterizes or filters differently, and a cone sample at a voxel edge may then read the
  // neighbour. Mean 1 step: a change to the cone tracing itself (weights, levels, step,
  // opacity correction) or to the injection moves far more; the same build on llvmpipe
  // gives 0.
  test::GoldenThresholds t;
  t.maxDifference = 40;
  t.meanDifference = 1.0;
  check("cornell-gi-128", readTextureRgb8(renderer.display()), t);
  const IndirectInputs in = renderer.resolvedIndirect();
  check("cornell-indirect-diffuse-128", encoded(*in.diffuse, false), t);
  check("cornell-glossy-128", encoded(*in.glossy, false), t);
  check("cornell-ao-128", encoded(*in.ao, true), t);
  // Cone soft shadows instead of the shadow map.
  cones.softShadows = true;
  gi.frame(renderer, scene, geometry, *scene.camera, cones, profiler);
  check("cornell-soft-shadows-128", readTextureRgb8(renderer.display()), t);
}
