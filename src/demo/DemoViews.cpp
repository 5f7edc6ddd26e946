#include "demo/DemoViews.h"

#include <algorithm>
#include <cmath>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo::demo {
namespace {

// view.frag's modes.
enum Mode : int {
  kAsIs = 0,
  kRadiance = 1,
  kGrey = 2,
  kNormal = 3,
  kAlbedo = 4,
  kSlice = 5,
  kSliceHdr = 6,
  kSliceRaw = 7
};

int toneMapIndex(ToneMap t) {
  return t == ToneMap::AcesFitted ? 0 : (t == ToneMap::Reinhard ? 1 : 2);
}

}  // namespace

DemoViews::DemoViews(const gl::ShaderLibrary& shaders)
    : view_(shaders.build("demo.view", {"demo/view.vert", "demo/view.frag"})),
      voxels_(shaders.build("demo.voxels", {"demo/voxels.comp"})),
      boxes_(shaders.build("demo.boxes", {"demo/boxes.vert", "demo/boxes.frag"})),
      vao_("demo.empty"),
      linear_("demo.linear") {
  glSamplerParameteri(linear_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(linear_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(linear_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(linear_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

int DemoViews::brickSlices(const GlobalIllumination& gi) {
  if (gi.store() == StoreKind::Dense) return gi.dense().resolution();
  return int(gi.voxels().octree.bricks().texels().z);
}

std::size_t DemoViews::bytes() const {
  return std::size_t(voxelSize_.x) * std::size_t(voxelSize_.y) * 4;
}

void DemoViews::blit(const gl::Texture& texture, int mode, const DemoControls& c,
                     glm::ivec2 viewport) const {
  glViewport(0, 0, viewport.x, viewport.y);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  view_.use();
  glUniform1i(view_.uniform("mode"), mode);
  glUniform1f(view_.uniform("exposure"), std::exp2(c.frame.exposureEv));
  glUniform1i(view_.uniform("toneMapOp"), toneMapIndex(c.frame.toneMap));
  glUniform1i(view_.uniform("sliceZ"), c.brickSlice);
  glUniform2f(view_.uniform("viewportSize"), float(viewport.x), float(viewport.y));
  if (mode >= kSlice) {
    glBindTextureUnit(SVO_TEX_VIEW_VOLUME, texture.id());
    glBindSampler(SVO_TEX_VIEW_VOLUME, 0);
  } else {
    glBindTextureUnit(SVO_TEX_VIEW_SOURCE, texture.id());
    glBindSampler(SVO_TEX_VIEW_SOURCE, linear_.id());
  }
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindSampler(SVO_TEX_VIEW_SOURCE, 0);
}

void DemoViews::voxels(const DemoControls& c, const Renderer& renderer,
                       const GlobalIllumination& gi, Profiler& profiler) {
  auto scope = profiler.scope("view.voxels");
  const int w = renderer.settings().width, h = renderer.settings().height;
  if (voxelSize_ != glm::ivec2(w, h)) {
    voxelImage_ = gl::Texture("demo.voxels", GL_TEXTURE_2D);
    glTextureStorage2D(voxelImage_.id(), 1, GL_RGBA8, w, h);
    glTextureParameteri(voxelImage_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(voxelImage_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    voxelSize_ = {w, h};
  }
  const Octree& octree = gi.voxels().octree;
  const GBuffer& g = renderer.gbuffer();
  voxels_.use();
  const glm::mat4 inverse = glm::inverse(g.projection * g.view);
  glUniformMatrix4fv(voxels_.uniform("inverseViewProjection"), 1, GL_FALSE, &inverse[0][0]);
  glUniform3fv(voxels_.uniform("cameraPosition"), 1, &g.cameraPosition[0]);
  glUniform3fv(voxels_.uniform("gridOrigin"), 1, &octree.grid().origin[0]);
  glUniform1f(voxels_.uniform("gridExtent"), octree.grid().extent);
  glUniform1ui(voxels_.uniform("depth"), std::uint32_t(octree.depth()));
  glUniform1ui(voxels_.uniform("level"),
               std::uint32_t(std::clamp(c.voxelLevel, 1, octree.depth())));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
  glBindTextureUnit(SVO_TEX_VOXEL_ALBEDO, octree.bricks().textures.albedo.id());
  glBindImageTexture(SVO_IMG_DEMO_VOXELS, voxelImage_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA8);
  glDispatchCompute(shared::svoTiles(std::uint32_t(w), SVO_IMAGE_TILE), shared::svoTiles(std::uint32_t(h), SVO_IMAGE_TILE), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  gl::checkErrors("view.voxels");
}

void DemoViews::boxes(const DemoControls& c, const Renderer& renderer, const GlobalIllumination& gi,
                      glm::ivec2 viewport, Profiler& profiler) const {
  auto scope = profiler.scope("view.boxes");
  const Octree& octree = gi.voxels().octree;
  const int level = std::clamp(c.voxelLevel, 1, octree.depth());
  if (std::size_t(level) >= octree.levelRanges().size() || !octree.nodePositions()) return;
  const GBuffer& g = renderer.gbuffer();
  const glm::mat4 viewProjection = g.projection * g.view;
  glViewport(0, 0, viewport.x, viewport.y);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  boxes_.use();
  glUniformMatrix4fv(boxes_.uniform("viewProjection"), 1, GL_FALSE, &viewProjection[0][0]);
  glUniform3fv(boxes_.uniform("gridOrigin"), 1, &octree.grid().origin[0]);
  glUniform1f(boxes_.uniform("gridExtent"), octree.grid().extent);
  glUniform1ui(boxes_.uniform("level"), std::uint32_t(level));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS, octree.nodePositions().id());
  glBindVertexArray(vao_.id());
  for (const Octree::TileRange& r : octree.levelRanges()[std::size_t(level)]) {
    glUniform1ui(boxes_.uniform("firstNode"), r.start * 8u);
    glDrawArrays(GL_LINES, 0, GLsizei(r.count * 8u * 24u));
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  gl::checkErrors("view.boxes");
}

void DemoViews::show(const DemoControls& c, const Renderer& renderer, const GlobalIllumination& gi,
                     glm::ivec2 viewport, Profiler& profiler) {
  const IndirectInputs in = renderer.resolvedIndirect();
  switch (c.view) {
    case View::Final:
      blit(renderer.display(), kAsIs, c, viewport);
      break;
    case View::Direct:
      blit(renderer.direct(), kRadiance, c, viewport);
      break;
    case View::IndirectDiffuse:
      blit(*in.diffuse, kRadiance, c, viewport);
      break;
    case View::Glossy:
      blit(*in.glossy, kRadiance, c, viewport);
      break;
    case View::Ao:
      blit(*in.ao, kGrey, c, viewport);
      break;
    case View::Normal:
      blit(renderer.gbuffer().normal, kNormal, c, viewport);
      break;
    case View::Albedo:
      blit(renderer.gbuffer().albedo, kAlbedo, c, viewport);
      break;
    case View::Voxels:
      if (gi.store() == StoreKind::Dense) {  // the octree's views; the dense store has slices
        blit(renderer.display(), kAsIs, c, viewport);
        break;
      }
      voxels(c, renderer, gi, profiler);
      blit(voxelImage_, kAsIs, c, viewport);
      break;
    case View::NodeBoxes:
      blit(renderer.display(), kAsIs, c, viewport);
      if (gi.store() != StoreKind::Dense) boxes(c, renderer, gi, viewport, profiler);
      break;
    case View::BrickSlice: {
      if (gi.store() == StoreKind::Dense) {  // the same textures' dense counterparts, level 0
        const DenseStore& d = gi.dense();
        switch (c.brickTexture) {
          case BrickTexture::Albedo:
            blit(d.albedo, kSlice, c, viewport);
            break;
          case BrickTexture::Normal:
            blit(d.normal, kSliceRaw, c, viewport);
            break;
          case BrickTexture::Emission:
            blit(d.emission, kSliceHdr, c, viewport);
            break;
          case BrickTexture::Opacity:
            blit(d.radiance[0], kSliceRaw, c, viewport);
            break;
          case BrickTexture::RadianceXp:
            blit(d.radiance[0], kSliceHdr, c, viewport);
            break;
        }
        break;
      }
      const BrickTextures& t = gi.voxels().octree.bricks().textures;
      switch (c.brickTexture) {
        case BrickTexture::Albedo:
          blit(t.albedo, kSlice, c, viewport);
          break;
        case BrickTexture::Normal:
          blit(t.normal, kSliceRaw, c, viewport);
          break;
        case BrickTexture::Emission:
          blit(t.emission, kSliceHdr, c, viewport);
          break;
        case BrickTexture::Opacity:
          blit(t.opacity, kSliceRaw, c, viewport);
          break;
        case BrickTexture::RadianceXp:
          blit(gi.radiance().directions[0], kSliceHdr, c, viewport);
          break;
      }
      break;
    }
  }
  gl::checkErrors("view");
}

}  // namespace svo::demo
