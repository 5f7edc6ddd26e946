// `svo export-vdb` (the CPU reference octree of a scene as .vdb) and `svo compare-vdb`.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "octree/ReferenceBricks.h"
#include "octree/ReferenceOctree.h"
#include "report/OutputFiles.h"
#include "scene/TriangleSoup.h"
#include "vdb/BoundCheck.h"
#include "vdb/ReferenceFragments.h"
#include "vdb/VdbExport.h"
#include "voxelize/Grid.h"

namespace svo::app {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int runExportVdb(const ExportVdbArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene scene = loadSceneOrDefault(args.scene);
  const int depth = args.depth > 0 ? args.depth : scene.voxels.depth;
  if (args.level < 0 || args.level > depth) {
    std::fprintf(stderr, "svo: error: --level %d not in 0..%d (0: every level)\n", args.level,
                 depth);
    return 1;
  }
  const Grid grid = makeGrid(scene, depth);
  const TriangleSoup soup = flatten(scene);
  const ReferenceResult ref =
      voxelizeReference(toGridSpace(soup.positions, grid), grid.resolution(), {});
  const ReferenceOctree octree(referenceVoxelFragments(scene, soup, ref), depth);
  const ReferenceBricks bricks(octree);
  const double buildMs = msSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  writeVdb(args.output, octree, &bricks, grid, args.level, args.provenance);
  const double writeMs = msSince(t1);
  std::printf("grid             %d^3 voxels of %.5g, origin (%.4g, %.4g, %.4g)\n",
              grid.resolution(), double(grid.voxelSize()), double(grid.origin.x),
              double(grid.origin.y), double(grid.origin.z));
  std::printf("fragments        %zu (CPU reference, conservative), %zu leaves\n",
              ref.fragments.size(), octree.leaves().size());
  std::printf("time             %.1f ms to build, %.1f ms to write\n", buildMs, writeMs);
  if (args.checkBounds) {
    const auto t2 = std::chrono::steady_clock::now();
    const BoundCheck check = checkLeafBounds(soup.positions, grid, octree);
    std::printf(
        "bound check      d <= 0.5: %zu voxels, %zu not leaves; d > sqrt(3)/2: %zu of %zu "
        "leaves; max leaf d %.4f (tolerance %.g voxels, %.1f ms, OpenVDB "
        "meshToUnsignedDistanceField)\n",
        check.inner, check.missingInner, check.farLeaves, check.leaves, check.maxLeafDistance,
        check.tolerance, msSince(t2));
    if (!check.ok()) {
      std::fprintf(stderr, "svo: error: the leaves violate the distance bounds\n");
      return 2;
    }
  }
  std::printf("wrote %s (%.2f MiB, %s)\n", args.output.c_str(),
              double(std::filesystem::file_size(args.output)) / 1048576.0,
              args.level == 0 ? "every level" : ("level " + std::to_string(args.level)).c_str());
  return 0;
}

int runCompareVdb(const CompareVdbArgs& args) {
  const VdbFile a = readVdb(args.a);
  const VdbFile b = readVdb(args.b);
  const std::vector<VdbComparison> rows = compareVdb(a, b);
  std::printf("A: %s\nB: %s\n", args.a.c_str(), args.b.c_str());
  std::printf("%5s %10s %10s %10s %9s", "level", "both", "only A", "only B", "IoU");
  for (const char* ch : kVdbChannels) std::printf("  %11s mean/max ", ch);
  std::printf("\n");
  bool exceeded = false;
  nlohmann::json json = {{"a", args.a}, {"b", args.b}, {"levels", nlohmann::json::array()}};
  for (const VdbComparison& c : rows) {
    std::printf("%5d %10zu %10zu %10zu %9.6f", c.level, c.both, c.onlyA, c.onlyB, c.iou);
    nlohmann::json row = {{"level", c.level},  {"both", c.both}, {"only_a", c.onlyA},
                          {"only_b", c.onlyB}, {"iou", c.iou},   {"attributes", c.attributes}};
    for (std::size_t i = 0; i < c.channels.size(); ++i) {
      if (c.attributes) {
        std::printf("  %9.3g / %-9.3g", c.channels[i].mean, c.channels[i].max);
        row[kVdbChannels[i]] = {{"mean", c.channels[i].mean}, {"max", c.channels[i].max}};
      } else {
        std::printf("  %21s", "-");
      }
      if (args.maxError >= 0.0 && c.attributes && c.channels[i].max > args.maxError) {
        exceeded = true;
      }
    }
    if (args.maxIouLoss >= 0.0 && 1.0 - c.iou > args.maxIouLoss) exceeded = true;
    std::printf("\n");
    json["levels"].push_back(row);
  }
  json["tolerance_exceeded"] = exceeded;
  if (!args.json.empty()) {
    writeFileAtomic(args.json, json.dump(2) + "\n");
    std::printf("wrote %s\n", args.json.c_str());
  }
  if (exceeded) {
    std::fprintf(stderr,
                 "svo: compare-vdb: a tolerance was exceeded (IoU loss > %g or error "
                 "> %g)\n",
                 args.maxIouLoss, args.maxError);
    return 3;
  }
  return 0;
}

}  // namespace svo::app
