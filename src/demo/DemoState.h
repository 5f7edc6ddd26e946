// The demo's state without GL: the controls the panel edits (every renderer parameter, the
// light, the animation and the view), the functions that turn them into the renderer's
// settings, the dynamic object's animated path, and the smoothed pass timings the profiler
// window shows. Tests drive these directly (tests/test_demo_state.cpp).
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gi/ConeTracePass.h"
#include "gi/FrameOptions.h"
#include "render/RenderSettings.h"
#include "gl/Profiler.h"
#include "scene/Scene.h"

namespace svo::demo {

// What the main view shows.
enum class View {
  Final,            // the composite (display)
  Direct,           // direct light, with exposure and tone map
  IndirectDiffuse,  // the indirect diffuse input (irradiance / pi), exposure and tone map
  Glossy,           // the glossy input
  Ao,               // ambient visibility, grey
  Normal,           // G-buffer normal * 0.5 + 0.5
  Albedo,           // G-buffer albedo, sRGB
  Voxels,           // the octree's nodes of one level, ray marched, brick albedo
  NodeBoxes,        // wireframe boxes of one level's nodes over the final image
  BrickSlice,       // one z slice of a brick-pool texture
};
inline constexpr int kViewCount = 10;
const char* viewName(View view);

// Where the cone tracer samples voxels: the sparse octree, or the dense grid of the seed
// thesis (src/dense, docs/dense.md). The panel switches between them without a restart.
enum class VoxelStore { SparseOctree, DenseGrid };

// Which brick-pool texture the slice view shows.
enum class BrickTexture { Albedo, Normal, Emission, Opacity, RadianceXp };
inline constexpr int kBrickTextureCount = 5;
const char* brickTextureName(BrickTexture t);

struct LightControls {
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // spot and directional
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
};

// The demo's defaults: the frame options' own, with smaller shadow maps (256 texels).
FrameOptions demoFrameDefaults();

struct DemoControls {
  // Octree and store.
  int depth = 6;  // a change rebuilds the octree
  VoxelStore store = VoxelStore::SparseOctree;
  // Effects, cones, shadows and image: the table shared with render and study
  // (gi/FrameOptions.h), which also draws their part of the panel.
  FrameOptions frame = demoFrameDefaults();
  int renderScale = 1;  // the frame is the window / this per axis
  // The scene's first light (applied by applyLight).
  LightControls light;
  // Dynamic object.
  bool animate = true;
  float animationSpeed = 1.0f;  // path cycles per 4 seconds
  // View.
  View view = View::Final;
  int voxelLevel = 4;  // Voxels and NodeBoxes: octree level 1..depth
  int brickSlice = 0;  // BrickSlice: z texel
  BrickTexture brickTexture = BrickTexture::Albedo;
};

// The cone tracer's settings for the controls.
IndirectSettings indirectSettings(const DemoControls& c);
// The renderer's settings for a frame of width x height.
RenderSettings renderSettings(const DemoControls& c, int width, int height);
// The frame size for a window framebuffer of fbWidth x fbHeight: divided by renderScale,
// at least 1 (0 x 0 stays 0 x 0: a minimized window renders nothing).
glm::ivec2 frameSize(const DemoControls& c, int fbWidth, int fbHeight);

// The controls' light from a scene light, and back.
LightControls lightControlsOf(const Light& light);
void applyLight(const LightControls& controls, Light& light);

// What changed between two sets of controls, i.e. what the demo must redo.
struct ControlChanges {
  bool rebuildOctree = false;  // depth or store
  bool settings = false;       // anything the renderer or cone tracer reads
  bool light = false;          // the light moved or changed colour
};
ControlChanges compare(const DemoControls& before, const DemoControls& after);

// The dynamic object's path: an offset from its rest position at time t (seconds), zero at
// t = 0, periodic with period 4 s / speed. It swings by `amplitude` towards `towards` (the
// scene's centre, in xz) and back, sideways, and lifts by 0.3 amplitude in between.
glm::vec3 animationOffset(float t, float speed, float amplitude, const glm::vec3& towards);

// Exponential moving averages and a short history of every pass's time, frame by frame.
class TimingHistory {
 public:
  explicit TimingHistory(std::size_t length = 120, double smoothing = 0.1)
      : length_(length), smoothing_(smoothing) {}

  // Adds a frame's passes from a Profiler cleared at the frame's start: each pass's
  // total (a pass run twice in the frame counts twice).
  void add(const std::vector<PassTiming>& passes);
  void add(const std::string& name, double milliseconds);
  void endFrame();  // passes not seen this frame get no history sample; frames++

  struct Series {
    double smoothed = 0.0;  // EMA
    double last = 0.0;
    std::deque<float> history;  // at most length values, oldest first
    std::size_t order = 0;      // first appearance
  };
  [[nodiscard]] const Series* find(const std::string& name) const;
  // Names in the order they first appeared.
  [[nodiscard]] std::vector<std::string> names() const;
  [[nodiscard]] std::size_t frames() const { return frames_; }
  void clear();

 private:
  std::size_t length_;
  double smoothing_;
  std::map<std::string, Series> series_;
  std::vector<std::pair<std::string, double>> pending_;  // this frame, in order
  std::size_t frames_ = 0;
};

}  // namespace svo::demo
