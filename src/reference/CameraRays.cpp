#include "reference/CameraRays.h"

#include <glm/gtc/matrix_transform.hpp>

namespace svo::reference {

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : position_(camera.position), width_(width), height_(height) {
  // The same float matrices the G-buffer pass builds, inverted in double.
  const glm::mat4 view = glm::lookAt(camera.position, camera.target, camera.up);
  const glm::mat4 projection =
      glm::perspective(glm::radians(camera.fovYDegrees), float(width) / float(height),
                       camera.nearPlane, camera.farPlane);
  const glm::mat4 viewProjection = projection * view;
  inverseViewProjection_ = glm::inverse(glm::dmat4(viewProjection));
}

CameraRay CameraRays::at(int x, int y) const {
  const double ndcX = 2.0 * (double(x) + 0.5) / double(width_) - 1.0;
  const double ndcY = 1.0 - 2.0 * (double(y) + 0.5) / double(height_);
  const glm::dvec4 n = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
  const glm::dvec4 f = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
  const glm::dvec3 nearPoint = glm::dvec3(n) / n.w;
  const glm::dvec3 farPoint = glm::dvec3(f) / f.w;
  CameraRay ray;
  ray.origin = nearPoint;
  ray.length = glm::length(farPoint - nearPoint);
  ray.direction = (farPoint - nearPoint) / ray.length;
  return ray;
}

}  // namespace svo::reference
