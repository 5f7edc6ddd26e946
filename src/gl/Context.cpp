#include "gl/Context.h"

#include "gl/Checks.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "gl/GlError.h"

namespace svo::gl {

std::string ContextInfo::summary() const {
  return "OpenGL " + version + " | " + renderer + " | " + vendor + " | via " + platform +
         (timerQueries ? " | timer queries" : " | CPU timing");
}

namespace {

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// Whether the driver's timer queries measure anything. Some drivers return 0 (llvmpipe
// in older Mesa) and Mesa 22's llvmpipe returns values unrelated to the work, so a query
// is trusted only when it is non-zero and no longer than the CPU time around it.
bool probeTimerQueries(const std::string& renderer) {
  if (renderer.find("llvmpipe") != std::string::npos ||
      renderer.find("softpipe") != std::string::npos) {
    return false;
  }
  GLuint q = 0;
  glCreateQueries(GL_TIME_ELAPSED, 1, &q);
  GLuint buf = 0;
  glCreateBuffers(1, &buf);
  glNamedBufferData(buf, 1 << 24, nullptr, GL_STATIC_DRAW);
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  glBeginQuery(GL_TIME_ELAPSED, q);
  for (int i = 0; i < 8; ++i) {
    glClearNamedBufferData(buf, GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, nullptr);
  }
  glEndQuery(GL_TIME_ELAPSED);
  GLuint64 ns = 0;
  glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
  const double cpuNs =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  glDeleteBuffers(1, &buf);
  glDeleteQueries(1, &q);
  while (glGetError() != GL_NO_ERROR) {
  }
  return ns > 0 && double(ns) <= cpuNs * 1.5 + 1e5;
}

}  // namespace

void initializeGl(ContextInfo& info, const ContextOptions& options) {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  info.vendor = str(GL_VENDOR);
  info.renderer = str(GL_RENDERER);
  info.version = str(GL_VERSION);
  if (major * 10 + minor < 45 || (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0) {
    throw ContextError("OpenGL 4.5 core profile is required, but the context is " + info.version +
                       " (" + info.renderer + ")");
  }
  if (options.debug) {
    installDebugCallback(true);
    setChecks(true);  // a debug context asks for the checks (gl/Checks.h)
  }
  info.timerQueries = probeTimerQueries(info.renderer);
  if (options.verbose) std::fprintf(stderr, "svo: %s\n", info.summary().c_str());
}

// ---------------------------------------------------------------- EGL, headless

struct HeadlessContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

EGLContext createEglContext(EGLDisplay display, bool debug, std::string& why) {
  const char* ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(ext, "EGL_KHR_surfaceless_context")) {
    why = "the display lacks EGL_KHR_surfaceless_context";
    return EGL_NO_CONTEXT;
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    why = "eglBindAPI(EGL_OPENGL_API) failed: the driver has no desktop OpenGL";
    return EGL_NO_CONTEXT;
  }
  EGLConfig config = nullptr;
  if (!hasExtension(ext, "EGL_KHR_no_config_context")) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (eglChooseConfig(display, attribs, &config, 1, &count) != EGL_TRUE || count == 0) {
      why = "no EGL config with EGL_OPENGL_BIT";
      return EGL_NO_CONTEXT;
    }
  }
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   4,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   5,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_CONTEXT_OPENGL_DEBUG,
                                   debug ? EGL_TRUE : EGL_FALSE,
                                   EGL_NONE};
  EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (ctx == EGL_NO_CONTEXT) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "0x%04x", eglGetError());
    why = std::string("eglCreateContext for OpenGL 4.5 core failed (EGL error ") + buf + ")";
  }
  return ctx;
}

}  // namespace

HeadlessContext::HeadlessContext(const ContextOptions& options) : impl_(std::make_unique<Impl>()) {
  const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (clientExt == nullptr) {
    throw ContextError(
        "EGL client extensions are unavailable: EGL 1.5 or EGL_EXT_client_extensions "
        "is required (install libegl1 and a driver such as libegl-mesa0)");
  }
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::vector<std::string> tried;
  auto tryDisplay = [&](EGLDisplay display, const char* platform) {
    if (display == EGL_NO_DISPLAY) {
      tried.push_back(std::string(platform) + ": no display");
      return false;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
      tried.push_back(std::string(platform) + ": eglInitialize failed");
      return false;
    }
    std::string why;
    EGLContext ctx = createEglContext(display, options.debug, why);
    if (ctx == EGL_NO_CONTEXT ||
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) != EGL_TRUE) {
      tried.push_back(std::string(platform) + ": " + (why.empty() ? "eglMakeCurrent failed" : why));
      if (ctx != EGL_NO_CONTEXT) eglDestroyContext(display, ctx);
      eglTerminate(display);
      return false;
    }
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress)) == 0) {
      tried.push_back(std::string(platform) + ": loading GL entry points failed");
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, ctx);
      eglTerminate(display);
      return false;
    }
    impl_->display = display;
    impl_->context = ctx;
    info_.platform = platform;
    return true;
  };

  bool ok = false;
  if (getPlatformDisplay && hasExtension(clientExt, "EGL_EXT_platform_device")) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (queryDevices && queryDevices(16, devices, &count) == EGL_TRUE) {
      for (EGLint i = 0; i < count && !ok; ++i) {
        // Mesa lists its software rasterizer as a device too; prefer hardware here and
        // leave software to the surfaceless platform below.
        const char* devExt = queryDeviceString ? queryDeviceString(devices[i], EGL_EXTENSIONS) : "";
        if (hasExtension(devExt, "EGL_MESA_device_software")) continue;
        ok = tryDisplay(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                        "EGL_EXT_platform_device");
      }
    }
  } else {
    tried.push_back("EGL_EXT_platform_device: not supported by the EGL client");
  }
  if (!ok && getPlatformDisplay && hasExtension(clientExt, "EGL_MESA_platform_surfaceless")) {
    ok = tryDisplay(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                    "EGL_MESA_platform_surfaceless");
  } else if (!ok) {
    tried.push_back("EGL_MESA_platform_surfaceless: not supported by the EGL client");
  }
  if (!ok) {
    std::string message = "no headless OpenGL 4.5 core context could be made through EGL:";
    for (const auto& t : tried) message += "\n  - " + t;
    message += "\n(on Debian: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)";
    throw ContextError(message);
  }
  try {
    initializeGl(info_, options);
  } catch (...) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
    eglTerminate(impl_->display);
    throw;
  }
}

HeadlessContext::~HeadlessContext() {
  if (impl_ && impl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
    eglTerminate(impl_->display);
  }
}

void HeadlessContext::makeCurrent() {
  eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context);
}

// ---------------------------------------------------------------- GLFW, windowed

WindowContext::WindowContext(int width, int height, const std::string& title,
                             const ContextOptions& options) {
  if (glfwInit() != GLFW_TRUE) {
    const char* description = nullptr;
    glfwGetError(&description);
    throw ContextError(std::string("GLFW could not initialise (is DISPLAY set? under a headless "
                                   "machine run through xvfb-run): ") +
                       (description ? description : "unknown reason"));
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const char* description = nullptr;
    glfwGetError(&description);
    glfwTerminate();
    throw ContextError(std::string("GLFW could not create a window with an OpenGL 4.5 core "
                                   "context: ") +
                       (description ? description : "unknown reason"));
  }
  glfwMakeContextCurrent(window_);
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) == 0) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw ContextError("loading OpenGL entry points through GLFW failed");
  }
  info_.platform = "GLFW";
  try {
    initializeGl(info_, options);
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
}

WindowContext::~WindowContext() {
  if (window_ != nullptr) {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
}

bool WindowContext::shouldClose() const {
  return glfwWindowShouldClose(window_) != 0;
}

void WindowContext::swapBuffers() {
  glfwSwapBuffers(window_);
}

}  // namespace svo::gl
