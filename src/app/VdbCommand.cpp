// `svo export-vdb` (the GPU octree or the CPU reference octree of a scene as .vdb) and
// `svo compare-vdb`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "gl/Context.h"
#include "gl/ShaderLoader.h"
#include "octree/OctreePipeline.h"
#include "octree/ReferenceBricks.h"
#include "octree/ReferenceOctree.h"
#include "report/OutputFiles.h"
#include "gl/Profiler.h"
#include "scene/SceneTransform.h"
#include "scene/TriangleSoup.h"
#include "dense/DenseBuilder.h"
#include "gi/DenseRadiance.h"
#include "vdb/BoundCheck.h"
#include "vdb/DenseVdbExport.h"
#include "gi/LightInjection.h"
#include "gi/RadiancePool.h"
#include "render/Renderer.h"
#include "vdb/GpuOctreeExport.h"
#include "vdb/ReferenceFragments.h"
#include "vdb/VdbExport.h"
#include "voxelize/Grid.h"

namespace svo::app {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Prints the check's line; false when a bound is violated.
bool reportBounds(const char* source, const BoundCheck& check, double ms) {
  std::printf(
      "bound check      %s: d <= 0.5: %zu voxels, %zu not leaves; d > sqrt(3)/2: %zu of %zu "
      "leaves; max leaf d %.4f (tolerance %.g voxels, %.1f ms, OpenVDB "
      "meshToUnsignedDistanceField)\n",
      source, check.inner, check.missingInner, check.farLeaves, check.leaves, check.maxLeafDistance,
      check.tolerance, ms);
  if (!check.ok()) {
    std::fprintf(stderr, "svo: error: the %s leaves violate the distance bounds\n", source);
  }
  return check.ok();
}

void reportWritten(const std::string& path, const char* source, int level) {
  std::printf("wrote %s (%s, %.2f MiB, %s)\n", path.c_str(), source,
              double(std::filesystem::file_size(path)) / 1048576.0,
              level == 0 ? "every level" : ("level " + std::to_string(level)).c_str());
}

// The dense store of `geometry` on `grid`, with the light of the scene's views (256^2 shadow
// maps) injected and filtered as `svo render --store dense` does, written as .vdb.
void exportDense(const ExportVdbArgs& args, const Scene& scene, const GpuGeometry& geometry,
                 const Grid& grid, const gl::ShaderLibrary& shaders, Profiler& profiler) {
  const auto t1 = std::chrono::steady_clock::now();
  const FragmentList list =
      VoxelizePass(shaders).run(geometry, grid, VoxelMode::Conservative, profiler);
  DenseStore store = DenseBuilder(shaders).build(grid, {&list}, profiler);
  const bool withRadiance = args.attributes && args.radiance;
  if (withRadiance) {
    RenderSettings settings;
    settings.width = 16;
    settings.height = 16;
    settings.shadows.resolution = 256;
    Renderer renderer(shaders, settings);
    renderer.renderShadows(geometry, scene.lights, scene.worldBounds(), profiler);
    DenseRadiance light(shaders);
    light.inject(store, renderer.lightViews(), settings.shadows, profiler);
    light.run(store, profiler);
  }
  glFinish();
  const double buildMs = msSince(t1);
  const auto t2 = std::chrono::steady_clock::now();
  const OctreeLevels levels = denseLevels(store, args.attributes, withRadiance);
  const double downloadMs = msSince(t2);
  const auto t3 = std::chrono::steady_clock::now();
  writeVdb(args.output, levels, grid, args.level, args.provenance);
  std::printf("dense store      %u fragments (conservative), %u voxels, %d mip levels\n",
              list.count, store.voxelCount, store.levels());
  std::printf("time             %.1f ms to build%s, %.1f ms to download, %.1f ms to write\n",
              buildMs, withRadiance ? " and inject the light" : "", downloadMs, msSince(t3));
  reportWritten(args.output, "dense", args.level);
}

}  // namespace

int runExportVdb(const ExportVdbArgs& args) {
  const SceneTransform transform = parseSceneTransform(args.scale, args.rotate, args.translate);
  const bool gpu = args.source == VdbSource::Gpu;
  if (!gpu && !args.referenceOutput.empty()) {
    std::fprintf(stderr,
                 "svo: error: --reference-out %s: only with --source gpu (--source reference "
                 "writes the reference to -o already)\n",
                 args.referenceOutput.c_str());
    return 1;
  }
  if (!args.referenceOutput.empty() && std::filesystem::weakly_canonical(args.referenceOutput) ==
                                           std::filesystem::weakly_canonical(args.output)) {
    std::fprintf(stderr, "svo: error: --reference-out %s is the same file as -o %s\n",
                 args.referenceOutput.c_str(), args.output.c_str());
    return 1;
  }
  const bool dense = args.store == "dense";
  if (dense && !gpu) {
    std::fprintf(stderr,
                 "svo: error: --store dense: only with --source gpu (the dense store "
                 "is built on the GPU)\n");
    return 1;
  }
  if (!dense && !args.octreeOutput.empty()) {
    std::fprintf(stderr,
                 "svo: error: --octree-out %s: only with --store dense (-o holds the "
                 "octree already)\n",
                 args.octreeOutput.c_str());
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = loadSceneOrDefault(args.scene);
  const int depth = args.depth > 0 ? args.depth : scene.voxels.depth;
  if (args.level < 0 || args.level > depth) {
    std::fprintf(stderr, "svo: error: --level %d not in 0..%d (0: every level)\n", args.level,
                 depth);
    return 1;
  }
  if (!transform.identity()) {
    transformScene(scene, transform.matrix());
    std::printf(
        "transform        scale (%g, %g, %g), rotate %g degrees about (%g, %g, %g), "
        "translate (%g, %g, %g)\n",
        double(transform.scale.x), double(transform.scale.y), double(transform.scale.z),
        double(transform.degrees), double(transform.axis.x), double(transform.axis.y),
        double(transform.axis.z), double(transform.translate.x), double(transform.translate.y),
        double(transform.translate.z));
  }
  const Grid grid = makeGrid(scene, depth);
  const TriangleSoup soup = flatten(scene);
  const double loadMs = msSince(t0);
  std::printf("grid             %d^3 voxels of %.5g, origin (%.4g, %.4g, %.4g)\n",
              grid.resolution(), double(grid.voxelSize()), double(grid.origin.x),
              double(grid.origin.y), double(grid.origin.z));
  std::printf("scene            %zu triangles, %.1f ms to load\n", soup.size(), loadMs);
  bool boundsOk = true;

  std::optional<gl::HeadlessContext> context;
  if (gpu) {
    gl::ContextOptions options;
    options.debug = args.debug;
    context.emplace(options);
  }
  if (dense) {
    Profiler profiler(context->info().timerQueries);
    const gl::ShaderLibrary shaders;
    const GpuGeometry geometry(scene, soup);
    exportDense(args, scene, geometry, grid, shaders, profiler);
  }
  if (gpu && (!dense || !args.octreeOutput.empty())) {
    const auto t1 = std::chrono::steady_clock::now();
    Profiler profiler(context->info().timerQueries);
    const gl::ShaderLibrary shaders;
    const GpuGeometry geometry(scene, soup);
    const std::string& octreeOut = dense ? args.octreeOutput : args.output;
    OctreePipeline pipeline(shaders);
    SparseVoxels voxels = pipeline.build(geometry, grid, VoxelMode::Conservative, profiler);
    // The exported albedo, normal and emission: bricks no frame needs, made for the export.
    if (args.attributes) pipeline.attributes(voxels.octree, profiler);
    // Radiance: the scene's lights injected from their views (shadow maps of 256^2) and the
    // emission, filtered like the renderer's.
    RadiancePool radiance;
    const bool withRadiance = args.attributes && args.radiance;
    if (withRadiance) {
      RenderSettings settings;
      settings.width = 16;
      settings.height = 16;
      settings.shadows.resolution = 256;
      Renderer renderer(shaders, settings);
      renderer.renderShadows(geometry, scene.lights, scene.worldBounds(), profiler);
      RadianceBuilder::prepare(voxels.octree, radiance);
      LightInjection(shaders).run(voxels.octree, radiance, renderer.lightViews(), settings.shadows,
                                  profiler);
      RadianceBuilder(shaders).run(voxels.octree, radiance, profiler);
    }
    glFinish();
    const double buildMs = msSince(t1);
    const auto t2 = std::chrono::steady_clock::now();
    const OctreeLevels levels =
        gpuOctreeLevels(voxels.octree, args.attributes, withRadiance ? &radiance : nullptr);
    const double downloadMs = msSince(t2);
    const auto t3 = std::chrono::steady_clock::now();
    writeVdb(octreeOut, levels, grid, args.level, args.provenance);
    const double writeMs = msSince(t3);
    std::printf("gpu octree       %u fragments (conservative), %zu voxels in %u leaves, %u bricks (%s)\n",
                voxels.fragmentCount, levels.levels.back().occupied.size(),
                voxels.octree.occupied().back(), voxels.octree.bricks().used,
                context->info().renderer.c_str());
    std::printf("time             %.1f ms to build%s, %.1f ms to download%s, %.1f ms to write\n",
                buildMs, withRadiance ? " and inject the light" : "", downloadMs,
                withRadiance ? " nodes, bricks and radiance"
                             : (args.attributes ? " nodes and bricks" : " nodes"),
                writeMs);
    if (args.checkBounds) {
      const auto t4 = std::chrono::steady_clock::now();
      const BoundCheck check = checkLeafBounds(soup.positions, grid, levels.levels.back().occupied);
      boundsOk = reportBounds("gpu", check, msSince(t4)) && boundsOk;
    }
    reportWritten(octreeOut, "gpu", args.level);
  }

  if (!gpu || !args.referenceOutput.empty()) {
    const std::string& out = gpu ? args.referenceOutput : args.output;
    const auto t1 = std::chrono::steady_clock::now();
    std::size_t fragments = 0;
    const ReferenceOctree octree = referenceOctree(scene, soup, grid, &fragments);
    const double octreeMs = msSince(t1);
    const auto t2 = std::chrono::steady_clock::now();
    std::optional<ReferenceBricks> bricks;
    if (args.attributes) bricks.emplace(octree);
    const double bricksMs = msSince(t2);
    const auto t3 = std::chrono::steady_clock::now();
    writeVdb(out, octree, bricks ? &*bricks : nullptr, grid, args.level, args.provenance);
    const double writeMs = msSince(t3);
    std::printf("reference octree %zu fragments (CPU reference, conservative), %zu voxels in %zu leaves\n",
                fragments, octree.voxels().size(), octree.occupiedCount(octree.depth()));
    std::printf(
        "time             %.1f ms to voxelize and build the octree, %.1f ms for the "
        "bricks, %.1f ms to write\n",
        octreeMs, bricksMs, writeMs);
    if (args.checkBounds) {
      const auto t4 = std::chrono::steady_clock::now();
      const BoundCheck check = checkLeafBounds(soup.positions, grid, octree);
      boundsOk = reportBounds("reference", check, msSince(t4)) && boundsOk;
    }
    reportWritten(out, "reference", args.level);
  }
  return boundsOk ? 0 : 2;
}

int runCompareVdb(const CompareVdbArgs& args) {
  const VdbFile a = readVdb(args.a);
  const VdbFile b = readVdb(args.b);
  const std::vector<VdbComparison> rows = compareVdb(a, b);
  std::printf("A: %s\nB: %s\n", args.a.c_str(), args.b.c_str());
  bool exceeded = false;
  nlohmann::json json = {{"a", args.a}, {"b", args.b}, {"levels", nlohmann::json::array()}};
  // Two tables: the values as exported, then premultiplied by opacity (as stored).
  for (int table = 0; table < 2; ++table) {
    std::printf(table == 0 ? "values as exported (rgb / a):\n"
                           : "premultiplied by each file's opacity (as the brick pool stores "
                             "them):\n");
    std::printf("%5s %10s %10s %10s %9s", "level", "both", "only A", "only B", "IoU");
    for (const char* ch : kVdbChannels) std::printf("  %11s mean/max ", ch);
    const bool radiance =
        std::any_of(rows.begin(), rows.end(), [](const VdbComparison& c) { return c.radiance; });
    if (radiance) std::printf("  %11s mean/max (mean of B)", "radiance");
    std::printf("\n");
    for (const VdbComparison& c : rows) {
      std::printf("%5d %10zu %10zu %10zu %9.6f", c.level, c.both, c.onlyA, c.onlyB, c.iou);
      const std::array<ChannelError, 4>& errors = table == 0 ? c.channels : c.stored;
      const double limit = table == 0 ? args.maxError : args.maxStoredError;
      for (const ChannelError& e : errors) {
        if (c.attributes) {
          std::printf("  %9.3g / %-9.3g", e.mean, e.max);
        } else {
          std::printf("  %21s", "-");
        }
        if (limit >= 0.0 && c.attributes && e.max > limit) exceeded = true;
      }
      if (args.maxIouLoss >= 0.0 && 1.0 - c.iou > args.maxIouLoss) exceeded = true;
      if (c.radiance) {
        const ChannelError& e = table == 0 ? c.radianceError : c.radianceStored;
        std::printf("  %9.3g / %-9.3g (%.3g)", e.mean, e.max, c.radianceMeanB);
      }
      std::printf("\n");
    }
  }
  for (const VdbComparison& c : rows) {
    nlohmann::json row = {{"level", c.level},  {"both", c.both}, {"only_a", c.onlyA},
                          {"only_b", c.onlyB}, {"iou", c.iou},   {"attributes", c.attributes}};
    if (c.attributes) {
      for (std::size_t i = 0; i < c.channels.size(); ++i) {
        row[kVdbChannels[i]] = {{"mean", c.channels[i].mean},
                                {"max", c.channels[i].max},
                                {"stored_mean", c.stored[i].mean},
                                {"stored_max", c.stored[i].max}};
      }
    }
    if (c.radiance) {
      row["radiance"] = {{"mean", c.radianceError.mean},
                         {"max", c.radianceError.max},
                         {"stored_mean", c.radianceStored.mean},
                         {"stored_max", c.radianceStored.max},
                         {"mean_of_b", c.radianceMeanB}};
    }
    json["levels"].push_back(row);
  }
  json["tolerance_exceeded"] = exceeded;
  if (!args.json.empty()) {
    writeFileAtomic(args.json, json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    std::printf("wrote %s\n", args.json.c_str());
  }
  if (exceeded) {
    std::string limits;
    const auto add = [&](const char* what, double v) {
      if (v < 0.0) return;
      limits += (limits.empty() ? "" : " or ") + std::string(what) + " > " + std::to_string(v);
    };
    add("IoU loss", args.maxIouLoss);
    add("error", args.maxError);
    add("stored error", args.maxStoredError);
    std::fprintf(stderr, "svo: compare-vdb: a tolerance was exceeded (%s)\n", limits.c_str());
    return 3;
  }
  return 0;
}

}  // namespace svo::app
