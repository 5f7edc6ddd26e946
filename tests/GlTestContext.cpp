#include "GlTestContext.h"

#include <memory>

#include "gl/Profiler.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

namespace svo::test {

gl::HeadlessContext& glContext() {
  static std::unique_ptr<gl::HeadlessContext> context = [] {
    gl::ContextOptions options;
    options.debug = true;
    options.verbose = false;
    return std::make_unique<gl::HeadlessContext>(options);
  }();
  return *context;
}

const gl::ShaderLibrary& shaderLibrary() {
  glContext();
  static const gl::ShaderLibrary library;
  return library;
}

Scene sceneFromTriangles(const std::vector<glm::vec3>& positions, const Material& material) {
  Scene scene;
  scene.source = "<test triangles>";
  Mesh mesh;
  mesh.name = "triangles";
  mesh.positions = positions;
  for (std::uint32_t i = 0; i < positions.size(); ++i) mesh.indices.push_back(i);
  mesh.materials.assign(positions.size() / 3, 0u);
  scene.meshes.push_back(std::move(mesh));
  scene.materials.push_back(material);
  return scene;
}

Grid identityGrid(int depth) {
  Grid g;
  g.depth = depth;
  g.origin = glm::vec3(0.0f);
  g.extent = float(1 << depth);
  return g;
}

GpuVoxels voxelizeOnGpu(const Scene& scene, const Grid& grid, VoxelMode mode) {
  static std::unique_ptr<VoxelizePass> pass;
  if (!pass) pass = std::make_unique<VoxelizePass>(shaderLibrary());
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(glContext().info().timerQueries);
  FragmentList list = pass->run(geometry, grid, mode, profiler);
  GpuVoxels out;
  out.fragments = list.download();
  out.counted = list.counted;
  return out;
}

}  // namespace svo::test
