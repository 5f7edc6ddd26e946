// The windowed context through GLFW. Needs an X server (ctest runs it under xvfb-run), so it
// is tagged [window] alone and runs in its own process.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "gl/Context.h"
#include "gl/GlError.h"

using namespace svo;

TEST_CASE("GLFW window gets an OpenGL 4.5 core context that draws", "[window]") {
  if (std::getenv("DISPLAY") == nullptr) FAIL("DISPLAY is not set: run under xvfb-run");
  gl::ContextOptions options;
  options.verbose = false;
  gl::WindowContext window(64, 48, "svo test", options);
  CHECK(window.info().platform == "GLFW");
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  CHECK(major * 10 + minor >= 45);
  int w = 0, h = 0;
  glfwGetFramebufferSize(window.window(), &w, &h);
  REQUIRE(w > 0);
  glViewport(0, 0, w, h);
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::vector<unsigned char> px(4);
  glReadPixels(w / 2, h / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  CHECK(int(px[0]) == Approx(64).margin(1));
  CHECK(int(px[1]) == Approx(128).margin(1));
  CHECK(int(px[2]) == Approx(191).margin(1));
  window.swapBuffers();
  glfwPollEvents();
  CHECK_FALSE(window.shouldClose());
  gl::checkErrors("window");
}
