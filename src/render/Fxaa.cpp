#include "render/Fxaa.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/fxaa.h"

namespace svo {

FxaaPass::FxaaPass(const gl::ShaderLibrary& shaders)
    : program_(shaders.build("fxaa", {"render/fxaa.comp"})) {}

void FxaaPass::run(const gl::Texture& source, const gl::Texture& target, int width, int height,
                   Profiler& profiler) const {
  if (!source || !target) throw std::invalid_argument("fxaa: no source or target texture");
  if (source.id() == target.id()) {
    throw std::invalid_argument("fxaa: the source and the target are one texture");
  }
  auto scope = profiler.scope("fxaa");
  program_.use();
  glBindTextureUnit(SVO_TEX_FXAA_SOURCE, source.id());
  glBindImageTexture(SVO_IMG_FXAA_OUTPUT, target.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
  glDispatchCompute(shared::svoTiles(GLuint(width), SVO_IMAGE_TILE),
                    shared::svoTiles(GLuint(height), SVO_IMAGE_TILE), 1);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                  GL_TEXTURE_UPDATE_BARRIER_BIT);
  gl::checkErrors("fxaa");
}

ImageRgb8 fxaaReference(const ImageRgb8& image) {
  const int w = image.width, h = image.height;
  const auto at = [&](int x, int y) {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    const std::size_t i = (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3;
    return glm::vec3(image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]) / 255.0f;
  };
  const auto luma = [](glm::vec3 c) { return shared::svoFxaaLuma(c); };
  ImageRgb8 out = image;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Rows run top to bottom here, so north (+y in the GPU's image) is the row above, y - 1.
      const glm::vec3 c = at(x, y), cn = at(x, y - 1), cs = at(x, y + 1), cw = at(x - 1, y),
                      ce = at(x + 1, y);
      const shared::FxaaBlend b = shared::svoFxaaBlend(
          luma(c), luma(cn), luma(cs), luma(cw), luma(ce), luma(at(x - 1, y - 1)),
          luma(at(x + 1, y - 1)), luma(at(x - 1, y + 1)), luma(at(x + 1, y + 1)));
      const glm::vec3 other = b.neighbour == SVO_FXAA_NORTH ? cn
                              : b.neighbour == SVO_FXAA_SOUTH ? cs
                              : b.neighbour == SVO_FXAA_WEST  ? cw
                              : b.neighbour == SVO_FXAA_EAST  ? ce
                                                              : c;
      float weight = b.weight;
      if (b.neighbour != SVO_FXAA_NONE) {
        // Follow the edge both ways for its ends (shaders/render/fxaa.comp; north is y - 1 here).
        const glm::ivec2 across = b.neighbour == SVO_FXAA_NORTH ? glm::ivec2(0, -1)
                                  : b.neighbour == SVO_FXAA_SOUTH ? glm::ivec2(0, 1)
                                  : b.neighbour == SVO_FXAA_WEST  ? glm::ivec2(-1, 0)
                                                                  : glm::ivec2(1, 0);
        const glm::ivec2 along = across.y != 0 ? glm::ivec2(1, 0) : glm::ivec2(0, 1);
        const float m = luma(c), l = luma(other);
        const float edge = 0.5f * (m + l), threshold = 0.25f * std::abs(l - m);
        int dist[2] = {SVO_FXAA_SEARCH_STEPS + 1, SVO_FXAA_SEARCH_STEPS + 1};
        float delta[2] = {0.0f, 0.0f};
        for (int side = 0; side < 2; ++side) {
          const glm::ivec2 step = side == 0 ? -along : along;
          for (int k = 1; k <= SVO_FXAA_SEARCH_STEPS; ++k) {
            const glm::ivec2 q = glm::ivec2(x, y) + k * step;
            const float d = 0.5f * (luma(at(q.x, q.y)) + luma(at(q.x + across.x, q.y + across.y))) - edge;
            if (std::abs(d) >= threshold) {
              dist[side] = k;
              delta[side] = d;
              break;
            }
          }
        }
        weight = std::max(weight, shared::svoFxaaEndWeight(m, l, dist[0], delta[0], dist[1], delta[1]));
      }
      const glm::vec3 r = glm::mix(c, other, weight);
      const std::size_t i = (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3;
      for (int k = 0; k < 3; ++k) {
        out.rgb[i + std::size_t(k)] =
            std::uint8_t(std::floor(std::clamp(r[k], 0.0f, 1.0f) * 255.0f + 0.5f));
      }
    }
  }
  return out;
}

}  // namespace svo
