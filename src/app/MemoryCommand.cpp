// `svo memory`: measured pool sizes of the sparse voxel octree against a dense grid at the
// same resolution, as a table, JSON and a PNG chart.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SharedScenes.h"
#include "app/DepthPlan.h"
#include "app/SceneSetup.h"
#include "gl/Context.h"
#include "dense/DenseBuilder.h"
#include "gi/RadiancePool.h"
#include "octree/BrickPool.h"
#include "octree/OctreePipeline.h"
#include "octree/OctreePlan.h"
#include "report/MemoryReport.h"
#include "report/OutputFiles.h"
#include "scene/TriangleSoup.h"

namespace svo::app {

namespace {

// Whether both lists hold the same pools (by name) with the same allocated and used bytes.
bool samePools(const std::vector<PoolFigure>& a, const std::vector<PoolFigure>& b) {
  if (a.size() != b.size()) return false;
  for (const PoolFigure& f : a) {
    const auto it = std::find_if(b.begin(), b.end(), [&](const PoolFigure& g) { return g.name == f.name; });
    if (it == b.end() || it->allocatedBytes != f.allocatedBytes || it->usedBytes != f.usedBytes) {
      return false;
    }
  }
  return true;
}

std::string poolDifferences(const std::vector<PoolFigure>& planned,
                            const std::vector<PoolFigure>& built) {
  std::string out;
  for (const PoolFigure& f : planned) {
    const auto it = std::find_if(built.begin(), built.end(),
                                 [&](const PoolFigure& g) { return g.name == f.name; });
    if (it == built.end()) {
      out += f.name + " planned, not built; ";
    } else if (it->allocatedBytes != f.allocatedBytes || it->usedBytes != f.usedBytes) {
      out += f.name + " planned " + std::to_string(f.allocatedBytes) + "/" +
             std::to_string(f.usedBytes) + " bytes, built " + std::to_string(it->allocatedBytes) +
             "/" + std::to_string(it->usedBytes) + "; ";
    }
  }
  for (const PoolFigure& g : built) {
    if (std::none_of(planned.begin(), planned.end(),
                     [&](const PoolFigure& f) { return f.name == g.name; })) {
      out += g.name + " built, not planned; ";
    }
  }
  return out;
}

}  // namespace

int runMemory(const MemoryArgs& args) {
  std::vector<std::string> scenes = defaultScenes("memory");
  scenes.insert(scenes.end(), args.scenes.begin(), args.scenes.end());
  gl::HeadlessContext context;
  gl::ShaderLibrary shaders;
  OctreePipeline pipeline(shaders);
  VoxelizePass voxelize(shaders);
  DenseBuilder denseBuilder(shaders);
  const std::uint64_t budget = std::uint64_t(args.budgetMiB) << 20;
  OctreeBuildOptions options;
  options.brickPoolLimitBytes = budget;

  std::vector<MemoryRow> rows;
  Batch batch("memory");
  for (const std::string& path : scenes) {
    std::unique_ptr<MeasuredScene> loaded;
    if (!batch.attempt("scene " + (path.empty() ? std::string("(default)") : path),
                       [&] { loaded = std::make_unique<MeasuredScene>(path); })) {
      continue;
    }
    const MeasuredScene& measured = *loaded;
    const Scene& scene = measured.scene;
    const GpuGeometry& geometry = measured.geometry;
    const std::string& name = measured.name;
    for (int depth : args.depths) {
      MemoryRow row;
      row.scene = name;
      row.depth = depth;
      const auto t0 = std::chrono::steady_clock::now();
      std::optional<OctreePlan> plan;
      try {
        // The plan first, on the CPU; then the build, whose pools must equal it.
        const Grid grid = makeGrid(scene, depth);
        plan = planOctree(countScene(toGridSpace(measured.soup.positions, grid), depth),
                          maxBricksPerAxis(), maxStorageBufferBytes());
        row.plannedPeakBytes = plan->peakBytes;
        if (plan->peakBytes > budget) {
          const int deepest =
              deepestDepthThatFits(scene, measured.soup, depth, StoreKind::Octree, budget);
          throw OctreePlanError(overBudget(*plan, budget) +
                                (deepest > 0 ? "; the deepest depth that fits is " +
                                                   std::to_string(deepest)
                                             : "; no depth from " + std::to_string(kMinDepth) +
                                                   " fits"));
        }
        Profiler profiler(context.info().timerQueries);
        const SparseVoxels voxels =
            pipeline.build(geometry, grid, VoxelMode::Conservative, profiler, options);
        RadiancePool radiance;
        RadianceBuilder::prepare(voxels.octree, radiance);
        row.pools = poolFigures(voxels);
        for (PoolFigure& f : radiancePoolFigures(radiance, voxels.octree.bricks())) {
          row.pools.push_back(std::move(f));
        }
        // Levels 0..L of the tree, then the voxels (level D; a leaf holds 2x2x2 of them).
        row.voxels = voxels.octree.voxelCount();
        row.occupied.assign(voxels.octree.occupied().begin(), voxels.octree.occupied().end());
        row.occupied.push_back(row.voxels);
        row.planAgrees = samePools(plan->frame, row.pools);
      } catch (const std::exception& e) {
        row.measured = false;
        row.note = e.what();
        glGetError();  // the failed allocation's error, reported above
      }
      // The dense store at the same resolution, from the same fragments, within the budget;
      // a store that does not fit is a note, a disagreement of measurement and formula a failure.
      batch.attempt(name + " dense store at " + std::to_string(1 << depth) + "^3", [&] {
        Profiler profiler(context.info().timerQueries);
        const FragmentList list =
            voxelize.run(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
        row.denseFormulaBytes = denseStoreBytes(depth, list.count, false);
        DenseBuildOptions dense;
        dense.limitBytes = budget;
        try {
          const DenseStore store = denseBuilder.build(list.grid, {&list}, profiler, dense);
          row.densePools = denseMeasuredFigures(store);
          row.denseFormulaBytes = totalAllocated(
              denseFormulaFigures(depth, store.slotCapacity, store.voxelCount, false, 0));
          row.denseMeasured = true;
        } catch (const DenseAllocationError& e) {
          row.denseNote = e.what();
          glGetError();
          return;
        }
        if (row.denseMeasuredBytes() != row.denseFormulaBytes) {
          throw std::runtime_error("measured " + std::to_string(row.denseMeasuredBytes()) +
                                   " bytes, the formulas " + std::to_string(row.denseFormulaBytes));
        }
      });
      if (row.measured && !row.planAgrees) {
        batch.attempt(name + " plan at " + std::to_string(1 << depth) + "^3", [&] {
          throw std::runtime_error("the pools as built differ from the plan: " +
                                   poolDifferences(plan->frame, row.pools));
        });
      }
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "memory: %s at %d^3: %s (%.1f s)\n", name.c_str(), 1 << depth,
                   row.measured ? "built" : row.note.c_str(), s);
      rows.push_back(std::move(row));
    }
  }
  std::printf("%s", memoryTable(rows, budget).c_str());
  const std::filesystem::path dir = args.outDir;
  nlohmann::json json = nlohmann::json::parse(memoryJson(rows, budget));
  json["failures"] = batch.failuresJson();
  writeFileAtomic(dir / "memory.json", json.dump(2) + "\n");
  writeMemoryChart(dir / "memory.png", rows, budget);
  std::printf("wrote %s and %s\n", (dir / "memory.json").string().c_str(),
              (dir / "memory.png").string().c_str());
  return batch.finish();
}

}  // namespace svo::app
