// A transform of the whole scene given on the command line (svo export-vdb --scale, --rotate,
// --translate): world = translate * rotate * scale * (the scene's own world position).
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "scene/Scene.h"

namespace svo {

struct SceneTransform {
  glm::vec3 scale{1.0f};             // per axis, none zero
  float degrees = 0.0f;              // rotation about `axis`, counter-clockwise looking down it
  glm::vec3 axis{0.0f, 0.0f, 1.0f};  // not zero; normalised when the matrix is made
  glm::vec3 translate{0.0f};

  [[nodiscard]] bool identity() const {
    return scale == glm::vec3(1.0f) && degrees == 0.0f && translate == glm::vec3(0.0f);
  }
  [[nodiscard]] glm::mat4 matrix() const;
};

// Parses the flags' texts (an empty text leaves that part as the identity): `scale` "S" or
// "SX,SY,SZ", none zero; `rotate` "DEG,AX,AY,AZ" with a non-zero axis; `translate` "X,Y,Z".
// Numbers must be finite. Throws std::invalid_argument naming the flag, the text and what was
// expected.
SceneTransform parseSceneTransform(const std::string& scale, const std::string& rotate,
                                   const std::string& translate);

// Applies `m` to every mesh (in front of its own transform) and to the scene's voxel bounds
// when it names them (the box around the moved corners). Camera and lights are moved too.
void transformScene(Scene& scene, const glm::mat4& m);

}  // namespace svo
