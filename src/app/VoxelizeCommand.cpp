// `svo voxelize`: the main job until the renderer exists.
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "app/VoxelImage.h"
#include "app/VoxelModeFlag.h"
#include "gl/Context.h"
#include "gl/ShaderLoader.h"
#include "report/OutputFiles.h"
#include "gl/Profiler.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"
#include "voxelize/ReferenceValues.h"
#include "voxelize/VoxelCompare.h"
#include "octree/OctreePipeline.h"
#include "voxelize/VoxelizePass.h"

namespace svo::app {

int runVoxelize(const VoxelizeArgs& args) {
  const Scene scene = loadSceneOrDefault(args.scene);
  const int depth = args.depth > 0 ? args.depth : scene.voxels.depth;
  const Grid grid = makeGrid(scene, depth);
  const char* modeName = voxelModeName(args.mode);
  std::fprintf(stderr, "grid: %d^3 voxels of %.5g, origin (%.4g, %.4g, %.4g), %s\n",
               grid.resolution(), double(grid.voxelSize()), double(grid.origin.x),
               double(grid.origin.y), double(grid.origin.z), modeName);

  gl::ContextOptions options;
  options.debug = args.debug;
  gl::HeadlessContext context(options);
  Profiler profiler(context.info().timerQueries);
  gl::ShaderLibrary shaders;

  const TriangleSoup soup = flatten(scene);
  const std::unique_ptr<GpuGeometry> geometry = uploadGeometry(scene, soup, profiler);
  VoxelizePass pass(shaders);
  FragmentList list = pass.run(*geometry, grid, args.mode, profiler);
  const std::vector<shared::VoxelFragment> fragments = list.download();
  const std::size_t voxels = distinctPositions(fragments).size();
  const double gpuMs =
      profiler.find("voxelize.count")->milliseconds + profiler.find("voxelize.write")->milliseconds;

  OctreeBuilder builder(shaders);
  Octree octree = builder.build(list, profiler);
  OctreePipeline pipeline(shaders);
  pipeline.buildValues(octree, {&list}, profiler, VoxelSlots::Occupied);

  std::printf("triangles        %zu\n", soup.size());
  std::printf("voxel fragments  %u (%.2f MiB)\n", list.count, double(list.bytes()) / 1048576.0);
  std::printf("distinct voxels  %zu (%.3f%% of %d^3)\n", voxels,
              100.0 * double(voxels) / std::pow(double(grid.resolution()), 3.0), grid.resolution());
  std::printf("octree nodes     %u tiles x 8 = %u nodes, node pool %.2f MiB, %.1f%% in use\n",
              octree.tilesUsed(), octree.tilesUsed() * 8,
              double(octree.nodePoolBytes()) / 1048576.0, 100.0 * octree.nodePoolUtilization());
  std::printf("bricks           %u in a %ux%ux%u grid, %.2f MiB (opacity and leaf values), %.1f%% in use\n",
              octree.bricks().used, octree.bricks().grid.x, octree.bricks().grid.y,
              octree.bricks().grid.z,
              double(octree.bricks().opacityBytes() + octree.bricks().leafValueBytes()) / 1048576.0,
              100.0 * octree.bricks().utilization());
  std::printf("timings:\n%s", profiler.table().c_str());
  std::printf("fragments/s      %.3g (counting + writing pass)\n",
              double(list.count) / (gpuMs * 1e-3));

  nlohmann::json stats = {{"scene", scene.source},
                          {"renderer", context.info().renderer},
                          {"depth", depth},
                          {"resolution", grid.resolution()},
                          {"mode", modeName},
                          {"triangles", soup.size()},
                          {"degenerate_triangles_skipped", scene.stats.degenerateTrianglesSkipped},
                          {"fragments", list.count},
                          {"fragment_list_bytes", list.bytes()},
                          {"voxels", voxels},
                          {"octree_tiles", octree.tilesUsed()},
                          {"node_pool_bytes", octree.nodePoolBytes()},
                          {"node_pool_utilization", octree.nodePoolUtilization()},
                          {"bricks", octree.bricks().used},
                          {"brick_pool_utilization", octree.bricks().utilization()}};
  for (const PassTiming& p : profiler.passes()) stats["timings_ms"][p.name] = p.milliseconds;

  if (args.reference) {
    const std::vector<glm::vec3> tris = toGridSpace(soup.positions, grid);
    const auto t0 = std::chrono::steady_clock::now();
    ReferenceOptions ro;
    ro.mode = args.mode;
    const ReferenceResult ref = voxelizeReference(tris, grid.resolution(), ro);
    const double cpuMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const ReferenceValues values = referenceValues(scene, soup, tris, ref, args.mode);
    const VoxelComparison cmp = compareWithReference(fragments, ref, &values, tris, args.mode);
    std::printf("reference        %.1f ms on the CPU\n", cpuMs);
    std::printf("compare          %s\n", cmp.summary().c_str());
    nlohmann::json examples = nlohmann::json::array();
    for (std::uint32_t p : cmp.examples) {
      const glm::uvec3 v = shared::svoUnpackPosition(p);
      examples.push_back({v.x, v.y, v.z});
    }
    stats["reference"] = {{"cpu_ms", cpuMs},
                          {"gpu_fragments", cmp.gpuFragments},
                          {"cpu_fragments", cmp.cpuFragments},
                          {"cpu_voxels", cmp.cpuVoxels},
                          {"only_gpu", cmp.onlyGpu},
                          {"only_cpu", cmp.onlyCpu},
                          {"count_differs_voxels", cmp.countVoxels},
                          {"count_differs_fragments", cmp.countFragments},
                          {"value_voxels", cmp.valueVoxels},
                          {"value_albedo_skipped_textured", cmp.albedoSkipped},
                          {"max_albedo_diff", cmp.maxAlbedo},
                          {"max_normal_diff", cmp.maxNormal},
                          {"max_emission_rel_diff", cmp.maxEmission},
                          {"value_over_tolerance", cmp.valueOver},
                          {"boundary_only_gpu", cmp.boundaryOnlyGpu},
                          {"boundary_only_cpu", cmp.boundaryOnlyCpu},
                          {"tie_pairs_cpu", cmp.boundaryPairsCpu},
                          {"unexplained", cmp.unexplained.size()},
                          {"differing_voxels_examples", examples},
                          {"exact", cmp.exact()}};
    if (!cmp.exact()) {
      std::string where;
      for (const auto& e : examples) where += " " + e.dump();
      std::fprintf(stderr,
                   "svo: error: the GPU fragment list differs from the reference: %zu vs %zu "
                   "fragments, %zu voxels only on the GPU, %zu only on the CPU, %zu voxels with "
                   "another fragment count, %zu voxels whose mean values differ by more than "
                   "one step of their format; e.g. voxels%s\n",
                   cmp.gpuFragments, cmp.cpuFragments, cmp.onlyGpu, cmp.onlyCpu, cmp.countVoxels,
                   cmp.valueOver, where.c_str());
      return 2;
    }
  }

  if (!args.image.empty()) {
    const VoxelImage image =
        renderVoxels(fragments, grid, cameraFor(scene), args.width, args.height);
    writePng(args.image, image.width, image.height, 3, image.rgb);
    std::printf("wrote            %s (%dx%d)\n", args.image.c_str(), image.width, image.height);
  }
  if (!args.json.empty()) {
    writeFileAtomic(args.json, stats.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    std::printf("wrote            %s\n", args.json.c_str());
  }
  return 0;
}

int runInfo(bool debug) {
  gl::ContextOptions options;
  options.debug = debug;
  options.verbose = false;
  gl::HeadlessContext context(options);
  std::printf("%s\n", context.info().summary().c_str());
  GLint v = 0;
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &v);
  std::printf("max framebuffer width   %d\n", v);
  GLint64 s = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &s);
  std::printf("max SSBO size           %lld bytes\n", static_cast<long long>(s));
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &v);
  std::printf("max 3D texture size     %d\n", v);
  return 0;
}

}  // namespace svo::app
