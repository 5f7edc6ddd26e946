// Scenes the OpenVDB tests share: the shared scene files (skipped with a warning when missing)
// and a mesh under a non-uniform scale, a rotation about an oblique axis and a translation.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <string>

#include "GlTestContext.h"
#include "TestMeshes.h"
#include "scene/SceneLoader.h"
#include "scene/SceneTransform.h"

namespace svo::test {

// The shared scene at `relative` (under SVO_SHARED_SCENES_DIR), or nullopt after a WARN.
inline std::optional<Scene> sharedScene(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(SVO_SHARED_SCENES_DIR) / relative;
  if (!std::filesystem::exists(path)) {
    WARN("skipped: the shared scene " << path.string() << " is missing");
    return std::nullopt;
  }
  return loadScene(path);
}

// What the transformed scenes use: scale (0.6, 1.4, 0.9), 37 degrees about (1, 2, 3), then a
// translation, the same flags a user gives svo export-vdb.
inline SceneTransform obliqueTransform() {
  return parseSceneTransform("0.6,1.4,0.9", "37,1,2,3", "0.3,-1.7,2.5");
}

// A torus (closed, curved in every direction) under obliqueTransform().
inline Scene transformedTorus() {
  Scene scene = sceneFromTriangles(torus(1.0f, 0.35f, 48, 24));
  transformScene(scene, obliqueTransform().matrix());
  return scene;
}

}  // namespace svo::test
