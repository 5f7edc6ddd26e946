#include "octree/NodePool.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <deque>

#include "shared/voxel_fragment.h"

namespace svo {

namespace {

constexpr std::uint32_t kFlagMask = SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF;

std::uint32_t childOf(std::uint32_t p, std::uint32_t c) {
  return (p << 1u) | (c & 1u) | (((c >> 1u) & 1u) << 10u) | (((c >> 2u) & 1u) << 20u);
}

std::uint32_t childIndexOf(std::uint32_t p) {
  return (p & 1u) | (((p >> 10u) & 1u) << 1u) | (((p >> 20u) & 1u) << 2u);
}

std::uint32_t parentOf(std::uint32_t p) {
  return (p >> 1u) & (0x1FFu | (0x1FFu << 10u) | (0x1FFu << 20u));
}

std::string positionText(std::uint32_t p) {
  const glm::uvec3 c = shared::svoUnpackPosition(p);
  return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + "," + std::to_string(c.z) + ")";
}

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", v);
  return buf;
}

struct Pending {
  std::uint32_t tile;
  std::uint32_t level;           // level of the nodes in this tile
  std::uint32_t parentPosition;  // position of their parent (0 for the root)
};

}  // namespace

std::vector<IndexedNode> enumerateNodePoolIndexed(const std::vector<shared::OctreeNode>& pool,
                                                  int depth, std::string* error, PoolCheck* check) {
  PoolCheck result;
  std::vector<IndexedNode> nodes;
  const auto problem = [&](const std::string& what) {
    if (result.problems++ == 0) result.error = what;
  };

  result.tilesInPool = pool.size() / 8;
  if (depth < 1 || depth > 10) {
    problem("depth " + std::to_string(depth) + " outside [1, 10]");
  } else if (result.tilesInPool == 0) {
    problem("pool of " + std::to_string(pool.size()) + " nodes holds no whole tile");
  } else {
    if (pool.size() % 8 != 0)
      problem("pool of " + std::to_string(pool.size()) + " nodes is not a whole number of tiles");
    const auto D = std::uint32_t(depth);
    result.tilesPerLevel.assign(std::size_t(depth), 0);
    std::vector<std::uint8_t> reached(result.tilesInPool, 0);
    std::deque<Pending> queue{Pending{0u, 1u, 0u}};
    reached[0] = 1;
    while (!queue.empty()) {
      const Pending t = queue.front();
      queue.pop_front();
      ++result.tilesReached;
      ++result.tilesPerLevel[t.level - 1];
      for (std::uint32_t c = 0; c < 8; ++c) {
        const std::size_t index = std::size_t(t.tile) * 8 + c;
        const std::uint32_t word = pool[index].child;
        const std::uint32_t position = childOf(t.parentPosition, c);
        nodes.push_back(IndexedNode{NodeRecord{std::uint8_t(t.level), position, word & kFlagMask},
                                    std::uint32_t(index), pool[index].brick});
        const auto where = [&] {
          return "node " + std::to_string(index) + " (tile " + std::to_string(t.tile) + " child " +
                 std::to_string(c) + ") at level " + std::to_string(t.level) + " " +
                 positionText(position) + ": ";
        };
        if ((word & SVO_NODE_LEAF) != 0u && t.level < D)
          problem(where() + "leaf flag above the leaf level " + std::to_string(D));
        if ((word & SVO_NODE_SUBDIVIDE) == 0u) continue;
        const std::uint32_t child = word & SVO_NODE_CHILD_MASK;
        if (t.level >= D) {
          problem(where() + "subdivide flag at the leaf level " + std::to_string(D));
        } else if (child == 0u) {
          problem(where() + "subdivided with child tile 0");
        } else if (child >= result.tilesInPool) {
          problem(where() + "child tile " + std::to_string(child) + " out of range (pool holds " +
                  std::to_string(result.tilesInPool) + " tiles)");
        } else if (reached[child] != 0u) {
          problem(where() + "child tile " + std::to_string(child) +
                  " already reached (a cycle or a shared tile)");
        } else {
          reached[child] = 1;
          queue.push_back(Pending{child, t.level + 1, position});
        }
      }
    }
    result.nodesReached = result.tilesReached * 8;
  }

  std::sort(nodes.begin(), nodes.end(), [](const IndexedNode& a, const IndexedNode& b) {
    return nodeRecordLess(a.node, b.node);
  });
  if (error != nullptr) *error = result.error;
  if (check != nullptr) *check = std::move(result);
  return nodes;
}

std::vector<NodeRecord> enumerateNodePool(const std::vector<shared::OctreeNode>& pool, int depth,
                                          std::string* error, PoolCheck* check) {
  const std::vector<IndexedNode> indexed = enumerateNodePoolIndexed(pool, depth, error, check);
  std::vector<NodeRecord> nodes;
  nodes.reserve(indexed.size());
  for (const IndexedNode& n : indexed) nodes.push_back(n.node);
  return nodes;
}

PoolCheck checkNodePool(const std::vector<shared::OctreeNode>& pool, int depth) {
  PoolCheck check;
  enumerateNodePool(pool, depth, nullptr, &check);
  return check;
}

std::string describeDifference(const std::vector<NodeRecord>& a, const std::vector<NodeRecord>& b,
                               std::size_t maxLines) {
  std::vector<NodeRecord> sa = a, sb = b;
  std::sort(sa.begin(), sa.end(), nodeRecordLess);
  std::sort(sb.begin(), sb.end(), nodeRecordLess);
  std::string out;
  std::size_t differences = 0;
  const auto line = [&](const NodeRecord& n, const std::string& left, const std::string& right) {
    if (differences++ >= maxLines) return;
    out += "level " + std::to_string(n.level) + " node " + positionText(n.position) + ": " + left +
           " vs " + right + "\n";
  };
  std::size_t i = 0, j = 0;
  while (i < sa.size() || j < sb.size()) {
    if (j == sb.size() || (i < sa.size() && nodeRecordLess(sa[i], sb[j]))) {
      line(sa[i], "flags " + hex(sa[i].flags), "missing");
      ++i;
    } else if (i == sa.size() || nodeRecordLess(sb[j], sa[i])) {
      line(sb[j], "missing", "flags " + hex(sb[j].flags));
      ++j;
    } else {
      if (sa[i].flags != sb[j].flags)
        line(sa[i], "flags " + hex(sa[i].flags), "flags " + hex(sb[j].flags));
      ++i;
      ++j;
    }
  }
  if (differences > maxLines)
    out += "... " + std::to_string(differences - maxLines) + " more differences\n";
  return out;
}

std::vector<shared::OctreeNode> makeNodePool(const ReferenceOctree& tree) {
  const int D = tree.depth();
  std::vector<shared::OctreeNode> pool(tree.tileCount() * 8, shared::OctreeNode{0u, 0u});
  // firstTile[l]: the first tile holding level-l nodes; their tiles follow the (sorted) order
  // of the occupied parents at level l - 1.
  std::vector<std::size_t> firstTile(std::size_t(D) + 2, 0);
  const std::vector<std::size_t> perLevel = tree.tilesPerLevel();
  for (int l = 1; l <= D; ++l)
    firstTile[std::size_t(l) + 1] = firstTile[std::size_t(l)] + perLevel[std::size_t(l) - 1];
  for (int l = 1; l <= D; ++l) {
    const std::vector<std::uint32_t>& parents = tree.occupied(l - 1);
    std::size_t rank = 0;
    for (std::uint32_t p : tree.occupied(l)) {
      std::size_t parentRank = 0;
      if (l > 1) {
        const auto it = std::lower_bound(parents.begin(), parents.end(), parentOf(p));
        parentRank = std::size_t(it - parents.begin());
      }
      const std::size_t tile = firstTile[std::size_t(l)] + parentRank;
      shared::OctreeNode& node = pool[tile * 8 + childIndexOf(p)];
      if (l < D)
        node.child = SVO_NODE_SUBDIVIDE | std::uint32_t(firstTile[std::size_t(l) + 1] + rank);
      else
        node.child = SVO_NODE_LEAF;
      ++rank;
    }
  }
  return pool;
}

}  // namespace svo
