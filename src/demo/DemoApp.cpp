#include "demo/DemoApp.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include "demo/CameraController.h"
#include "demo/CameraPath.h"
#include "demo/DemoSession.h"
#include "report/FrameSoak.h"
#include "demo/DemoUi.h"
#include "gl/Context.h"
#include "gl/GlError.h"
#include "gl/ShaderLoader.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "scene/SceneLoader.h"
#include "voxelize/Grid.h"

namespace svo::demo {
namespace {

Scene loadScene(const std::string& path) {
  Scene scene = path.empty() ? loadDefaultScene() : svo::loadScene(path);
  std::fprintf(stderr, "scene: %s: %zu meshes, %zu triangles, %zu lights\n", scene.source.c_str(),
               scene.meshes.size(), scene.triangleCount(), scene.lights.size());
  return scene;
}

// The window's back buffer as an RGB PNG, rows top to bottom.
void writeScreenshot(const std::string& path, int width, int height) {
  std::vector<std::uint8_t> rgb(std::size_t(width) * std::size_t(height) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  std::vector<std::uint8_t> flipped(rgb.size());
  const std::size_t row = std::size_t(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(&rgb[std::size_t(height - 1 - y) * row], row, &flipped[std::size_t(y) * row]);
  }
  writePng(path, width, height, 3, flipped);
}

bool keyDown(GLFWwindow* w, int key) {
  return glfwGetKey(w, key) == GLFW_PRESS;
}

// Edge detection of keys polled from GLFW.
class Keys {
 public:
  bool pressed(GLFWwindow* w, int key) {
    const bool down = keyDown(w, key);
    const bool was = down_[key];
    down_[key] = down;
    return down && !was;
  }

 private:
  std::map<int, bool> down_;
};

// One window with ImGui and a session; run() renders frames until closed or `frames`.
class DemoWindow {
 public:
  DemoWindow(const DemoOptions& options, const DemoControls& controls)
      : options_(options),
        controls_(controls),
        window_(options.width, options.height, "svo demo", contextOptions(options)),
        profiler_(window_.info().timerQueries) {
    glfwSwapInterval(0);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_.window(), true);
    ImGui_ImplOpenGL3_Init("#version 450");
    imgui_ = true;

    DemoScene scene = prepareDemoScene(loadScene(options.scene));
    for (const std::string& n : scene.notes) std::fprintf(stderr, "demo: %s\n", n.c_str());
    if (options.planDepth) controls_.depth = options.planDepth(scene.scene);
    // The octree's levels are 1..depth - 1 (its leaves hold 2x2x2 voxels); the leaves first.
    controls_.voxelLevel = controls_.voxelLevel > 0
                               ? std::min(controls_.voxelLevel, controls_.depth - 1)
                               : controls_.depth - 1;
    const Camera camera = defaultCamera(scene.scene);
    camera_ = CameraController(camera, scene.scene.worldBounds());
    if (!scene.scene.lights.empty()) {
      const LightControls fromScene = lightControlsOf(scene.scene.lights[0]);
      controls_.light = fromScene;
    }
    lightStep_ = 0.01f * std::max(1e-3f, glm::length(scene.scene.worldBounds().size()));
    if (options.cameraPath == "orbit") {
      path_ = CameraPath::orbit(camera_.position(), camera_.pivot(), 8.0f, 0.25f);
    } else if (!options.cameraPath.empty()) {
      try {
        path_ = CameraPath::load(options.cameraPath);
      } catch (const CameraPathError& e) {
        throw std::invalid_argument(std::string("--camera-path: ") + e.what());
      }
    }
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_.window(), &fw, &fh);
    const glm::ivec2 frame = frameSize(controls_, std::max(fw, 1), std::max(fh, 1));
    session_ =
        std::make_unique<DemoSession>(shaders_, std::move(scene), controls_, frame, profiler_);
    status_.scene = session_->scene().scene.source;
    status_.renderer = window_.info().renderer;
    status_.clock = window_.info().timerQueries ? "GL timer queries" : "CPU time after glFinish";
    gl::checkErrors("demo.start");
  }

  ~DemoWindow() {
    session_.reset();
    if (imgui_) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
  }
  DemoWindow(const DemoWindow&) = delete;
  DemoWindow& operator=(const DemoWindow&) = delete;

  // Per-frame pass times (ms) of every frame rendered, for the benchmark.
  std::vector<std::map<std::string, double>> frameTimes;
  bool recordFrames = false;

  DemoControls& controls() { return controls_; }
  [[nodiscard]] std::string clockName() const { return status_.renderer + ", " + status_.clock; }
  void forceCameraPath(const CameraPath& p) { path_ = p; }
  [[nodiscard]] const DemoSession& session() const { return *session_; }

  int run(int frames) {
    int rendered = 0;
    auto last = std::chrono::steady_clock::now();
    while (!window_.shouldClose() && (frames == 0 || rendered < frames)) {
      glfwPollEvents();
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(window_.window(), &fw, &fh);
      if (fw <= 0 || fh <= 0) {  // minimized: nothing to draw into
        glfwWaitEventsTimeout(0.05);
        last = std::chrono::steady_clock::now();
        continue;
      }
      const auto now = std::chrono::steady_clock::now();
      const float wall = std::chrono::duration<float>(now - last).count();
      last = now;
      const float dt = options_.timeStep > 0.0f ? options_.timeStep : std::min(wall, 0.25f);
      frameOnce(dt, glm::ivec2(fw, fh), rendered, frames);
      ++rendered;
      if (options_.soak) {
        glFinish();
        gl::checkErrors(("demo frame " + std::to_string(rendered)).c_str());
        soak_.sample(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now)
                .count());
      }
    }
    if (!options_.screenshot.empty() && !screenshotTaken_ && rendered > 0 && frames == 0) {
      // Closed by the user: draw once more and keep that frame.
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(window_.window(), &fw, &fh);
      if (fw > 0 && fh > 0) {
        wantScreenshot_ = true;
        frameOnce(0.0f, glm::ivec2(fw, fh), rendered, rendered + 1);
      }
    }
    // The frames whose timer queries are still pending (GPU timers), waiting for them.
    while (profiler_.resolveFrame()) takeCompleted();
    std::printf("demo: %d frames rendered\n", rendered);
    if (options_.soak) std::printf("demo: %s\n", soak_.summary().text().c_str());
    return 0;
  }

 private:
  static gl::ContextOptions contextOptions(const DemoOptions& o) {
    gl::ContextOptions c;
    c.debug = o.debug;
    return c;
  }

  void printDynamic(int frame) {
    if (!options_.printDynamic) return;
    const glm::vec3 o = session_->dynamicOffset();
    const Bounds b = session_->gi().dynamicFragmentBounds();
    std::printf(
        "demo: frame %d: dynamic offset %.4f %.4f %.4f, %u fragments, bounds %.4f %.4f "
        "%.4f .. %.4f %.4f %.4f\n",
        frame, double(o.x), double(o.y), double(o.z), session_->gi().dynamicFragments().count,
        double(b.min.x), double(b.min.y), double(b.min.z), double(b.max.x), double(b.max.y),
        double(b.max.z));
  }

  void handleInput(float dt) {
    GLFWwindow* w = window_.window();
    const ImGuiIO& io = ImGui::GetIO();
    const bool keyboard = !io.WantCaptureKeyboard;
    const bool mouse = !io.WantCaptureMouse;
    if (keyboard) {
      if (keys_.pressed(w, GLFW_KEY_F5)) status_.reload = true;
      if (keys_.pressed(w, GLFW_KEY_F12)) status_.screenshot = true;
      if (keys_.pressed(w, GLFW_KEY_TAB)) status_.toggleCamera = true;
      if (keys_.pressed(w, GLFW_KEY_SPACE)) controls_.animate = !controls_.animate;
      if (keys_.pressed(w, GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(w, GLFW_TRUE);
      // Arrow keys move the light in xz, page up/down in y.
      const float s = lightStep_ * 30.0f * dt;
      if (keyDown(w, GLFW_KEY_LEFT)) controls_.light.position.x -= s;
      if (keyDown(w, GLFW_KEY_RIGHT)) controls_.light.position.x += s;
      if (keyDown(w, GLFW_KEY_UP)) controls_.light.position.z += s;
      if (keyDown(w, GLFW_KEY_DOWN)) controls_.light.position.z -= s;
      if (keyDown(w, GLFW_KEY_PAGE_UP)) controls_.light.position.y += s;
      if (keyDown(w, GLFW_KEY_PAGE_DOWN)) controls_.light.position.y -= s;
    }
    if (status_.toggleCamera) {
      camera_.setMode(camera_.mode() == CameraMode::Fly ? CameraMode::Orbit : CameraMode::Fly);
      status_.toggleCamera = false;
    }
    CameraInput in;
    in.dt = dt;
    if (keyboard) {
      in.forward = keyDown(w, GLFW_KEY_W);
      in.back = keyDown(w, GLFW_KEY_S);
      in.left = keyDown(w, GLFW_KEY_A);
      in.right = keyDown(w, GLFW_KEY_D);
      in.up = keyDown(w, GLFW_KEY_E);
      in.down = keyDown(w, GLFW_KEY_Q);
      in.fast = keyDown(w, GLFW_KEY_LEFT_SHIFT) || keyDown(w, GLFW_KEY_RIGHT_SHIFT);
    }
    if (mouse) {
      in.look = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
      in.drag = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
      in.mouseDelta = {io.MouseDelta.x, io.MouseDelta.y};
      if (io.MouseDelta.x < -1e6f || io.MouseDelta.y < -1e6f) in.mouseDelta = glm::vec2(0.0f);
      in.scroll = io.MouseWheel;
    }
    camera_.update(in);
  }

  // Adds the newest frame read back by the profiler to the history (and the recorded frames).
  void takeCompleted() {
    taken_ = profiler_.completedFrameIndex();
    history_.add(profiler_.completedFrame());
    history_.endFrame();
    if (recordFrames) {
      std::map<std::string, double> times;
      for (const PassTiming& p : profiler_.completedFrame()) times[p.name] += p.totalMs;
      frameTimes.push_back(std::move(times));
    }
  }

  void frameOnce(float dt, glm::ivec2 fb, int index, int frames) {
    if (options_.cycleViews) controls_.view = View(index % kViewCount);
    std::optional<Profiler::Scope> frameScope;
    frameScope.emplace(profiler_, "frame");
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    status_.frame = index;
    status_.maxDepth = kMaxDepth;
    status_.brickSlices = DemoViews::brickSlices(session_->gi());
    status_.dynamicOffset = session_->dynamicOffset();
    status_.dynamicFragments = session_->gi().dynamicFragments().count;
    status_.cameraMode = camera_.mode();
    status_.scripted = !path_.empty();
    if (options_.ui) {
      drawControlsWindow(controls_, status_);
      drawProfilerWindow(history_);
      drawMemoryWindow(memory_);
    }
    handleInput(dt);
    if (controls_.animate) animationTime_ += dt * controls_.animationSpeed;
    pathTime_ += dt;
    if (!path_.empty()) {
      const CameraKey k = path_.at(pathTime_);
      camera_.lookAt(k.position, k.target);
    }
    if (status_.reload) {
      status_.reload = false;
      status_.shaderError = session_->reloadShaders();
      status_.message = status_.shaderError.empty() ? "shaders reloaded" : "";
      std::fprintf(stderr, "demo: shader reload %s%s\n",
                   status_.shaderError.empty() ? "ok" : "failed: ", status_.shaderError.c_str());
    }
    controls_.voxelLevel = std::clamp(controls_.voxelLevel, 1, std::max(1, controls_.depth - 1));
    const glm::ivec2 frame = frameSize(controls_, fb.x, fb.y);
    session_->render(controls_, camera_.camera(), animationTime_, frame, profiler_);
    if (index == 0) printDynamic(index);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    session_->show(controls_, fb, profiler_);
    {
      auto s = profiler_.scope("ui");
      ImGui::Render();
      glViewport(0, 0, fb.x, fb.y);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    gl::checkErrors("demo.frame");
    const bool lastFrame = frames > 0 && index == frames - 1;
    const bool final = (lastFrame || wantScreenshot_) && !options_.screenshot.empty();
    if (status_.screenshot || final) {
      const std::string path = !options_.screenshot.empty()
                                   ? options_.screenshot
                                   : "out/demo-" + std::to_string(++shots_) + ".png";
      writeScreenshot(path, fb.x, fb.y);
      status_.message = "wrote " + path;
      std::printf("demo: wrote %s (%dx%d)\n", path.c_str(), fb.x, fb.y);
      screenshotTaken_ = screenshotTaken_ || final;
      status_.screenshot = false;
      wantScreenshot_ = false;
    }
    if (lastFrame) printDynamic(index);
    window_.swapBuffers();
    frameScope.reset();
    // With GPU timers a frame's times arrive kLatency frames later (nothing waits here).
    profiler_.endFrame();
    if (profiler_.completedFrameIndex() > taken_) takeCompleted();
    if (index % 10 == 0 || memory_.empty()) memory_ = session_->memory();
  }

  DemoOptions options_;
  DemoControls controls_;
  gl::WindowContext window_;
  gl::ShaderLibrary shaders_;
  Profiler profiler_;
  int taken_ = -1;  // the newest frame whose times were taken
  bool imgui_ = false;
  std::unique_ptr<DemoSession> session_;
  FrameSoak soak_;  // options_.soak
  CameraController camera_;
  CameraPath path_;
  TimingHistory history_;
  std::vector<MemoryLine> memory_;
  UiStatus status_;
  Keys keys_;
  float animationTime_ = 0.0f;
  float pathTime_ = 0.0f;
  float lightStep_ = 0.01f;
  int shots_ = 0;
  bool wantScreenshot_ = false;
  bool screenshotTaken_ = false;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int runDemo(const DemoOptions& options, DemoControls controls) {
  if (!options.screenshot.empty()) {
    const std::filesystem::path p(options.screenshot);
    if (p.extension() != ".png") {
      throw std::invalid_argument("--screenshot: " + options.screenshot +
                                  ": expected a .png file name");
    }
  }
  if (!options.cameraPath.empty() && options.cameraPath != "orbit") {
    // Read the file before any window opens, so a bad one fails fast and clearly.
    try {
      (void)CameraPath::load(options.cameraPath);
    } catch (const CameraPathError& e) {
      throw std::invalid_argument(std::string("--camera-path: ") + e.what());
    }
  }
  DemoWindow window(options, controls);
  return window.run(options.frames);
}

int runDemoBench(const BenchOptions& options, const DemoControls& controls) {
  struct Case {
    std::string scene;
    bool moving;
    std::map<std::string, double> medians;
    std::uint32_t fragments = 0;
  };
  std::vector<Case> cases;
  std::vector<std::string> order;
  std::string clock;
  for (const std::string& scene : options.scenes) {
    DemoOptions o;
    o.scene = scene;
    o.width = options.width;
    o.height = options.height;
    o.timeStep = 1.0f / 30.0f;
    o.debug = options.debug;
    o.printDynamic = false;
    o.planDepth = options.planDepth;
    DemoWindow window(o, controls);
    clock = window.clockName();
    for (bool moving : {false, true}) {
      window.controls().animate = moving;
      window.recordFrames = false;
      window.run(options.warmup);
      window.frameTimes.clear();
      window.recordFrames = true;
      window.run(options.frames);
      Case c;
      c.scene = scene.empty() ? "cornell-box" : std::filesystem::path(scene).stem().string();
      c.moving = moving;
      c.fragments = window.session().gi().dynamicFragments().count;
      std::map<std::string, std::vector<double>> all;
      for (const auto& frame : window.frameTimes) {
        for (const auto& [name, ms] : frame) {
          all[name].push_back(ms);
          if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
        }
      }
      for (auto& [name, v] : all) {
        while (v.size() < window.frameTimes.size()) v.push_back(0.0);  // not run that frame
        c.medians[name] = median(v);
      }
      cases.push_back(std::move(c));
    }
  }
  std::printf(
      "\nsvo demo --bench: %dx%d, depth %d, %d timed frames per case after %d warm-up "
      "(medians, ms; %s; per-level sub-passes folded into their pass)\n",
      options.width, options.height, controls.depth, options.frames, options.warmup, clock.c_str());
  std::printf("%-26s", "pass");
  for (const Case& c : cases) {
    std::printf(" %22s", (c.scene + (c.moving ? " moving" : " still")).c_str());
  }
  std::printf("\n");
  std::vector<std::string> rows = order;
  std::stable_sort(rows.begin(), rows.end(), [](const std::string& a, const std::string& b) {
    return (a == "frame") < (b == "frame");
  });
  for (const std::string& name : rows) {
    // Per-level sub-passes are inside their pass's row.
    if (name.find(".level") != std::string::npos) continue;
    std::printf("%-26s", name.c_str());
    for (const Case& c : cases) {
      auto it = c.medians.find(name);
      if (it == c.medians.end()) {
        std::printf(" %22s", "-");
      } else {
        std::printf(" %22.2f", it->second);
      }
    }
    std::printf("\n");
  }
  std::printf("%-26s", "dynamic fragments");
  for (const Case& c : cases) std::printf(" %22u", c.fragments);
  std::printf("\n");
  if (!options.json.empty()) {
    nlohmann::json out = {{"width", options.width}, {"height", options.height},
                          {"depth", controls.depth}, {"frames", options.frames},
                          {"warmup", options.warmup}, {"clock", clock}};
    for (const Case& c : cases) {
      out["cases"].push_back({{"scene", c.scene},
                              {"moving", c.moving},
                              {"dynamic_fragments", c.fragments},
                              {"median_ms", c.medians}});
    }
    writeFileAtomic(options.json, out.dump(2) + "\n");
    std::printf("wrote %s\n", options.json.c_str());
  }
  return 0;
}

}  // namespace svo::demo
