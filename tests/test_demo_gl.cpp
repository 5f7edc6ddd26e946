// The demo's session headless: the dynamic object moves and its voxels follow, every view
// draws without a GL error and shows something, the panel's settings reach the renderer, and
// a broken shader on hot reload keeps the old programs and reports the file.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "GlTestContext.h"
#include "demo/DemoSession.h"
#include "gl/GlError.h"
#include "render/Image.h"
#include "scene/SceneLoader.h"

using namespace svo;
using namespace svo::demo;
namespace fs = std::filesystem;

namespace {

DemoControls smallControls() {
  DemoControls c;
  c.depth = 5;
  c.voxelLevel = 4;
  c.frame.shadowResolution = 64;
  return c;
}

Camera sceneCamera(const Scene& s) {
  return s.camera ? *s.camera : Camera{};
}

// Distinct colours of an RGB8 image.
std::size_t distinctColours(const ImageRgb8& image) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    colours.insert(std::uint32_t(image.rgb[i]) | std::uint32_t(image.rgb[i + 1]) << 8 |
                   std::uint32_t(image.rgb[i + 2]) << 16);
  }
  return colours.size();
}

}  // namespace

TEST_CASE("demo session: the dynamic object moves, its voxels follow, every view draws",
          "[gl][demo]") {
  test::glContext();
  Profiler profiler(false);
  DemoControls c = smallControls();
  DemoSession session(test::shaderLibrary(), prepareDemoScene(loadDefaultScene()), c, {64, 48},
                      profiler);
  const Camera camera = sceneCamera(session.scene().scene);
  session.render(c, camera, 0.0f, {64, 48}, profiler);
  const Bounds rest = session.gi().dynamicFragmentBounds();
  REQUIRE_FALSE(rest.empty());
  const int updates = session.updates();
  session.render(c, camera, 1.0f, {64, 48}, profiler);
  CHECK(session.updates() == updates + 1);
  CHECK_FALSE(session.gi().radianceKept());  // the object moved: the radiance is updated
  const Bounds moved = session.gi().dynamicFragmentBounds();
  CHECK(glm::length(session.dynamicOffset()) > 0.01f);
  CHECK(glm::length(moved.min - rest.min) > 0.5f * session.gi().voxels().octree.grid().voxelSize());
  // The same time again: no update, and the radiance of the last frame is kept.
  session.render(c, camera, 1.0f, {64, 48}, profiler);
  CHECK(session.updates() == updates + 1);
  CHECK(session.gi().radianceKept());
  const ImageRgb8 frame = readTextureRgb8(session.renderer().display());
  CHECK(distinctColours(frame) > 20);

  // Every view into a framebuffer of the frame's size.
  gl::Texture target("test.demo.view", GL_TEXTURE_2D);
  glTextureStorage2D(target.id(), 1, GL_RGBA8, 64, 48);
  gl::Framebuffer fbo("test.demo.fbo");
  glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, target.id(), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  for (int v = 0; v < kViewCount; ++v) {
    c.view = View(v);
    c.brickSlice = 4;
    session.show(c, {64, 48}, profiler);
    glFinish();
    const ImageRgb8 shown = readTextureRgb8(target);
    INFO("view " << viewName(c.view));
    CHECK(distinctColours(shown) > (c.view == View::Ao ? 1u : 4u));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::checkErrors("test.demo.views");
  CHECK_FALSE(session.memory().empty());
}

TEST_CASE("demo session: the panel switches to the dense store and back without a restart",
          "[gl][demo][dense]") {
  test::glContext();
  Profiler profiler(false);
  DemoControls c = smallControls();
  DemoSession session(test::shaderLibrary(), prepareDemoScene(loadDefaultScene()), c, {64, 48},
                      profiler);
  const Camera camera = sceneCamera(session.scene().scene);
  session.render(c, camera, 0.0f, {64, 48}, profiler);
  const ImageRgb8 octreeFrame = readTextureRgb8(session.renderer().display());
  c.store = VoxelStore::DenseGrid;
  session.render(c, camera, 0.0f, {64, 48}, profiler);
  REQUIRE(session.gi().store() == StoreKind::Dense);
  CHECK(session.gi().voxels().octree.nodePool().size() == 0);  // the octree was released
  CHECK(session.gi().dense().voxelCount > 0);
  const Bounds rest = session.gi().dynamicFragmentBounds();
  const std::uint32_t voxels = session.gi().dense().voxelCount;
  session.render(c, camera, 1.0f, {64, 48}, profiler);  // the dynamic object moves: re-voxelized
  const Bounds moved = session.gi().dynamicFragmentBounds();
  CHECK(glm::length(moved.min - rest.min) > 0.5f * session.gi().dense().grid.voxelSize());
  CHECK(session.gi().denseUpdate().dynamicFragments > 0);
  CHECK(session.gi().dense().voxelCount > voxels / 2);
  const ImageRgb8 denseFrame = readTextureRgb8(session.renderer().display());
  CHECK(distinctColours(denseFrame) > 20);
  CHECK(denseFrame.rgb != octreeFrame.rgb);
  gl::Texture target("test.demo.view", GL_TEXTURE_2D);
  glTextureStorage2D(target.id(), 1, GL_RGBA8, 64, 48);
  gl::Framebuffer fbo("test.demo.fbo");
  glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, target.id(), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  for (int v = 0; v < kViewCount; ++v) {
    c.view = View(v);
    c.brickSlice = 16;
    session.show(c, {64, 48}, profiler);
    glFinish();
    INFO("view " << viewName(c.view));
    CHECK(distinctColours(readTextureRgb8(target)) > 1u);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::checkErrors("test.demo.dense.views");
  bool denseLines = false;
  for (const MemoryLine& l : session.memory()) denseLines = denseLines || l.name == "dense index";
  CHECK(denseLines);
  // And back.
  c.store = VoxelStore::SparseOctree;
  session.render(c, camera, 1.0f, {64, 48}, profiler);
  CHECK(session.gi().store() == StoreKind::Octree);
  CHECK(session.gi().voxels().octree.nodePool().size() > 0);
}

TEST_CASE("demo session: panel settings reach the renderer, a new size remakes the targets",
          "[gl][demo]") {
  test::glContext();
  Profiler profiler(false);
  DemoControls c = smallControls();
  DemoSession session(test::shaderLibrary(), prepareDemoScene(loadDefaultScene()), c, {32, 32},
                      profiler);
  const Camera camera = sceneCamera(session.scene().scene);
  c.frame.exposureEv = 2.0f;
  c.frame.weightGlossy = 0.5f;
  c.frame.pcfRadius = 0;
  session.render(c, camera, 0.0f, {32, 32}, profiler);
  CHECK(session.renderer().settings().composite.exposureEv == 2.0f);
  CHECK(session.renderer().settings().composite.glossy == 0.5f);
  CHECK(session.renderer().settings().shadows.pcfRadius == 0);
  const ImageRgb8 bright = readTextureRgb8(session.renderer().display());
  c.frame.exposureEv = -2.0f;
  session.render(c, camera, 0.0f, {32, 32}, profiler);
  const ImageRgb8 dark = readTextureRgb8(session.renderer().display());
  double sumBright = 0.0, sumDark = 0.0;
  for (std::size_t i = 0; i < bright.rgb.size(); ++i) {
    sumBright += bright.rgb[i];
    sumDark += dark.rgb[i];
  }
  CHECK(sumBright > 1.5 * sumDark);
  session.render(c, camera, 0.0f, {40, 24}, profiler);
  CHECK(session.renderer().settings().width == 40);
  CHECK(session.renderer().settings().height == 24);
  c.light.position.y -= 0.1f;
  session.render(c, camera, 0.0f, {40, 24}, profiler);
  CHECK(session.scene().scene.lights[0].position.y == Approx(c.light.position.y));
}

TEST_CASE("demo session: hot reload with a broken shader keeps the old programs", "[gl][demo]") {
  test::glContext();
  const fs::path root =
      fs::temp_directory_path() / ("svo-demo-shaders-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::copy(test::shaderLibrary().root(), root, fs::copy_options::recursive);
  const gl::ShaderLibrary shaders(root);
  Profiler profiler(false);
  DemoControls c = smallControls();
  DemoSession session(shaders, prepareDemoScene(loadDefaultScene()), c, {32, 32}, profiler);
  const Camera camera = sceneCamera(session.scene().scene);
  session.render(c, camera, 0.0f, {32, 32}, profiler);
  const ImageRgb8 before = readTextureRgb8(session.renderer().display());

  std::string original;
  {
    std::ifstream in(root / "cone_trace.comp");
    std::stringstream s;
    s << in.rdbuf();
    original = s.str();
  }
  std::ofstream(root / "cone_trace.comp") << original << "\nthis is not glsl;\n";
  const std::string error = session.reloadShaders();
  CHECK_THAT(error, Catch::Contains("cone_trace.comp"));
  session.render(c, camera, 0.0f, {32, 32}, profiler);  // the old programs still work
  const ImageRgb8 after = readTextureRgb8(session.renderer().display());
  CHECK(after.rgb == before.rgb);

  std::ofstream(root / "cone_trace.comp") << original;
  CHECK(session.reloadShaders().empty());
  session.render(c, camera, 0.0f, {32, 32}, profiler);
  gl::checkErrors("test.demo.reload");
  fs::remove_all(root);
}
