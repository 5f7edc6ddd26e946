#include "demo/CameraController.h"

#include <algorithm>
#include <cmath>

namespace svo::demo {
namespace {

constexpr float kMaxPitch = 1.5533430f;  // 89 degrees

}  // namespace

glm::vec3 directionOf(float yaw, float pitch) {
  return {std::cos(pitch) * std::cos(yaw), std::sin(pitch), std::cos(pitch) * std::sin(yaw)};
}

CameraController::CameraController(const Camera& camera, const Bounds& scene) : base_(camera) {
  const float diagonal = std::max(1e-3f, glm::length(scene.size()));
  speed_ = 0.25f * diagonal;
  minDistance_ = 0.01f * diagonal;
  lookAt(camera.position, camera.target);
  if (distance_ < 0.1f * diagonal) {
    pivot_ = scene.empty() ? camera.target : scene.center();
    distance_ = std::max(minDistance_, glm::length(pivot_ - position_));
  }
}

void CameraController::lookAt(const glm::vec3& position, const glm::vec3& target) {
  glm::vec3 d = target - position;
  const float length = glm::length(d);
  d = length > 0.0f ? d / length : glm::vec3(0.0f, 0.0f, -1.0f);
  pitch_ = std::clamp(std::asin(std::clamp(d.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  yaw_ = std::atan2(d.z, d.x);
  position_ = position;
  distance_ = std::max(minDistance_, length);
  pivot_ = position + directionOf(yaw_, pitch_) * distance_;
}

glm::vec3 CameraController::forward() const {
  return directionOf(yaw_, pitch_);
}

glm::vec3 CameraController::position() const {
  return mode_ == CameraMode::Fly ? position_ : pivot_ - forward() * distance_;
}

void CameraController::setMode(CameraMode mode) {
  if (mode == mode_) return;
  if (mode == CameraMode::Orbit) {
    pivot_ = position_ + forward() * distance_;
  } else {
    position_ = pivot_ - forward() * distance_;
  }
  mode_ = mode;
}

void CameraController::update(const CameraInput& in) {
  const bool turn = mode_ == CameraMode::Fly ? in.look : in.drag;
  if (turn) {
    yaw_ += in.mouseDelta.x * kLookRadiansPerPixel;
    pitch_ = std::clamp(pitch_ - in.mouseDelta.y * kLookRadiansPerPixel, -kMaxPitch, kMaxPitch);
    yaw_ = std::remainder(yaw_, 2.0f * 3.14159265f);
  }
  const glm::vec3 f = forward();
  const glm::vec3 worldUp = base_.up;
  glm::vec3 right = glm::cross(f, worldUp);
  right = glm::length(right) > 1e-6f ? glm::normalize(right) : glm::vec3(1.0f, 0.0f, 0.0f);
  glm::vec3 move(0.0f);
  if (in.forward) move += f;
  if (in.back) move -= f;
  if (in.right) move += right;
  if (in.left) move -= right;
  if (in.up) move += worldUp;
  if (in.down) move -= worldUp;
  const float step = speed_ * (in.fast ? 4.0f : 1.0f) * std::max(0.0f, in.dt);
  if (glm::length(move) > 0.0f) move = glm::normalize(move) * step;
  if (mode_ == CameraMode::Fly) {
    position_ += move;
    if (in.scroll != 0.0f) speed_ *= std::pow(1.2f, in.scroll);
  } else {
    pivot_ += move;  // WASD pans the pivot
    if (in.scroll != 0.0f) {
      distance_ = std::max(minDistance_, distance_ * std::pow(0.85f, in.scroll));
    }
  }
}

Camera CameraController::camera() const {
  Camera c = base_;
  c.position = position();
  c.target = c.position + forward() * std::max(distance_, minDistance_);
  return c;
}

}  // namespace svo::demo
