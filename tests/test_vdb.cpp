// OpenVDB export of the CPU reference octree: export, read back, compare, bad input; the
// bound check of the reference leaves; the scene transform of svo export-vdb.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <catch2/catch.hpp>

#include "TempDir.h"
#include "VdbTestUtil.h"
#include "octree/ReferenceBricks.h"
#include "octree/ReferenceOctree.h"
#include "report/OutputFiles.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "vdb/BoundCheck.h"
#include "scene/SceneTransform.h"
#include "shared/voxel_fragment.h"
#include "vdb/ReferenceFragments.h"
#include "vdb/VdbExport.h"
#include "voxelize/Grid.h"
#include "voxelize/ReferenceVoxelizer.h"

namespace {

namespace fs = std::filesystem;
using svo::shared::VoxelFragment;

constexpr int kDepth = 5;

// A spherical shell of radius 10 voxels at depth 5, coloured by position.
std::vector<VoxelFragment> shellFragments() {
  std::vector<VoxelFragment> out;
  const int r = 1 << kDepth;
  for (int z = 0; z < r; ++z) {
    for (int y = 0; y < r; ++y) {
      for (int x = 0; x < r; ++x) {
        const glm::vec3 d = glm::vec3(float(x), float(y), float(z)) + 0.5f - float(r) * 0.5f;
        const float len = glm::length(d);
        if (std::fabs(len - 10.0f) > 0.8f) continue;
        const glm::vec4 albedo(float(x) / float(r), float(y) / float(r), 0.5f, 1.0f);
        const glm::vec3 emission = z < 4 ? glm::vec3(2.0f, 1.0f, 0.5f) : glm::vec3(0.0f);
        out.push_back(VoxelFragment{
            svo::shared::svoPackPosition(glm::uvec3(unsigned(x), unsigned(y), unsigned(z))),
            svo::shared::packUnorm4x8(albedo), svo::shared::packSnorm4x8(glm::vec4(d / len, 0.0f)),
            svo::shared::svoPackRgb9e5(emission)});
      }
    }
  }
  return out;
}

svo::Grid testGrid() {
  svo::Grid g;
  g.origin = glm::vec3(-1.0f, -2.0f, 0.5f);
  g.extent = 4.0f;
  g.depth = kDepth;
  return g;
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("VDB export reads back equal to the reference octree and bricks", "[cpu][vdb]") {
  const svo::test::TempDir tmp("svo-vdb-test");
  const svo::ReferenceOctree octree(shellFragments(), kDepth);
  const svo::ReferenceBricks bricks(octree);
  const svo::Grid grid = testGrid();
  const fs::path file = tmp.path / "all.vdb";
  svo::writeVdb(file, octree, &bricks, grid, 0, "svo test");
  REQUIRE(fs::exists(file));
  CHECK(entries(tmp.path) == 1);  // no temporary file left

  const svo::VdbFile vdb = svo::readVdb(file);
  CHECK(vdb.depth == kDepth);
  CHECK(vdb.metadata.at("svo_provenance") == "svo test");
  REQUIRE(vdb.levels.size() == std::size_t(kDepth));
  for (const svo::VdbLevel& level : vdb.levels) {
    INFO("level " << level.level);
    const int l = level.level;
    CHECK(level.hasAttributes);
    CHECK(level.voxelSize == Approx(4.0 / double(1 << l)));
    CHECK(level.voxels.size() == octree.occupiedCount(l));
    std::size_t checked = 0;
    if (l == octree.voxelDepth()) {
      // The finest level is the voxels (a leaf holds 2x2x2), each its own mean as the leaf
      // values round it.
      for (const svo::ReferenceOctree::VoxelValue& v : octree.voxels()) {
        const glm::uvec3 c = svo::shared::svoUnpackPosition(v.position);
        const auto it = level.voxels.find(svo::vdbKey(int(c.x), int(c.y), int(c.z)));
        REQUIRE(it != level.voxels.end());
        const glm::vec4 s = glm::round(glm::vec4(v.albedo * v.opacity, v.opacity) * 255.0f) / 255.0f;
        CHECK(std::fabs(it->second.albedo.x - s.x / s.w) <= 1e-6f);
        CHECK(std::fabs(it->second.opacity - s.w) <= 1e-6f);
        ++checked;
      }
      CHECK(checked > 0);
      continue;
    }
    const svo::ReferenceBrickLevel& bl = bricks.level(l);
    for (std::uint32_t p : octree.occupied(l)) {
      const glm::uvec3 c = svo::shared::svoUnpackPosition(p);
      const auto it = level.voxels.find(svo::vdbKey(int(c.x), int(c.y), int(c.z)));
      REQUIRE(it != level.voxels.end());
      const auto b = bl.albedo.find(p);
      if (b == bl.albedo.end()) continue;
      const glm::vec4 s = b->second[13];
      const glm::vec3 want = s.w > 0.0f ? glm::vec3(s) / s.w : glm::vec3(0.0f);
      CHECK(std::fabs(it->second.albedo.x - want.x) <= 1e-6f);
      CHECK(std::fabs(it->second.albedo.y - want.y) <= 1e-6f);
      CHECK(std::fabs(it->second.albedo.z - want.z) <= 1e-6f);
      CHECK(std::fabs(it->second.opacity - s.w) <= 1e-6f);
      ++checked;
    }
    CHECK(checked > 0);
  }

  // One level only, without bricks.
  const fs::path one = tmp.path / "l3.vdb";
  svo::writeVdb(one, octree, nullptr, grid, 3, "svo test");
  const svo::VdbFile l3 = svo::readVdb(one);
  REQUIRE(l3.levels.size() == 1);
  CHECK(l3.levels[0].level == 3);
  CHECK_FALSE(l3.levels[0].hasAttributes);
  CHECK(l3.levels[0].voxels.size() == octree.occupiedCount(3));
}

TEST_CASE("VDB compare: identical files and a subset", "[cpu][vdb]") {
  const svo::test::TempDir tmp("svo-vdb-test");
  const std::vector<VoxelFragment> all = shellFragments();
  std::vector<VoxelFragment> half;  // every other voxel of the shell
  for (std::size_t i = 0; i < all.size(); i += 2) half.push_back(all[i]);
  const svo::ReferenceOctree octreeA(all, kDepth);
  const svo::ReferenceBricks bricksA(octreeA);
  const svo::ReferenceOctree octreeB(half, kDepth);
  const svo::ReferenceBricks bricksB(octreeB);
  const svo::Grid grid = testGrid();
  svo::writeVdb(tmp.path / "a.vdb", octreeA, &bricksA, grid, 0, "a");
  svo::writeVdb(tmp.path / "b.vdb", octreeB, &bricksB, grid, 0, "b");
  const svo::VdbFile a = svo::readVdb(tmp.path / "a.vdb");
  const svo::VdbFile b = svo::readVdb(tmp.path / "b.vdb");

  const auto same = svo::compareVdb(a, a);
  REQUIRE(same.size() == std::size_t(kDepth));
  for (const svo::VdbComparison& c : same) {
    CHECK(c.iou == 1.0);
    CHECK(c.onlyA == 0);
    CHECK(c.onlyB == 0);
    CHECK(c.both == octreeA.occupiedCount(c.level));
    CHECK(c.attributes);
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK(c.channels[i].mean == 0.0);
      CHECK(c.channels[i].max == 0.0);
      CHECK(c.stored[i].max == 0.0);
    }
  }

  const auto diff = svo::compareVdb(a, b);
  REQUIRE(diff.size() == std::size_t(kDepth));
  const svo::VdbComparison& leaves = diff.back();
  CHECK(leaves.level == kDepth);
  CHECK(leaves.onlyA > 0);
  CHECK(leaves.onlyB == 0);
  CHECK(leaves.iou < 1.0);
  CHECK(leaves.both == octreeB.occupiedCount(kDepth));
  // Coarser levels mix the missing children in: some brick values differ.
  double coarseError = 0.0;
  for (const svo::VdbComparison& c : diff) {
    if (c.level < kDepth) coarseError = std::max(coarseError, c.channels[1].max);
  }
  CHECK(coarseError > 0.0);
  // Premultiplied by opacity the differences remain, and opacity reads the same both ways.
  double storedError = 0.0;
  for (const svo::VdbComparison& c : diff) {
    storedError = std::max(storedError, c.stored[0].max);
    CHECK(c.stored[1].max == c.channels[1].max);
  }
  CHECK(storedError > 0.0);
}

TEST_CASE("VDB bad input gives clear errors and no partial file", "[cpu][vdb]") {
  const svo::test::TempDir tmp("svo-vdb-test");
  const svo::ReferenceOctree octree(shellFragments(), kDepth);
  const svo::Grid grid = testGrid();

  const fs::path missing = tmp.path / "missing.vdb";
  CHECK_THROWS_WITH(svo::readVdb(missing),
                    Catch::Contains("missing.vdb") && Catch::Contains("no such VDB file"));

  const fs::path text = tmp.path / "text.vdb";
  std::ofstream(text) << "this is not a VDB file\n";
  CHECK_THROWS_AS(svo::readVdb(text), svo::VdbError);
  CHECK_THROWS_WITH(svo::readVdb(text),
                    Catch::Contains("text.vdb") && Catch::Contains("not a VDB file"));

  const fs::path l3 = tmp.path / "l3.vdb";
  svo::writeVdb(l3, octree, nullptr, grid, 3, "svo test");
  CHECK_THROWS_WITH(svo::readVdb(l3, 4),
                    Catch::Contains("l3.vdb") && Catch::Contains("no grid named occupancy_L4"));

  const fs::path unwritable = "/proc/nonexistent/x.vdb";
  CHECK_THROWS_AS(svo::writeVdb(unwritable, octree, nullptr, grid, 0, "x"), svo::OutputError);
  CHECK_THROWS_WITH(svo::writeVdb(unwritable, octree, nullptr, grid, 0, "x"),
                    Catch::Contains("/proc/nonexistent/x.vdb"));
  CHECK_FALSE(fs::exists(unwritable));

  // The rename onto a folder fails after the temporary file is written: it is removed.
  const fs::path folder = tmp.path / "folder.vdb";
  fs::create_directories(folder / "inside");
  const std::size_t before = entries(tmp.path);
  CHECK_THROWS_AS(svo::writeVdb(folder, octree, nullptr, grid, 0, "x"), svo::OutputError);
  CHECK(entries(tmp.path) == before);

  CHECK_THROWS_AS(svo::writeVdb(tmp.path / "bad-level.vdb", octree, nullptr, grid, 9, "x"),
                  svo::OutputError);
  CHECK_FALSE(fs::exists(tmp.path / "bad-level.vdb"));
}

TEST_CASE("OpenVDB's mesh-to-volume bounds hold for the reference leaves", "[cpu][vdb]") {
  const svo::Scene scene = svo::loadDefaultScene();
  const svo::Grid grid = svo::makeGrid(scene, kDepth);
  const svo::TriangleSoup soup = svo::flatten(scene);
  const svo::ReferenceResult ref =
      svo::voxelizeReference(svo::toGridSpace(soup.positions, grid), grid.resolution(), {});
  const svo::ReferenceOctree octree(svo::referenceVoxelFragments(scene, soup, grid, ref), kDepth);
  const svo::BoundCheck check = svo::checkLeafBounds(soup.positions, grid, octree);
  INFO("inner " << check.inner << " missing " << check.missingInner << " leaves " << check.leaves
                << " far " << check.farLeaves << " max d " << check.maxLeafDistance);
  CHECK(check.leaves == octree.voxels().size());
  CHECK(check.inner > 0);
  CHECK(check.ok());
  CHECK(check.maxLeafDistance <= std::sqrt(3.0) / 2.0 + check.tolerance);

  // Leaves dropped (every even x) break the first bound; a leaf far from every triangle the
  // second.
  std::vector<VoxelFragment> fragments = svo::referenceVoxelFragments(scene, soup, grid, ref);
  std::erase_if(fragments, [](const VoxelFragment& f) { return (f.position & 1u) == 0u; });
  const svo::BoundCheck holed =
      svo::checkLeafBounds(soup.positions, grid, svo::ReferenceOctree(fragments, kDepth), 1e-3);
  CHECK(holed.missingInner > 0);
  CHECK(holed.farLeaves == 0);

  const int r = grid.resolution();
  bool placed = false;
  for (int z = 2; z < r - 2 && !placed; ++z) {
    for (int y = 2; y < r - 2 && !placed; ++y) {
      for (int x = 2; x < r - 2 && !placed; ++x) {
        bool empty = true;
        for (int dz = -2; dz <= 2 && empty; ++dz)
          for (int dy = -2; dy <= 2 && empty; ++dy)
            for (int dx = -2; dx <= 2 && empty; ++dx)
              empty = octree.findVoxel(svo::shared::svoPackPosition(glm::uvec3(
                          unsigned(x + dx), unsigned(y + dy), unsigned(z + dz)))) == nullptr;
        if (!empty) continue;
        fragments = svo::referenceVoxelFragments(scene, soup, grid, ref);
        fragments.push_back(fragments.front());
        fragments.back().position =
            svo::shared::svoPackPosition(glm::uvec3(unsigned(x), unsigned(y), unsigned(z)));
        placed = true;
      }
    }
  }
  REQUIRE(placed);
  const svo::BoundCheck stray =
      svo::checkLeafBounds(soup.positions, grid, svo::ReferenceOctree(fragments, kDepth), 1e-3);
  CHECK(stray.farLeaves == 1);
  CHECK(stray.missingInner == 0);
}

namespace {

void checkReferenceBounds(const svo::Scene& scene, int depth, const char* name) {
  const svo::Grid grid = svo::makeGrid(scene, depth);
  const svo::TriangleSoup soup = svo::flatten(scene);
  const svo::ReferenceOctree octree = svo::referenceOctree(scene, soup, grid);
  const svo::BoundCheck check = svo::checkLeafBounds(soup.positions, grid, octree);
  std::printf(
      "[bounds reference %s %d^3] d <= 0.5: %zu voxels, %zu not leaves; %zu leaves, %zu "
      "with d > sqrt(3)/2, max d %.4f\n",
      name, 1 << depth, check.inner, check.missingInner, check.leaves, check.farLeaves,
      check.maxLeafDistance);
  INFO(name << " at " << (1 << depth) << "^3: inner " << check.inner << " missing "
            << check.missingInner << " leaves " << check.leaves << " far " << check.farLeaves
            << " max d " << check.maxLeafDistance);
  CHECK(check.leaves == octree.voxels().size());
  CHECK(check.inner > 0);
  CHECK(check.missingInner == 0);
  CHECK(check.farLeaves == 0);
}

}  // namespace

TEST_CASE("OpenVDB's mesh-to-volume bounds hold for the reference leaves of the test scenes",
          "[cpu][vdb]") {
  checkReferenceBounds(svo::loadDefaultScene(), 6, "cornell-box (default)");
  checkReferenceBounds(svo::test::transformedTorus(), 6, "torus, scaled, rotated, translated");
  if (const auto obj = svo::test::sharedScene("cornell-box/CornellBox-Original.obj")) {
    checkReferenceBounds(*obj, 6, "CornellBox-Original.obj");
  }
  if (auto bunny = svo::test::sharedScene("bunny/stanford-bunny.obj")) {
    checkReferenceBounds(*bunny, 6, "bunny");
    svo::transformScene(*bunny, svo::test::obliqueTransform().matrix());
    checkReferenceBounds(*bunny, 6, "bunny, scaled, rotated, translated");
  }
}

TEST_CASE("Scene transform flags: parsed, applied to the whole scene, bad values rejected",
          "[cpu][vdb]") {
  // Scale 2, then 90 degrees about z, then (1, 0, 0): (1, 0, 0) -> (2, 0, 0) -> (0, 2, 0)
  // -> (1, 2, 0).
  const svo::SceneTransform t = svo::parseSceneTransform("2", "90,0,0,5", "1,0,0");
  CHECK(t.scale == glm::vec3(2.0f));
  CHECK(t.degrees == 90.0f);
  const glm::vec3 p = glm::vec3(t.matrix() * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  CHECK(glm::length(p - glm::vec3(1.0f, 2.0f, 0.0f)) < 1e-5f);
  CHECK(svo::parseSceneTransform("", "", "").identity());
  CHECK(svo::parseSceneTransform("1,-2,3", "", "").scale == glm::vec3(1.0f, -2.0f, 3.0f));

  // Every mesh vertex moves through the matrix; named voxel bounds follow the corners.
  svo::Scene scene = svo::loadDefaultScene();
  const svo::TriangleSoup before = svo::flatten(scene);
  const svo::SceneTransform oblique = svo::test::obliqueTransform();
  svo::transformScene(scene, oblique.matrix());
  const svo::TriangleSoup after = svo::flatten(scene);
  REQUIRE(after.positions.size() == before.positions.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < before.positions.size(); ++i) {
    const glm::vec3 want = glm::vec3(oblique.matrix() * glm::vec4(before.positions[i], 1.0f));
    worst = std::max(worst, glm::length(after.positions[i] - want));
  }
  CHECK(worst < 1e-5f);
  REQUIRE(scene.voxels.bounds.has_value());
  const svo::Bounds world = scene.worldBounds();
  for (int a = 0; a < 3; ++a) {
    CHECK(scene.voxels.bounds->min[a] <= world.min[a]);
    CHECK(scene.voxels.bounds->max[a] >= world.max[a]);
  }

  const auto error = [](const std::string& s, const std::string& r, const std::string& tr) {
    try {
      (void)svo::parseSceneTransform(s, r, tr);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("0", "", ""), Catch::Contains("--scale 0") && Catch::Contains("none of them 0"));
  CHECK_THAT(error("1,0,2", "", ""), Catch::Contains("--scale 1,0,2"));
  CHECK_THAT(error("1,2", "", ""), Catch::Contains("--scale 1,2: 2 numbers"));
  CHECK_THAT(error("big", "", ""), Catch::Contains("--scale big") && Catch::Contains("'big'"));
  CHECK_THAT(error("nan", "", ""), Catch::Contains("not a finite number"));
  CHECK_THAT(error("1,,2", "", ""), Catch::Contains("--scale 1,,2"));
  CHECK_THAT(error("", "30,0,0,0", ""), Catch::Contains("--rotate 30,0,0,0: the axis is zero"));
  CHECK_THAT(error("", "30,1", ""),
             Catch::Contains("--rotate 30,1: 2 numbers") && Catch::Contains("DEG,AX,AY,AZ"));
  CHECK_THAT(error("", "", "1,2"), Catch::Contains("--translate 1,2: 2 numbers"));
  CHECK_THAT(error("", "", "1,2,3x"), Catch::Contains("--translate 1,2,3x"));
}
