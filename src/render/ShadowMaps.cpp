#include "render/ShadowMaps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {
namespace {

constexpr float kMaxSpotHalfAngleDegrees = 85.0f;  // a perspective map covers at most this

std::array<glm::vec3, 8> corners(const Bounds& b) {
  std::array<glm::vec3, 8> c{};
  for (int i = 0; i < 8; ++i) {
    c[std::size_t(i)] = glm::vec3((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                                  (i & 4) ? b.max.z : b.min.z);
  }
  return c;
}

// An up vector not parallel to `forward`.
glm::vec3 upFor(const glm::vec3& forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// Near and far planes of a perspective view from `eye` that holds the whole scene.
void depthRange(LightView& v, const glm::vec3& eye, const Bounds& scene) {
  float far = 0.0f;
  for (const glm::vec3& c : corners(scene)) far = std::max(far, glm::length(c - eye));
  v.farPlane = std::max(far * 1.05f, 1e-3f);
  v.nearPlane = std::max(v.farPlane * 1e-3f, 1e-5f);
}

gl::Texture makeTarget(const std::string& label, GLenum target, GLenum format, int size,
                       bool shadowCompare) {
  gl::Texture t(label, target);
  glTextureStorage2D(t.id(), 1, format, size, size);
  const GLint filter = shadowCompare ? GL_LINEAR : GL_NEAREST;
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, filter);
  const GLint wrap =
      (shadowCompare && target == GL_TEXTURE_2D) ? GL_CLAMP_TO_BORDER : GL_CLAMP_TO_EDGE;
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, wrap);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, wrap);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_R, wrap);
  if (shadowCompare) {
    // Outside a spot or directional map nothing is in shadow: the border depth is the far plane.
    const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glTextureParameterfv(t.id(), GL_TEXTURE_BORDER_COLOR, border);
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(t.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  }
  return t;
}

std::size_t texelBytes(GLenum format) {
  switch (format) {
    case GL_RGBA32F:
      return 16;
    case GL_RGBA16F:
      return 8;
    default:
      return 4;  // GL_DEPTH_COMPONENT32F
  }
}

}  // namespace

std::size_t LightView::bytes() const {
  if (!depth) return 0;
  const std::size_t texels = std::size_t(resolution) * std::size_t(resolution) * std::size_t(faces);
  return texels *
         (texelBytes(GL_DEPTH_COMPONENT32F) + texelBytes(GL_RGBA32F) + 2 * texelBytes(GL_RGBA16F));
}

LightView makeLightViewGeometry(const Light& light, const Bounds& sceneBounds, int resolution) {
  Bounds scene = sceneBounds;
  if (scene.empty()) scene = Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
  LightView v;
  v.light = light;
  v.resolution = resolution;
  const float res = float(resolution);
  switch (light.type) {
    case LightType::Point: {
      v.faces = 6;
      depthRange(v, light.position, scene);
      // The GL cube-map faces: looking along +X -X +Y -Y +Z -Z, with the up vectors that
      // make a face's rendered image match the cube map's (s, t) texel layout.
      const glm::vec3 dirs[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
      const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
      for (std::size_t f = 0; f < 6; ++f) {
        v.view[f] = glm::lookAt(light.position, light.position + dirs[f], ups[f]);
        v.projection[f] = glm::perspective(glm::radians(90.0f), 1.0f, v.nearPlane, v.farPlane);
      }
      v.texelSize = 2.0f / res;
      break;
    }
    case LightType::Spot: {
      const glm::vec3 forward = glm::normalize(light.direction);
      depthRange(v, light.position, scene);
      const float half = std::min(light.outerAngleDegrees + 1.0f, kMaxSpotHalfAngleDegrees);
      v.view[0] = glm::lookAt(light.position, light.position + forward, upFor(forward));
      v.projection[0] = glm::perspective(glm::radians(2.0f * half), 1.0f, v.nearPlane, v.farPlane);
      v.texelSize = 2.0f * std::tan(glm::radians(half)) / res;
      break;
    }
    case LightType::Directional: {
      const glm::vec3 forward = glm::normalize(light.direction);
      const float radius = 0.5f * glm::length(scene.size()) + 1e-3f;
      const glm::vec3 eye = scene.center() - forward * (2.0f * radius);
      v.view[0] = glm::lookAt(eye, scene.center(), upFor(forward));
      glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
      for (const glm::vec3& c : corners(scene)) {
        const glm::vec3 p = glm::vec3(v.view[0] * glm::vec4(c, 1.0f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      const float margin = 0.01f * radius;
      v.nearPlane = -hi.z - margin;
      v.farPlane = -lo.z + margin;
      v.projection[0] = glm::ortho(lo.x - margin, hi.x + margin, lo.y - margin, hi.y + margin,
                                   v.nearPlane, v.farPlane);
      v.texelSize = std::max(hi.x - lo.x, hi.y - lo.y) / res;
      break;
    }
  }
  return v;
}

shared::LightParams LightView::params(const ShadowSettings& shadows) const {
  shared::LightParams p{};
  p.viewProjection = viewProjection(0);
  p.position = glm::vec4(light.position, 1.0f);
  p.direction = glm::vec4(glm::normalize(light.direction), 0.0f);
  p.radiantColor = glm::vec4(light.color * light.intensity, 0.0f);
  p.spotCos = glm::vec4(std::cos(glm::radians(light.innerAngleDegrees)),
                        std::cos(glm::radians(light.outerAngleDegrees)), 0.0f, 0.0f);
  p.depthRange = glm::vec4(nearPlane, farPlane, 0.0f, 0.0f);
  p.shadowParams = glm::vec4(1.0f / float(std::max(1, resolution)), texelSize,
                             shadows.normalOffsetTexels, float(shadows.pcfRadius));
  p.type = light.type == LightType::Point  ? SVO_LIGHT_POINT
           : light.type == LightType::Spot ? SVO_LIGHT_SPOT
                                           : SVO_LIGHT_DIRECTIONAL;
  p.shadows = (shadows.enabled && depth) ? 1u : 0u;
  return p;
}

ShadowMapPass::ShadowMapPass(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("shadow_map", {"render/scene.vert", "render/shadow_map.frag"})),
      framebuffer_("shadow_map.framebuffer") {}

void ShadowMapPass::draw(const GpuGeometry& geometry, const LightView& v, int face,
                         const ShadowSettings& settings) {
  const GLuint fb = framebuffer_.id();
  const GLuint targets[4] = {v.depth.id(), v.position.id(), v.normal.id(), v.albedo.id()};
  const GLenum attachments[4] = {GL_DEPTH_ATTACHMENT, GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1,
                                 GL_COLOR_ATTACHMENT2};
  for (int i = 0; i < 4; ++i) {
    if (v.faces == 6) {
      glNamedFramebufferTextureLayer(fb, attachments[i], targets[i], 0, face);
    } else {
      glNamedFramebufferTexture(fb, attachments[i], targets[i], 0);
    }
  }
  glNamedFramebufferDrawBuffers(fb, 3, attachments + 1);
  if (glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw gl::GlError("shadow.maps: the light-view framebuffer is incomplete");
  }
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (GLint i = 0; i < 3; ++i) glClearNamedFramebufferfv(fb, GL_COLOR, i, zero);
  const float one = 1.0f;
  glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &one);

  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glViewport(0, 0, v.resolution, v.resolution);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // scenes are two-sided (open meshes, single quads)
  glDisable(GL_BLEND);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(settings.slopeBias, settings.constantBias);

  program_.use();
  const glm::mat4 vp = v.viewProjection(face);
  glProgramUniformMatrix4fv(program_.id(), 0, 1, GL_FALSE, &vp[0][0]);
  const glm::vec4 towards = v.light.type == LightType::Directional
                                ? glm::vec4(-glm::normalize(v.light.direction), 0.0f)
                                : glm::vec4(v.light.position, 1.0f);
  glProgramUniform4fv(program_.id(), 1, 1, &towards[0]);
  glBindVertexArray(geometry.vertexArray().id());
  for (const DrawRange& r : geometry.ranges()) {
    const Material& m = geometry.materials()[r.material];
    glProgramUniform4f(program_.id(), 2, m.albedo.x, m.albedo.y, m.albedo.z, 1.0f);
    glBindTextureUnit(SVO_TEX_MATERIAL_ALBEDO, geometry.albedoTexture(r.material).id());
    glDrawArrays(GL_TRIANGLES, GLint(r.firstVertex), GLsizei(r.vertexCount));
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ShadowMapPass::render(const GpuGeometry& geometry, const std::vector<Light>& lights,
                           const Bounds& sceneBounds, const ShadowSettings& settings,
                           std::vector<LightView>& views, Profiler& profiler) {
  auto scope = profiler.scope("shadow.maps");
  std::vector<LightView> previous = std::move(views);
  views.clear();
  {
    auto allocate = profiler.scope("shadow.maps.allocate");
    for (std::size_t i = 0; i < lights.size(); ++i) {
      LightView v = makeLightViewGeometry(lights[i], sceneBounds, settings.resolution);
      if (i < previous.size() && previous[i].depth && settings.enabled &&
          previous[i].faces == v.faces && previous[i].resolution == v.resolution) {
        // Same kind of map as last frame: keep its textures.
        v.depth = std::move(previous[i].depth);
        v.position = std::move(previous[i].position);
        v.normal = std::move(previous[i].normal);
        v.albedo = std::move(previous[i].albedo);
      } else if (settings.enabled) {
        const std::string name = "light" + std::to_string(i);
        const GLenum target = v.target();
        v.depth = makeTarget(name + ".depth", target, GL_DEPTH_COMPONENT32F, v.resolution, true);
        v.position = makeTarget(name + ".position", target, GL_RGBA32F, v.resolution, false);
        v.normal = makeTarget(name + ".normal", target, GL_RGBA16F, v.resolution, false);
        v.albedo = makeTarget(name + ".albedo", target, GL_RGBA16F, v.resolution, false);
      }
      views.push_back(std::move(v));
    }
  }
  {
    auto drawScope = profiler.scope("shadow.maps.draw");
    for (const LightView& v : views) {
      if (!v.depth) continue;
      for (int f = 0; f < v.faces; ++f) draw(geometry, v, f, settings);
    }
  }
  gl::checkErrors("shadow.maps");
}

}  // namespace svo
