// The R11F_G11F_B10F quantizer of shared/brick.h, which the emission bricks are rounded with
// before every store (border transfer, mipmap) and the CPU brick reference rounds alike: its
// results are the format's nearest values (closed forms, and glm's own packing of the format),
// the GLSL build gives the same bits as the C++ one, and an image store keeps them exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "GlTestContext.h"
#include "gl/GlError.h"
#include "gl/Handles.h"
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/dispatch.h"

using namespace svo;

namespace {

float quantize(float x, int channel) {
  return shared::svoQuantizeR11G11B10F(glm::vec3(x))[channel];
}

// Values spread evenly over the format's exponents (2^-24 to 2^17, past both ends), a tenth of
// them exact powers of two or halfway points of the red channel's step, and zero, negatives,
// infinity and NaN.
std::vector<glm::vec4> testValues(std::size_t count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> exponent(-24.0f, 17.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<glm::vec4> v;
  for (std::size_t i = 0; i < count; ++i) {
    glm::vec4 x;
    for (int c = 0; c < 3; ++c) {
      const float e = std::floor(exponent(rng));
      x[c] = i % 10 == 0 ? std::ldexp(1.0f + float(i % 64) / 64.0f + 1.0f / 128.0f, int(e))
                         : std::exp2(e) * (1.0f + unit(rng));
    }
    x.w = 0.0f;
    v.push_back(x);
  }
  v[1] = glm::vec4(0.0f, -1.0f, -0.0f, 0.0f);
  v[2] = glm::vec4(std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                   1e30f, 0.0f);
  return v;
}

}  // namespace

TEST_CASE("the R11G11B10F quantizer rounds to the nearest value the format holds", "[cpu]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Nothing below zero, and NaN, in an unsigned float: 0.
  for (float x : {0.0f, -0.0f, -1.0f, -1e30f, nan}) {
    INFO(x);
    CHECK(quantize(x, 0) == 0.0f);
    CHECK(quantize(x, 2) == 0.0f);
  }
  // The largest values: (2 - 2^-6) 2^15 in 11 bits, (2 - 2^-5) 2^15 in 10; anything above is
  // clamped to them (GL's conversion may give infinity there; the bricks never want it).
  CHECK(quantize(65024.0f, 0) == 65024.0f);
  CHECK(quantize(1e9f, 0) == 65024.0f);
  CHECK(quantize(std::numeric_limits<float>::infinity(), 1) == 65024.0f);
  CHECK(quantize(64512.0f, 2) == 64512.0f);
  CHECK(quantize(65000.0f, 2) == 64512.0f);
  // Normal values: 6 mantissa bits for red and green, 5 for blue; halfway rounds up.
  CHECK(quantize(1.0f, 0) == 1.0f);
  CHECK(quantize(1.0f + 1.0f / 128.0f, 0) == 1.0f + 1.0f / 64.0f);
  CHECK(quantize(1.0f + 1.0f / 128.0f - 1.0f / 1048576.0f, 0) == 1.0f);
  CHECK(quantize(1.0f + 1.0f / 64.0f, 2) == 1.0f + 1.0f / 32.0f);
  CHECK(quantize(1.0f + 1.0f / 64.0f - 1.0f / 1048576.0f, 2) == 1.0f);
  CHECK(quantize(3.0f - 1.0f / 128.0f, 0) == 3.0f);  // a carry into the exponent's next binade
  CHECK(quantize(1.99f, 0) == 2.0f - 1.0f / 64.0f);
  // Below the smallest normal value 2^-14 the step is fixed: 2^-20 (red), 2^-19 (blue).
  const float r = std::ldexp(1.0f, -20), b = std::ldexp(1.0f, -19);
  CHECK(quantize(std::ldexp(1.0f, -14), 0) == std::ldexp(1.0f, -14));
  CHECK(quantize(r, 0) == r);
  CHECK(quantize(1.4f * r, 0) == r);
  CHECK(quantize(1.6f * r, 0) == 2.0f * r);
  CHECK(quantize(0.4f * r, 0) == 0.0f);
  CHECK(quantize(37.3f * r, 0) == 37.0f * r);
  CHECK(quantize(1.6f * b, 2) == 2.0f * b);

  // Every value of the sweep: held by the format exactly (a normal value has no mantissa bit
  // below the channel's last and an exponent of -14 to 15; a denormal one is a whole multiple
  // of the fixed step; glm's packing of the format cannot serve as the check: glm 0.9.9
  // unpacks its own packing of the denormals, and of some zeros beside them, as other values), and within half a step of the input, the step of
  // the input's binade: so no value of the format is nearer.
  double worst[3] = {0.0, 0.0, 0.0};
  std::size_t checked = 0, denormal = 0;
  const float smallestNormal = std::ldexp(1.0f, -14);
  for (const glm::vec4& x : testValues(100000)) {
    const glm::vec3 q = shared::svoQuantizeR11G11B10F(glm::vec3(x));
    for (int c = 0; c < 3; ++c) {
      const int bits = c == 2 ? 5 : 6;
      if (q[c] >= smallestNormal) {
        int e = 0;
        std::frexp(q[c], &e);
        CHECK((glm::floatBitsToUint(q[c]) & ((1u << (23 - bits)) - 1u)) == 0u);
        CHECK(e - 1 <= 15);
      } else if (q[c] > 0.0f) {
        const float units = q[c] / std::ldexp(1.0f, -14 - bits);
        CHECK(units == std::floor(units));
        ++denormal;
      } else {
        CHECK(q[c] == 0.0f);
      }
    }
    for (int c = 0; c < 3; ++c) {
      const float v = x[c];
      if (!(v > 0.0f) || v >= (c == 2 ? 64512.0f : 65024.0f)) continue;
      const int bits = c == 2 ? 5 : 6;
      int e = 0;
      std::frexp(v, &e);  // v = f 2^e, f in [0.5, 1)
      const double step = std::ldexp(1.0, std::max(e - 1, -14) - bits);
      const double err = std::abs(double(v) - double(q[c]));
      if (err > 0.5 * step) {
        FAIL_CHECK("channel " << c << ": " << v << " -> " << q[c] << ", more than half a step "
                              << step << " away");
      }
      if (v >= std::ldexp(1.0f, -14)) worst[c] = std::max(worst[c], err / double(v));
      ++checked;
    }
  }
  std::printf("[packed float] %zu values (%zu denormal): largest relative error red %.3g, green %.3g, blue %.3g "
              "(bounds 2^-7 = %.3g, 2^-6 = %.3g)\n",
              checked, denormal, worst[0], worst[1], worst[2], std::ldexp(1.0, -7), std::ldexp(1.0, -6));
  CHECK(checked > 250000);
  CHECK(denormal > 10000);
  CHECK(worst[0] <= std::ldexp(1.0, -7));
  CHECK(worst[1] <= std::ldexp(1.0, -7));
  CHECK(worst[2] <= std::ldexp(1.0, -6));
  CHECK(worst[0] > std::ldexp(1.0, -8));  // the sweep reaches the bound's neighbourhood
}

TEST_CASE("a quantized R11G11B10F value packs into one word and back exactly", "[cpu]") {
  // The leaf values keep a voxel's emission as the format's bits (shared/brick.h).
  std::size_t checked = 0, differ = 0;
  for (const glm::vec4& x : testValues(100000)) {
    const glm::vec3 q = shared::svoQuantizeR11G11B10F(glm::vec3(x));
    const glm::vec3 back = shared::svoUnpackR11G11B10F(shared::svoPackR11G11B10F(q));
    ++checked;
    if (back != q && differ++ < 5) UNSCOPED_INFO(q.x << ", " << q.y << ", " << q.z << " -> " << back.x << ", " << back.y << ", " << back.z);
  }
  CHECK(differ == 0);
  CHECK(checked == 100000);
  // The channels' places: red bits 0..10, green 11..21, blue 22..31 (1.0 = exponent 15).
  CHECK(shared::svoPackR11G11B10F(glm::vec3(1.0f, 0.0f, 0.0f)) == 15u << 6u);
  CHECK(shared::svoPackR11G11B10F(glm::vec3(0.0f, 1.0f, 0.0f)) == (15u << 6u) << 11u);
  CHECK(shared::svoPackR11G11B10F(glm::vec3(0.0f, 0.0f, 1.0f)) == (15u << 5u) << 22u);
  CHECK(shared::svoPackR11G11B10F(glm::vec3(65024.0f, 65024.0f, 64512.0f)) == 0xF7FDFFBFu);
}

TEST_CASE("the GLSL R11G11B10F quantizer gives the C++ bits and the image store keeps them",
          "[gl][layout]") {
  gl::Program p = test::shaderLibrary().build("test.packed_float", {"test/packed_float.comp"});
  constexpr GLuint kWidth = 64;
  const std::vector<glm::vec4> values = testValues(64 * kWidth);
  gl::Buffer in("test.floats", values.size() * sizeof(glm::vec4), values.data());
  gl::Buffer out("test.quantized", values.size() * sizeof(glm::vec4));
  gl::Texture image("test.packed_float", GL_TEXTURE_2D);
  const GLuint height = GLuint(values.size()) / kWidth;
  glTextureStorage2D(image.id(), 1, GL_R11F_G11F_B10F, GLsizei(kWidth), GLsizei(height));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TEST_FLOATS, in.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TEST_QUANTIZED, out.id());
  glBindImageTexture(SVO_IMG_TEST_PACKED_FLOAT, image.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_R11F_G11F_B10F);
  p.use();
  glUniform1ui(p.uniform("valueCount"), GLuint(values.size()));
  glUniform1ui(p.uniform("imageWidth"), kWidth);
  glDispatchCompute(GLuint(values.size()) / SVO_GROUP_SIZE, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  gl::checkErrors("test.packed_float");

  const auto gpu = out.read<glm::vec4>(values.size());
  std::vector<float> stored(values.size() * 3);
  glGetTextureImage(image.id(), 0, GL_RGB, GL_FLOAT, GLsizei(stored.size() * sizeof(float)),
                    stored.data());
  gl::checkErrors("test.packed_float read-back");
  std::size_t shaderDiffers = 0, storeDiffers = 0, nonZero = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const glm::vec3 cpu = shared::svoQuantizeR11G11B10F(glm::vec3(values[i]));
    for (int c = 0; c < 3; ++c) {
      nonZero += cpu[c] > 0.0f;
      if (gpu[i][c] != cpu[c]) {
        if (shaderDiffers++ < 5) UNSCOPED_INFO(values[i][c] << ": GLSL " << gpu[i][c] << ", C++ " << cpu[c]);
      }
      if (stored[3 * i + std::size_t(c)] != cpu[c]) {
        if (storeDiffers++ < 5) {
          UNSCOPED_INFO(values[i][c] << ": stored " << stored[3 * i + std::size_t(c)] << ", quantized "
                                     << cpu[c]);
        }
      }
    }
  }
  // The leaf values' packing of the format (svoPackR11G11B10F) gives GL's own texel bits.
  std::vector<std::uint32_t> texels(values.size());
  glGetTextureImage(image.id(), 0, GL_RGB, GL_UNSIGNED_INT_10F_11F_11F_REV,
                    GLsizei(texels.size() * sizeof(std::uint32_t)), texels.data());
  gl::checkErrors("test.packed_float bits");
  std::size_t bitsDiffer = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t packed = shared::svoPackR11G11B10F(shared::svoQuantizeR11G11B10F(glm::vec3(values[i])));
    if (packed != texels[i] && bitsDiffer++ < 5) {
      UNSCOPED_INFO(values[i].x << ", " << values[i].y << ", " << values[i].z << ": packed " << packed
                                << ", GL's texel " << texels[i]);
    }
  }
  std::printf("[packed float gl] %zu values x 3 channels (%zu non-zero): GLSL differs from C++ "
              "in %zu, the store changes %zu, the packed bits differ from GL's texels in %zu\n",
              values.size(), nonZero, shaderDiffers, storeDiffers, bitsDiffer);
  CHECK(bitsDiffer == 0);
  CHECK(nonZero > values.size() * 2);
  CHECK(shaderDiffers == 0);
  CHECK(storeDiffers == 0);
}
