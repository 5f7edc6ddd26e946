// `svo bench-voxelize`: voxel fragments per second of the GPU pass and of the CPU
// reference, per scene and depth. Numbers to read, not a timed test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SharedScenes.h"
#include "app/SceneSetup.h"
#include "gl/Context.h"
#include "report/OutputFiles.h"
#include "gl/Profiler.h"
#include "scene/TriangleSoup.h"
#include "voxelize/VoxelizePass.h"

namespace svo::app {
int runBenchVoxelize(const BenchVoxelizeArgs& args) {
  const std::vector<std::string> scenes =
      args.scenes.empty() ? defaultScenes("bench-voxelize") : args.scenes;
  gl::ContextOptions options;
  gl::HeadlessContext context(options);
  gl::ShaderLibrary shaders;
  VoxelizePass pass(shaders);
  nlohmann::json results = nlohmann::json::array();

  std::printf("%-22s %5s %6s %11s %10s %12s %10s %12s %8s\n", "scene", "depth", "mode", "fragments",
              "gpu ms", "gpu frag/s", "cpu ms", "cpu frag/s", "gpu/cpu");
  Batch batch("bench-voxelize");
  for (const std::string& path : scenes) {
    std::unique_ptr<MeasuredScene> loaded;
    if (!batch.attempt("scene " + (path.empty() ? std::string("(default)") : path),
                       [&] { loaded = std::make_unique<MeasuredScene>(path); })) {
      continue;
    }
    const MeasuredScene& measured = *loaded;
    const Scene& scene = measured.scene;
    const TriangleSoup& soup = measured.soup;
    const GpuGeometry& geometry = measured.geometry;
    const std::string& name = measured.name;
    for (int depth : args.depths) {
      for (VoxelMode mode : {VoxelMode::Conservative, VoxelMode::Thin}) {
        const std::string item = name + " at depth " + std::to_string(depth) +
                                 (mode == VoxelMode::Conservative ? " conservative" : " thin");
        batch.attempt(item, [&] {
          const Grid grid = makeGrid(scene, depth);
          std::vector<double> gpuMs;
          std::uint32_t fragments = 0;
          for (int r = 0; r <= args.repeat; ++r) {  // r == 0 warms up
            Profiler profiler(context.info().timerQueries);
            FragmentList list = pass.run(geometry, grid, mode, profiler);
            fragments = list.count;
            if (r > 0) {
              gpuMs.push_back(profiler.find("voxelize.count")->milliseconds +
                              profiler.find("voxelize.write")->milliseconds);
            }
          }
          const double g = median(gpuMs);
          double c = 0.0;
          std::size_t cpuFragments = 0;
          if (args.cpu) {
            const std::vector<glm::vec3> tris = toGridSpace(soup.positions, grid);
            ReferenceOptions ro;
            ro.mode = mode;
            const auto t0 = std::chrono::steady_clock::now();
            const ReferenceResult ref = voxelizeReference(tris, grid.resolution(), ro);
            c = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count();
            cpuFragments = ref.fragments.size();
          }
          const char* modeName = mode == VoxelMode::Conservative ? "cons" : "thin";
          const double gRate = double(fragments) / (g * 1e-3);
          const double cRate = c > 0.0 ? double(cpuFragments) / (c * 1e-3) : 0.0;
          std::printf("%-22s %5d %6s %11u %10.2f %12.3g %10.2f %12.3g %8.2f\n", name.c_str(), depth,
                      modeName, fragments, g, gRate, c, cRate, c > 0.0 ? gRate / cRate : 0.0);
          std::fflush(stdout);
          results.push_back({{"scene", name},
                             {"depth", depth},
                             {"mode", modeName},
                             {"fragments", fragments},
                             {"gpu_ms", g},
                             {"gpu_fragments_per_s", gRate},
                             {"cpu_ms", c},
                             {"cpu_fragments", cpuFragments},
                             {"cpu_fragments_per_s", cRate}});
        });
      }
    }
  }
  std::printf("renderer: %s; gpu ms = counting + writing pass (median of %d), %s\n",
              context.info().renderer.c_str(), args.repeat,
              context.info().timerQueries ? "GL timer queries" : "CPU time after glFinish");
  if (!args.json.empty()) {
    writeFileAtomic(args.json, nlohmann::json{{"renderer", context.info().renderer},
                                              {"results", results},
                                              {"failures", batch.failuresJson()}}
                                       .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                                   "\n");
  }
  return batch.finish();
}

}  // namespace svo::app
