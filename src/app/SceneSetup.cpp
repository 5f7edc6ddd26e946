#include "app/SceneSetup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "scene/SceneLoader.h"

namespace svo::app {

std::unique_ptr<GpuGeometry> uploadGeometry(const Scene& scene, const TriangleSoup& soup,
                                            Profiler& profiler) {
  auto scope = profiler.scope("upload.geometry");
  return std::make_unique<GpuGeometry>(scene, soup);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Scene loadSceneOrDefault(const std::string& path) {
  Scene scene = path.empty() ? loadDefaultScene() : loadScene(path);
  std::fprintf(stderr, "scene: %s: %zu meshes, %zu triangles, %zu materials, %zu lights",
               scene.source.c_str(), scene.meshes.size(), scene.triangleCount(),
               scene.materials.size(), scene.lights.size());
  if (scene.stats.degenerateTrianglesSkipped > 0) {
    std::fprintf(stderr, ", %zu zero-area triangles skipped",
                 scene.stats.degenerateTrianglesSkipped);
  }
  std::fprintf(stderr, "\n");
  for (const std::string& w : scene.stats.warnings)
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  return scene;
}

Camera cameraFor(const Scene& scene) {
  if (scene.camera) return *scene.camera;
  const Bounds b = scene.worldBounds();
  Camera c;
  const glm::vec3 size = b.size();
  const float radius = 0.5f * std::max(1e-6f, glm::length(size));
  c.target = b.center();
  const float distance = radius / std::tan(glm::radians(c.fovYDegrees) * 0.5f);
  c.position = c.target + glm::vec3(0.0f, 0.25f * radius, 1.05f * distance);
  c.nearPlane = distance * 0.01f;
  c.farPlane = distance * 4.0f;
  return c;
}

MeasuredScene::MeasuredScene(const std::string& path)
    : scene(loadSceneOrDefault(path)),
      soup(flatten(scene)),
      geometry(scene, soup),
      name(path.empty() ? "cornell-box (default)"
                        : std::filesystem::path(path).filename().string()) {}

}  // namespace svo::app
