// The CPU reference voxelizer. See docs/reference-voxelizer.md for the tests, the scan and
// why the scan finds exactly the voxels that testing the whole bounding box finds.
#include "voxelize/ReferenceVoxelizer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <thread>

#include "shared/tri_box_overlap.h"
#include "shared/voxel_fragment.h"

namespace svo {
namespace {

constexpr std::size_t kChunkTriangles = 256;

// Inclusive range of voxel indices.
struct IndexRange {
  int lo = 0;
  int hi = -1;
  [[nodiscard]] bool empty() const { return lo > hi; }
};

// Voxels i whose closed interval [i, i + 1] meets [mn, mx], clamped to [0, r - 1]: a value
// exactly on an integer touches the voxels on both sides of it. Computed in float like the
// bounding-box test of svoTriBoxOverlap (p >= min - 1, p <= max), so both agree on the grid.
IndexRange closedRange(float mn, float mx, int r) {
  float lo = std::max(std::ceil(mn) - 1.0f, 0.0f);
  float hi = std::min(std::floor(mx), float(r - 1));
  if (!(lo <= hi)) return {};
  return {int(lo), int(hi)};
}

// Same for a range computed in double (the plane over one column), already widened.
IndexRange closedRange(double mn, double mx, IndexRange clampTo) {
  double lo = std::max(std::ceil(mn) - 1.0, double(clampTo.lo));
  double hi = std::min(std::floor(mx), double(clampTo.hi));
  if (!(lo <= hi)) return {};
  return {int(lo), int(hi)};
}

bool usableNormal(const glm::vec3& n) {
  return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) &&
         (n.x != 0.0f || n.y != 0.0f || n.z != 0.0f);
}

// The dominant axis of n: the largest |n_i|, ties going to the lower axis (x before y
// before z), so the choice is deterministic.
int dominantAxis(const glm::vec3& n) {
  float ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (ax >= ay && ax >= az) return 0;
  if (ay >= az) return 1;
  return 2;
}

std::uint64_t fragmentKey(int x, int y, int z, std::uint32_t triangle) {
  std::uint32_t pos = shared::svoPackPosition(glm::uvec3(unsigned(x), unsigned(y), unsigned(z)));
  return (std::uint64_t(pos) << 32) | triangle;
}

// Every voxel of the triangle's (closed) bounding box goes through the exact test.
void voxelizeExhaustive(const shared::TriBoxSetup& s, const IndexRange box[3],
                        std::uint32_t triangle, std::vector<std::uint64_t>& out) {
  for (int z = box[2].lo; z <= box[2].hi; ++z) {
    for (int y = box[1].lo; y <= box[1].hi; ++y) {
      for (int x = box[0].lo; x <= box[0].hi; ++x) {
        if (shared::svoTriBoxOverlap(s, glm::vec3(float(x), float(y), float(z))) != 0u) {
          out.push_back(fragmentKey(x, y, z, triangle));
        }
      }
    }
  }
}

// Columns along the dominant axis d: for each column (u, w) of the bounding box, only the
// voxels that the triangle's plane can reach over the column's square go through the exact
// test. |n_d| >= |n_u|, |n_w|, so the plane rises by at most one voxel per step in u or w and
// a column holds a handful of candidates.
void voxelizeColumns(const shared::TriBoxSetup& s, const glm::vec3& a, float maxCoord,
                     const IndexRange box[3], std::uint32_t triangle,
                     std::vector<std::uint64_t>& out) {
  const int d = dominantAxis(s.n);
  const int u = (d + 1) % 3;
  const int w = (d + 2) % 3;
  // Plane n . (q - a) = 0 solved for q_d, in double from the same float normal the exact
  // test uses: q_d = a_d - su (q_u - a_u) - sw (q_w - a_w).
  const double nd = double(s.n[d]);
  const double su = double(s.n[u]) / nd;
  const double sw = double(s.n[w]) / nd;
  const double halfSpread = 0.5 * (std::abs(su) + std::abs(sw));
  // The exact test runs in float; widen the plane's range so that a voxel it accepts
  // through rounding is still a candidate. Extra candidates cost a test, never a voxel.
  // Its error grows with the size of the coordinates: about 1e-3 voxel at 1024.
  const double margin = 1.0e-2 + 1.0e-5 * double(maxCoord);
  int p[3];
  for (int iw = box[w].lo; iw <= box[w].hi; ++iw) {
    for (int iu = box[u].lo; iu <= box[u].hi; ++iu) {
      double centre = double(a[d]) - su * (double(iu) + 0.5 - double(a[u])) -
                      sw * (double(iw) + 0.5 - double(a[w]));
      IndexRange col =
          closedRange(centre - halfSpread - margin, centre + halfSpread + margin, box[d]);
      p[u] = iu;
      p[w] = iw;
      for (int id = col.lo; id <= col.hi; ++id) {
        p[d] = id;
        if (shared::svoTriBoxOverlap(s, glm::vec3(float(p[0]), float(p[1]), float(p[2]))) != 0u) {
          out.push_back(fragmentKey(p[0], p[1], p[2], triangle));
        }
      }
    }
  }
}

// LSD radix sort of 64-bit keys, one pass per byte that is not the same in every key (a
// 256^3 grid with 20 000 triangles needs about 6 of the 8 passes). Stable passes, so the
// result is the sorted order, as std::sort's but several times faster at 10^5..10^7 keys.
void radixSort(std::vector<std::uint64_t>& keys) {
  if (keys.size() < 2) return;
  std::uint64_t anyOne = 0, allOne = ~std::uint64_t(0);
  for (std::uint64_t k : keys) {
    anyOne |= k;
    allOne &= k;
  }
  const std::uint64_t varying = anyOne & ~allOne;
  std::vector<std::uint64_t> buffer(keys.size());
  for (int shift = 0; shift < 64; shift += 8) {
    if (((varying >> shift) & 0xffu) == 0) continue;
    std::size_t offsets[256] = {};
    for (std::uint64_t k : keys) ++offsets[(k >> shift) & 0xffu];
    std::size_t sum = 0;
    for (std::size_t& o : offsets) {
      const std::size_t c = o;
      o = sum;
      sum += c;
    }
    for (std::uint64_t k : keys) buffer[offsets[(k >> shift) & 0xffu]++] = k;
    keys.swap(buffer);
  }
}

void voxelizeTriangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, int resolution,
                      const ReferenceOptions& options, std::uint32_t triangle,
                      std::vector<std::uint64_t>& out) {
  const shared::TriBoxSetup s =
      shared::svoTriBoxSetup(a, b, c, 0.0f, 1.0f, static_cast<std::uint32_t>(options.mode));
  if (!usableNormal(s.n)) return;
  const glm::vec3 mn = glm::min(a, glm::min(b, c));
  const glm::vec3 mx = glm::max(a, glm::max(b, c));
  IndexRange box[3];
  for (int i = 0; i < 3; ++i) {
    box[i] = closedRange(mn[i], mx[i], resolution);
    if (box[i].empty()) return;
  }
  if (options.exhaustive) {
    voxelizeExhaustive(s, box, triangle, out);
  } else {
    const glm::vec3 far = glm::max(glm::abs(mn), glm::abs(mx));
    voxelizeColumns(s, a, std::max({far.x, far.y, far.z, 1.0f}), box, triangle, out);
  }
}

}  // namespace

ReferenceResult voxelizeReference(const std::vector<glm::vec3>& gridTriangles, int resolution,
                                  const ReferenceOptions& options) {
  if (resolution < 1 || resolution > 1024) {
    throw std::invalid_argument("voxelizeReference: resolution " + std::to_string(resolution) +
                                " is outside [1, 1024] (10 bits per axis)");
  }
  if (gridTriangles.size() % 3 != 0) {
    throw std::invalid_argument("voxelizeReference: " + std::to_string(gridTriangles.size()) +
                                " vertices is not a multiple of 3");
  }
  const std::size_t triangleCount = gridTriangles.size() / 3;
  if (triangleCount > std::size_t(UINT32_MAX)) {
    throw std::invalid_argument("voxelizeReference: more than 2^32 - 1 triangles");
  }
  const std::size_t chunkCount = (triangleCount + kChunkTriangles - 1) / kChunkTriangles;
  std::size_t threads = options.threads > 0 ? std::size_t(options.threads)
                                            : std::size_t(std::thread::hardware_concurrency());
  threads = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(chunkCount, 1));

  // Each thread sorts the (position << 32 | triangle) keys it produced; the sorted runs are
  // then merged. Sorted keys are the (position, triangle) order whichever thread produced a
  // fragment, so the result does not depend on the thread count or the scheduling.
  std::vector<std::vector<std::uint64_t>> runs(threads);
  std::atomic<std::size_t> nextChunk{0};
  auto work = [&](std::size_t t) {
    std::vector<std::uint64_t>& out = runs[t];
    for (;;) {
      const std::size_t chunk = nextChunk.fetch_add(1, std::memory_order_relaxed);
      if (chunk >= chunkCount) break;
      const std::size_t end = std::min(triangleCount, (chunk + 1) * kChunkTriangles);
      for (std::size_t tri = chunk * kChunkTriangles; tri < end; ++tri) {
        voxelizeTriangle(gridTriangles[3 * tri], gridTriangles[3 * tri + 1],
                         gridTriangles[3 * tri + 2], resolution, options,
                         static_cast<std::uint32_t>(tri), out);
      }
    }
    radixSort(out);
  };
  if (threads == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(work, t);
    for (std::thread& th : pool) th.join();
  }
  while (runs.size() > 1) {
    std::vector<std::vector<std::uint64_t>> merged((runs.size() + 1) / 2);
    for (std::size_t i = 0; i < runs.size(); i += 2) {
      if (i + 1 == runs.size()) {
        merged[i / 2] = std::move(runs[i]);
        continue;
      }
      merged[i / 2].resize(runs[i].size() + runs[i + 1].size());
      std::merge(runs[i].begin(), runs[i].end(), runs[i + 1].begin(), runs[i + 1].end(),
                 merged[i / 2].begin());
    }
    runs = std::move(merged);
  }
  const std::vector<std::uint64_t>& keys = runs.front();

  ReferenceResult result;
  result.fragments.resize(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::uint32_t pos = static_cast<std::uint32_t>(keys[i] >> 32);
    result.fragments[i] = {pos, static_cast<std::uint32_t>(keys[i] & 0xffffffffu)};
    if (result.voxels.empty() || result.voxels.back() != pos) result.voxels.push_back(pos);
  }
  return result;
}

bool triangleTouchesVoxel(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                          const glm::ivec3& voxel, VoxelMode mode, float epsilon) {
  // Test in the voxel's own frame (the voxel becomes [0, 1]^3): far from the origin a
  // grid coordinate has too few bits left to hold a 1e-5 shift of the box.
  const glm::vec3 o(voxel);
  const shared::TriBoxSetup s = shared::svoTriBoxSetup(
      a - o, b - o, c - o, -epsilon, 1.0f + 2.0f * epsilon, static_cast<std::uint32_t>(mode));
  if (!usableNormal(s.n)) return false;
  return shared::svoTriBoxOverlap(s, glm::vec3(0.0f)) != 0u;
}

}  // namespace svo
