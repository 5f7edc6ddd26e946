#include "render/PartUpsampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gl/Profiler.h"

namespace svo {
namespace {

gl::Texture frameTexture(const char* label, GLenum format, int width, int height, float value) {
  gl::Texture t(label, GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, format, width, height);
  const float texel[4] = {value, value, value, 1.0f};
  glClearTexImage(t.id(), 0, GL_RGBA, GL_FLOAT, texel);
  return t;
}

}  // namespace

PartUpsampler::PartUpsampler(const gl::ShaderLibrary& shaders, int width, int height)
    : pass_(shaders),
      black_(frameTexture("parts.black", GL_RGBA16F, width, height, 0.0f)),
      white_(frameTexture("parts.white", GL_RGBA16F, width, height, 1.0f)),
      linear_(frameTexture("parts.linear", GL_RGBA32F, width, height, 0.0f)),
      display_(frameTexture("parts.display", GL_RGBA8, width, height, 0.0f)),
      width_(width),
      height_(height) {}

ImageF PartUpsampler::part(const std::string& name, const IndirectInputs& in, const GBuffer& g,
                           const CompositeSettings& frame) {
  const gl::Texture* texture = name == "indirect-diffuse" ? in.diffuse
                               : name == "glossy"         ? in.glossy
                               : name == "ao"             ? in.ao
                                                          : nullptr;
  if (texture == nullptr) {
    throw std::invalid_argument("PartUpsampler: no part \"" + name +
                                "\" (expected indirect-diffuse, glossy or ao)");
  }
  ImageF own = readTexture(*texture);
  if (own.width == width_ && own.height == height_) return own;  // traced at the frame's size
  CompositeInputs c;
  c.direct = &black_;
  c.emission = &black_;
  c.albedo = &white_;
  c.position = &g.position;
  c.normal = &g.normal;
  c.indirect.diffuse = &black_;
  c.indirect.glossy = &black_;
  c.indirect.ao = &white_;
  CompositeSettings s;
  s.direct = s.indirectDiffuse = s.glossy = s.ao = 0.0f;
  s.edgeAwareUpsample = frame.edgeAwareUpsample;
  if (name == "indirect-diffuse") {
    c.indirect.diffuse = texture;
    s.indirectDiffuse = 1.0f;
  } else if (name == "glossy") {
    c.indirect.glossy = texture;
    s.glossy = 1.0f;
  } else {
    c.direct = &white_;  // ao x (1 x direct): the ao alone
    c.indirect.ao = texture;
    s.direct = 1.0f;
    s.ao = 1.0f;
  }
  Profiler profiler(false);
  pass_.run(c, s, linear_, display_, width_, height_, profiler);
  return readTexture(linear_);
}

double partsSumError(const ImageF& emission, const ImageF& direct, const ImageF& albedo,
                     const ImageF& diffuse, const ImageF& glossy, const ImageF& total) {
  const std::pair<const char*, const ImageF*> parts[] = {{"emission", &emission},
                                                         {"direct", &direct},
                                                         {"albedo", &albedo},
                                                         {"indirect-diffuse", &diffuse},
                                                         {"glossy", &glossy}};
  for (const auto& [name, image] : parts) {
    if (image->width != total.width || image->height != total.height ||
        image->rgba.size() != total.rgba.size()) {
      throw std::invalid_argument(std::string("partsSumError: ") + name + " is " +
                                  std::to_string(image->width) + "x" +
                                  std::to_string(image->height) + ", the total " +
                                  std::to_string(total.width) + "x" +
                                  std::to_string(total.height));
    }
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < total.rgba.size(); ++k) {
    if (k % 4 == 3) continue;
    const double sum = double(emission.rgba[k]) + double(direct.rgba[k]) +
                       double(albedo.rgba[k]) * double(diffuse.rgba[k]) + double(glossy.rgba[k]);
    const double d = std::abs(sum - double(total.rgba[k])) / (std::abs(sum) + 1e-3);
    if (std::isnan(d)) return d;  // a NaN anywhere is the worst difference
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace svo
