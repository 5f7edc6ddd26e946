#include "RenderTestUtil.h"

#include "GlTestContext.h"
#include "gl/Profiler.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

namespace svo::test {

QuadSceneBuilder::QuadSceneBuilder() {
  scene.source = "<test quads>";
}

QuadSceneBuilder& QuadSceneBuilder::quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                                         const glm::vec3& d, const Material& material) {
  Mesh mesh;
  mesh.name = "quad" + std::to_string(scene.meshes.size());
  mesh.positions = {a, b, c, d};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  const auto m = std::uint32_t(scene.materials.size());
  mesh.materials = {m, m};
  scene.materials.push_back(material);
  scene.meshes.push_back(std::move(mesh));
  return *this;
}

QuadSceneBuilder& QuadSceneBuilder::horizontal(float y, float cx, float cz, float h,
                                               const Material& material) {
  return quad({cx - h, y, cz - h}, {cx + h, y, cz - h}, {cx + h, y, cz + h}, {cx - h, y, cz + h},
              material);
}

RenderSettings testSettings(int width, int height) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.ambient = false;
  return s;
}

RenderedFrame renderFrame(const Scene& scene, const Camera& camera,
                          const RenderSettings& settings) {
  const gl::ShaderLibrary& shaders = shaderLibrary();
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  Renderer renderer(shaders, settings);
  renderer.renderFrame(geometry, camera, scene.lights, scene.worldBounds(), profiler);
  RenderedFrame f;
  const GBuffer& g = renderer.gbuffer();
  f.position = readTexture(g.position);
  f.normal = readTexture(g.normal);
  f.albedo = readTexture(g.albedo);
  f.direct = readTexture(renderer.direct());
  f.linear = readTexture(renderer.linear());
  f.display = readTextureRgb8(renderer.display());
  f.cameraPosition = camera.position;
  return f;
}

}  // namespace svo::test
