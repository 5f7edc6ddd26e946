// `svo study`: the renderer over a grid of settings on one scene (src/app/StudyGrid.h), each
// configuration's frame time and the error of each part against the reference path tracer
// (docs/reference.md, cached), written as study.json, study.csv, a Markdown report with
// thumbnails and error heat maps, and time-against-error charts with their Pareto fronts
// (tools/plot_study.py). docs/accuracy.md explains the numbers.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "app/FrameFlags.h"
#include "app/Commands.h"
#include "app/DepthPlan.h"
#include "app/SceneSetup.h"
#include "app/StudyReport.h"
#include "gi/GlobalIllumination.h"
#include "gl/Context.h"
#include "reference/ReferenceCompare.h"
#include "reference/ReferenceCache.h"
#include "render/CompositePass.h"
#include "render/PartUpsampler.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "voxelize/Grid.h"

namespace svo::app {
namespace fs = std::filesystem;

namespace {


std::string minutes(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, seconds < 90.0 ? "%.0f s" : "%.1f min",
                seconds < 90.0 ? seconds : seconds / 60.0);
  return text;
}

// Per pass, octree time / dense time of every pair of configurations with the same settings
// (measured in this run), printed and kept in the results for study.json.
void printStoreRatios(const std::vector<StudyConfig>& configs, StudyResults& results) {
  std::map<std::string, const StudyMeasurement*> byId;
  for (const StudyMeasurement& m : results.measurements) {
    if (m.error.empty()) byId[m.id] = &m;
  }
  bool header = false;
  for (const StudyConfig& c : configs) {
    if (c.store != StoreKind::Octree) continue;
    const auto o = byId.find(c.id()), d = byId.find("dense-" + c.settingsId());
    if (o == byId.end() || d == byId.end()) continue;
    if (!header) {
      std::printf("octree / dense, per pass (this run):\n%-22s", "settings");
      for (const auto& [pass, ms] : o->second->passesMs) std::printf(" %11s", pass.c_str());
      std::printf(" %11s\n", "frame");
      header = true;
    }
    std::printf("%-22s", c.settingsId().c_str());
    nlohmann::json ratio = {{"octree", c.id()}, {"dense", "dense-" + c.settingsId()}};
    for (const auto& [pass, ms] : o->second->passesMs) {
      const auto it = d->second->passesMs.find(pass);
      const double r = it != d->second->passesMs.end() && it->second > 0.0 ? ms / it->second : 0.0;
      std::printf(" %10.2fx", r);
      ratio["passes"][pass] = r;
    }
    const double f = d->second->frameMs > 0.0 ? o->second->frameMs / d->second->frameMs : 0.0;
    std::printf(" %10.2fx\n", f);
    ratio["frame"] = f;
    results.storeRatios.push_back(ratio);
  }
}

}  // namespace

CLI::App* addStudyCommand(CLI::App& cli, StudyArgs& args) {
  CLI::App* cmd = cli.add_subcommand(
      "study",
      "Speed against accuracy: the renderer over a grid of settings, each part's error against "
      "the reference path tracer; JSON, CSV, Markdown report and charts");
  cmd->add_option("scene", args.scene, "Scene file; default: the embedded Cornell box")
      ->check(CLI::ExistingFile);
  cmd->add_option("--store", args.grid.stores,
                  "Voxel stores, each configuration in each (octree, dense: docs/dense.md)")
      ->check(CLI::IsMember({"octree", "dense"}))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--depths", args.depths,
                  "Octree depths, or auto: the deepest whose pools fit the budget")
      ->check(depthValidator())
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--budget-mib", args.budgetMiB,
                  "Memory each voxel store may take at its peak, MiB; every depth is planned "
                  "against it before any GPU work (default: the GPU's dedicated memory where "
                  "the driver says, else " +
                      std::to_string(kDefaultBudgetMiB) + ")")
      ->check(CLI::Range(1, 1 << 22));
  cmd->add_option("--cones", args.grid.coneSets, "Diffuse cone sets, as render's --cones (7, 6, 19)")
      ->check(frameChoices("--cones"))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--apertures", args.grid.apertures, "Diffuse cone apertures, degrees (render's --aperture range)")
      ->check(frameRange("--aperture"))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--steps", args.grid.steps, "Step factors, step / cone diameter (render's --step range)")
      ->check(frameRange("--step"))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_flag("!--no-skip-off", args.grid.skipOff,
                "Do not measure with empty-space skipping off");
  cmd->add_option("--indirect-scales", args.grid.indirectScales,
                  "Indirect scales N: the cones traced at the image size / N and upsampled "
                  "edge-aware, as render's --indirect-scale (1 to 8)")
      ->check(CLI::Range(1, 8))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--grid", args.grid.grid,
                  "axes: one setting at a time around 7 cones, 60 deg, step 0.5, skipping, at "
                  "every depth; full: every combination")
      ->check(CLI::IsMember({"axes", "full"}))
      ->capture_default_str();
  cmd->add_option("--ao-falloff", args.grid.aoFalloff, frameHelp("--ao-falloff"))
      ->check(frameRange("--ao-falloff"))
      ->capture_default_str();
  cmd->add_option("--width", args.width, "Image width")
      ->check(CLI::Range(16, 2048))
      ->capture_default_str();
  cmd->add_option("--height", args.height, "Image height")
      ->check(CLI::Range(16, 2048))
      ->capture_default_str();
  cmd->add_option("--bounces", args.bounces,
                  "Bounces of indirect light, the renderer's (render's --bounces) and the "
                  "reference's alike")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--reference-rse", args.referenceRse,
                  "The reference's target relative standard error per part")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--reference-spp", args.referenceSpp, "The reference's samples per pixel at most")
      ->check(CLI::Range(1, 1 << 24))
      ->capture_default_str();
  cmd->add_option(
         "--edge-jump", args.edgeJump,
         "Position jump (world units) that marks a geometric edge; 0: 5% of the view distance")
      ->check(CLI::Range(0.0f, 1e6f));
  cmd->add_option("--out-dir", args.outDir, "Folder for the study's files")->capture_default_str();
  cmd->add_option("--cache-dir", args.cacheDir, "Folder of cached references")
      ->capture_default_str();
  cmd->add_flag("!--no-default-light", args.defaultLight,
                "Study a scene without lights as it is (else a point light is added)");
  return cmd;
}

int runStudy(const StudyArgs& args) {
  const fs::path outDir = args.outDir;
  Scene scene = loadSceneOrDefault(args.scene);
  if (args.defaultLight) {
    if (const auto note = addDefaultLight(scene))
      std::fprintf(stderr, "light: %s\n", note->c_str());
  }
  if (args.bounces > 1) {
    for (const std::string& storeName : args.grid.stores) {
      if (parseStoreKind(storeName) == StoreKind::Dense) {
        throw std::invalid_argument("--bounces " + std::to_string(args.bounces) +
                                    ": more than one bounce needs the octree store (--store "
                                    "dense has one)");
      }
    }
  }
  // Every depth of the sweep in every store, planned before the reference and any GPU work:
  // one that does not fit stops the study here, naming it.
  gl::HeadlessContext context;
  const TriangleSoup soup = flatten(scene);
  StudyGridArgs gridArgs = args.grid;
  gridArgs.depths.clear();
  for (const std::string& d : args.depths) {
    for (const std::string& storeName : args.grid.stores) {
      DepthRequest request;
      request.depth = d;
      request.budgetMiB = args.budgetMiB;
      const int depth = planDepth("study", scene, soup, request, parseStoreKind(storeName));
      if (std::find(gridArgs.depths.begin(), gridArgs.depths.end(), depth) ==
          gridArgs.depths.end()) {
        gridArgs.depths.push_back(depth);
      }
    }
  }
  const std::vector<StudyConfig> configs = studyConfigs(gridArgs);
  checkOutputFolder(outDir, "--out-dir");
  checkOutputFolder(args.cacheDir, "--cache-dir");
  const Camera camera = cameraFor(scene);
  ReferenceSettings rs;
  rs.width = args.width;
  rs.height = args.height;
  rs.bounces = args.bounces;
  rs.targetRse = args.referenceRse;
  rs.maxSpp = args.referenceSpp;
  rs.aoFalloff = args.grid.aoFalloff;
  rs.gridDepth = gridArgs.depths.front();  // the AO cube does not depend on the depth
  validate(rs);
  std::fprintf(stderr, "study: %zu configurations on %s at %dx%d\n", configs.size(),
               scene.source.c_str(), args.width, args.height);
  const CachedReference ref =
      cachedReference(scene, camera, rs, args.cacheDir, [](const ReferenceProgress& p) {
        if (!p.roundFinished) return;
        std::fprintf(stderr, "study: reference %d of ~%d samples per pixel, ETA %s\n", p.sppDone,
                     p.sppPredicted, minutes(p.etaSeconds).c_str());
      });
  std::fprintf(stderr, "study: reference %s, %d spp, %.1f s%s\n", ref.images.key.c_str(),
               ref.images.spp, ref.images.seconds, ref.fromCache ? ", from the cache" : "");

  gl::ShaderLibrary shaders;
  const GpuGeometry geometry(scene, soup);
  GlobalIllumination gi(shaders);
  StudyResults results;
  results.scene = scene.source;
  results.renderer = context.info().renderer;
  results.referenceTotal = ref.images.total;
  nlohmann::json noise = nlohmann::json::object();
  for (const ReferencePart& p : ref.images.parts) {
    noise[p.name] = {{"rse", p.rse}, {"image_mean_rse", p.imageMeanRse}, {"noisy", p.noisy}};
  }
  results.reference = {{"key", ref.images.key},         {"spp", ref.images.spp},
                       {"seconds", ref.images.seconds}, {"bounces", rs.bounces},
                       {"folder", ref.folder.string()}, {"noise", noise}};
  Batch batch("study");
  std::unique_ptr<PartUpsampler> upsampler;  // made at the first configuration
  int builtDepth = -1;
  StoreKind builtStore = StoreKind::Octree;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const StudyConfig& c = configs[i];
    StudyMeasurement m;
    m.id = c.id();
    m.label = c.label();
    m.family = c.family();
    m.parameters = c.parameters();
    const bool ok = batch.attempt(m.label, [&] {
      if (builtDepth != c.depth || builtStore != c.store) {
        builtDepth = -1;
        Profiler build(context.info().timerQueries);
        gi.build(scene, geometry, c.depth, build, c.store);
        builtDepth = c.depth;
        builtStore = c.store;
      }
      RenderSettings settings;
      settings.width = args.width;
      settings.height = args.height;
      settings.ambient = false;      // the reference's escaping rays see black
      settings.composite.ao = 0.0f;  // the reference's total has no AO; AO is its own part
      Renderer renderer(shaders, settings);
      IndirectSettings cones = c.indirect();
      cones.bounces = args.bounces;  // the renderer's bounces are the reference's
      Profiler warm(context.info().timerQueries);
      gi.frame(renderer, scene, geometry, camera, cones, warm);  // allocates the light views
      Profiler profiler(context.info().timerQueries);
      gi.frame(renderer, scene, geometry, camera, cones, profiler);
      for (const char* pass :
           {"shadow.maps", "inject", "radiance", "gbuffer", "cones", "direct", "composite"}) {
        const PassTiming* t = profiler.find(pass);
        m.passesMs[pass] = t != nullptr ? t->milliseconds : 0.0;
        m.frameMs += m.passesMs[pass];
      }
      m.coneSamples = gi.coneStats().coneSamples;
      const IndirectInputs in = renderer.resolvedIndirect();
      std::map<std::string, ImageF> parts;
      parts["direct"] = readTexture(renderer.direct());
      // As the total shows them: at a lower resolution, the composite's own upsampling.
      if (!upsampler) upsampler = std::make_unique<PartUpsampler>(shaders, args.width, args.height);
      for (const char* name : {"indirect-diffuse", "glossy", "ao"}) {
        parts[name] = upsampler->part(name, in, renderer.gbuffer(), settings.composite);
      }
      parts["total"] = readTexture(renderer.linear());
      {
        // The parts are what the total is made of: emission + direct + albedo x diffuse +
        // glossy (the study's composite has no AO), pixel for pixel, at every scale.
        const ImageF emission = readTexture(renderer.gbuffer().emission);
        const ImageF albedo = readTexture(renderer.gbuffer().albedo);
        const double worst = partsSumError(emission, parts["direct"], albedo,
                                           parts["indirect-diffuse"], parts["glossy"],
                                           parts["total"]);
        if (!(worst <= 1e-4)) {
          throw std::logic_error("the parts do not add up to the total (relative difference " +
                                 std::to_string(worst) + ")");
        }
      }
      const ImageF positions = readTexture(renderer.gbuffer().position);
      // A geometric edge: the mesh changes, or the surface point jumps by more than 5% of the
      // camera's distance to the scene (a silhouette within one mesh).
      const float jump = args.edgeJump > 0.0f
                             ? args.edgeJump
                             : 0.05f * glm::length(scene.worldBounds().center() - camera.position);
      PartComparison cmp = compareToReference(parts, ref.images, positions, jump);
      m.errors = std::move(cmp.parts);
      m.surfaces = std::move(cmp.surfaces);
      m.indirectError = std::move(cmp.indirectError);
      m.total = parts["total"];
    });
    if (!ok) m.error = batch.failures().back().second;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = elapsed / double(i + 1) * double(configs.size() - i - 1);
    const auto it = m.errors.find("indirect-diffuse");
    char line[160];
    if (!ok) {
      std::snprintf(line, sizeof line, "failed");
    } else {
      std::snprintf(line, sizeof line, "frame %.0f ms, indirect MRE %.1f%%, rel. mean %+.1f%%",
                    m.frameMs, it != m.errors.end() ? 100.0 * it->second.meanRelativeError : 0.0,
                    it != m.errors.end() ? 100.0 * it->second.relativeErrorOfMean : 0.0);
    }
    std::fprintf(stderr, "study: [%zu/%zu] %-24s %s (ETA %s)\n", i + 1, configs.size(),
                 m.label.c_str(), line, minutes(eta).c_str());
    results.measurements.push_back(std::move(m));
    writeStudyData(outDir, results);  // partial results are kept
  }
  printStoreRatios(configs, results);
  writeStudyData(outDir, results);
  const StudyReportFiles files =
      writeStudyReport(outDir, results, fs::path(SVO_TOOLS_DIR) / "plot_study.py");
  if (!files.chartWarning.empty())
    std::fprintf(stderr, "warning: %s\n", files.chartWarning.c_str());
  for (const std::string& f : files.written) std::printf("wrote %s\n", f.c_str());
  return batch.finish();
}

}  // namespace svo::app
