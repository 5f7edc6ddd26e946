#include "scene/SceneTransform.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace svo {

namespace {

// The comma-separated numbers of `text`, for the flag `flag`; `expected` says what it wants.
std::vector<float> numbers(const std::string& flag, const std::string& text,
                           const std::string& expected) {
  std::vector<float> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(',', start);
    const std::string item = text.substr(start, end == std::string::npos ? end : end - start);
    char* stop = nullptr;
    errno = 0;
    const double v = std::strtod(item.c_str(), &stop);
    const bool blank = item.find_first_not_of(" \t") == std::string::npos;
    if (blank || stop == item.c_str() || *stop != '\0' || errno == ERANGE || !std::isfinite(v) ||
        std::fabs(v) > 3.0e38) {
      throw std::invalid_argument(flag + " " + text + ": '" + item + "' is not a finite number; " +
                                  "expected " + expected);
    }
    out.push_back(float(v));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

glm::mat4 SceneTransform::matrix() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  if (degrees != 0.0f) m = glm::rotate(m, glm::radians(degrees), glm::normalize(axis));
  return glm::scale(m, scale);
}

SceneTransform parseSceneTransform(const std::string& scale, const std::string& rotate,
                                   const std::string& translate) {
  SceneTransform t;
  if (!scale.empty()) {
    const char* expected = "S or SX,SY,SZ, none of them 0";
    const std::vector<float> v = numbers("--scale", scale, expected);
    if (v.size() != 1 && v.size() != 3) {
      throw std::invalid_argument("--scale " + scale + ": " + std::to_string(v.size()) +
                                  " numbers; expected " + expected);
    }
    t.scale = v.size() == 1 ? glm::vec3(v[0]) : glm::vec3(v[0], v[1], v[2]);
    if (t.scale.x == 0.0f || t.scale.y == 0.0f || t.scale.z == 0.0f) {
      throw std::invalid_argument("--scale " + scale + ": a scale of 0 flattens the scene; " +
                                  "expected " + expected);
    }
  }
  if (!rotate.empty()) {
    const char* expected = "DEG,AX,AY,AZ (an angle in degrees and a non-zero axis)";
    const std::vector<float> v = numbers("--rotate", rotate, expected);
    if (v.size() != 4) {
      throw std::invalid_argument("--rotate " + rotate + ": " + std::to_string(v.size()) +
                                  " numbers; expected " + expected);
    }
    t.degrees = v[0];
    t.axis = glm::vec3(v[1], v[2], v[3]);
    const float len = glm::length(t.axis);
    if (!(len > 1e-20f) || !std::isfinite(len)) {
      throw std::invalid_argument("--rotate " + rotate + ": the axis is zero; expected " +
                                  expected);
    }
  }
  if (!translate.empty()) {
    const char* expected = "X,Y,Z";
    const std::vector<float> v = numbers("--translate", translate, expected);
    if (v.size() != 3) {
      throw std::invalid_argument("--translate " + translate + ": " + std::to_string(v.size()) +
                                  " numbers; expected " + expected);
    }
    t.translate = glm::vec3(v[0], v[1], v[2]);
  }
  return t;
}

void transformScene(Scene& scene, const glm::mat4& m) {
  for (Mesh& mesh : scene.meshes) mesh.transform = m * mesh.transform;
  if (scene.voxels.bounds) {
    const Bounds b = *scene.voxels.bounds;
    Bounds moved;
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y,
                             (c & 4) ? b.max.z : b.min.z);
      moved.extend(glm::vec3(m * glm::vec4(corner, 1.0f)));
    }
    scene.voxels.bounds = moved;
  }
  const auto point = [&](const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); };
  const auto direction = [&](const glm::vec3& d) {
    const glm::vec3 v = glm::mat3(m) * d;
    const float len = glm::length(v);
    return len > 0.0f ? v / len : d;
  };
  if (scene.camera) {
    scene.camera->position = point(scene.camera->position);
    scene.camera->target = point(scene.camera->target);
    scene.camera->up = direction(scene.camera->up);
  }
  for (Light& light : scene.lights) {
    light.position = point(light.position);
    light.direction = direction(light.direction);
  }
}

}  // namespace svo
