// OpenVDB export of the GPU octree: the file read back against the export of the CPU
// reference, level by level; the OpenVDB bound check on the GPU leaves; bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "GlTestContext.h"
#include "TempDir.h"
#include "OctreeTestUtil.h"
#include "TestMeshes.h"
#include "VdbTestUtil.h"
#include "gi/LightInjection.h"
#include "gi/RadiancePool.h"
#include "octree/OctreePipeline.h"
#include "render/Renderer.h"
#include "shared/voxel_fragment.h"
#include "octree/ReferenceBricks.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "vdb/BoundCheck.h"
#include "vdb/GpuOctreeExport.h"
#include "vdb/ReferenceFragments.h"
#include "vdb/VdbExport.h"

using namespace svo;

namespace {

namespace fs = std::filesystem;

// The renderer's build with the attribute bricks an export needs.
SparseVoxels buildPipeline(const Scene& scene, const TriangleSoup& soup, const Grid& grid) {
  return test::buildPipeline(scene, soup, grid, true);
}

// The GPU leaves of `scene` at `depth` against OpenVDB's distances: both bounds hold.
void checkGpuBounds(const Scene& scene, int depth, const char* name) {
  const Grid grid = makeGrid(scene, depth);
  const TriangleSoup soup = flatten(scene);
  const SparseVoxels b = buildPipeline(scene, soup, grid);
  const std::vector<std::uint32_t> leaves = gpuVoxelPositions(b.octree);  // the voxels
  const BoundCheck check = checkLeafBounds(soup.positions, grid, leaves);
  std::printf(
      "[bounds gpu %s %d^3] d <= 0.5: %zu voxels, %zu not leaves; %zu leaves, %zu with "
      "d > sqrt(3)/2, max d %.4f\n",
      name, 1 << depth, check.inner, check.missingInner, check.leaves, check.farLeaves,
      check.maxLeafDistance);
  INFO(name << " at " << (1 << depth) << "^3: inner " << check.inner << " missing "
            << check.missingInner << " leaves " << check.leaves << " far " << check.farLeaves
            << " max d " << check.maxLeafDistance);
  CHECK(check.leaves == leaves.size());
  // The octree's voxel count includes the voxels the surface only touches at an edge or a
  // corner (coverage 0: present, empty), which the export leaves out.
  CHECK(check.leaves <= b.octree.voxelCount());
  CHECK(check.inner > 0);
  CHECK(check.missingInner == 0);
  CHECK(check.farLeaves == 0);
  // The same check fails once leaves are missing: every fourth GPU leaf dropped.
  std::vector<std::uint32_t> holed;
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    if (i % 4 != 0) holed.push_back(leaves[i]);
  }
  CHECK(checkLeafBounds(soup.positions, grid, holed).missingInner > 0);
}

// Tolerances per channel (albedo, opacity, normal, emission). Both sides round to the pool's
// formats after every step, and a sum landing on a rounding tie may round one unit apart
// (see test_mipmap_gpu.cpp); the GPU and the reference have the same fragments with the same
// values (tests/test_voxelize_agree.cpp). Premultiplied by opacity, as the pool stores them:
// one RGBA8 unit, 1/255, for albedo, opacity and normal. Emission is R11F_G11F_B10F, which
// both sides round with the same rule (svoQuantizeR11G11B10F) and which holds the light's 17
// only to steps of 0.25 (red, green) and 0.5 (blue): 1/64 (what it was with RGBA16F, one step
// of 17 there) asks that they agree exactly, which they do while their inputs are equal, as
// this scene's uniform lamp makes them.
constexpr double kStoredTolerance[4] = {1.0 / 255.0 + 1e-6, 1.0 / 255.0 + 1e-6,
                                        1.0 / 255.0 + 1e-6, 1.0 / 64.0};

// The cells an export of `octree` holds at `level`: every node above the voxels; at the voxels
// those with opacity after RGBA8 rounding (a voxel the surface only touches has none).
std::vector<std::uint32_t> exportedCells(const ReferenceOctree& octree, int level) {
  if (level < octree.voxelDepth()) return octree.occupied(level);
  std::vector<std::uint32_t> cells;
  for (const ReferenceOctree::VoxelValue& v : octree.voxels()) {
    if (std::round(v.opacity * 255.0f) > 0.0f) cells.push_back(v.position);
  }
  return cells;
}
std::size_t exportedCount(const ReferenceOctree& octree, int level) {
  return exportedCells(octree, level).size();
}

// Exports the GPU octree of `scene` and its CPU reference, reads both files back and checks
// every level: the same voxels, and each premultiplied channel within kStoredTolerance.
std::vector<VdbComparison> compareExports(const Scene& scene, int depth, const char* name) {
  const test::TempDir tmp("svo-vdb-gpu-test");
  const Grid grid = makeGrid(scene, depth);
  const TriangleSoup soup = flatten(scene);
  const SparseVoxels voxels = buildPipeline(scene, soup, grid);
  writeVdb(tmp.path / "gpu.vdb", gpuOctreeLevels(voxels.octree, true), grid, 0, "svo test gpu");
  const ReferenceOctree octree = referenceOctree(scene, soup, grid);
  const ReferenceBricks bricks(octree);
  writeVdb(tmp.path / "reference.vdb", octree, &bricks, grid, 0, "svo test reference");

  const VdbFile gpu = readVdb(tmp.path / "gpu.vdb");
  const VdbFile ref = readVdb(tmp.path / "reference.vdb");
  CHECK(gpu.metadata.at("svo_source") == "gpu");
  CHECK(ref.metadata.at("svo_source") == "reference");
  const std::vector<VdbComparison> rows = compareVdb(gpu, ref);
  REQUIRE(rows.size() == std::size_t(depth));
  for (const VdbComparison& c : rows) {
    std::printf(
        "[vdb gpu vs reference %s %d^3] level %d: %zu voxels, IoU %.6f; max "
        "error albedo %.5f opacity %.5f normal %.5f emission %.5f; premultiplied %.5f "
        "%.5f %.5f %.5f\n",
        name, 1 << depth, c.level, c.both, c.iou, c.channels[0].max, c.channels[1].max,
        c.channels[2].max, c.channels[3].max, c.stored[0].max, c.stored[1].max, c.stored[2].max,
        c.stored[3].max);
    INFO(name << " at " << (1 << depth) << "^3, level " << c.level);
    CHECK(c.iou == 1.0);
    CHECK(c.onlyA == 0);
    CHECK(c.onlyB == 0);
    CHECK(c.both == exportedCount(octree, c.level));
    REQUIRE(c.attributes);
    for (std::size_t i = 0; i < 4; ++i) {
      INFO(kVdbChannels[i]);
      CHECK(c.stored[i].max <= kStoredTolerance[i]);
    }
  }
  return rows;
}

}  // namespace

TEST_CASE("GPU octree export equals the reference export on every level: Cornell box 64^3",
          "[gl][vdb]") {
  // Measured (llvmpipe, 64^3), premultiplied: albedo 0, opacity 0, normal 1/255 (level 3),
  // emission 0 (0.0078 while emission was RGBA16F, up to commit 915cd5d).
  const std::vector<VdbComparison> rows = compareExports(loadDefaultScene(), 6, "cornell-box");
  // As exported (rgb / a), a unit of rgb becomes 1/(255 a): 4/255 for albedo allows it down to
  // a = 1/4; the normal's * 2 - 1 doubles that, 8/255; opacity and emission as above. These hold
  // for this scene only (a smaller a magnifies the unit further). Measured: albedo 0, opacity 0,
  // normal 0.0244 (level 3, one unit of a small a), emission 0.
  const double tolerance[4] = {4.0 / 255.0, 1.0 / 255.0 + 1e-6, 8.0 / 255.0, 1.0 / 64.0};
  for (const VdbComparison& c : rows) {
    INFO("level " << c.level);
    for (std::size_t i = 0; i < 4; ++i) {
      INFO(kVdbChannels[i]);
      CHECK(c.channels[i].max <= tolerance[i]);
    }
  }
}

TEST_CASE("GPU octree export equals the reference export on voxel-face-aligned geometry",
          "[gl][vdb]") {
  // A box whose faces, and a centred icosphere whose symmetry planes, lie on voxel faces at
  // every depth: the grid bounds are the unit cube. Voxels on the box's edges and corners
  // hold fragments of two or three faces, so a lost (triangle, voxel) pair moves their mean
  // normal by far more than a unit.
  std::vector<glm::vec3> tris = test::box(glm::vec3(0.25f), glm::vec3(0.75f));
  const std::vector<glm::vec3> sphere = test::icosphere(2, glm::vec3(0.5f), 0.2f);
  tris.insert(tris.end(), sphere.begin(), sphere.end());
  Material emitter;
  emitter.emission = glm::vec3(2.0f, 1.0f, 0.5f);
  Scene scene = test::sceneFromTriangles(tris, emitter);
  Bounds unit;
  unit.extend(glm::vec3(0.0f));
  unit.extend(glm::vec3(1.0f));
  scene.voxels.bounds = unit;
  compareExports(scene, 5, "box and sphere on voxel faces");
}

TEST_CASE("GPU octree export: occupancy only, one level, bad input", "[gl][vdb]") {
  constexpr int kDepth = 5;
  const test::TempDir tmp("svo-vdb-gpu-test");
  const Scene scene = loadDefaultScene();
  const Grid grid = makeGrid(scene, kDepth);
  const TriangleSoup soup = flatten(scene);
  test::Built b = test::buildOnGpu(scene, kDepth);  // node pool only, no bricks yet
  const ReferenceOctree octree(b.fragments, kDepth);

  // Levels 1..L are the nodes; level D the voxels, from the leaf values (which a node pool
  // alone does not have).
  SparseVoxels built = buildPipeline(scene, soup, grid);
  const OctreeLevels levels = gpuOctreeLevels(built.octree, false);
  CHECK_FALSE(levels.attributes);
  REQUIRE(levels.levels.size() == std::size_t(kDepth) + 1);
  for (int l = 1; l <= kDepth; ++l)
    CHECK(levels.levels[std::size_t(l)].occupied == exportedCells(octree, l));
  CHECK_THROWS_WITH(gpuOctreeLevels(b.octree, false), Catch::Contains("no leaf values"));
  writeVdb(tmp.path / "l3.vdb", levels, grid, 3, "svo test");
  const VdbFile l3 = readVdb(tmp.path / "l3.vdb");
  REQUIRE(l3.levels.size() == 1);
  CHECK(l3.levels[0].level == 3);
  CHECK_FALSE(l3.levels[0].hasAttributes);
  CHECK(l3.levels[0].voxels.size() == octree.occupiedCount(3));

  // Bricks asked of an octree that has none.
  CHECK_THROWS_AS(gpuOctreeLevels(b.octree, true), VdbError);
  CHECK_THROWS_WITH(gpuOctreeLevels(b.octree, true), Catch::Contains("no bricks"));
  // A grid of another depth, and a level out of range: errors naming the file, no file.
  CHECK_THROWS_WITH(writeVdb(tmp.path / "d6.vdb", levels, makeGrid(scene, 6), 0, "x"),
                    Catch::Contains("d6.vdb") && Catch::Contains("depth"));
  CHECK_THROWS_WITH(writeVdb(tmp.path / "l9.vdb", levels, grid, 9, "x"),
                    Catch::Contains("l9.vdb") && Catch::Contains("level 9"));
  CHECK_FALSE(fs::exists(tmp.path / "d6.vdb"));
  CHECK_FALSE(fs::exists(tmp.path / "l9.vdb"));

  // A corrupt node pool (a child tile out of range): an error naming the node, no crash.
  std::vector<shared::OctreeNode> nodes = b.octree.downloadNodes();
  for (shared::OctreeNode& n : nodes) {
    if ((n.child & SVO_NODE_SUBDIVIDE) != 0u) {
      n.child = SVO_NODE_SUBDIVIDE | (b.octree.tileCapacity() + 5u);
      break;
    }
  }
  glNamedBufferSubData(b.octree.nodePool().id(), 0, GLsizeiptr(nodes.size() * sizeof(nodes[0])),
                       nodes.data());
  CHECK_THROWS_WITH(gpuOctreeLevels(b.octree, false),
                    Catch::Contains("corrupt") && Catch::Contains("out of range"));

  // Attributes asked of an octree whose attribute bricks were not made (a frame's octree has
  // none): an error saying so, not a read of missing textures.
  SparseVoxels v = buildPipeline(scene, soup, grid);
  REQUIRE(v.octree.bricks().textures.hasAttributes());
  v.octree.edit("the test", [](Octree::Contents& c) { dropAttributeTextures(c.bricks); });
  CHECK_THROWS_WITH(gpuOctreeLevels(v.octree, true), Catch::Contains("were not made"));
  CHECK(gpuOctreeLevels(v.octree, false).levels.size() == std::size_t(kDepth) + 1);
}

TEST_CASE("OpenVDB's mesh-to-volume bounds hold for the GPU leaves", "[gl][vdb]") {
  checkGpuBounds(loadDefaultScene(), 6, "cornell-box (default)");
  checkGpuBounds(test::transformedTorus(), 6, "torus, scaled, rotated, translated");
  if (const auto obj = test::sharedScene("cornell-box/CornellBox-Original.obj")) {
    checkGpuBounds(*obj, 6, "CornellBox-Original.obj");
  }
  if (auto bunny = test::sharedScene("bunny/stanford-bunny.obj")) {
    checkGpuBounds(*bunny, 6, "bunny");
    transformScene(*bunny, test::obliqueTransform().matrix());
    checkGpuBounds(*bunny, 6, "bunny, scaled, rotated, translated");
  }
}

TEST_CASE("export-vdb: the GPU octree's radiance grids re-read as exported, emitters and lit "
          "voxels bright, others dark",
          "[gl][vdb]") {
  test::TempDir dir("svo-vdb-gpu-test");
  const Scene scene = loadDefaultScene();
  const int depth = 5;
  const Grid grid = makeGrid(scene, depth);
  const TriangleSoup soup = flatten(scene);
  SparseVoxels v = buildPipeline(scene, soup, grid);
  // The light injected and filtered as the renderer does.
  RadiancePool radiance;
  {
    Profiler profiler(false);
    RenderSettings settings;
    settings.width = 16;
    settings.height = 16;
    settings.shadows.resolution = 128;
    const GpuGeometry geometry(scene, soup);
    Renderer renderer(test::shaderLibrary(), settings);
    renderer.renderShadows(geometry, scene.lights, scene.worldBounds(), profiler);
    RadianceBuilder::prepare(v.octree, radiance);
    LightInjection(test::shaderLibrary())
        .run(v.octree, radiance, renderer.lightViews(), settings.shadows, profiler);
    RadianceBuilder(test::shaderLibrary()).run(v.octree, radiance, profiler);
  }
  const OctreeLevels levels = gpuOctreeLevels(v.octree, true, &radiance);
  REQUIRE(levels.radiance);
  const fs::path file = dir.path / "radiance.vdb";
  writeVdb(file, levels, grid, 0, "test");
  const VdbFile back = readVdb(file);
  REQUIRE(back.levels.size() == std::size_t(depth));
  std::size_t compared = 0, differ = 0, emitters = 0, dimEmitters = 0, lit = 0;
  for (const VdbLevel& level : back.levels) {
    CHECK(level.hasRadiance);
    const OctreeLevels::Level& exported = levels.levels[std::size_t(level.level)];
    for (std::size_t i = 0; i < exported.occupied.size(); ++i) {
      const glm::uvec3 c = shared::svoUnpackPosition(exported.occupied[i]);
      const VdbVoxel& voxel = back.levels[std::size_t(level.level - 1)].voxels.at(
          vdbKey(int(c.x), int(c.y), int(c.z)));
      const BrickCentre& b = exported.centres[i];
      const glm::vec3 expected = b.albedo.w > 0.0f ? b.radiance / b.albedo.w : glm::vec3(0.0f);
      ++compared;
      differ += glm::length(voxel.radiance - expected) > 1e-5f * (1.0f + glm::length(expected)) ? 1 : 0;
      if (level.level != depth) continue;
      if (voxel.emission.x > 1.0f) {
        ++emitters;
        // An emitter's radiance is at least its emission, less R11G11B10's rounding (blue
        // keeps 5 mantissa bits: up to 3.1% when the driver truncates).
        const bool dim = glm::any(glm::lessThan(voxel.radiance, 0.95f * voxel.emission));
        dimEmitters += dim ? 1 : 0;
      } else if (glm::length(voxel.radiance) > 1e-3f) {
        ++lit;
      }
    }
  }
  std::printf("[vdb] radiance: %zu voxels re-read, %zu differ; %zu emitting leaves (%zu dimmer "
              "than their emission), %zu lit leaves\n",
              compared, differ, emitters, dimEmitters, lit);
  CHECK(compared > 0);
  CHECK(differ == 0);
  CHECK(emitters > 0);
  CHECK(dimEmitters == 0);
  CHECK(lit > 100);
}
