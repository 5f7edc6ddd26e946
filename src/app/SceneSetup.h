// Small helpers the commands share: which scene to load and from where to look at it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gl/Profiler.h"

#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

#include "scene/Scene.h"

namespace svo::app {

// The scene at `path`, or the embedded default scene when `path` is empty. Prints the
// loader's counts and warnings to stderr.
Scene loadSceneOrDefault(const std::string& path);

// The scene's camera, or SceneDefaults' one (from outside, or from inside an enclosure).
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

// The exit status of a batch command (memory, bench-*) when some scenes or cases failed and
// its outputs hold the others.
inline constexpr int kExitPartial = 4;

// A batch command's scenes and cases: one that fails is reported on stderr at once and
// recorded, and the command goes on with the rest, then writes what succeeded.
class Batch {
 public:
  explicit Batch(std::string command) : command_(std::move(command)) {}
  // Runs `work`; returns false (after reporting) when it threw.
  bool attempt(const std::string& item, const std::function<void()>& work);
  [[nodiscard]] const std::vector<std::pair<std::string, std::string>>& failures() const {
    return failures_;
  }
  // [{"item": ..., "error": ...}] for the JSON outputs.
  [[nodiscard]] nlohmann::json failuresJson() const;
  // Prints what failed; returns 0 when nothing did, kExitPartial otherwise.
  [[nodiscard]] int finish() const;

 private:
  std::string command_;
  std::vector<std::pair<std::string, std::string>> failures_;
};

}  // namespace svo::app
