// The compositing pass against its CPU reference (src/render/ToneMap.h): exposure, each tone
// map and sRGB on a ramp of radiance values; and the blend of direct, indirect diffuse,
// glossy, AO and emission through the interface the cone tracer will use (IndirectInputs,
// textures of other sizes than the frame).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "GlTestContext.h"
#include "render/CompositePass.h"
#include "render/Image.h"
#include "render/ToneMap.h"

using namespace svo;

namespace {

gl::Texture texture(const char* label, GLenum format, int w, int h,
                    const std::vector<float>& rgba) {
  gl::Texture t(label, GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, format, w, h);
  glTextureSubImage2D(t.id(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  return t;
}

gl::Texture constant(const char* label, GLenum format, int w, int h, float v) {
  return texture(label, format, w, h, std::vector<float>(std::size_t(w * h * 4), v));
}

struct Output {
  ImageF linear;
  ImageRgb8 display;
};

Output composite(const CompositeInputs& in, const CompositeSettings& s, int w, int h) {
  static CompositePass pass(test::shaderLibrary());
  const gl::Texture linear = constant("test.linear", GL_RGBA32F, w, h, 0.0f);
  const gl::Texture display = constant("test.display", GL_RGBA8, w, h, 0.0f);
  Profiler profiler(false);
  pass.run(in, s, linear, display, w, h, profiler);
  return {readTexture(linear), readTextureRgb8(display)};
}

}  // namespace

TEST_CASE("render: exposure, tone maps and sRGB match the CPU reference", "[gl][render]") {
  test::glContext();
  const int w = 64, h = 4;
  // Radiance from 2^-10 to 2^6 along x (and 0 in the first pixel), one ramp per channel.
  std::vector<float> ramp(std::size_t(w * h * 4), 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float v = x == 0 ? 0.0f : std::exp2(-10.0f + 16.0f * float(x) / float(w - 1));
      const std::size_t i = std::size_t((y * w + x) * 4);
      ramp[i] = v;
      ramp[i + 1] = 0.5f * v;
      ramp[i + 2] = 2.0f * v;
    }
  }
  const gl::Texture direct = texture("test.direct", GL_RGBA32F, w, h, ramp);
  const gl::Texture zero = constant("test.zero", GL_RGBA16F, w, h, 0.0f);
  CompositeInputs in;
  in.direct = &direct;
  in.emission = &zero;
  in.albedo = &zero;
  for (ToneMap op : {ToneMap::AcesFitted, ToneMap::Reinhard, ToneMap::Clamp}) {
    for (float ev : {0.0f, 1.5f, -2.0f}) {
      CompositeSettings s;
      s.toneMap = op;
      s.exposureEv = ev;
      const Output out = composite(in, s, w, h);
      int worst = 0;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          for (int k = 0; k < 3; ++k) {
            const std::size_t i = std::size_t((y * w + x) * 4 + k);
            // The linear output before exposure is the input itself (weights 1, AO 1).
            REQUIRE(out.linear.rgba[i] == ramp[i]);
            const int expected = displayValue(ramp[i], ev, op);
            const int got = out.display.rgb[std::size_t((y * w + x) * 3 + k)];
            worst = std::max(worst, std::abs(got - expected));
          }
        }
      }
      INFO("tone map " << int(op) << ", ev " << ev);
      // One step of 255: float rounding in pow() may put a value on the other side of a
      // quantization boundary; anything larger is a different curve.
      CHECK(worst <= 1);
    }
  }
}

TEST_CASE("render: compositing blends direct, indirect, glossy, AO and emission with their weights",
          "[gl][render]") {
  test::glContext();
  const int w = 8, h = 8;
  const gl::Texture direct = constant("test.direct", GL_RGBA32F, w, h, 0.375f);
  const gl::Texture emission = constant("test.emission", GL_RGBA16F, w, h, 0.25f);
  const gl::Texture albedo = constant("test.albedo", GL_RGBA16F, w, h, 0.5f);
  // The cone tracer's outputs may be smaller than the frame: sampled at the pixel centres.
  const gl::Texture diffuse = constant("test.indirect", GL_RGBA16F, 4, 4, 0.1875f);
  const gl::Texture glossy = constant("test.glossy", GL_RGBA16F, 2, 2, 0.125f);
  const gl::Texture ao = constant("test.ao", GL_RGBA16F, 1, 1, 0.5f);
  CompositeInputs in;
  in.direct = &direct;
  in.emission = &emission;
  in.albedo = &albedo;

  struct Case {
    bool indirect;
    CompositeSettings s;
    float expected;
  };
  CompositeSettings half;
  half.direct = 0.5f;
  half.indirectDiffuse = 2.0f;
  half.glossy = 0.0f;
  half.ao = 0.0f;
  const Case cases[] = {
      // Defaults (no indirect inputs): emission + direct.
      {false, CompositeSettings{}, 0.25f + 0.375f},
      // 0.25 + 0.5 (0.375 + 0.1875 * 0.5 + 0.125)
      {true, CompositeSettings{}, 0.25f + 0.5f * (0.375f + 0.09375f + 0.125f)},
      // 0.25 + 1 (0.5 * 0.375 + 2 * 0.1875 * 0.5 + 0): AO weight 0 turns AO off
      {true, half, 0.25f + 0.1875f + 0.1875f},
  };
  for (const Case& c : cases) {
    in.indirect =
        c.indirect ? IndirectInputs{&diffuse, &glossy, &ao} : IndirectInputs{};
    const Output out = composite(in, c.s, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        INFO("pixel " << x << "," << y);
        // Every input is exactly representable in half floats (multiples of 1/64).
        CHECK(out.linear.at(x, y).x == Approx(c.expected).epsilon(1e-6));
      }
    }
  }
}

// Cones traced at 1/4 of the frame (--indirect-scale 4): the left half of the frame is one
// surface, whose texels carry light 1, the right half another, whose texels carry 0. The
// edge-aware upsampling keeps each half's light on its side (to 1e-6); bilinear (the control)
// mixes them next to the edge. Two edges: a crease (the normals differ) and a depth step (the
// same normal, planes 5 cm apart).
TEST_CASE("render: edge-aware upsampling keeps each surface's light on its side of an edge",
          "[gl][render]") {
  test::glContext();
  const int w = 16, h = 8, lw = 4, lh = 2;
  const gl::Texture zero = constant("test.zero", GL_RGBA16F, w, h, 0.0f);
  const gl::Texture one = constant("test.one", GL_RGBA16F, w, h, 1.0f);
  std::vector<float> low(std::size_t(lw * lh * 4), 0.0f);
  for (int y = 0; y < lh; ++y) {
    for (int x = 0; x < lw / 2; ++x) {
      for (int c = 0; c < 4; ++c) low[std::size_t((y * lw + x) * 4 + c)] = 1.0f;
    }
  }
  const gl::Texture diffuse = texture("test.indirect.quarter", GL_RGBA16F, lw, lh, low);
  for (const bool crease : {true, false}) {
    INFO((crease ? "crease" : "depth step"));
    std::vector<float> position(std::size_t(w * h * 4)), normal(std::size_t(w * h * 4));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t((y * w + x) * 4);
        const bool left = x < w / 2;
        const float u = 0.01f * float(x), v = 0.01f * float(y);
        if (left || !crease) {  // the plane z = 0, or z = 0.05 right of a depth step
          position[i] = u, position[i + 1] = v, position[i + 2] = left ? 0.0f : 0.05f;
          normal[i + 2] = 1.0f;
        } else {  // the plane x = 0.08, at right angles to the left one
          position[i] = 0.08f, position[i + 1] = v, position[i + 2] = u - 0.08f;
          normal[i] = 1.0f;
        }
        position[i + 3] = 1.0f;
      }
    }
    const gl::Texture p = texture("test.gbuffer.position", GL_RGBA32F, w, h, position);
    const gl::Texture n = texture("test.gbuffer.normal", GL_RGBA16F, w, h, normal);
    CompositeInputs in;
    in.direct = &zero;
    in.emission = &zero;
    in.albedo = &one;
    in.position = &p;
    in.normal = &n;
    in.indirect.diffuse = &diffuse;
    CompositeSettings s;
    s.toneMap = ToneMap::Clamp;
    const Output edge = composite(in, s, w, h);
    s.edgeAwareUpsample = false;
    const Output bilinear = composite(in, s, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        INFO("pixel " << x << "," << y);
        const float want = x < w / 2 ? 1.0f : 0.0f;
        CHECK(edge.linear.rgba[std::size_t((y * w + x) * 4)] == Approx(want).margin(1e-6));
      }
    }
    // The control: bilinear weights put 0.625 of the left texel on the last left pixel.
    CHECK(bilinear.linear.rgba[std::size_t((0 * w + 7) * 4)] == Approx(0.625f).margin(1e-3));
    CHECK(bilinear.linear.rgba[std::size_t((0 * w + 8) * 4)] == Approx(0.375f).margin(1e-3));
  }
}

TEST_CASE("render: the composite refuses a missing input and names it", "[gl][render]") {
  test::glContext();
  const gl::Texture zero = constant("test.zero", GL_RGBA16F, 4, 4, 0.0f);
  const gl::Texture released;  // a texture that was given back (or never made)
  CompositeInputs in;
  in.direct = &zero;
  in.emission = &zero;
  CHECK_THROWS_WITH(composite(in, CompositeSettings{}, 4, 4), "composite: no albedo texture");
  in.albedo = &released;
  CHECK_THROWS_WITH(composite(in, CompositeSettings{}, 4, 4), "composite: no albedo texture");
  in.albedo = &zero;
  in.direct = nullptr;
  CHECK_THROWS_WITH(composite(in, CompositeSettings{}, 4, 4), "composite: no direct texture");
  in.direct = &zero;
  CHECK_NOTHROW(composite(in, CompositeSettings{}, 4, 4));
}
