// The GL platform layer: context, RAII handles, errors that name the pass, the profiler.
#include <catch2/catch.hpp>

#include <chrono>

#include <string>

#include "GlTestContext.h"
#include "gl/GlError.h"
#include "gl/Handles.h"
#include "gl/Profiler.h"

using namespace svo;

TEST_CASE("headless context is OpenGL 4.5 core", "[gl][platform]") {
  const gl::ContextInfo& info = test::glContext().info();
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  CHECK(major * 10 + minor >= 45);
  CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
  CHECK_FALSE(info.renderer.empty());
  CHECK((info.platform == "EGL_EXT_platform_device" ||
         info.platform == "EGL_MESA_platform_surfaceless"));
  CHECK_THAT(info.summary(), Catch::Contains(info.renderer));
}

TEST_CASE("handles are move-only owners that delete once", "[gl][platform]") {
  test::glContext();
  GLuint id = 0;
  {
    gl::Buffer a("test.buffer", 64);
    id = a.id();
    REQUIRE(id != 0);
    CHECK(glIsBuffer(id) == GL_TRUE);
    gl::Buffer b(std::move(a));
    CHECK(a.id() == 0);  // NOLINT: moved-from state is specified as empty
    CHECK(b.id() == id);
    CHECK(b.size() == 64);
    gl::Buffer c;
    c = std::move(b);
    CHECK(c.id() == id);
    CHECK(glIsBuffer(id) == GL_TRUE);
    char label[64] = {};
    GLsizei length = 0;
    glGetObjectLabel(GL_BUFFER, id, sizeof label, &length, label);
    CHECK(std::string(label) == "test.buffer");
  }
  CHECK(glIsBuffer(id) == GL_FALSE);
  gl::checkErrors("handles");
}

TEST_CASE("buffer upload and download round-trip", "[gl][platform]") {
  test::glContext();
  std::vector<std::uint32_t> data{1, 2, 3, 0xdeadbeef};
  gl::Buffer b("test.roundtrip", data.size() * 4, data.data());
  CHECK(b.read<std::uint32_t>(4) == data);
  b.clearToZero();
  CHECK(b.read<std::uint32_t>(4) == std::vector<std::uint32_t>(4, 0));
}

TEST_CASE("GL errors surface as exceptions naming the pass", "[gl][platform]") {
  test::glContext();
  glBindBuffer(0x1234, 0);  // GL_INVALID_ENUM
  try {
    gl::checkErrors("my.pass");
    FAIL("no exception");
  } catch (const gl::GlError& e) {
    CHECK_THAT(e.what(), Catch::Contains("my.pass"));
    CHECK_THAT(e.what(), Catch::Contains("GL_INVALID_ENUM"));
  }
  CHECK_NOTHROW(gl::checkErrors("clean"));
}

TEST_CASE("profiler names and times passes", "[gl][platform]") {
  test::glContext();
  Profiler profiler(test::glContext().info().timerQueries);
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  {
    auto s = profiler.scope("clear");
    gl::Buffer b("test.profiled", 1 << 20);
    b.clearToZero();
  }
  { auto s = profiler.scope("clear"); }
  const PassTiming* p = profiler.find("clear");
  REQUIRE(p != nullptr);
  glFinish();
  const double wallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  CHECK(p->calls == 2);
  // A 1 MiB allocation and clear takes time on either clock, and no more than the wall time
  // around both scopes (the table is read after them).
  CHECK(p->milliseconds > 0.0);
  CHECK(p->milliseconds <= wallMs);
  CHECK(p->gpuTimer == test::glContext().info().timerQueries);
  CHECK_THAT(profiler.table(), Catch::Contains("clear"));
  CHECK(profiler.find("missing") == nullptr);
}

#include "gl/Dispatch.h"
#include "gl/ShaderLoader.h"
#include "shared/bindings.h"

TEST_CASE("one-dimensional dispatches split over x and y reach every thread once",
          "[gl][platform]") {
  const std::uint32_t threads = 65535u * 64u + 1000u;  // more groups than one dimension allows
  const glm::uvec3 g = svo::shared::svoDispatchGroups(threads);
  CHECK(g.x <= 65535u);
  CHECK(std::uint64_t(g.x) * g.y * 64 >= threads);
  CHECK(svo::shared::svoDispatchGroups(0) == glm::uvec3(0, 0, 1));
  svo::gl::Program p = svo::test::shaderLibrary().build("test.dispatch", {"test/dispatch.comp"});
  svo::gl::Buffer marks("test.marks", std::size_t(threads) * 4);
  marks.clearToZero();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TEST_MARKS, marks.id());
  p.use();
  glUniform1ui(p.uniform("threadCount"), threads);
  svo::gl::dispatchThreads(threads);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  const auto m = marks.read<std::uint32_t>(threads);
  std::size_t wrong = 0;
  for (std::uint32_t i = 0; i < threads; ++i) wrong += m[i] != i + 1;
  CHECK(wrong == 0);
  svo::gl::checkErrors("test.dispatch");
}
