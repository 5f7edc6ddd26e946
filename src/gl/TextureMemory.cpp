#include "gl/TextureMemory.h"

namespace svo {

std::uint64_t measuredTextureBytes(const gl::Texture& texture) {
  if (!texture) return 0;
  GLint levels = 0;
  glGetTextureParameteriv(texture.id(), GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
  std::uint64_t bytes = 0;
  for (GLint level = 0; level < levels; ++level) {
    GLint w = 0, h = 0, d = 0, bits = 0;
    glGetTextureLevelParameteriv(texture.id(), level, GL_TEXTURE_WIDTH, &w);
    glGetTextureLevelParameteriv(texture.id(), level, GL_TEXTURE_HEIGHT, &h);
    glGetTextureLevelParameteriv(texture.id(), level, GL_TEXTURE_DEPTH, &d);
    for (GLenum c : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
                     GL_TEXTURE_ALPHA_SIZE}) {
      GLint b = 0;
      glGetTextureLevelParameteriv(texture.id(), level, c, &b);
      bits += b;
    }
    bytes += std::uint64_t(w) * std::uint64_t(h) * std::uint64_t(d) * std::uint64_t(bits) / 8;
  }
  return bytes;
}

}  // namespace svo
