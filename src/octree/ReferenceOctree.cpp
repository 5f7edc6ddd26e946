#include "octree/ReferenceOctree.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/brick.h"
#include "voxelize/VoxelSet.h"

namespace svo {

namespace {

// The parent cell of packed position p: every coordinate halved.
constexpr std::uint32_t kHalfMask = 0x1FFu | (0x1FFu << 10u) | (0x1FFu << 20u);
std::uint32_t parentOf(std::uint32_t p) {
  return (p >> 1u) & kHalfMask;
}

// Child `c` (x | y << 1 | z << 2) of the node at packed position p (coordinates < 512).
std::uint32_t childOf(std::uint32_t p, std::uint32_t c) {
  return (p << 1u) | (c & 1u) | (((c >> 1u) & 1u) << 10u) | (((c >> 2u) & 1u) << 20u);
}

struct Accumulator {
  double albedo[3] = {0.0, 0.0, 0.0};
  double opacity = 0.0;
  double normal[3] = {0.0, 0.0, 0.0};
  double emission[3] = {0.0, 0.0, 0.0};
  std::uint32_t count = 0;
  std::uint32_t emitting = 0;  // fragments with emission (the GPU's fixed-point value > 0)

  void add(const shared::VoxelFragment& f) {
    const glm::vec4 a = shared::unpackUnorm4x8(f.albedo);
    const glm::vec4 n = shared::unpackSnorm4x8(f.normal);
    const glm::vec3 e = shared::svoUnpackRgb9e5(f.emission);
    for (int i = 0; i < 3; ++i) {
      albedo[i] += double(a[i]);
      normal[i] += double(n[i]);
      emission[i] += double(e[i]);
    }
    opacity += double(a.w);
    ++count;
    // The GPU counts a fragment as emitting when a fixed-point component rounds above zero.
    if (std::round(e.x * SVO_EMISSION_SCALE) > 0.0f ||
        std::round(e.y * SVO_EMISSION_SCALE) > 0.0f ||
        std::round(e.z * SVO_EMISSION_SCALE) > 0.0f) {
      ++emitting;
    }
  }

  ReferenceOctree::VoxelValue mean(std::uint32_t position) const {
    ReferenceOctree::VoxelValue v;
    v.position = position;
    v.fragments = count;
    const double inv = 1.0 / double(count);
    for (int i = 0; i < 3; ++i) {
      v.albedo[i] = float(albedo[i] * inv);
      // The mean over the emitting fragments: an emitter is not diluted by the surfaces it lies on.
      v.emission[i] = emitting > 0 ? float(emission[i] / double(emitting)) : 0.0f;
    }
    v.opacity = float(opacity * inv);
    const double nx = normal[0] * inv, ny = normal[1] * inv, nz = normal[2] * inv;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    // Snorm8 components are multiples of 1/127, so a mean that does not cancel is far larger.
    if (len > 1e-9) v.normal = glm::vec3(float(nx / len), float(ny / len), float(nz / len));
    return v;
  }
};

}  // namespace

ReferenceOctree::ReferenceOctree(const std::vector<shared::VoxelFragment>& fragments, int depth)
    : depth_(depth - int(SVO_LEAF_VOXEL_SHIFT)), fragmentCount_(fragments.size()) {
  if (depth < kMinDepth || depth > kMaxDepth)
    throw std::invalid_argument("ReferenceOctree: depth " + std::to_string(depth) + " outside [" +
                                std::to_string(kMinDepth) + ", " + std::to_string(kMaxDepth) + "]");
  const std::uint32_t res = 1u << depth;
  const std::size_t D = std::size_t(depth);
  const std::size_t L = std::size_t(depth_);

  // Leaves: sort (position, fragment index) keys, then accumulate each run.
  std::vector<std::uint64_t> keys(fragments.size());
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    const std::uint32_t p = fragments[i].position;
    const glm::uvec3 c = shared::svoUnpackPosition(p);
    if ((p >> 30u) != 0u || c.x >= res || c.y >= res || c.z >= res)
      throw std::invalid_argument("ReferenceOctree: fragment " + std::to_string(i) + " at (" +
                                  std::to_string(c.x) + "," + std::to_string(c.y) + "," +
                                  std::to_string(c.z) + ") outside the " + std::to_string(res) +
                                  "^3 grid");
    keys[i] = (std::uint64_t(p) << 32u) | std::uint64_t(i);
  }
  std::sort(keys.begin(), keys.end());

  occupied_.assign(D + 1, {});
  std::vector<std::uint32_t>& finest = occupied_[D];
  for (std::size_t i = 0; i < keys.size();) {
    const auto p = std::uint32_t(keys[i] >> 32u);
    Accumulator acc;
    for (; i < keys.size() && std::uint32_t(keys[i] >> 32u) == p; ++i)
      acc.add(fragments[std::size_t(keys[i] & 0xFFFFFFFFu)]);
    voxels_.push_back(acc.mean(p));
    finest.push_back(p);
  }
  keys = {};

  // Occupied cells of the coarser levels: parents of the finer ones.
  for (std::size_t l = D; l-- > 0;) {
    std::vector<std::uint32_t> parents(occupied_[l + 1].size());
    std::transform(occupied_[l + 1].begin(), occupied_[l + 1].end(), parents.begin(), parentOf);
    occupied_[l] = distinctSorted(std::move(parents));
  }

  // Nodes: the 8 children of every occupied node of the level above (of the root always).
  nodeCounts_.assign(L + 1, 0);
  nodeCounts_[0] = 1;
  std::size_t total = 8;
  for (std::size_t l = 1; l < L; ++l) total += 8 * occupied_[l].size();
  nodes_.reserve(total);
  const std::vector<std::uint32_t> rootOnly{0u};
  std::vector<std::uint32_t> children;
  for (std::size_t l = 1; l <= L; ++l) {
    const std::vector<std::uint32_t>& parents = l == 1 ? rootOnly : occupied_[l - 1];
    children.clear();
    children.reserve(parents.size() * 8);
    for (std::uint32_t p : parents)
      for (std::uint32_t c = 0; c < 8; ++c) children.push_back(childOf(p, c));
    std::sort(children.begin(), children.end());
    const std::uint32_t flag = l < L ? SVO_NODE_SUBDIVIDE : SVO_NODE_LEAF;
    const std::vector<std::uint32_t>& occ = occupied_[l];
    std::size_t k = 0;
    for (std::uint32_t c : children) {
      while (k < occ.size() && occ[k] < c) ++k;
      const bool isOccupied = k < occ.size() && occ[k] == c;
      nodes_.push_back(NodeRecord{std::uint8_t(l), c, isOccupied ? flag : 0u});
    }
    nodeCounts_[l] = children.size();
  }
}

std::size_t ReferenceOctree::nodeCount(int level) const {
  if (level < 0 || level > depth_) return 0;
  return nodeCounts_[std::size_t(level)];
}

std::size_t ReferenceOctree::occupiedCount(int level) const {
  if (level < 0 || level > voxelDepth()) return 0;
  return occupied_[std::size_t(level)].size();
}

const std::vector<std::uint32_t>& ReferenceOctree::occupied(int level) const {
  static const std::vector<std::uint32_t> kEmpty;
  if (level < 0 || level > voxelDepth()) return kEmpty;
  return occupied_[std::size_t(level)];
}

std::size_t ReferenceOctree::tileCount() const {
  std::size_t tiles = 1;
  for (int l = 1; l < depth_; ++l) tiles += occupiedCount(l);
  return tiles;
}

std::vector<std::size_t> ReferenceOctree::tilesPerLevel() const {
  std::vector<std::size_t> out(std::size_t(depth_), 0);
  out[0] = 1;
  for (int l = 1; l < depth_; ++l) out[std::size_t(l)] = occupiedCount(l);
  return out;
}

const ReferenceOctree::VoxelValue* ReferenceOctree::findVoxel(std::uint32_t position) const {
  const auto it =
      std::lower_bound(voxels_.begin(), voxels_.end(), position,
                       [](const VoxelValue& v, std::uint32_t p) { return v.position < p; });
  return it != voxels_.end() && it->position == position ? &*it : nullptr;
}

}  // namespace svo
