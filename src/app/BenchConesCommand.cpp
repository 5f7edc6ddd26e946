// `svo bench-cones`: the renderer's per-pass times and the cone tracer's samples per second,
// for several octree depths and image sizes, and the speed-up of empty-space skipping on the
// glossy cone, each measured in the same run. Numbers to read, not a timed test.
#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "gi/GlobalIllumination.h"
#include "gl/Context.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "scene/TriangleSoup.h"

namespace svo::app {
int runBenchCones(const BenchConesArgs& args) {
  gl::HeadlessContext context;
  gl::ShaderLibrary shaders;
  Scene scene = loadSceneOrDefault(args.scene);
  if (args.defaultLight) {
    if (const auto note = addDefaultLight(scene))
      std::fprintf(stderr, "light: %s\n", note->c_str());
  }
  Camera camera = cameraFor(scene);
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  GlobalIllumination gi(shaders);
  nlohmann::json results = nlohmann::json::array();
  std::printf("%5s %6s %9s %9s %9s %9s %9s %9s %11s %11s %12s | %10s %10s %7s\n", "leaf", "image",
              "shadows", "inject", "radiance", "gbuffer", "cones", "direct", "frame ms", "samples",
              "samples/s", "gloss skip", "no skip", "speedup");
  Batch batch("bench-cones");
  for (int depth : args.depths) {
    if (!batch.attempt("depth " + std::to_string(depth), [&] {
          Profiler build(context.info().timerQueries);
          gi.build(scene, geometry, depth, build);
        })) {
      continue;
    }
    for (int size : args.sizes) {
      batch.attempt("depth " + std::to_string(depth) + " at " + std::to_string(size) + "^2", [&] {
        RenderSettings settings;
        settings.width = size;
        settings.height = size;
        Renderer renderer(shaders, settings);
        IndirectSettings cones;
        Profiler warm(context.info().timerQueries);
        gi.frame(renderer, scene, geometry, camera, cones, warm);  // allocates the targets
        Profiler profiler(context.info().timerQueries);
        gi.frame(renderer, scene, geometry, camera, cones, profiler);
        const auto ms = [&](const char* name) {
          for (const PassTiming& p : profiler.passes())
            if (p.name == name) return p.milliseconds;
          return 0.0;
        };
        double frame = 0.0;
        for (const char* p :
             {"shadow.maps", "inject", "radiance", "gbuffer", "cones", "direct", "composite"}) {
          frame += ms(p);
        }
        // The full cone pass, repeated, for samples per second.
        std::vector<double> full;
        for (int r = 0; r < args.repeat; ++r)
          full.push_back(gi.traceOnly(renderer, scene, cones, profiler));
        const double fullMs = median(full);
        const std::uint64_t samples = gi.coneStats().coneSamples;
        // The glossy cone alone, skipping on and off.
        IndirectSettings glossy = cones;
        glossy.diffuse = false;
        glossy.glossyRoughness = args.glossyRoughness;
        std::vector<double> on, off;
        std::uint64_t samplesOn = 0, samplesOff = 0;
        for (int r = 0; r < args.repeat; ++r) {
          glossy.cones.skipEmpty = true;
          on.push_back(gi.traceOnly(renderer, scene, glossy, profiler));
          samplesOn = gi.coneStats().coneSamples;
          glossy.cones.skipEmpty = false;
          off.push_back(gi.traceOnly(renderer, scene, glossy, profiler));
          samplesOff = gi.coneStats().coneSamples;
        }
        const double onMs = median(on), offMs = median(off);
        std::printf(
            "%4d^3 %4d^2 %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %11.1f %11llu %12.3g | %10.1f "
            "%10.1f %6.2fx\n",
            1 << depth, size, ms("shadow.maps"), ms("inject"), ms("radiance"), ms("gbuffer"),
            fullMs, ms("direct"), frame, static_cast<unsigned long long>(samples),
            double(samples) / (fullMs / 1000.0), onMs, offMs, offMs / onMs);
        std::fflush(stdout);
        results.push_back({{"leaf_resolution", 1 << depth},
                           {"image", size},
                           {"passes_ms",
                            {{"shadow.maps", ms("shadow.maps")},
                             {"inject", ms("inject")},
                             {"radiance", ms("radiance")},
                             {"gbuffer", ms("gbuffer")},
                             {"cones", fullMs},
                             {"direct", ms("direct")},
                             {"composite", ms("composite")}}},
                           {"frame_ms", frame},
                           {"cone_samples", samples},
                           {"cone_samples_per_second", double(samples) / (fullMs / 1000.0)},
                           {"glossy_skip_ms", onMs},
                           {"glossy_no_skip_ms", offMs},
                           {"glossy_samples_skip", samplesOn},
                           {"glossy_samples_no_skip", samplesOff},
                           {"skip_speedup", offMs / onMs}});
      });
    }
  }
  std::printf(
      "(cones: median of %d passes, wall time after glFinish; the other passes: one frame; "
      "speedup: the glossy cone alone, roughness %.2f, with and without empty-space skipping, "
      "against the seed thesis's 2.6x; renderer: %s)\n",
      args.repeat, double(args.glossyRoughness), context.info().renderer.c_str());
  if (!args.json.empty()) {
    writeFileAtomic(args.json, nlohmann::json{{"renderer", context.info().renderer},
                                              {"results", results},
                                              {"failures", batch.failuresJson()}}
                                       .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                                   "\n");
    std::printf("wrote %s\n", args.json.c_str());
  }
  return batch.finish();
}

}  // namespace svo::app
