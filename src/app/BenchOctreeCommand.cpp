// `svo bench-octree`: build time of the octree per stage and per level. Numbers to read,
// not a timed test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/SharedScenes.h"
#include "app/SceneSetup.h"
#include "dense/DenseDynamic.h"
#include "gi/DenseRadiance.h"
#include "gl/Context.h"
#include "octree/DynamicOctree.h"
#include "octree/OctreePipeline.h"
#include "report/OutputFiles.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"

namespace svo::app {
namespace {

// `base` with the meshes of `object` added as static geometry, scaled to a third of the
// base's size and standing on its floor near the front.
Scene withObject(Scene base, const Scene& object) {
  const Bounds box = base.worldBounds();
  const Bounds ob = object.worldBounds();
  const glm::vec3 boxSize = box.max - box.min, obSize = ob.max - ob.min;
  const float scale = 0.33f * glm::min(boxSize.x, glm::min(boxSize.y, boxSize.z)) /
                      glm::max(obSize.x, glm::max(obSize.y, obSize.z));
  const glm::vec3 centre = 0.5f * (ob.min + ob.max);
  const glm::vec3 place(box.min.x + 0.5f * boxSize.x, box.min.y + 0.01f * boxSize.y,
                        box.min.z + 0.75f * boxSize.z);
  const glm::mat4 fit = glm::translate(glm::mat4(1.0f), place) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(scale)) *
                        glm::translate(glm::mat4(1.0f), -glm::vec3(centre.x, ob.min.y, centre.z));
  const auto materialOffset = std::uint32_t(base.materials.size());
  const int textureOffset = int(base.textures.size());
  for (Material m : object.materials) {
    if (m.texture >= 0) m.texture += textureOffset;
    base.materials.push_back(m);
  }
  base.textures.insert(base.textures.end(), object.textures.begin(), object.textures.end());
  for (Mesh m : object.meshes) {
    for (std::uint32_t& index : m.materials) index += materialOffset;
    m.transform = fit * m.transform;
    m.dynamic = false;
    base.meshes.push_back(std::move(m));
  }
  return base;
}

}  // namespace

int runBenchOctree(const BenchOctreeArgs& args) {
  std::vector<std::string> scenes = args.scenes.empty() ? defaultScenes("bench-octree") : args.scenes;
  gl::HeadlessContext context;
  gl::ShaderLibrary shaders;
  OctreePipeline pipeline(shaders);
  nlohmann::json results = nlohmann::json::array();
  Batch batch("bench-octree");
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
    // warm-up: the first dispatch of each shader compiles it in some drivers
    batch.attempt(name + " warm-up", [&] {
      Profiler warm(context.info().timerQueries);
      (void)pipeline.build(geometry, makeGrid(scene, args.depths.front()), VoxelMode::Conservative,
                           warm);
    });
    for (int depth : args.depths) {
      batch.attempt(name + " at depth " + std::to_string(depth), [&] {
        Profiler profiler(context.info().timerQueries);
        SparseVoxels v =
            pipeline.build(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
        double total = 0.0;
        nlohmann::json passes = nlohmann::json::object();
        for (const PassTiming& p : profiler.passes()) {
          passes[p.name] = p.milliseconds;
          // Per-level scopes nest inside octree.build; count the outer scope only.
          if (p.name.rfind("octree.level", 0) != 0) total += p.milliseconds;
        }
        std::printf("== %s at %d^3: %u fragments, %u tiles, %u bricks; total %.1f ms\n%s",
                    name.c_str(), 1 << depth, v.fragmentCount, v.octree.tilesUsed(),
                    v.octree.bricks().used, total, profiler.table().c_str());
        // The albedo, normal and emission bricks that no frame reads, made as the VDB export and
        // the demo's voxel views make them: the same two passes with all four kinds, so this
        // is also what the build's border transfer and mipmap cost while they made them.
        Profiler attributes(context.info().timerQueries);
        pipeline.attributes(v.octree, attributes);
        double attributeMs = 0.0;
        for (const PassTiming& p : attributes.passes()) attributeMs += p.milliseconds;
        std::printf("   attribute bricks on demand (not in the build): %.1f ms\n", attributeMs);
        std::fflush(stdout);
        results.push_back({{"scene", name},
                           {"depth", depth},
                           {"fragments", v.fragmentCount},
                           {"tiles", v.octree.tilesUsed()},
                           {"bricks", v.octree.bricks().used},
                           {"total_ms", total},
                           {"passes_ms", passes},
                           {"attributes_on_demand_ms", attributeMs}});
      });
    }
  }
  // Dynamic update against a full rebuild, in the same run: the Cornell box with its short
  // block dynamic, moving a little every frame, once with the box alone as the static part
  // and once with the bunny added to it (a static part several times larger, the same
  // dynamic block). The update voxelizes the block and brings the node pool, neighbours,
  // bricks and filtered values up to date; the rebuild voxelizes everything and builds it all.
  nlohmann::json dynamicResults = nlohmann::json::array();
  if (args.dynamicFrames > 0) {
    std::vector<std::pair<std::string, Scene>> variants;
    variants.emplace_back("cornell-box", loadSceneOrDefault(""));
    const std::filesystem::path bunnyPath = sharedBunny();
    if (!bunnyPath.empty()) {
      variants.emplace_back("cornell-box + static bunny",
                            withObject(loadSceneOrDefault(""), loadScene(bunnyPath)));
    }
    VoxelizePass voxelize(shaders);
    OctreeBuilder builder(shaders);
    DenseBuilder denseBuilder(shaders);
    DenseRadiance denseRadiance(shaders);
    std::printf(
        "\ndynamic update vs full rebuild (node pool and values), a moving block, %d frames;\n"
        "the dense store of the seed thesis in the same run (re-voxelize the block, refill, "
        "rebuild the radiance mips):\n",
        args.dynamicFrames);
    std::printf("%-27s %5s %9s %9s %10s %10s %11s %11s %7s | %10s %10s %10s %8s\n", "static part",
                "depth", "dyn frags", "all frags", "recomputed", "of nodes", "update ms",
                "rebuild ms", "ratio", "dense upd", "dense mips", "dense reb", "oct/dns");
    for (auto& [variantName, scene] : variants) {
      Mesh* block = nullptr;
      for (Mesh& m : scene.meshes) {
        if (m.name == "short_block") block = &m;
      }
      if (block == nullptr)
        throw std::runtime_error("bench-octree: the default scene has no short_block");
      block->dynamic = true;
      const glm::mat4 rest = block->transform;
      for (int depth : args.depths) {
        batch.attempt("dynamic update, " + variantName + " at depth " + std::to_string(depth), [&] {
          const Grid grid = makeGrid(scene, depth);
          Profiler p(context.info().timerQueries);
          const TriangleSoup staticSoup = flatten(scene, MeshFilter::Static);
          const GpuGeometry staticGeometry(scene, staticSoup);
          const FragmentList staticList =
              voxelize.run(staticGeometry, grid, VoxelMode::Conservative, p);
          Octree octree = builder.build(staticList, p);
          pipeline.buildValues(octree, {&staticList}, p, VoxelSlots::PerBrick);
          DynamicOctree dynamic(shaders, builder);
          dynamic.setStatic(octree);
          // The dense store's static part, from the same static fragments.
          DenseBuildOptions denseOptions;
          denseOptions.dynamic = true;
          denseOptions.extraSlots = 4096;
          DenseStore dense = denseBuilder.build(grid, {&staticList}, p, denseOptions);
          DenseDynamic denseDynamic(denseBuilder);
          denseDynamic.setStatic(dense);
          dense.injection.clearToZero();
          std::vector<double> update, rebuild, denseUpdate, denseMips, denseRebuild;
          std::uint32_t dynFragments = 0, allFragments = 0;
          std::uint64_t recomputed = 0, nodes = 0;
          for (int f = 0; f <= args.dynamicFrames; ++f) {  // frame 0 warms up
            block->transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.002f * float(f), 0.0f,
                                                                         0.001f * float(f))) *
                               rest;
            glFinish();
            auto t0 = std::chrono::steady_clock::now();
            const TriangleSoup dynSoup = flatten(scene, MeshFilter::Dynamic);
            const GpuGeometry dynGeometry(scene, dynSoup);
            const FragmentList dynList =
                voxelize.run(dynGeometry, grid, VoxelMode::Conservative, p);
            glFinish();
            const double blockVoxelizeMs =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count();
            const DynamicUpdateStats stats = dynamic.update(octree, dynList, p);
            glFinish();
            auto t1 = std::chrono::steady_clock::now();
            const TriangleSoup allSoup = flatten(scene);
            const GpuGeometry allGeometry(scene, allSoup);
            const FragmentList allList =
                voxelize.run(allGeometry, grid, VoxelMode::Conservative, p);
            glFinish();
            const double allVoxelizeMs =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1)
                    .count();
            Octree full = builder.build(allList, p);
            pipeline.buildValues(full, {&allList}, p, VoxelSlots::Occupied);
            glFinish();
            auto t2 = std::chrono::steady_clock::now();
            // Dense: the block re-voxelized into the grid (the same list), the store refilled
            // (take out the old block, restore the static sums, add the new, resolve, occupancy),
            // then the radiance's level 0 and full mip chains rebuilt.
            denseDynamic.update(dense, dynList, p);
            glFinish();
            auto t3 = std::chrono::steady_clock::now();
            denseRadiance.run(dense, p);
            glFinish();
            auto t4 = std::chrono::steady_clock::now();
            {
              DenseStore fresh = denseBuilder.build(grid, {&allList}, p);
              fresh.injection.clearToZero();
              denseRadiance.run(fresh, p);
              glFinish();
            }
            auto t5 = std::chrono::steady_clock::now();
            const auto ms = [](auto a, auto b) {
              return std::chrono::duration<double, std::milli>(b - a).count();
            };
            dynFragments = dynList.count;
            allFragments = allList.count;
            recomputed = 0;
            nodes = 0;
            for (std::size_t l = 1; l < stats.valueStats.bordered.size(); ++l) {
              recomputed += stats.valueStats.bordered[l];
              nodes += stats.valueStats.levelNodes[l];
            }
            if (f > 0) {
              update.push_back(ms(t0, t1));
              rebuild.push_back(ms(t1, t2));
              // The block's voxelization (inside the octree's update time) is counted once
              // more for the dense update: the same list serves both.
              denseUpdate.push_back(ms(t2, t3) + blockVoxelizeMs);
              denseMips.push_back(ms(t3, t4));
              denseRebuild.push_back(ms(t4, t5) + allVoxelizeMs);
            }
          }
          const double u = median(update), r = median(rebuild);
          const double du = median(denseUpdate), dm = median(denseMips), dr = median(denseRebuild);
          std::printf(
              "%-27s %5d %9u %9u %10llu %10llu %11.2f %11.2f %7.2f | %10.2f %10.2f %10.2f %7.2fx\n",
              variantName.c_str(), depth, dynFragments, allFragments,
              static_cast<unsigned long long>(recomputed), static_cast<unsigned long long>(nodes),
              u, r, r / u, du, dm, dr, u / (du + dm));
          std::fflush(stdout);
          dynamicResults.push_back({{"static_part", variantName},
                                    {"depth", depth},
                                    {"dynamic_fragments", dynFragments},
                                    {"all_fragments", allFragments},
                                    {"nodes_recomputed", recomputed},
                                    {"nodes", nodes},
                                    {"update_ms", u},
                                    {"rebuild_ms", r},
                                    {"dense_update_ms", du},
                                    {"dense_mips_ms", dm},
                                    {"dense_rebuild_ms", dr}});
        });
        block->transform = rest;
      }
    }
    std::printf(
        "(medians; wall time after glFinish; update = voxelize the block + node pool, "
        "neighbours, bricks and values of what it touches; rebuild = voxelize everything + "
        "the whole build; recomputed = nodes whose final brick values the update rewrote;\n"
        " dense upd = voxelize the block + DenseDynamic::update; dense mips = radiance level 0 +\n"
        " the six mip chains (the seed rebuilds them after each update; the octree's radiance\n"
        " filter runs every frame too and is not in its update column); dense reb = voxelize\n"
        " everything + a fresh dense store + its mips; oct/dns = update / (dense upd + mips))\n");
  }

  std::printf("renderer: %s; %s; octree.levelN is inside octree.build\n",
              context.info().renderer.c_str(),
              context.info().timerQueries ? "GL timer queries" : "CPU time after glFinish");
  if (!args.json.empty()) {
    writeFileAtomic(args.json, nlohmann::json{{"renderer", context.info().renderer},
                                              {"results", results},
                                              {"dynamic", dynamicResults},
                                              {"failures", batch.failuresJson()}}
                                       .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                                   "\n");
  }
  return batch.finish();
}

}  // namespace svo::app
