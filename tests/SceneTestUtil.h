// Helpers shared by the scene tests.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <string>

#include <glm/glm.hpp>

#include "scene/SceneError.h"

namespace svo::test {

inline const std::filesystem::path kSceneData = std::filesystem::path(SVO_TEST_DATA_DIR) / "scene";
inline const std::filesystem::path kSharedScenes = SVO_SHARED_SCENES_DIR;

// The message of the SceneError that `f` throws; fails the test if it throws none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const svo::SceneError& e) {
    return e.what();
  }
  FAIL("no SceneError was thrown");
  return {};
}

inline bool near(const glm::vec3& a, const glm::vec3& b) {
  return glm::length(a - b) < 1e-5f;
}

}  // namespace svo::test
