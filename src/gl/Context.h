// OpenGL 4.5 core contexts: headless through EGL, windowed through GLFW.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace svo::gl {

// Thrown when no OpenGL 4.5 core context can be made; what() names what is missing.
class ContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ContextInfo {
  std::string platform;  // e.g. "EGL_EXT_platform_device", "EGL_MESA_platform_surfaceless", "GLFW"
  std::string vendor;
  std::string renderer;
  std::string version;
  bool timerQueries = false;  // whether GL_TIME_ELAPSED queries give non-zero results

  [[nodiscard]] std::string summary() const;
};

struct ContextOptions {
  bool debug = false;   // KHR_debug context, messages to stderr; asks for gl/Checks.h's checks
  bool verbose = true;  // print the renderer string at start-up
};

// A surfaceless EGL context: EGL_EXT_platform_device first (GPU drivers), then
// EGL_MESA_platform_surfaceless (Mesa llvmpipe). Current on the creating thread.
class HeadlessContext {
 public:
  explicit HeadlessContext(const ContextOptions& options = {});
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  [[nodiscard]] const ContextInfo& info() const { return info_; }
  void makeCurrent();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ContextInfo info_;
};

// A GLFW window with a 4.5 core context, current on the creating thread.
class WindowContext {
 public:
  WindowContext(int width, int height, const std::string& title,
                const ContextOptions& options = {});
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  [[nodiscard]] const ContextInfo& info() const { return info_; }
  [[nodiscard]] GLFWwindow* window() const { return window_; }
  [[nodiscard]] bool shouldClose() const;
  void swapBuffers();

 private:
  GLFWwindow* window_ = nullptr;
  ContextInfo info_;
};

// Loads GL entry points for the current context, checks for 4.5 core, fills `info`.
// Throws ContextError when the version is too old.
void initializeGl(ContextInfo& info, const ContextOptions& options);

}  // namespace svo::gl
