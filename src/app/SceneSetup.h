// Small helpers the commands share: which scene to load and from where to look at it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "report/Profiler.h"

#include "scene/TriangleSoup.h"
#include "voxelize/GpuGeometry.h"

#include "scene/Scene.h"

namespace svo::app {

// The scene at `path`, or the embedded default scene when `path` is empty. Prints the
// loader's counts and warnings to stderr.
Scene loadSceneOrDefault(const std::string& path);

// The scene's camera, or one that frames its bounds from the front (+z) when it has none.
Camera cameraFor(const Scene& scene);

// The scene's triangles on the GPU, timed as the pass "upload.geometry".
std::unique_ptr<GpuGeometry> uploadGeometry(const Scene& scene, const TriangleSoup& soup,
                                            Profiler& profiler);

// The median of timings (the upper one of an even count); `v` must not be empty.
double median(std::vector<double> v);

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
