#include "octree/BrickReadback.h"

#include "shared/brick.h"

namespace svo {

BrickTextureImage::BrickTextureImage(const gl::Texture& texture, glm::uvec3 texels)
    : texels_(texels), rgba_(std::size_t(texels.x) * texels.y * texels.z * 4) {
  if (rgba_.empty()) return;
  glGetTextureImage(texture.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(rgba_.size() * sizeof(float)),
                    rgba_.data());
}

glm::vec4 BrickTextureImage::texel(glm::uvec3 at) const {
  const std::size_t i = ((std::size_t(at.z) * texels_.y + at.y) * texels_.x + at.x) * 4;
  return glm::vec4(rgba_[i], rgba_[i + 1], rgba_[i + 2], rgba_[i + 3]);
}

glm::vec4 BrickTextureImage::brickSample(std::uint32_t brickWord, int t) const {
  const glm::uvec3 origin = shared::svoUnpackBrick(brickWord) * SVO_BRICK_SIZE;
  return texel(origin + glm::uvec3(unsigned(t % 3), unsigned((t / 3) % 3), unsigned(t / 9)));
}

}  // namespace svo
