// `svo bench-cones`: the renderer's per-pass times and the cone tracer's samples per second,
// for several octree depths and image sizes, for each voxel store (the octree and the dense
// grid of the seed thesis, docs/dense.md) in the same run with the ratio of their passes, and
// the speed-up of empty-space skipping on the glossy cone. Numbers to read, not a timed test.
#include <algorithm>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "gi/GlobalIllumination.h"
#include "gl/Context.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "scene/TriangleSoup.h"

namespace svo::app {
namespace {

const char* kPasses[] = {"shadow.maps", "inject", "radiance", "gbuffer",
                         "cones",       "direct", "composite"};

struct Case {
  double buildMs = 0.0;
  std::map<std::string, double> ms;  // per pass; "cones" is the median of the repeats
  double frameMs = 0.0;
  std::uint64_t samples = 0;
  double glossySkipMs = 0.0, glossyNoSkipMs = 0.0;
  std::uint64_t samplesSkip = 0, samplesNoSkip = 0;
};

Case measure(GlobalIllumination& gi, const gl::ShaderLibrary& shaders, const Scene& scene,
             const GpuGeometry& geometry, const Camera& camera, int size, bool timers,
             const BenchConesArgs& args) {
  Case c;
  RenderSettings settings;
  settings.width = size;
  settings.height = size;
  Renderer renderer(shaders, settings);
  IndirectSettings cones;
  Profiler warm(timers);
  gi.frame(renderer, scene, geometry, camera, cones, warm);  // allocates the targets
  Profiler profiler(timers);
  gi.frame(renderer, scene, geometry, camera, cones, profiler);
  for (const char* p : kPasses) {
    const PassTiming* t = profiler.find(p);
    c.ms[p] = t != nullptr ? t->milliseconds : 0.0;
  }
  // The full cone pass, repeated, for samples per second.
  std::vector<double> full;
  for (int r = 0; r < args.repeat; ++r)
    full.push_back(gi.traceOnly(renderer, scene, cones, profiler));
  c.ms["cones"] = median(full);
  for (const char* p : kPasses) c.frameMs += c.ms[p];
  c.samples = gi.coneStats().coneSamples;
  // The glossy cone alone, skipping on and off.
  IndirectSettings glossy = cones;
  glossy.diffuse = false;
  glossy.glossyRoughness = args.glossyRoughness;
  std::vector<double> on, off;
  for (int r = 0; r < args.repeat; ++r) {
    glossy.cones.skipEmpty = true;
    on.push_back(gi.traceOnly(renderer, scene, glossy, profiler));
    c.samplesSkip = gi.coneStats().coneSamples;
    glossy.cones.skipEmpty = false;
    off.push_back(gi.traceOnly(renderer, scene, glossy, profiler));
    c.samplesNoSkip = gi.coneStats().coneSamples;
  }
  c.glossySkipMs = median(on);
  c.glossyNoSkipMs = median(off);
  return c;
}

nlohmann::json caseJson(const Case& c) {
  nlohmann::json passes = nlohmann::json::object();
  for (const auto& [name, ms] : c.ms) passes[name] = ms;
  return {{"build_ms", c.buildMs},
          {"passes_ms", passes},
          {"frame_ms", c.frameMs},
          {"cone_samples", c.samples},
          {"cone_samples_per_second", double(c.samples) / (c.ms.at("cones") / 1000.0)},
          {"glossy_skip_ms", c.glossySkipMs},
          {"glossy_no_skip_ms", c.glossyNoSkipMs},
          {"glossy_samples_skip", c.samplesSkip},
          {"glossy_samples_no_skip", c.samplesNoSkip},
          {"skip_speedup", c.glossyNoSkipMs / c.glossySkipMs}};
}

}  // namespace

int runBenchCones(const BenchConesArgs& args) {
  std::vector<StoreKind> stores;
  for (const std::string& s : args.stores) stores.push_back(parseStoreKind(s));
  if (stores.empty()) throw std::invalid_argument("--store: expected octree, dense or both");
  gl::HeadlessContext context;
  gl::ShaderLibrary shaders;
  const bool timers = context.info().timerQueries;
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
  std::printf("%-6s %5s %6s %9s %9s %9s %9s %9s %9s %9s %11s %11s %12s | %10s %10s %7s\n", "store",
              "grid", "image", "build", "shadows", "inject", "radiance", "gbuffer", "cones",
              "direct", "frame ms", "samples", "samples/s", "gloss skip", "no skip", "speedup");
  Batch batch("bench-cones");
  for (int depth : args.depths) {
    std::map<int, std::map<StoreKind, Case>> cases;  // by image size
    for (StoreKind store : stores) {
      const std::string name = std::string(storeName(store)) + " depth " + std::to_string(depth);
      double buildMs = 0.0;
      if (!batch.attempt(name, [&] {
            Profiler build(timers);
            gi.build(scene, geometry, depth, build, store);
            const PassTiming* t = build.find(store == StoreKind::Dense ? "dense" : "octree");
            buildMs = t != nullptr ? t->milliseconds : 0.0;
          })) {
        continue;
      }
      for (int size : args.sizes) {
        batch.attempt(name + " at " + std::to_string(size) + "^2", [&] {
          Case c = measure(gi, shaders, scene, geometry, camera, size, timers, args);
          c.buildMs = buildMs;
          std::printf(
              "%-6s %4d^3 %4d^2 %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %11.1f %11llu %12.3g | "
              "%10.1f %10.1f %6.2fx\n",
              storeName(store), 1 << depth, size, c.buildMs, c.ms["shadow.maps"], c.ms["inject"],
              c.ms["radiance"], c.ms["gbuffer"], c.ms["cones"], c.ms["direct"], c.frameMs,
              static_cast<unsigned long long>(c.samples),
              double(c.samples) / (c.ms["cones"] / 1000.0), c.glossySkipMs, c.glossyNoSkipMs,
              c.glossyNoSkipMs / c.glossySkipMs);
          std::fflush(stdout);
          nlohmann::json j = caseJson(c);
          j["store"] = storeName(store);
          j["leaf_resolution"] = 1 << depth;
          j["image"] = size;
          results.push_back(j);
          cases[size][store] = std::move(c);
        });
      }
    }
    // The ratio of each pass between the first two stores, measured in this run.
    if (stores.size() < 2) continue;
    for (const auto& [size, byStore] : cases) {
      const auto a = byStore.find(stores[0]), b = byStore.find(stores[1]);
      if (a == byStore.end() || b == byStore.end()) continue;
      const auto ratio = [](double x, double y) { return y > 0.0 ? x / y : 0.0; };
      const Case &x = a->second, &y = b->second;
      std::printf(
          "%-6s %4d^3 %4d^2 %8.2fx %8.2fx %8.2fx %8.2fx %8.2fx %8.2fx %8.2fx %10.2fx "
          "%11s %12s | %9.2fx %9.2fx\n",
          "ratio", 1 << depth, size, ratio(x.buildMs, y.buildMs),
          ratio(x.ms.at("shadow.maps"), y.ms.at("shadow.maps")),
          ratio(x.ms.at("inject"), y.ms.at("inject")),
          ratio(x.ms.at("radiance"), y.ms.at("radiance")),
          ratio(x.ms.at("gbuffer"), y.ms.at("gbuffer")), ratio(x.ms.at("cones"), y.ms.at("cones")),
          ratio(x.ms.at("direct"), y.ms.at("direct")), ratio(x.frameMs, y.frameMs), "", "",
          ratio(x.glossySkipMs, y.glossySkipMs), ratio(x.glossyNoSkipMs, y.glossyNoSkipMs));
      nlohmann::json r = {
          {"leaf_resolution", 1 << depth},        {"image", size},
          {"of", storeName(stores[0])},           {"to", storeName(stores[1])},
          {"build", ratio(x.buildMs, y.buildMs)}, {"frame", ratio(x.frameMs, y.frameMs)}};
      for (const char* p : kPasses) r["passes"][p] = ratio(x.ms.at(p), y.ms.at(p));
      results.push_back({{"ratio", r}});
    }
  }
  std::printf(
      "(cones: median of %d passes, wall time after glFinish; build: the store's build, once per "
      "depth; the other passes: one frame; ratio: %s / %s of each pass in this run; speedup: the "
      "glossy cone alone, roughness %.2f, with and without empty-space skipping, against the "
      "seed thesis's 2.6x; renderer: %s)\n",
      args.repeat, storeName(stores[0]), stores.size() > 1 ? storeName(stores[1]) : "-",
      double(args.glossyRoughness), context.info().renderer.c_str());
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
