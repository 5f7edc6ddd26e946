// The parts of a frame as it shows them (src/render/PartUpsampler.h): the composite's own
// upsampling of cones traced at a lower resolution, one part at a time, and the check that the
// parts add up to the total (partsSumError), which `svo study` applies to every configuration.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "GlTestContext.h"
#include "render/CompositePass.h"
#include "render/Image.h"
#include "render/PartUpsampler.h"

using namespace svo;

namespace {

ImageF filled(int w, int h, float v) {
  return {w, h, std::vector<float>(std::size_t(w * h) * 4, v)};
}

gl::Texture texture(const char* label, GLenum format, const ImageF& im) {
  gl::Texture t(label, GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, format, im.width, im.height);
  glTextureSubImage2D(t.id(), 0, 0, 0, im.width, im.height, GL_RGBA, GL_FLOAT, im.rgba.data());
  return t;
}

// A w x h ramp (x + 2 y) / 64 in every channel, a = 1: multiples of 1/64, exact in half floats.
ImageF ramp(int w, int h, float scale) {
  ImageF im = filled(w, h, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        im.rgba[std::size_t((y * w + x) * 4 + c)] = scale * float(x + 2 * y) / 64.0f;
      }
    }
  }
  return im;
}

}  // namespace

TEST_CASE("parts: the sum check is 0 for parts that add up and names what does not fit",
          "[cpu][render]") {
  const int w = 6, h = 4;
  const ImageF emission = ramp(w, h, 0.25f), direct = ramp(w, h, 1.0f), albedo = filled(w, h, 0.5f),
               diffuse = ramp(w, h, 2.0f), glossy = filled(w, h, 0.125f);
  ImageF total = filled(w, h, 1.0f);
  for (std::size_t k = 0; k < total.rgba.size(); ++k) {
    if (k % 4 == 3) continue;
    total.rgba[k] = emission.rgba[k] + direct.rgba[k] + albedo.rgba[k] * diffuse.rgba[k] +
                    glossy.rgba[k];
  }
  CHECK(partsSumError(emission, direct, albedo, diffuse, glossy, total) < 1e-7);

  SECTION("one channel of one pixel 1% off is a difference of 1%") {
    const std::size_t k = std::size_t((2 * w + 3) * 4 + 1);
    const double sum = double(total.rgba[k]);
    total.rgba[k] = float(sum * 1.01);
    CHECK(partsSumError(emission, direct, albedo, diffuse, glossy, total) ==
          Approx(0.01 * sum / (sum + 1e-3)).epsilon(1e-4));
  }
  SECTION("alpha does not count") {
    for (std::size_t k = 3; k < total.rgba.size(); k += 4) total.rgba[k] = 7.0f;
    CHECK(partsSumError(emission, direct, albedo, diffuse, glossy, total) < 1e-7);
  }
  SECTION("a part traced smaller and not upsampled is refused by name") {
    const ImageF small = ramp(w / 2, h / 2, 2.0f);
    CHECK_THROWS_WITH(partsSumError(emission, direct, albedo, small, glossy, total),
                      Catch::Contains("indirect-diffuse is 3x2, the total 6x4"));
  }
  SECTION("a NaN is the largest difference") {
    total.rgba[0] = std::numeric_limits<float>::quiet_NaN();
    CHECK(std::isnan(partsSumError(emission, direct, albedo, diffuse, glossy, total)));
  }
}

// A frame of 16 x 8 whose cones were traced at 4 x 2 (diffuse; --indirect-scale 4), 8 x 4
// (glossy) and 16 x 8 (ao): each part from the upsampler, put together on the CPU, is the
// composite's total to float rounding; a part traced at the frame's size comes back as it is.
TEST_CASE("parts: upsampled one at a time, the parts add up to the composite's total",
          "[gl][render]") {
  test::glContext();
  const int w = 16, h = 8;
  const gl::Texture directT = texture("test.direct", GL_RGBA32F, ramp(w, h, 1.0f));
  const gl::Texture emissionT = texture("test.emission", GL_RGBA16F, ramp(w, h, 0.25f));
  const gl::Texture albedoT = texture("test.albedo", GL_RGBA16F, filled(w, h, 0.5f));
  const gl::Texture diffuseT = texture("test.diffuse.quarter", GL_RGBA16F, ramp(4, 2, 8.0f));
  const gl::Texture glossyT = texture("test.glossy.half", GL_RGBA16F, ramp(8, 4, 2.0f));
  const gl::Texture aoT = texture("test.ao", GL_RGBA16F, ramp(w, h, 0.5f));
  // Two planes at right angles, the crease at x = 8 (as in the edge-aware test).
  ImageF position = filled(w, h, 1.0f), normal = filled(w, h, 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t((y * w + x) * 4);
      const float u = 0.01f * float(x), v = 0.01f * float(y);
      if (x < w / 2) {
        position.rgba[i] = u, position.rgba[i + 1] = v, position.rgba[i + 2] = 0.0f;
        normal.rgba[i + 2] = 1.0f;
      } else {
        position.rgba[i] = 0.08f, position.rgba[i + 1] = v, position.rgba[i + 2] = u - 0.08f;
        normal.rgba[i] = 1.0f;
      }
    }
  }
  GBuffer g;
  g.width = w;
  g.height = h;
  g.position = texture("test.gbuffer.position", GL_RGBA32F, position);
  g.normal = texture("test.gbuffer.normal", GL_RGBA16F, normal);
  const IndirectInputs in{&diffuseT, &glossyT, &aoT};

  for (const bool edgeAware : {true, false}) {
    INFO((edgeAware ? "edge-aware" : "bilinear"));
    CompositeSettings frame;
    frame.ao = 0.0f;  // as the study composites its total: AO is its own part
    frame.edgeAwareUpsample = edgeAware;
    CompositeInputs c;
    c.direct = &directT;
    c.emission = &emissionT;
    c.albedo = &albedoT;
    c.position = &g.position;
    c.normal = &g.normal;
    c.indirect = in;
    CompositePass pass(test::shaderLibrary());
    const gl::Texture linear = texture("test.linear", GL_RGBA32F, filled(w, h, 0.0f));
    const gl::Texture display = texture("test.display", GL_RGBA8, filled(w, h, 0.0f));
    Profiler profiler(false);
    pass.run(c, frame, linear, display, w, h, profiler);
    const ImageF total = readTexture(linear);

    PartUpsampler upsampler(test::shaderLibrary(), w, h);
    const ImageF diffuse = upsampler.part("indirect-diffuse", in, g, frame);
    const ImageF glossy = upsampler.part("glossy", in, g, frame);
    const ImageF ao = upsampler.part("ao", in, g, frame);
    REQUIRE(diffuse.width == w);
    REQUIRE(glossy.height == h);
    // Read back as the total is (readTexture's row order), in the textures' formats.
    CHECK(partsSumError(readTexture(emissionT), readTexture(directT), readTexture(albedoT),
                        diffuse, glossy, total) < 1e-5);
    CHECK(ao.rgba == readTexture(aoT).rgba);  // the frame's size: unchanged
    // The upsampled part is not the nearest texel: it varies within a 4 x 4 block of pixels.
    CHECK(diffuse.at(1, 1).x != diffuse.at(2, 1).x);
  }
  CHECK_THROWS_WITH(PartUpsampler(test::shaderLibrary(), w, h).part("total", in, g, {}),
                    Catch::Contains("no part \"total\""));
}
