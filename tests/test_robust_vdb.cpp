// compare-vdb's reader on bad files (issue 17): crafted files with the wrong grid types,
// transforms, levels and values give a VdbError naming the file and what was expected;
// mutated and truncated files (the fuzzer's inputs) give a VdbError or a result, never a
// crash, a hang or an unbounded allocation.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include <openvdb/openvdb.h>

#include "TempDir.h"
#include "vdb/VdbExport.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A file as svo writes it: depth 5, level `level` with one voxel, occupancy and attributes,
// then `edit` changes the grids and the file metadata before writing.
template <typename Edit>
void writeCrafted(const fs::path& path, Edit edit) {
  openvdb::initialize();
  const int level = 5;
  const double voxel = 4.0 / 32.0;
  const auto t = openvdb::math::Transform::createLinearTransform(voxel);
  auto occ = openvdb::BoolGrid::create();
  occ->setName("occupancy_L5");
  auto albedo = openvdb::Vec3SGrid::create();
  albedo->setName("albedo_L5");
  auto opacity = openvdb::FloatGrid::create();
  opacity->setName("opacity_L5");
  auto normal = openvdb::Vec3SGrid::create();
  normal->setName("normal_L5");
  auto emission = openvdb::Vec3SGrid::create();
  emission->setName("emission_L5");
  openvdb::GridPtrVec grids{occ, albedo, opacity, normal, emission};
  const openvdb::Coord c(3, 4, 5);
  occ->tree().setValueOn(c, true);
  albedo->tree().setValueOn(c, openvdb::Vec3s(0.5f));
  opacity->tree().setValueOn(c, 1.0f);
  normal->tree().setValueOn(c, openvdb::Vec3s(0.0f, 1.0f, 0.0f));
  emission->tree().setValueOn(c, openvdb::Vec3s(0.0f));
  for (auto& g : grids) g->setTransform(t->copy());
  openvdb::MetaMap meta;
  meta.insertMeta("svo_depth", openvdb::Int32Metadata(level));
  meta.insertMeta("svo_levels", openvdb::StringMetadata("5"));
  meta.insertMeta("svo_attributes", openvdb::BoolMetadata(true));
  meta.insertMeta("svo_scene_extent", openvdb::DoubleMetadata(4.0));
  edit(grids, meta);
  openvdb::io::File file(path.string());
  file.write(grids, meta);
  file.close();
}

std::string vdbErrorOf(const fs::path& path) {
  try {
    svo::readVdb(path);
  } catch (const svo::VdbError& e) {
    return e.what();
  }
  FAIL("no VdbError for " << path);
  return {};
}

}  // namespace

TEST_CASE("robust: a crafted svo VDB file reads back", "[cpu][vdb][robust]") {
  const svo::test::TempDir tmp("svo-robust-vdb-ok");
  const fs::path ok = tmp.path / "ok.vdb";
  writeCrafted(ok, [](openvdb::GridPtrVec&, openvdb::MetaMap&) {});
  const svo::VdbFile f = svo::readVdb(ok);
  REQUIRE(f.levels.size() == 1);
  CHECK(f.levels[0].voxels.size() == 1);
  CHECK(f.levels[0].voxelSize == Approx(0.125));
  CHECK(f.levels[0].voxels.begin()->second.albedo.x == Approx(0.5f));
}

TEST_CASE("robust: VDB grids are validated before use", "[cpu][vdb][robust]") {
  const svo::test::TempDir tmp("svo-robust-vdb");
  const fs::path p = tmp.path / "bad.vdb";

  SECTION("a grid of the wrong type") {
    writeCrafted(p, [](openvdb::GridPtrVec& g, openvdb::MetaMap&) {
      auto f = openvdb::FloatGrid::create();
      f->setName("occupancy_L5");
      f->setTransform(g[0]->transform().copy());
      g[0] = f;
    });
    const std::string m = vdbErrorOf(p);
    CHECK_THAT(m, Contains("bad.vdb: occupancy_L5 is a Tree_float_5_4_3 grid, expected "
                           "Tree_bool_5_4_3"));
  }
  SECTION("a transform that does not match the level") {
    writeCrafted(p, [](openvdb::GridPtrVec& g, openvdb::MetaMap&) {
      g[1]->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
    });
    CHECK_THAT(vdbErrorOf(p), Contains("bad.vdb: albedo_L5 has voxel size (0.5") &&
                                  Contains("expected a linear transform with voxel size 0.125"));
  }
  SECTION("a non-uniform transform") {
    writeCrafted(p, [](openvdb::GridPtrVec& g, openvdb::MetaMap&) {
      auto t = openvdb::math::Transform::createLinearTransform(0.125);
      t->preScale(openvdb::Vec3d(1.0, 2.0, 1.0));
      g[0]->setTransform(t);
    });
    CHECK_THAT(vdbErrorOf(p), Contains("occupancy_L5 has voxel size"));
  }
  SECTION("voxels outside the level's 2^level cube") {
    writeCrafted(p, [](openvdb::GridPtrVec& g, openvdb::MetaMap&) {
      openvdb::gridPtrCast<openvdb::BoolGrid>(g[0])->tree().setValueOn(
          openvdb::Coord(-1, 2000000, 7), true);
    });
    CHECK_THAT(vdbErrorOf(p), Contains("occupancy_L5 has voxels from (-1, 4, 5) to (3, 2000000, 7)") &&
                                  Contains("expected coordinates in 0..31"));
  }
  SECTION("a NaN albedo") {
    writeCrafted(p, [](openvdb::GridPtrVec& g, openvdb::MetaMap&) {
      openvdb::gridPtrCast<openvdb::Vec3SGrid>(g[1])->tree().setValueOn(
          openvdb::Coord(3, 4, 5), openvdb::Vec3s(std::numeric_limits<float>::quiet_NaN()));
    });
    CHECK_THAT(vdbErrorOf(p), Contains("level 5 voxel (3, 4, 5) has a non-finite value"));
  }
  SECTION("svo_depth out of range") {
    writeCrafted(p, [](openvdb::GridPtrVec&, openvdb::MetaMap& m) {
      m.removeMeta("svo_depth");
      m.insertMeta("svo_depth", openvdb::Int32Metadata(2000000000));
    });
    CHECK_THAT(vdbErrorOf(p), Contains("bad.vdb: svo_depth 2000000000 is not in 1..10"));
  }
  SECTION("svo_levels with a level beyond the depth") {
    writeCrafted(p, [](openvdb::GridPtrVec&, openvdb::MetaMap& m) {
      m.removeMeta("svo_levels");
      m.insertMeta("svo_levels", openvdb::StringMetadata("5,31"));
    });
    CHECK_THAT(vdbErrorOf(p), Contains("svo_levels lists level 31 is not in 1..5"));
  }
  SECTION("svo_levels that are not integers") {
    writeCrafted(p, [](openvdb::GridPtrVec&, openvdb::MetaMap& m) {
      m.removeMeta("svo_levels");
      m.insertMeta("svo_levels", openvdb::StringMetadata("5,99999999999999999999"));
    });
    CHECK_THAT(vdbErrorOf(p), Contains("svo_levels item \"99999999999999999999\" is not an integer"));
  }
  SECTION("svo_levels listing a level twice") {
    writeCrafted(p, [](openvdb::GridPtrVec&, openvdb::MetaMap& m) {
      m.removeMeta("svo_levels");
      m.insertMeta("svo_levels", openvdb::StringMetadata("5,5"));
    });
    CHECK_THAT(vdbErrorOf(p), Contains("svo_levels lists level 5 twice"));
  }
  SECTION("metadata of the wrong type") {
    writeCrafted(p, [](openvdb::GridPtrVec&, openvdb::MetaMap& m) {
      m.removeMeta("svo_depth");
      m.insertMeta("svo_depth", openvdb::StringMetadata("five"));
    });
    CHECK_THAT(vdbErrorOf(p), Contains("bad.vdb: not an svo VDB file"));
  }
}

TEST_CASE("robust: mutated and truncated VDB files never crash the reader", "[cpu][vdb][robust]") {
  // OpenVDB trusts its input: some of these overflow a heap buffer, abort or ask for
  // gigabytes inside the library. readVdb runs it in a child process with limits, so each is
  // a VdbError naming the file (or, where the damage is harmless, a result).
  const svo::test::TempDir tmp("svo-robust-vdb-mutate");
  const fs::path good = tmp.path / "good.vdb";
  writeCrafted(good, [](openvdb::GridPtrVec&, openvdb::MetaMap&) {});
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  REQUIRE(bytes.size() > 256);
  std::mt19937 rng(17);
  const fs::path bad = tmp.path / "mutated.vdb";
  int errors = 0, read = 0;
  for (int i = 0; i < 120; ++i) {
    std::string m = bytes;
    if (i < 20) {
      m.resize(bytes.size() * std::size_t(i) / 20);  // truncated
    } else {
      const int flips = 1 + int(rng() % 4);
      for (int k = 0; k < flips; ++k) {
        const std::size_t at = rng() % m.size();
        // Alternate bit flips with the large values that sizes and counts are read from.
        m[at] = i % 3 == 0 ? char(0x7f) : i % 3 == 1 ? char(0xff) : char(m[at] ^ (1 << (rng() % 8)));
      }
    }
    std::ofstream(bad, std::ios::binary | std::ios::trunc).write(m.data(), std::streamsize(m.size()));
    try {
      (void)svo::readVdb(bad);
      ++read;
    } catch (const svo::VdbError& e) {
      INFO(e.what());
      CHECK_THAT(std::string(e.what()), Contains("mutated.vdb"));
      ++errors;
    }
  }
  CHECK(errors > 0);
  INFO(read << " of the mutated files read");
  CHECK(errors + read == 120);
}
