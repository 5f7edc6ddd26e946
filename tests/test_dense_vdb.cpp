// OpenVDB: the dense store per mip level against the GPU octree of the same fragments, level by
// level through the files (export-vdb --store dense, compare-vdb), on the Cornell box.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ConeTestUtil.h"
#include "OctreeTestUtil.h"
#include "GlTestContext.h"
#include "TempDir.h"
#include "gi/DenseRadiance.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "vdb/DenseVdbExport.h"
#include "vdb/GpuOctreeExport.h"
#include "vdb/VdbExport.h"

using namespace svo;

TEST_CASE("the dense store's mip levels against the octree's levels, through OpenVDB",
          "[gl][vdb][dense]") {
  Scene scene = loadDefaultScene();
  const int depth = 5;
  scene.voxels.depth = depth;
  test::Traced octree = test::build(scene, StoreKind::Octree);
  test::makeBrickAttributes(octree.voxels.octree);
  const test::Traced dense = test::build(scene, StoreKind::Dense);
  const Grid grid = makeGrid(scene, depth);
  test::TempDir dir("svo-dense-vdb");
  const auto o = dir.path / "octree.vdb", d = dir.path / "dense.vdb";
  writeVdb(o, gpuOctreeLevels(octree.voxels.octree, true, &octree.radiance), grid, 0, "test");
  writeVdb(d, denseLevels(dense.dense, true, true), grid, 0, "test");
  const VdbFile a = readVdb(o), b = readVdb(d);
  CHECK(b.metadata.at("svo_source") == "dense");
  const std::vector<VdbComparison> rows = compareVdb(a, b);
  REQUIRE(rows.size() == std::size_t(depth));
  for (const VdbComparison& c : rows) {
    // The signed mean opacity difference, octree - dense, for the docs.
    double signedOpacity = 0.0, octreeOpacity = 0.0;
    float largestEmission = 0.0f;  // the dense store's, any channel
    const VdbLevel& la = a.levels[std::size_t(c.level - 1)];
    const VdbLevel& lb = b.levels[std::size_t(c.level - 1)];
    for (const auto& [key, va] : la.voxels) {
      const auto it = lb.voxels.find(key);
      if (it == lb.voxels.end()) continue;
      signedOpacity += double(va.opacity - it->second.opacity);
      const glm::vec3 e = it->second.emission;
      largestEmission = std::max(largestEmission, std::max(e.x, std::max(e.y, e.z)));
      octreeOpacity += double(va.opacity);
    }
    std::printf("[dense vdb] level %d: mean opacity octree %.4f, octree - dense %+.4f\n", c.level,
                octreeOpacity / double(std::max<std::size_t>(1, c.both)),
                signedOpacity / double(std::max<std::size_t>(1, c.both)));
    std::printf(
        "[dense vdb] level %d: %zu cells, IoU %.6f; stored albedo %.4f/%.4f, opacity "
        "%.4f/%.4f, normal %.4f/%.4f, emission %.4f/%.4f, radiance %.4f/%.4f (mean %.3f)\n",
        c.level, c.both, c.iou, c.stored[0].mean, c.stored[0].max, c.stored[1].mean,
        c.stored[1].max, c.stored[2].mean, c.stored[2].max, c.stored[3].mean, c.stored[3].max,
        c.radianceStored.mean, c.radianceStored.max, c.radianceMeanB);
    INFO("level " << c.level);
    // The same fragments: the same occupied cells at every level (exact).
    CHECK(c.iou == 1.0);
    CHECK(c.attributes);
    CHECK(c.radiance);
    if (c.level == depth) {
      // The leaves: the same integer sums and rounding (exact).
      for (const ChannelError& e : c.stored) CHECK(e.max == 0.0);
      // Radiance: R11G11B10 (6 and 5 mantissa bits) against RGBA16F, and the order of the
      // injection's float additions: within 4% of the level's mean radiance on average.
      CHECK(c.radianceStored.mean < 0.04 * c.radianceMeanB);
    } else if (c.level == depth - 1) {
      // One level up the octree's Gaussian centre sample is the box mean of its children
      // (docs/dense.md): within an RGBA8 unit (plus one for the octree's rounding of its
      // children's lattice samples); emission (RGBA16F) within 3 half-float steps of the
      // level's largest value: the octree's value is rounded to RGBA16F at its children's
      // lattice samples and again at its own, the dense box mean once (measured 2.1 steps at
      // the lamp's 17, step 1/64).
      CHECK(c.stored[0].max <= 2.0 / 255.0);
      CHECK(c.stored[1].max <= 2.0 / 255.0);
      CHECK(c.stored[2].max <= 2.0 / 255.0);
      const double step =
          std::ldexp(1.0, int(std::floor(std::log2(std::max(largestEmission, 1e-3f)))) - 10);
      INFO("largest emission " << largestEmission << ", half-float step " << step);
      CHECK(c.stored[3].max <= 3.0 * step);
    }
    // Coarser levels differ by the filters (the octree's lattice Gaussian with its edge
    // normalisation and border transfer, the dense box): printed above, in docs/dense.md.
  }
}
