// The demo's rendering without the window: the scene with its dynamic object, the geometry
// on the GPU, the octree (static part built once, the dynamic object re-inserted whenever it
// moves), the renderer and the views. DemoApp drives it from the window; tests drive it
// headless.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "demo/DemoScene.h"
#include "demo/DemoState.h"
#include "demo/DemoViews.h"
#include "gi/GlobalIllumination.h"
#include "gl/ShaderLoader.h"
#include "render/Renderer.h"
#include "report/MemoryReport.h"
#include "gl/Profiler.h"
#include "geometry/GpuGeometry.h"

namespace svo::demo {

struct MemoryLine {
  std::string name;
  std::uint64_t allocatedBytes = 0;
  std::uint64_t usedBytes = 0;  // equal to allocated where the whole area is in use
};

class DemoSession {
 public:
  // Builds the octree at controls.depth and a renderer of frame size `frame`.
  DemoSession(const gl::ShaderLibrary& shaders, DemoScene scene, const DemoControls& controls,
              glm::ivec2 frame, Profiler& profiler);

  // One frame at animation time `time` (seconds; the object moves only when it changes):
  // applies the controls (a new depth rebuilds the octree, a new size remakes the targets),
  // moves and re-voxelizes the dynamic object, renders. Pass "frame" holds it all.
  void render(const DemoControls& controls, const Camera& camera, float time, glm::ivec2 frame,
              Profiler& profiler);
  // Draws the chosen view into the bound framebuffer's viewport.
  void show(const DemoControls& controls, glm::ivec2 viewport, Profiler& profiler);

  // Recompiles every per-frame program (renderer, light injection, radiance, cones, views).
  // Returns "" on success; on a shader error its text, and the old programs stay in use.
  std::string reloadShaders();

  [[nodiscard]] const DemoScene& scene() const { return scene_; }
  [[nodiscard]] Scene& mutableScene() { return scene_.scene; }
  [[nodiscard]] const Renderer& renderer() const { return *renderer_; }
  [[nodiscard]] const GlobalIllumination& gi() const { return gi_; }
  [[nodiscard]] glm::vec3 dynamicOffset() const { return offset_; }
  [[nodiscard]] const DynamicUpdateStats& lastUpdate() const { return update_; }
  [[nodiscard]] int updates() const { return updates_; }  // dynamic updates so far
  [[nodiscard]] std::vector<MemoryLine> memory() const;

 private:
  void rebuild(int depth, VoxelStore store, Profiler& profiler);
  const gl::ShaderLibrary& shaders_;
  DemoScene scene_;
  std::unique_ptr<GpuGeometry> geometry_;
  GlobalIllumination gi_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<DemoViews> views_;
  int depth_ = 0;
  VoxelStore store_ = VoxelStore::SparseOctree;
  float time_ = 0.0f;
  glm::vec3 offset_{0.0f};
  DynamicUpdateStats update_;
  int updates_ = 0;
};

}  // namespace svo::demo
