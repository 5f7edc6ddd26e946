// Small helpers the commands share: which scene to load and from where to look at it.
#pragma once

#include <string>

#include "scene/TriangleSoup.h"
#include "voxelize/GpuGeometry.h"

#include "scene/Scene.h"

namespace svo::app {

// The scene at `path`, or the embedded default scene when `path` is empty. Prints the
// loader's counts and warnings to stderr.
Scene loadSceneOrDefault(const std::string& path);

// The scene's camera, or one that frames its bounds from the front (+z) when it has none.
Camera cameraFor(const Scene& scene);

// A scene loaded for measuring: the scene, its triangles on the GPU, and a short name for
// tables ("cornell-box (default)" or the file name). Needs a current GL context.
struct MeasuredScene {
  Scene scene;
  TriangleSoup soup;
  GpuGeometry geometry;
  std::string name;

  explicit MeasuredScene(const std::string& path);
};

}  // namespace svo::app
