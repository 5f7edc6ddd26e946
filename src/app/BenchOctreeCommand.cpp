// `svo bench-octree`: build time of the octree per stage and per level. Numbers to read,
// not a timed test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "gl/Context.h"
#include "octree/DynamicOctree.h"
#include "octree/OctreePipeline.h"
#include "report/OutputFiles.h"
#include "scene/TriangleSoup.h"

namespace svo::app {

int runBenchOctree(const BenchOctreeArgs& args) {
  std::vector<std::string> scenes = args.scenes.empty() ? defaultScenes() : args.scenes;
  gl::HeadlessContext context;
  gl::ShaderLibrary shaders;
  OctreePipeline pipeline(shaders);
  nlohmann::json results = nlohmann::json::array();
  for (const std::string& path : scenes) {
    const MeasuredScene measured(path);
    const Scene& scene = measured.scene;
    const GpuGeometry& geometry = measured.geometry;
    const std::string& name = measured.name;
    {  // warm-up: the first dispatch of each shader compiles it in some drivers
      Profiler warm(context.info().timerQueries);
      (void)pipeline.build(geometry, makeGrid(scene, args.depths.front()), VoxelMode::Conservative,
                           warm);
    }
    for (int depth : args.depths) {
      Profiler profiler(context.info().timerQueries);
      const SparseVoxels v =
          pipeline.build(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
      double total = 0.0;
      nlohmann::json passes = nlohmann::json::object();
      for (const PassTiming& p : profiler.passes()) {
        passes[p.name] = p.milliseconds;
        // Per-level scopes nest inside octree.build; count the outer scope only.
        if (p.name.rfind("octree.level", 0) != 0) total += p.milliseconds;
      }
      std::printf("== %s at %d^3: %u fragments, %u tiles, %u bricks; total %.1f ms\n%s",
                  name.c_str(), 1 << depth, v.fragments.count, v.octree.tilesUsed,
                  v.octree.bricks.used, total, profiler.table().c_str());
      std::fflush(stdout);
      results.push_back({{"scene", name},
                         {"depth", depth},
                         {"fragments", v.fragments.count},
                         {"tiles", v.octree.tilesUsed},
                         {"bricks", v.octree.bricks.used},
                         {"total_ms", total},
                         {"passes_ms", passes}});
    }
  }
  // Dynamic update against a full rebuild, in the same run: the Cornell box with its short
  // block dynamic, moving a little every frame. Both sides voxelize what they need (the
  // block alone, or everything) and build the node pool; bricks are not updated per frame yet.
  nlohmann::json dynamicResults = nlohmann::json::array();
  if (args.dynamicFrames > 0) {
    Scene scene = loadSceneOrDefault("");
    Mesh* block = nullptr;
    for (Mesh& m : scene.meshes) {
      if (m.name == "short_block") block = &m;
    }
    if (block == nullptr)
      throw std::runtime_error("bench-octree: the default scene has no short_block");
    block->dynamic = true;
    const glm::mat4 rest = block->transform;
    VoxelizePass voxelize(shaders);
    OctreeBuilder builder(shaders);
    std::printf(
        "\ndynamic update vs full rebuild (node pool), cornell-box with a moving block, %d "
        "frames:\n",
        args.dynamicFrames);
    std::printf("%6s %12s %12s %14s %14s %8s\n", "depth", "dyn frags", "all frags", "update ms",
                "rebuild ms", "ratio");
    for (int depth : args.depths) {
      const Grid grid = makeGrid(scene, depth);
      Profiler p(context.info().timerQueries);
      const TriangleSoup staticSoup = flatten(scene, MeshFilter::Static);
      const GpuGeometry staticGeometry(scene, staticSoup);
      const FragmentList staticList =
          voxelize.run(staticGeometry, grid, VoxelMode::Conservative, p);
      Octree octree = builder.build(staticList, p);
      DynamicOctree dynamic(shaders, builder);
      dynamic.setStatic(octree);
      std::vector<double> update, rebuild;
      std::uint32_t dynFragments = 0, allFragments = 0;
      for (int f = 0; f <= args.dynamicFrames; ++f) {  // frame 0 warms up
        block->transform =
            glm::translate(glm::mat4(1.0f), glm::vec3(0.002f * float(f), 0.0f, 0.001f * float(f))) *
            rest;
        glFinish();
        auto t0 = std::chrono::steady_clock::now();
        const TriangleSoup dynSoup = flatten(scene, MeshFilter::Dynamic);
        const GpuGeometry dynGeometry(scene, dynSoup);
        const FragmentList dynList = voxelize.run(dynGeometry, grid, VoxelMode::Conservative, p);
        (void)dynamic.update(octree, dynList, p);
        glFinish();
        auto t1 = std::chrono::steady_clock::now();
        const TriangleSoup allSoup = flatten(scene);
        const GpuGeometry allGeometry(scene, allSoup);
        const FragmentList allList = voxelize.run(allGeometry, grid, VoxelMode::Conservative, p);
        (void)builder.build(allList, p);
        glFinish();
        auto t2 = std::chrono::steady_clock::now();
        dynFragments = dynList.count;
        allFragments = allList.count;
        if (f > 0) {
          update.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
          rebuild.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
        }
      }
      std::sort(update.begin(), update.end());
      std::sort(rebuild.begin(), rebuild.end());
      const double u = update[update.size() / 2], r = rebuild[rebuild.size() / 2];
      std::printf("%6d %12u %12u %14.2f %14.2f %8.2f\n", depth, dynFragments, allFragments, u, r,
                  r / u);
      dynamicResults.push_back({{"depth", depth},
                                {"dynamic_fragments", dynFragments},
                                {"all_fragments", allFragments},
                                {"update_ms", u},
                                {"rebuild_ms", r}});
    }
    std::printf(
        "(medians; wall time after glFinish; update = voxelize the block + insert it, "
        "rebuild = voxelize everything + build the node pool)\n");
  }

  std::printf("renderer: %s; %s; octree.levelN is inside octree.build\n",
              context.info().renderer.c_str(),
              context.info().timerQueries ? "GL timer queries" : "CPU time after glFinish");
  if (!args.json.empty()) {
    writeFileAtomic(args.json, nlohmann::json{{"renderer", context.info().renderer},
                                              {"results", results},
                                              {"dynamic", dynamicResults}}
                                       .dump(2) +
                                   "\n");
  }
  return 0;
}

}  // namespace svo::app
