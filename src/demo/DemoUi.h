// The demo's ImGui windows: the controls panel (every renderer parameter, the store, the
// light, the animation, the view), the profiler (smoothed pass times, history graphs, frame
// time) and the memory table. They edit DemoControls and report what the user asked for.
#pragma once

#include <string>
#include <vector>

#include "demo/CameraController.h"
#include "demo/DemoSession.h"
#include "demo/DemoState.h"

namespace svo::demo {

// What the panel shows besides the controls, and what it asks the app to do.
struct UiStatus {
  int maxDepth = 10;
  int brickSlices = 1;
  int frame = 0;
  std::string scene;
  std::string renderer;     // the GL renderer string
  std::string clock;        // "CPU time after glFinish" or "GL timer queries"
  std::string shaderError;  // the last hot reload's error ("" when it worked)
  std::string message;      // e.g. the last screenshot written
  glm::vec3 dynamicOffset{0.0f};
  std::uint32_t dynamicFragments = 0;
  CameraMode cameraMode = CameraMode::Fly;
  bool scripted = false;  // a camera path drives the camera
  // Requests (set by the panel, cleared by the app).
  bool reload = false;
  bool screenshot = false;
  bool toggleCamera = false;
};

void drawControlsWindow(DemoControls& controls, UiStatus& status);
// The rows of the frame option table (gi/FrameOptions.h) whose panel section is `section`:
// a checkbox, slider or list each, with the table's label and range.
void drawFrameOptions(FrameOptions& options, const char* section);
void drawProfilerWindow(const TimingHistory& history);
void drawMemoryWindow(const std::vector<MemoryLine>& lines);

}  // namespace svo::demo
