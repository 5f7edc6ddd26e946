// Golden images of whole frames ([image]): catch unintended changes to what the renderer
// draws where no analytic answer covers the whole picture. Regenerate with
// SVO_UPDATE_GOLDEN=1 build/tests/svo_tests "[image][render]" after an intended change, and
// look at the new PNG before committing it.
#include <catch2/catch.hpp>

#include "GlTestContext.h"
#include "GoldenImage.h"
#include "RenderTestUtil.h"
#include "scene/SceneLoader.h"

using namespace svo;

TEST_CASE("render: direct light of the default Cornell box at 128x128 matches its golden image",
          "[gl][render][image]") {
  const Scene scene = loadDefaultScene();
  REQUIRE(scene.camera);
  RenderSettings s = test::testSettings(128, 128);  // no ambient: direct light and emission
  const test::RenderedFrame f = test::renderFrame(scene, *scene.camera, s);
  // Max 24 steps: a pixel on a shadow or silhouette edge may flip between neighbours when
  // another driver rasterizes or filters a little differently. Mean 0.5 steps: anything
  // that changes the lighting itself (a BRDF term, a unit, the tone map) moves far more
  // pixels than that; the same build on llvmpipe gives 0 and 0.
  test::GoldenThresholds t;
  t.maxDifference = 24;
  t.meanDifference = 0.5;
  const test::GoldenResult r = test::compareWithGolden("cornell-direct-128", f.display, t);
  if (r.updated) WARN(r.message);
  INFO(r.message);
  CHECK(r.passed);
}
