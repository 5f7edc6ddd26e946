// Set utilities on packed voxel positions and the 6-connected outside flood fill.
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "shared/voxel_fragment.h"
#include "voxelize/VoxelSet.h"

namespace {

std::uint32_t pack(unsigned x, unsigned y, unsigned z) {
  return svo::shared::svoPackPosition(glm::uvec3(x, y, z));
}

// The faces of the box [lo, hi]^3 (in cells), a closed 6-separating shell.
std::vector<std::uint32_t> shell(unsigned lo, unsigned hi) {
  std::vector<std::uint32_t> out;
  for (unsigned z = lo; z <= hi; ++z)
    for (unsigned y = lo; y <= hi; ++y)
      for (unsigned x = lo; x <= hi; ++x)
        if (x == lo || x == hi || y == lo || y == hi || z == lo || z == hi)
          out.push_back(pack(x, y, z));
  return out;
}

}  // namespace

TEST_CASE("distinctSorted sorts and removes duplicates", "[cpu][voxelset]") {
  CHECK(svo::distinctSorted({}).empty());
  CHECK(svo::distinctSorted({5, 1, 5, 3, 1, 1}) == std::vector<std::uint32_t>{1, 3, 5});
  CHECK(svo::distinctSorted({pack(1, 0, 0), pack(0, 0, 1), pack(0, 1, 0)}) ==
        std::vector<std::uint32_t>{pack(1, 0, 0), pack(0, 1, 0), pack(0, 0, 1)});
}

TEST_CASE("diffSorted splits two sorted sets", "[cpu][voxelset]") {
  const svo::SetDiff d = svo::diffSorted({1, 2, 4, 7, 9}, {2, 3, 4, 10});
  CHECK(d.onlyA == std::vector<std::uint32_t>{1, 7, 9});
  CHECK(d.onlyB == std::vector<std::uint32_t>{3, 10});
  CHECK(d.both == 2u);
  const svo::SetDiff e = svo::diffSorted({}, {4, 5});
  CHECK(e.onlyA.empty());
  CHECK(e.onlyB == std::vector<std::uint32_t>{4, 5});
  CHECK(e.both == 0u);
  const svo::SetDiff same = svo::diffSorted({3, 8}, {3, 8});
  CHECK(same.onlyA.empty());
  CHECK(same.onlyB.empty());
  CHECK(same.both == 2u);
}

TEST_CASE("DenseOccupancy stores packed positions", "[cpu][voxelset]") {
  const svo::DenseOccupancy occ(8, {pack(0, 0, 0), pack(7, 3, 5), pack(7, 3, 5), pack(2, 7, 1)});
  CHECK(occ.resolution() == 8);
  CHECK(occ.count() == 3u);
  CHECK(occ.at(0, 0, 0));
  CHECK(occ.at(7, 3, 5));
  CHECK(occ.at(2, 7, 1));
  CHECK_FALSE(occ.at(1, 0, 0));
  CHECK_FALSE(occ.at(5, 3, 7));
  CHECK_FALSE(occ.at(-1, 0, 0));
  CHECK_FALSE(occ.at(8, 0, 0));
  CHECK_THROWS_AS(svo::DenseOccupancy(8, {pack(8, 0, 0)}), std::invalid_argument);
  CHECK_THROWS_AS(svo::DenseOccupancy(0, {}), std::invalid_argument);
}

TEST_CASE("outside flood fill and enclosed cells", "[cpu][voxelset]") {
  SECTION("empty grid: everything is outside") {
    const svo::DenseOccupancy occ(6, {});
    CHECK(svo::floodFillOutside6(occ) == 216u);
    CHECK(svo::countEnclosedEmpty6(occ) == 0u);
  }
  SECTION("a closed shell encloses its interior") {
    const svo::DenseOccupancy occ(10, shell(2, 7));  // interior 3..6: 4^3 cells
    std::vector<std::uint8_t> reached;
    CHECK(svo::floodFillOutside6(occ, &reached) == 1000u - 152u - 64u);  // shell: 6^3 - 4^3
    CHECK(svo::countEnclosedEmpty6(occ) == 64u);
    REQUIRE(reached.size() == 1000u);
    CHECK(reached[occ.index(4, 4, 4)] == 0);
    CHECK(reached[occ.index(0, 0, 0)] == 1);
    CHECK(reached[occ.index(2, 2, 2)] == 0);  // occupied
  }
  SECTION("one missing face cell opens it") {
    auto cells = shell(2, 7);
    std::erase(cells, pack(4, 5, 2));
    CHECK(svo::countEnclosedEmpty6(svo::DenseOccupancy(10, cells)) == 0u);
  }
  SECTION("a diagonal gap is not a 6-connected hole") {
    // Remove an edge cell of the shell: the interior touches it only through a cell edge.
    auto cells = shell(2, 7);
    std::erase(cells, pack(2, 2, 4));
    CHECK(svo::countEnclosedEmpty6(svo::DenseOccupancy(10, cells)) == 64u);
  }
  SECTION("a shell on the grid boundary") {
    const svo::DenseOccupancy occ(5, shell(0, 4));
    CHECK(svo::floodFillOutside6(occ) == 0u);
    CHECK(svo::countEnclosedEmpty6(occ) == 27u);
  }
}
