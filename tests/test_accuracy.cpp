// The renderer against the ground truth: the default Cornell box's parts from `svo render`'s
// pipeline (GlobalIllumination, no ambient term) compared with the reference path tracer
// (cached in the build tree) at 64x64, octree depths 6 and 7. The bounds are what the
// renderer measures now plus a margin for the reference's noise; docs/accuracy.md says where
// each comes from. Tighten them as the renderer improves; never widen them to fit.
#include <catch2/catch.hpp>

#include <cstdio>
#include <map>

#include "GlTestContext.h"
#include "gi/GlobalIllumination.h"
#include "reference/ReferenceCache.h"
#include "reference/ReferenceCompare.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

namespace {

// Bounds (docs/accuracy.md): the worse of depths 6 and 7 as measured after the fixes of the
// slab composition, the cube's exit, the surface clearance, the emitters' leaf rule and the AO
// transmittance
// (indirect-diffuse: relative error of the mean -34.5%, MRE 57.4%; AO +3.4%, 11.2%), plus 3
// points for the reference's noise and the drivers' rounding. Before the fixes: -70.1%, 76.2%;
// AO +26.5%, 29.2%. A regression guard: the indirect light is still too dark (floor and blocks).
constexpr double SVO_ACCURACY_INDIRECT_MEAN = 0.38;
constexpr double SVO_ACCURACY_INDIRECT_MRE = 0.61;
constexpr double SVO_ACCURACY_AO_MEAN = 0.065;
constexpr double SVO_ACCURACY_AO_MRE = 0.145;
// Two bounces against the reference's two, as measured when the bounce came in (the worse of
// depths 6 and 7: indirect-diffuse rel. mean -33.7%, MRE 47.4%; depth 6: -25.6%, 43.1%), plus
// the same 3 points. As dark as one bounce on the mean: the second bounce gathers with the
// same cones, which see about 0.7 of a closed box's light (the furnace test).
constexpr double SVO_ACCURACY_TWO_BOUNCE_MEAN = 0.37;
constexpr double SVO_ACCURACY_TWO_BOUNCE_MRE = 0.505;

svo::CachedReference makeReference(int bounces) {
  const svo::Scene scene = svo::loadDefaultScene();
  svo::ReferenceSettings rs;
  rs.width = 64;
  rs.height = 64;
  rs.bounces = bounces;
  rs.targetRse = 0.02;  // per pixel; the image mean's is about 60 times smaller
  return svo::cachedReference(scene, *scene.camera, rs, SVO_TEST_CACHE_DIR);
}

const svo::CachedReference& cornellReference(int bounces = 1) {
  static const svo::CachedReference one = makeReference(1);
  if (bounces == 1) return one;
  static const svo::CachedReference two = makeReference(2);
  return two;
}

svo::PartComparison renderAndCompare(int depth, int bounces = 1) {
  (void)svo::test::glContext();
  const svo::Scene scene = svo::loadDefaultScene();
  const svo::CachedReference& ref = cornellReference(bounces);
  const svo::TriangleSoup soup = svo::flatten(scene);
  const svo::GpuGeometry geometry(scene, soup);
  const svo::gl::ShaderLibrary& shaders = svo::test::shaderLibrary();
  svo::GlobalIllumination gi(shaders);
  svo::Profiler profiler(false);
  gi.build(scene, geometry, depth, profiler);
  svo::RenderSettings settings;
  settings.width = 64;
  settings.height = 64;
  settings.ambient = false;
  settings.composite.ao = 0.0f;
  svo::Renderer renderer(shaders, settings);
  svo::IndirectSettings cones;
  cones.bounces = bounces;
  gi.frame(renderer, scene, geometry, *scene.camera, cones, profiler);
  const svo::IndirectInputs in = renderer.resolvedIndirect();
  std::map<std::string, svo::ImageF> parts;
  parts["direct"] = svo::readTexture(renderer.direct());
  parts["indirect-diffuse"] = svo::readTexture(*in.diffuse);
  parts["ao"] = svo::readTexture(*in.ao);
  parts["total"] = svo::readTexture(renderer.linear());
  const svo::ImageF positions = svo::readTexture(renderer.gbuffer().position);
  const float jump = 0.05f * glm::length(scene.worldBounds().center() - scene.camera->position);
  svo::PartComparison cmp = svo::compareToReference(parts, ref.images, positions, jump);
  for (const auto& [name, s] : cmp.parts)
    std::printf("[accuracy depth %d, %d bounce%s] %-16s %s\n", depth, bounces,
                bounces == 1 ? "" : "s", name.c_str(), svo::describe(s).c_str());
  for (const auto& [name, s] : cmp.surfaces)
    std::printf("[accuracy depth %d]   indirect on %-12s rel. mean %+.1f%%\n", depth, name.c_str(),
                100.0 * s.relativeErrorOfMean);
  return cmp;
}

}  // namespace

TEST_CASE("accuracy: the Cornell box against the reference path tracer", "[gl][accuracy]") {
  const svo::CachedReference& ref = cornellReference();
  // The reference's own noise must be far below the errors it measures.
  const svo::ReferencePart* indirect = ref.images.part("indirect-diffuse");
  REQUIRE(indirect != nullptr);
  CHECK(indirect->rse <= 0.02);
  CHECK(indirect->imageMeanRse < 0.002);
  for (int depth : {6, 7}) {
    INFO("depth " << depth);
    const svo::PartComparison cmp = renderAndCompare(depth);
    REQUIRE(cmp.parts.count("direct"));
    REQUIRE(cmp.parts.count("indirect-diffuse"));
    REQUIRE(cmp.parts.count("ao"));
    CHECK(cmp.comparablePixels > 2000);
    // Direct light: the same closed form on both sides; shadow-map edges only.
    CHECK(std::abs(cmp.parts.at("direct").relativeErrorOfMean) < 0.01);
    CHECK(cmp.parts.at("direct").meanRelativeError < 0.03);
    const svo::ErrorStats& id = cmp.parts.at("indirect-diffuse");
    CHECK(std::abs(id.relativeErrorOfMean) < SVO_ACCURACY_INDIRECT_MEAN);
    CHECK(id.meanRelativeError < SVO_ACCURACY_INDIRECT_MRE);
    const svo::ErrorStats& ao = cmp.parts.at("ao");
    CHECK(std::abs(ao.relativeErrorOfMean) < SVO_ACCURACY_AO_MEAN);
    CHECK(ao.meanRelativeError < SVO_ACCURACY_AO_MRE);
  }
}

// Two bounces (RadianceBounce) against the reference's two (`svo reference --bounces 2`).
TEST_CASE("accuracy: two bounces on the Cornell box against the reference's two",
          "[gl][accuracy][bounces]") {
  for (int depth : {6, 7}) {
    INFO("depth " << depth);
    const svo::PartComparison cmp = renderAndCompare(depth, 2);
    REQUIRE(cmp.parts.count("indirect-diffuse"));
    const svo::ErrorStats& id = cmp.parts.at("indirect-diffuse");
    CHECK(std::abs(id.relativeErrorOfMean) < SVO_ACCURACY_TWO_BOUNCE_MEAN);
    CHECK(id.meanRelativeError < SVO_ACCURACY_TWO_BOUNCE_MRE);
  }
}
