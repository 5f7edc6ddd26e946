// Scenes the OpenVDB tests share: the shared scene files (skipped with a warning when missing)
// and a mesh under a non-uniform scale, a rotation about an oblique axis and a translation.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <string>

#include "GlTestContext.h"
#include "SharedScene.h"
#include "TestMeshes.h"
#include "scene/SceneLoader.h"
#include "scene/SceneTransform.h"

namespace svo::test {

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
