// The demo's camera, free of GL and of the window: a fly camera (WASD + mouse look) and an
// orbit camera (mouse drag turns about a pivot, the wheel dollies), both driven by a
// CameraInput per frame. Speeds scale with the scene's size.
#pragma once

#include <glm/glm.hpp>

#include "scene/Scene.h"

namespace svo::demo {

enum class CameraMode { Fly, Orbit };

// What the user did since the last frame.
struct CameraInput {
  bool forward = false, back = false, left = false, right = false;  // W S A D
  bool up = false, down = false;                                    // E Q
  bool fast = false;                                                // shift: 4x speed
  bool look = false;        // fly: the mouse turns the camera (right button held)
  bool drag = false;        // orbit: the mouse turns about the pivot (left button held)
  glm::vec2 mouseDelta{0};  // pixels, y down
  float scroll = 0.0f;      // wheel steps: orbit dolly, fly speed
  float dt = 0.0f;          // seconds
};

class CameraController {
 public:
  CameraController() = default;
  // Starts at `camera` (its position, direction, fov and planes); `scene` sets the speed:
  // a quarter of the bounds' diagonal per second, and the orbit pivot at the camera target
  // (or the scene's centre when the target is nearer than a tenth of the diagonal).
  CameraController(const Camera& camera, const Bounds& scene);

  void update(const CameraInput& input);

  // Switching keeps the view: fly to orbit takes the pivot at the orbit distance ahead.
  void setMode(CameraMode mode);
  [[nodiscard]] CameraMode mode() const { return mode_; }

  [[nodiscard]] Camera camera() const;
  [[nodiscard]] glm::vec3 position() const;
  [[nodiscard]] glm::vec3 forward() const;
  [[nodiscard]] glm::vec3 pivot() const { return pivot_; }
  [[nodiscard]] float distance() const { return distance_; }
  [[nodiscard]] float speed() const { return speed_; }  // world units per second
  [[nodiscard]] float yaw() const { return yaw_; }      // radians
  [[nodiscard]] float pitch() const { return pitch_; }  // radians, within +-89 degrees

  // Sets position and target directly (scripted paths).
  void lookAt(const glm::vec3& position, const glm::vec3& target);

  static constexpr float kLookRadiansPerPixel = 0.004f;

 private:
  CameraMode mode_ = CameraMode::Fly;
  Camera base_;               // fov, planes and up
  glm::vec3 position_{0.0f};  // fly
  glm::vec3 pivot_{0.0f};     // orbit
  float distance_ = 1.0f;     // orbit
  float yaw_ = 0.0f, pitch_ = 0.0f;
  float speed_ = 1.0f;
  float minDistance_ = 0.01f;
};

// Unit direction of yaw (about +y, 0 = +x) and pitch (up from the xz plane).
glm::vec3 directionOf(float yaw, float pitch);

}  // namespace svo::demo
