#include "render/Renderer.h"

#include <stdexcept>
#include <string>

#include "gl/GlError.h"

namespace svo {
namespace {

gl::Texture makeImage(const char* label, GLenum format, int width, int height) {
  gl::Texture t(label, GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, format, width, height);
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}

const RenderSettings& checked(const RenderSettings& s) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  auto check = [&](const char* name, int v) {
    if (v <= 0 || v > maxSize) {
      throw std::invalid_argument(std::string(name) + " must be 1 to " + std::to_string(maxSize) +
                                  ", got " + std::to_string(v));
    }
  };
  check("width", s.width);
  check("height", s.height);
  check("shadow map resolution", s.shadows.resolution);
  if (s.shadows.pcfRadius < 0 || s.shadows.pcfRadius > 8) {
    throw std::invalid_argument("PCF radius must be 0 to 8, got " +
                                std::to_string(s.shadows.pcfRadius));
  }
  return s;
}

}  // namespace

Renderer::Renderer(const gl::ShaderLibrary& shaders, const RenderSettings& settings)
    : settings_(checked(settings)),
      shadowPass_(shaders),
      gbufferPass_(shaders),
      directPass_(shaders),
      compositePass_(shaders),
      fxaaPass_(shaders),
      gbuffer_(makeGBuffer(settings.width, settings.height)),
      direct_(makeImage("render.direct", GL_RGBA32F, settings.width, settings.height)),
      linear_(makeImage("render.linear", GL_RGBA32F, settings.width, settings.height)),
      display_(makeImage("render.display", GL_RGBA8, settings.width, settings.height)),
      composited_(makeImage("render.composited", GL_RGBA8, settings.width, settings.height)) {
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // PCF across cube-face edges
  gl::checkErrors("render.allocate");
}

void Renderer::setSettings(const RenderSettings& settings) {
  if (settings.width != settings_.width || settings.height != settings_.height) {
    throw std::invalid_argument("Renderer::setSettings: the size " +
                                std::to_string(settings.width) + "x" +
                                std::to_string(settings.height) + " differs from the targets' " +
                                std::to_string(settings_.width) + "x" +
                                std::to_string(settings_.height));
  }
  settings_ = checked(settings);
}

void Renderer::renderShadows(const GpuGeometry& geometry, const std::vector<Light>& lights,
                             const Bounds& sceneBounds, Profiler& profiler) {
  shadowPass_.render(geometry, lights, sceneBounds, settings_.shadows, lights_, profiler);
}

void Renderer::renderGBuffer(const GpuGeometry& geometry, const Camera& camera,
                             Profiler& profiler) {
  gbufferPass_.run(geometry, camera, gbuffer_, profiler);
}

void Renderer::renderDirect(Profiler& profiler) {
  directPass_.run(gbuffer_, lights_, settings_, direct_, profiler, coneVisibility_);
}

IndirectInputs Renderer::resolvedIndirect() const {
  IndirectInputs r = indirect_;
  if (r.diffuse == nullptr) r.diffuse = &compositePass_.black();
  if (r.glossy == nullptr) r.glossy = &compositePass_.black();
  if (r.ao == nullptr) r.ao = &compositePass_.white();
  return r;
}

void Renderer::composite(Profiler& profiler) {
  CompositeInputs in;
  in.direct = &direct_;
  in.emission = &gbuffer_.emission;
  in.albedo = &gbuffer_.albedo;
  in.position = &gbuffer_.position;
  in.normal = &gbuffer_.normal;
  in.indirect = indirect_;
  const bool fxaa = settings_.composite.fxaa;
  compositePass_.run(in, settings_.composite, linear_, fxaa ? composited_ : display_,
                     settings_.width, settings_.height, profiler);
  if (fxaa) fxaaPass_.run(composited_, display_, settings_.width, settings_.height, profiler);
}

void Renderer::renderFrame(const GpuGeometry& geometry, const Camera& camera,
                           const std::vector<Light>& lights, const Bounds& sceneBounds,
                           Profiler& profiler, const IndirectStage& indirect) {
  renderShadows(geometry, lights, sceneBounds, profiler);
  renderGBuffer(geometry, camera, profiler);
  renderDirect(profiler);
  if (indirect) setIndirect(indirect(*this, profiler));
  composite(profiler);
}

std::size_t Renderer::targetBytes() const {
  const std::size_t pixels = std::size_t(settings_.width) * std::size_t(settings_.height);
  return gbuffer_.bytes() + pixels * (16 + 16 + 4 + 4);
}

std::size_t Renderer::lightViewBytes() const {
  std::size_t total = 0;
  for (const LightView& v : lights_) total += v.bytes();
  return total;
}

}  // namespace svo
