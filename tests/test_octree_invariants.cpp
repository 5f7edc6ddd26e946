// The octree's invariants (src/octree/OctreeInvariants.h): a real build passes them after
// every pass, and each invariant, broken on purpose, is caught and named.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <utility>

#include "GlTestContext.h"
#include "OctreeTestUtil.h"
#include "octree/BorderTransfer.h"
#include "octree/OctreeInvariants.h"
#include "scene/SceneLoader.h"

using namespace svo;

namespace {

// Breaks the octree inside `edit`, expects the edit to throw a message holding `what`, then
// restores it in another edit, which must pass.
template <class Break, class Restore>
void expectCaught(Octree& o, const char* what, Break breakIt, Restore restore) {
  INFO(what);
  try {
    o.edit("the test", breakIt);
    FAIL("not caught");
  } catch (const std::logic_error& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("octree after the test") && Catch::Contains(what));
  }
  CHECK_NOTHROW(o.edit("the test", restore));
  CHECK_NOTHROW(checkOctree(o, "the test"));
}

}  // namespace

TEST_CASE("the octree's invariants hold after every pass and each broken one is named",
          "[gl][octree]") {
  test::glContext();
  test::Built built = test::buildOnGpu(loadDefaultScene(), 5);
  test::buildBricksOnGpu(built);  // neighbours, bricks, leaf write: each checks on its way out
  Octree& o = built.octree;
  REQUIRE_NOTHROW(checkOctree(o, "the test"));
  REQUIRE(o.levelRanges().size() == 5);  // levels 0..4: the leaves (2x2x2 voxels) are level 4

  const std::uint32_t used = o.tilesUsed(), capacity = o.tileCapacity();
  expectCaught(
      o, "tiles used but the pool holds", [&](Octree::Contents& x) { x.tilesUsed = capacity + 1; },
      [&](Octree::Contents& x) { x.tilesUsed = used; });
  expectCaught(
      o, "the levels' ranges cover",
      [&](Octree::Contents& x) {
        x.levelRanges[4].back().count -= 1;
        x.levelTiles[4] -= 1;
      },
      [&](Octree::Contents& x) {
        x.levelRanges[4].back().count += 1;
        x.levelTiles[4] += 1;
      });
  expectCaught(
      o, "belongs to two levels' ranges",
      [&](Octree::Contents& x) { x.levelRanges[3].push_back(x.levelRanges[2].front()); },
      [&](Octree::Contents& x) { x.levelRanges[3].pop_back(); });
  expectCaught(
      o, "first tile range is not the static build's",
      [&](Octree::Contents& x) { x.levelStart[4] += 1; },
      [&](Octree::Contents& x) { x.levelStart[4] -= 1; });
  expectCaught(
      o, "per-level lists", [&](Octree::Contents& x) { x.occupied.push_back(0); },
      [&](Octree::Contents& x) { x.occupied.pop_back(); });
  expectCaught(
      o, "level 0 (the root) has tile ranges",
      [&](Octree::Contents& x) {
        x.levelRanges[0].push_back({0, 0});
      },
      [&](Octree::Contents& x) { x.levelRanges[0].clear(); });
  expectCaught(
      o, "past the",
      [&](Octree::Contents& x) {
        x.levelRanges[4].push_back({used, 1});
      },
      [&](Octree::Contents& x) { x.levelRanges[4].pop_back(); });
  const std::uint32_t bricks = o.bricks().used;
  expectCaught(
      o, "bricks handed out", [&](Octree::Contents& x) { x.bricks.used = x.bricks.capacity() + 1; },
      [&](Octree::Contents& x) { x.bricks.used = bricks; });
  gl::Buffer neighbours;
  o.edit("the test", [&](Octree::Contents& x) { neighbours = std::move(x.neighbourPool); });
  expectCaught(
      o, "neighbour pointers for",
      [&](Octree::Contents& x) { x.neighbourPool = gl::Buffer("test.short", 24); },
      [&](Octree::Contents& x) { x.neighbourPool = std::move(neighbours); });
  expectCaught(
      o, "the node pool buffer has", [&](Octree::Contents& x) { x.tileCapacity = capacity * 2; },
      [&](Octree::Contents& x) { x.tileCapacity = capacity; });

  // An edit inside an edit is checked once, when the outermost ends: the inner one may see
  // the outer one's half-made change.
  CHECK_NOTHROW(o.edit("the test", [&](Octree::Contents& x) {
    x.tilesUsed = capacity + 1;
    o.edit("the inner test", [](Octree::Contents&) {});
    x.tilesUsed = used;
  }));
  // A change that throws goes on with its own exception, and the next edit is checked again.
  CHECK_THROWS_WITH(o.edit("the test", [](Octree::Contents&) { throw std::runtime_error("gone"); }),
                    "gone");
  CHECK_THROWS_WITH(o.edit("the test", [&](Octree::Contents& x) { x.tilesUsed = capacity + 1; }),
                    Catch::Contains("tiles used but the pool holds"));
  o.edit("the test", [&](Octree::Contents& x) { x.tilesUsed = used; });
  CHECK_NOTHROW(checkOctree(o, "the test"));

  // The border transfer reads the leaves' own values from the accumulators: without them
  // (released after a static build) it refuses to run rather than write zeros.
  static BorderTransfer border(test::shaderLibrary());
  Profiler profiler(false);
  gl::Buffer accumulators;
  o.edit("the test", [&](Octree::Contents& x) { accumulators = std::move(x.leafAccumulators); });
  CHECK_THROWS_WITH(border.run(o, o.depth(), profiler), Catch::Contains("no leaf accumulators"));
  o.edit("the test", [&](Octree::Contents& x) { x.leafAccumulators = std::move(accumulators); });
  CHECK_NOTHROW(border.run(o, o.depth(), profiler));
}
