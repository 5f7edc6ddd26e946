// The real-time frame (issue 16): timer queries come from a pool and are read back two
// frames later; a frame without statistics and without checks waits for nothing and reads
// nothing back, counted by hooking the GL entry points that do; a frame in which nothing the
// radiance is made from changed keeps the last radiance.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <glad/gl.h>

#include "GlTestContext.h"
#include "RenderTestUtil.h"
#include "gi/GlobalIllumination.h"
#include "gl/Checks.h"
#include "gl/GlError.h"
#include "gl/Profiler.h"
#include "render/Image.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

using namespace svo;

TEST_CASE("GPU timer queries come from a pool and are read back at the end of the frame two later",
          "[gl][profiler]") {
  test::glContext();
  // Forced on: llvmpipe's timestamps read 0, but the queries, their pool and their read-back
  // order are the same as on a GPU.
  Profiler profiler(Profiler::Clock::GpuTimer);
  const auto frame = [&] {
    {
      auto outer = profiler.scope("pass");
      auto inner = profiler.scope("pass.inner");
    }
    profiler.endFrame();
  };
  frame();  // frame 0
  CHECK(profiler.queriesRead() == 0);
  CHECK(profiler.pendingScopes() == 2);
  CHECK(profiler.completedFrameIndex() == -1);
  frame();  // frame 1
  CHECK(profiler.queriesRead() == 0);
  CHECK(profiler.pendingScopes() == 4);
  frame();  // frame 2: frame 0 is read back
  CHECK(profiler.queriesRead() == 4);
  CHECK(profiler.pendingScopes() == 4);
  CHECK(profiler.completedFrameIndex() == 0);
  REQUIRE(profiler.completedFrame().size() == 2);
  CHECK(profiler.completedFrame()[0].name == "pass.inner");
  CHECK(profiler.completedFrame()[1].name == "pass");
  CHECK(profiler.completedFrame()[1].calls == 1);
  CHECK(profiler.completedFrame()[1].gpuTimer);
  for (int f = 3; f < 12; ++f) frame();
  CHECK(profiler.completedFrameIndex() == 9);
  // Four queries a frame, three frames in flight: the pool stops growing.
  CHECK(profiler.queryPoolSize() == 12);
  // Asking for all the times waits for the pending frames.
  const PassTiming* p = profiler.find("pass");
  REQUIRE(p != nullptr);
  CHECK(p->calls == 12);
  CHECK(profiler.pendingScopes() == 0);
  CHECK(profiler.queriesRead() == 48);
  CHECK_FALSE(profiler.resolveFrame());
}

TEST_CASE("the CPU clock completes a frame's times at its end", "[gl][profiler]") {
  test::glContext();
  Profiler profiler(Profiler::Clock::CpuFinish);
  { auto s = profiler.scope("pass"); }
  CHECK(profiler.completedFrameIndex() == -1);
  profiler.endFrame();
  CHECK(profiler.completedFrameIndex() == 0);
  REQUIRE(profiler.completedFrame().size() == 1);
  CHECK(profiler.completedFrame()[0].name == "pass");
  CHECK_FALSE(profiler.completedFrame()[0].gpuTimer);
  CHECK(profiler.queriesRead() == 0);
  CHECK(profiler.queryPoolSize() == 0);
}

namespace {

// Counts the calls that wait for the GPU or read its results back (and glGetError), by
// replacing glad's entry points with counting wrappers for the life of the object.
struct StallCounter {
  static inline int waits = 0, readbacks = 0, errorChecks = 0;
  static inline PFNGLFINISHPROC finish = nullptr;
  static inline PFNGLGETNAMEDBUFFERSUBDATAPROC getNamedBufferSubData = nullptr;
  static inline PFNGLGETBUFFERSUBDATAPROC getBufferSubData = nullptr;
  static inline PFNGLGETTEXTUREIMAGEPROC getTextureImage = nullptr;
  static inline PFNGLREADPIXELSPROC readPixels = nullptr;
  static inline PFNGLGETQUERYOBJECTUI64VPROC getQueryObjectui64v = nullptr;
  static inline PFNGLMAPNAMEDBUFFERRANGEPROC mapNamedBufferRange = nullptr;
  static inline PFNGLCLIENTWAITSYNCPROC clientWaitSync = nullptr;
  static inline PFNGLGETERRORPROC getError = nullptr;

  StallCounter() {
    waits = readbacks = errorChecks = 0;
    finish = glad_glFinish;
    getNamedBufferSubData = glad_glGetNamedBufferSubData;
    getBufferSubData = glad_glGetBufferSubData;
    getTextureImage = glad_glGetTextureImage;
    readPixels = glad_glReadPixels;
    getQueryObjectui64v = glad_glGetQueryObjectui64v;
    mapNamedBufferRange = glad_glMapNamedBufferRange;
    clientWaitSync = glad_glClientWaitSync;
    getError = glad_glGetError;
    glad_glFinish = [] { ++waits; finish(); };
    glad_glClientWaitSync = [](GLsync s, GLbitfield f, GLuint64 t) {
      ++waits;
      return clientWaitSync(s, f, t);
    };
    glad_glGetNamedBufferSubData = [](GLuint b, GLintptr o, GLsizeiptr n, void* d) {
      ++readbacks;
      getNamedBufferSubData(b, o, n, d);
    };
    glad_glGetBufferSubData = [](GLenum t, GLintptr o, GLsizeiptr n, void* d) {
      ++readbacks;
      getBufferSubData(t, o, n, d);
    };
    glad_glGetTextureImage = [](GLuint t, GLint l, GLenum f, GLenum ty, GLsizei n, void* d) {
      ++readbacks;
      getTextureImage(t, l, f, ty, n, d);
    };
    glad_glReadPixels = [](GLint x, GLint y, GLsizei w, GLsizei h, GLenum f, GLenum t, void* d) {
      ++readbacks;
      readPixels(x, y, w, h, f, t, d);
    };
    glad_glGetQueryObjectui64v = [](GLuint q, GLenum p, GLuint64* v) {
      ++readbacks;
      getQueryObjectui64v(q, p, v);
    };
    glad_glMapNamedBufferRange = [](GLuint b, GLintptr o, GLsizeiptr n, GLbitfield a) {
      ++readbacks;
      return mapNamedBufferRange(b, o, n, a);
    };
    glad_glGetError = [] {
      ++errorChecks;
      return getError();
    };
  }
  ~StallCounter() {
    glad_glFinish = finish;
    glad_glGetNamedBufferSubData = getNamedBufferSubData;
    glad_glGetBufferSubData = getBufferSubData;
    glad_glGetTextureImage = getTextureImage;
    glad_glReadPixels = readPixels;
    glad_glGetQueryObjectui64v = getQueryObjectui64v;
    glad_glMapNamedBufferRange = mapNamedBufferRange;
    glad_glClientWaitSync = clientWaitSync;
    glad_glGetError = getError;
  }
  StallCounter(const StallCounter&) = delete;
  StallCounter& operator=(const StallCounter&) = delete;
};

// Restores the checks' setting on leaving.
struct ChecksSetting {
  bool before = gl::checksEnabled();
  ~ChecksSetting() { gl::setChecks(before); }
};

}  // namespace

TEST_CASE("a frame without statistics or checks waits for nothing and reads nothing back",
          "[gl][profiler]") {
  const Scene scene = loadDefaultScene();
  REQUIRE(scene.camera);
  GlobalIllumination gi(test::shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler build(false);
  gi.build(scene, geometry, 5, build);
  Renderer renderer(test::shaderLibrary(), test::testSettings(64, 64));
  IndirectSettings cones;
  Profiler profiler(Profiler::Clock::GpuTimer);
  gi.frame(renderer, scene, geometry, *scene.camera, cones, profiler);  // allocates the targets
  ChecksSetting restore;
  SECTION("without statistics and checks: no wait, no read-back, no glGetError") {
    gl::setChecks(false);
    gi.setStatistics(false);
    Profiler timers(Profiler::Clock::GpuTimer);
    StallCounter count;
    for (int f = 0; f < Profiler::kLatency; ++f) {  // no frame's queries are due yet
      gi.frame(renderer, scene, geometry, *scene.camera, cones, timers);
      timers.endFrame();
    }
    CHECK(StallCounter::waits == 0);
    CHECK(StallCounter::readbacks == 0);
    CHECK(StallCounter::errorChecks == 0);
    CHECK(timers.pendingScopes() > 0);
  }
  SECTION("with statistics: the cone pass's counters are read back after a glFinish") {
    gl::setChecks(false);
    gi.setStatistics(true);
    StallCounter count;
    gi.frame(renderer, scene, geometry, *scene.camera, cones, profiler);
    CHECK(StallCounter::waits > 0);
    CHECK(StallCounter::readbacks > 0);
    CHECK(StallCounter::errorChecks == 0);
    CHECK(gi.coneStats().coneSamples > 0);
  }
  SECTION("with checks: glGetError after the passes") {
    gl::setChecks(true);
    gi.setStatistics(false);
    StallCounter count;
    gi.frame(renderer, scene, geometry, *scene.camera, cones, profiler);
    CHECK(StallCounter::errorChecks > 0);
    CHECK(StallCounter::readbacks == 0);
  }
}

TEST_CASE("without checks, GL errors are not looked for", "[gl][profiler]") {
  test::glContext();
  ChecksSetting restore;
  gl::setChecks(false);
  {
    StallCounter count;
    glBindBuffer(0x1234, 0);  // GL_INVALID_ENUM
    CHECK_NOTHROW(gl::checkErrors("unchecked"));
    CHECK(StallCounter::errorChecks == 0);
  }
  gl::setChecks(true);
  CHECK_THROWS(gl::checkErrors("checked"));  // the error is still there when asked for
}

namespace {
int uniformLookups = 0;
PFNGLGETUNIFORMLOCATIONPROC getUniformLocation = nullptr;
}  // namespace

TEST_CASE("a program asks GL for each uniform location once", "[gl][profiler]") {
  gl::Program p = test::shaderLibrary().build("test.uniforms", {"test/dispatch.comp"});
  getUniformLocation = glad_glGetUniformLocation;
  uniformLookups = 0;
  glad_glGetUniformLocation = [](GLuint program, const GLchar* name) {
    ++uniformLookups;
    return getUniformLocation(program, name);
  };
  const GLint first = p.uniform("threadCount");
  const GLint again = p.uniform("threadCount");
  const GLint absent = p.uniform("noSuchUniform");
  (void)p.uniform("noSuchUniform");
  gl::Program moved = std::move(p);
  const GLint afterMove = moved.uniform("threadCount");
  const int lookups = uniformLookups;
  glad_glGetUniformLocation = getUniformLocation;
  CHECK(first >= 0);
  CHECK(again == first);
  CHECK(afterMove == first);
  CHECK(absent == -1);
  CHECK(lookups == 2);  // threadCount and noSuchUniform, once each
  CHECK(first == glGetUniformLocation(moved.id(), "threadCount"));
}

TEST_CASE("a frame keeps the radiance while nothing it is made from changed", "[gl][profiler]") {
  Scene scene = loadDefaultScene();
  REQUIRE(scene.camera);
  REQUIRE_FALSE(scene.lights.empty());
  GlobalIllumination gi(test::shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler build(false);
  gi.buildDynamic(scene, 4, build);
  Renderer renderer(test::shaderLibrary(), test::testSettings(32, 32));
  IndirectSettings cones;
  using Update = GlobalIllumination::RadianceUpdate;
  Camera camera = *scene.camera;
  // Whether the frame ran the light injection and the radiance passes (their profiler scopes).
  const auto updated = [&](Update update) {
    Profiler p(false);
    gi.frame(renderer, scene, geometry, camera, cones, p, update);
    const bool inject = p.find("inject") != nullptr, radiance = p.find("radiance") != nullptr;
    CHECK(inject == radiance);
    CHECK(gi.radianceKept() == !radiance);
    return radiance;
  };
  CHECK(updated(Update::WhenChanged));  // the first frame has no radiance to keep
  const ImageF first = readTexture(renderer.linear());
  CHECK_FALSE(updated(Update::WhenChanged));
  // The same radiance, G-buffer and cones: the same image, bit for bit.
  CHECK(readTexture(renderer.linear()).rgba == first.rgba);
  // An update of the same inputs: the same image but for the order in which the injection's
  // float atomics add (a few units in the last place of the half-float cone targets).
  CHECK(updated(Update::EveryFrame));
  const ImageF again = readTexture(renderer.linear());
  double largest = 0.0;
  for (std::size_t i = 0; i < first.rgba.size(); ++i) {
    largest = std::max(largest, double(std::abs(again.rgba[i] - first.rgba[i])));
  }
  CHECK(largest < 2e-3);
  CHECK_FALSE(updated(Update::WhenChanged));
  // The camera and the composite are not inputs of the radiance.
  camera.position += glm::vec3(0.02f, 0.0f, 0.0f);
  CHECK_FALSE(updated(Update::WhenChanged));
  RenderSettings settings = renderer.settings();
  settings.composite.exposureEv = 1.0f;
  renderer.setSettings(settings);
  CHECK_FALSE(updated(Update::WhenChanged));
  // The lights, the shadow settings, the store's contents and the programs are.
  scene.lights[0].position.y -= 0.01f;
  CHECK(updated(Update::WhenChanged));
  CHECK_FALSE(updated(Update::WhenChanged));
  scene.lights[0].intensity *= 0.5f;
  CHECK(updated(Update::WhenChanged));
  settings.shadows.resolution = 256;
  renderer.setSettings(settings);
  CHECK(updated(Update::WhenChanged));
  CHECK_FALSE(updated(Update::WhenChanged));
  (void)gi.updateDynamic(scene, build);
  CHECK(updated(Update::WhenChanged));
  gi.reloadShaders(test::shaderLibrary());
  CHECK(updated(Update::WhenChanged));
  gi.build(scene, geometry, 4, build);
  CHECK(updated(Update::WhenChanged));
  CHECK_FALSE(updated(Update::WhenChanged));
  // The bounce count, and with more than one bounce the cones the bounces gather with.
  cones.bounces = 2;
  CHECK(updated(Update::WhenChanged));
  CHECK_FALSE(updated(Update::WhenChanged));
  cones.cones.apertureDegrees = 45.0f;
  CHECK(updated(Update::WhenChanged));
  {
    Profiler p(false);
    gi.frame(renderer, scene, geometry, camera, cones, p, Update::EveryFrame);
    CHECK(p.find("radiance.bounce") != nullptr);
  }
  cones.bounces = 1;
  CHECK(updated(Update::WhenChanged));
  cones.cones.apertureDegrees = 60.0f;  // one bounce: the cones are no input of the radiance
  CHECK_FALSE(updated(Update::WhenChanged));
  {
    Profiler p(false);
    gi.frame(renderer, scene, geometry, camera, cones, p, Update::EveryFrame);
    CHECK(p.find("radiance.bounce") == nullptr);
  }
  // A frame that updates on every frame never keeps.
  CHECK(updated(Update::EveryFrame));
}
