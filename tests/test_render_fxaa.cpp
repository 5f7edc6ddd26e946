// Anti-aliasing of the display image (render/Fxaa.h): the GPU pass against its CPU reference
// and against values worked out by hand; and the renderer's switch, which must leave the
// linear image alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "GlTestContext.h"
#include "RenderTestUtil.h"
#include "render/Fxaa.h"
#include "render/Image.h"
#include "scene/SceneLoader.h"

using namespace svo;

namespace {

// An RGBA8 texture holding `image` (rows top to bottom, as readTextureRgb8 returns them).
gl::Texture upload(const ImageRgb8& image) {
  gl::Texture t("test.fxaa.source", GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, GL_RGBA8, image.width, image.height);
  std::vector<std::uint8_t> rgba(std::size_t(image.width) * std::size_t(image.height) * 4, 255);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      // GL rows run bottom to top.
      const std::size_t from = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3;
      const std::size_t to =
          (std::size_t(image.height - 1 - y) * std::size_t(image.width) + std::size_t(x)) * 4;
      for (int k = 0; k < 3; ++k) rgba[to + std::size_t(k)] = image.rgb[from + std::size_t(k)];
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(t.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      rgba.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  return t;
}

ImageRgb8 onGpu(const ImageRgb8& image) {
  static const FxaaPass pass(test::shaderLibrary());
  const gl::Texture source = upload(image);
  gl::Texture target("test.fxaa.target", GL_TEXTURE_2D);
  glTextureStorage2D(target.id(), 1, GL_RGBA8, image.width, image.height);
  Profiler profiler(false);
  pass.run(source, target, image.width, image.height, profiler);
  return readTextureRgb8(target);
}

ImageRgb8 filled(int w, int h, std::uint8_t v) {
  return {w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 3, v)};
}

void set(ImageRgb8& image, int x, int y, std::uint8_t v) {
  const std::size_t i = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3;
  image.rgb[i] = image.rgb[i + 1] = image.rgb[i + 2] = v;
}

int value(const ImageRgb8& image, int x, int y) {
  return image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3];
}

int largestDifference(const ImageRgb8& a, const ImageRgb8& b) {
  int worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) worst = std::max(worst, std::abs(a.rgb[i] - b.rgb[i]));
  return worst;
}

int changedPixels(const ImageRgb8& a, const ImageRgb8& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    n += (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2]);
  }
  return n;
}

}  // namespace

TEST_CASE("render: the anti-aliasing leaves flat areas alone and blends a step by the worked-out amount",
          "[gl][render]") {
  test::glContext();
  SECTION("a missing texture or one texture as both source and target is refused") {
    const FxaaPass pass(test::shaderLibrary());
    gl::Texture t("test.fxaa.one", GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), 1, GL_RGBA8, 4, 4);
    const gl::Texture none;
    Profiler profiler(false);
    CHECK_THROWS_WITH(pass.run(t, t, 4, 4, profiler), Catch::Contains("one texture"));
    CHECK_THROWS_WITH(pass.run(none, t, 4, 4, profiler), Catch::Contains("no source"));
  }
  SECTION("a flat image and a gentle ramp are unchanged") {
    const ImageRgb8 flat = filled(16, 8, 137);
    CHECK(changedPixels(onGpu(flat), flat) == 0);
    CHECK(changedPixels(fxaaReference(flat), flat) == 0);
    ImageRgb8 ramp = filled(32, 4, 0);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 32; ++x) set(ramp, x, y, std::uint8_t(100 + x));  // contrast 2/255
    CHECK(changedPixels(onGpu(ramp), ramp) == 0);
  }
  SECTION("a vertical black-white step") {
    ImageRgb8 step = filled(16, 8, 0);
    for (int y = 0; y < 8; ++y)
      for (int x = 8; x < 16; ++x) set(step, x, y, 255);
    // At the last black pixel: luma range 1, the edge across x (second differences 4 against
    // 0), the brighter side east; the neighbourhood's mean (2 (0 + 0 + 0 + 1) + 0 + 1 + 0 + 1)
    // / 12 = 1/3, so t = 1/3, smoothstep 7/27 and weight (7/27)^2 x 0.75 = 0.0504: 12.85 of 255,
    // 13 after rounding. The first white pixel mirrors it: 255 - 13.
    const ImageRgb8 gpu = onGpu(step);
    const ImageRgb8 cpu = fxaaReference(step);
    for (int y = 0; y < 8; ++y) {
      INFO("row " << y);
      CHECK(value(gpu, 7, y) == 13);
      CHECK(value(gpu, 8, y) == 242);
      CHECK(value(cpu, 7, y) == 13);
      CHECK(value(cpu, 8, y) == 242);
      for (int x : {0, 5, 6, 9, 10, 15}) CHECK(value(gpu, x, y) == value(step, x, y));
    }
  }
  SECTION("a long step: the search along the edge blends by the distance to its end") {
    // Dark above, bright below; the edge is between rows 3 and 4 for x < 16 and moves up one
    // row at x = 16 (rows 3 and below bright there).
    ImageRgb8 step = filled(32, 8, 0);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 32; ++x)
        if (y >= (x < 16 ? 4 : 3)) set(step, x, y, 255);
    // Row 3, x = 15: the last dark pixel before the step. Its 3x3 rule: the edge across y, the
    // bright neighbour south, mean L/2 so t = 1/2 and weight (1/2)^2 x 0.75 = 0.1875. The search
    // finds no end westwards within 8 pixels (distance 9) and the end one pixel east, where the
    // straddling pair's mean luma is L against the pixel's pair's L/2: weight 0.5 - 1 / (1 + 9)
    // = 0.4, 102 of 255. At x = 14 the end is 2 away: 0.5 - 2/11 = 0.318 (81; its own rule
    // 0.0504); at x = 13, 0.5 - 3/12 = 0.25 (64); at x = 5 no end lies within 8 either way, so
    // the 3x3 rule's 0.0504 stays (13).
    const ImageRgb8 gpu = onGpu(step);
    const ImageRgb8 cpu = fxaaReference(step);
    for (const ImageRgb8* image : {&gpu, &cpu}) {
      CHECK(value(*image, 15, 3) == 102);
      CHECK(value(*image, 14, 3) == 81);
      CHECK(value(*image, 13, 3) == 64);
      CHECK(value(*image, 5, 3) == 13);
    }
    CHECK(largestDifference(gpu, cpu) <= 1);
  }
  SECTION("a one-pixel staircase and a lone pixel: the GPU agrees with the CPU reference") {
    ImageRgb8 stairs = filled(24, 24, 20);
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x)
        if (x > y) set(stairs, x, y, 230);
    set(stairs, 4, 18, 255);  // a lone bright pixel on the dark side
    const ImageRgb8 gpu = onGpu(stairs);
    const ImageRgb8 cpu = fxaaReference(stairs);
    CHECK(largestDifference(gpu, cpu) <= 1);  // float rounding at a .5 boundary at most
    CHECK(changedPixels(gpu, stairs) >= 40);  // both sides of the 23 steps
    // The lone pixel stands out from its whole neighbourhood: it takes the most of one
    // neighbour, mean 25/12 levels above 20... so t = 1 - 1/12 and the weight is near 0.75.
    CHECK(value(gpu, 4, 18) < 100);
  }
}

TEST_CASE("render: --fxaa anti-aliases the display image and leaves the linear image alone",
          "[gl][render]") {
  test::glContext();
  const Scene scene = loadDefaultScene();
  REQUIRE(scene.camera);
  RenderSettings s = test::testSettings(96, 96);
  const test::RenderedFrame plain = test::renderFrame(scene, *scene.camera, s);
  s.composite.fxaa = true;
  const test::RenderedFrame aa = test::renderFrame(scene, *scene.camera, s);
  CHECK(aa.linear.rgba == plain.linear.rgba);
  const ImageRgb8 expected = fxaaReference(plain.display);
  CHECK(largestDifference(aa.display, expected) <= 1);
  const int changed = changedPixels(aa.display, plain.display);
  INFO(changed << " of " << 96 * 96 << " pixels changed");
  CHECK(changed > 50);           // the box's edges and the blocks' silhouettes
  CHECK(changed < 96 * 96 / 4);  // not the flat walls
}
