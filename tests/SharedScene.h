// The shared scenes (../shared/scenes, SVO_SHARED_SCENES_DIR): a test that needs one skips
// with a warning naming the missing file instead of failing where the folder is absent.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <string>

#include "scene/SceneLoader.h"

namespace svo::test {

// The path of the shared scene at `relative`, or nullopt after a WARN.
inline std::optional<std::filesystem::path> sharedScenePath(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(SVO_SHARED_SCENES_DIR) / relative;
  if (!std::filesystem::exists(path)) {
    WARN("skipped: the shared scene " << path.string() << " is missing");
    return std::nullopt;
  }
  return path;
}

// The shared scene at `relative`, loaded, or nullopt after a WARN.
inline std::optional<Scene> sharedScene(const std::string& relative) {
  if (const auto path = sharedScenePath(relative)) return loadScene(*path);
  return std::nullopt;
}

}  // namespace svo::test
