// `svo bench-octree`: build time of the octree per stage and per level. Numbers to read,
// not a timed test.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "gl/Context.h"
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
    const Scene scene = loadSceneOrDefault(path);
    const TriangleSoup soup = flatten(scene);
    const GpuGeometry geometry(scene, soup);
    const std::string name =
        path.empty() ? "cornell-box (default)" : std::filesystem::path(path).filename().string();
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
  std::printf("renderer: %s; %s; octree.levelN is inside octree.build\n",
              context.info().renderer.c_str(),
              context.info().timerQueries ? "GL timer queries" : "CPU time after glFinish");
  if (!args.json.empty()) {
    writeFileAtomic(
        args.json,
        nlohmann::json{{"renderer", context.info().renderer}, {"results", results}}.dump(2) + "\n");
  }
  return 0;
}

}  // namespace svo::app
