// Primary rays through pixel centres, the ones the G-buffer rasterizes: the renderer's
// view (glm::lookAt) and projection (glm::perspective(fovY, width / height, near, far),
// OpenGL depth range -1..1), pixel (x, y) of an ImageF (rows top to bottom, so GL window row
// height - 1 - y) at its centre. The ray runs from the near plane to the far plane, as the
// rasterizer clips.
#pragma once

#include <glm/glm.hpp>

#include "scene/Scene.h"

namespace svo::reference {

struct CameraRay {
  glm::dvec3 origin{0.0};     // on the near plane
  glm::dvec3 direction{0.0};  // unit
  double length = 0.0;        // to the far plane
};

class CameraRays {
 public:
  CameraRays(const Camera& camera, int width, int height);
  [[nodiscard]] CameraRay at(int x, int y) const;
  [[nodiscard]] glm::dvec3 position() const { return position_; }

 private:
  glm::dmat4 inverseViewProjection_{1.0};
  glm::dvec3 position_{0.0};
  int width_ = 1;
  int height_ = 1;
};

}  // namespace svo::reference
