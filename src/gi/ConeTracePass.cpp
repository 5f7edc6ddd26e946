#include "gi/ConeTracePass.h"

#include <algorithm>
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include <cmath>

#include "gl/GlError.h"

namespace svo {
namespace {

gl::Texture target(const char* label, int w, int h) {
  gl::Texture t(label, GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, GL_RGBA16F, w, h);
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace

ConeTracePass::ConeTracePass(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("cones", {"cone_trace.comp"})),
      dense_(shaders.build("cones.dense", {"cone_trace.comp"}, {{"SVO_DENSE_STORE", "1"}})) {}

std::size_t ConeTracePass::bytes() const {
  return std::size_t(width_) * std::size_t(height_) * 8 * 4;
}

IndirectInputs ConeTracePass::run(const GBuffer& g, const Octree& octree,
                                  const RadiancePool& radiance, const std::vector<Light>& lights,
                                  const IndirectSettings& s, Profiler& profiler,
                                  IndirectStats* stats) {
  auto scope = profiler.scope("cones");
  prepareTargets(g, s);
  ConeTracer::bind(program_, octree, radiance, s.cones);
  return trace(program_, g, lights, s, stats);
}

IndirectInputs ConeTracePass::run(const GBuffer& g, const DenseStore& dense,
                                  const std::vector<Light>& lights, const IndirectSettings& s,
                                  Profiler& profiler, IndirectStats* stats) {
  auto scope = profiler.scope("cones");
  prepareTargets(g, s);
  ConeTracer::bind(dense_, dense, s.cones);
  return trace(dense_, g, lights, s, stats);
}

void ConeTracePass::prepareTargets(const GBuffer& g, const IndirectSettings& s) {
  const int scale = std::max(1, s.scale);
  const int w = std::max(1, g.width / scale), h = std::max(1, g.height / scale);
  if (w != width_ || h != height_) {
    diffuse_ = target("cones.diffuse", w, h);
    glossy_ = target("cones.glossy", w, h);
    ao_ = target("cones.ao", w, h);
    visibility_ = target("cones.visibility", w, h);
    width_ = w;
    height_ = h;
  }
}

IndirectInputs ConeTracePass::trace(const gl::Program& program, const GBuffer& g,
                                    const std::vector<Light>& lights, const IndirectSettings& s,
                                    IndirectStats* stats) {
  const int w = width_, h = height_;
  glUniform2i(program.uniform("targetSize"), w, h);
  glUniform2i(program.uniform("frameSize"), g.width, g.height);
  glUniform3f(program.uniform("cameraPosition"), g.cameraPosition.x, g.cameraPosition.y,
              g.cameraPosition.z);
  glUniform1i(program.uniform("doDiffuse"), s.diffuse ? 1 : 0);
  glUniform1i(program.uniform("doGlossy"), s.glossy ? 1 : 0);
  glUniform1f(program.uniform("glossyRoughness"), s.glossyRoughness);
  std::vector<glm::vec4> cones;
  if (s.softShadows) {
    for (const Light& l : lights) {
      if (cones.size() == 4) break;
      cones.push_back(l.type == LightType::Directional ? glm::vec4(-l.direction, 1.0f)
                                                       : glm::vec4(l.position, 0.0f));
    }
  }
  glUniform1i(program.uniform("lightCount"), GLint(cones.size()));
  if (!cones.empty())
    glUniform4fv(program.uniform("lightCone"), GLsizei(cones.size()), &cones[0].x);
  glUniform1f(program.uniform("shadowAperture"), s.shadowApertureDegrees * 3.14159265f / 180.0f);
  glBindTextureUnit(SVO_TEX_G_POSITION, g.position.id());
  glBindTextureUnit(SVO_TEX_G_NORMAL, g.normal.id());
  glBindTextureUnit(SVO_TEX_G_ALBEDO, g.albedo.id());
  glBindImageTexture(SVO_IMG_CONE_DIFFUSE, diffuse_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  glBindImageTexture(SVO_IMG_CONE_GLOSSY, glossy_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  glBindImageTexture(SVO_IMG_CONE_AO, ao_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  glBindImageTexture(SVO_IMG_CONE_VISIBILITY, visibility_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  if (!counters_) {
    const std::uint32_t zero[2] = {0, 0};
    counters_ = gl::Buffer("cones.counters", sizeof zero, zero);
  } else {
    counters_.clearToZero();
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_CONE_COUNTERS, counters_.id());
  glDispatchCompute(shared::svoTiles(GLuint(w), SVO_IMAGE_TILE), shared::svoTiles(GLuint(h), SVO_IMAGE_TILE), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                  GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::checkErrors("cones");
  if (stats != nullptr) {
    std::uint32_t c[2] = {0, 0};
    counters_.download(c, sizeof c);
    stats->coneSamples = c[0];
    stats->skips = c[1];
  }
  IndirectInputs out;
  out.diffuse = s.diffuse ? &diffuse_ : nullptr;
  out.glossy = s.glossy ? &glossy_ : nullptr;
  out.ao = s.diffuse ? &ao_ : nullptr;
  return out;
}

}  // namespace svo
