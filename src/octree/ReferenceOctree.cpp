#include "octree/ReferenceOctree.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

// The leaf write's sums (lib/brick_leaf.glsl, leafAccumulate), in the same integers.
struct Accumulator {
  std::int64_t albedo[3] = {0, 0, 0};    // each fragment's rgb in 1/255 times its coverage, rounded
  std::int64_t coverage = 0;             // the fragments' coverage (albedo alpha) in 1/255
  std::int64_t normal[3] = {0, 0, 0};    // snorm8 xyz times coverage (in 1/255) / 16, rounded
  std::int64_t emission[3] = {0, 0, 0};  // in 1/SVO_EMISSION_SCALE times coverage, rounded
  std::uint32_t count = 0;
  std::int64_t emitting = 0;  // the emitting fragments' coverage in 1/255

  void add(const shared::VoxelFragment& f) {
    const int w = int(f.albedo >> 24u);
    const glm::vec3 e = shared::svoUnpackRgb9e5(f.emission);
    bool emits = false;
    for (int i = 0; i < 3; ++i) {
      const int a = int((f.albedo >> (8u * unsigned(i))) & 255u);
      const int n = int(std::int8_t(std::uint8_t((f.normal >> (8u * unsigned(i))) & 255u)));
      // GLSL round() may round halves either way; the fixed-point values are far from halves.
      const int fixedPoint = int(std::round(e[i] * SVO_EMISSION_SCALE));
      emits = emits || fixedPoint > 0;
      albedo[i] += (a * w + 127) / 255;
      normal[i] += (n < 0 ? -1 : 1) * ((std::abs(n) * w + 8) / 16);
      emission[i] += (fixedPoint * w + 127) / 255;
    }
    coverage += w;
    ++count;
    if (emits) emitting += w;
  }

  ReferenceOctree::VoxelValue mean(std::uint32_t position) const {
    ReferenceOctree::VoxelValue v;
    v.position = position;
    v.fragments = count;
    // As leafMeanAt: opacity the coverage, at most 1; albedo the coverage-weighted mean;
    // emission over the emitters' coverage, no less than one voxel, then unpremultiplied.
    v.opacity = float(std::min(double(coverage) / 255.0, 1.0));
    const double weight = double(std::max<std::int64_t>(coverage, 1));
    const double emitters = std::max(double(emitting) / 255.0, 1.0);
    for (int i = 0; i < 3; ++i) {
      v.albedo[i] = float(double(albedo[i]) / weight);
      v.emission[i] =
          v.opacity > 0.0f
              ? float(double(emission[i]) / (double(SVO_EMISSION_SCALE) * emitters) / double(v.opacity))
              : 0.0f;
    }
    const double nx = double(normal[0]), ny = double(normal[1]), nz = double(normal[2]);
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (len > 0.0) v.normal = glm::vec3(float(nx / len), float(ny / len), float(nz / len));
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
