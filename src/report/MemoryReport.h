// Memory report: the sparse octree's pools (measured by the caller) against a dense grid at the
// same effective resolution, as a text table, JSON and a PNG bar chart. See docs/memory.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace svo {

// One GPU storage area of the sparse structure.
struct PoolFigure {
  std::string name;                  // "fragment list", "node pool", "brick pool albedo", ...
  std::uint64_t allocatedBytes = 0;  // GPU storage reserved
  std::uint64_t usedBytes = 0;       // the part holding live fragments / nodes / bricks
};

// Total allocated bytes of a figure list.
std::uint64_t totalAllocated(const std::vector<PoolFigure>& figures);

struct MemoryRow {
  std::string scene;
  int depth = 0;  // resolution R = 2^depth leaf voxels per axis (docs/resolution.md)
  std::vector<PoolFigure> pools;
  bool measured = true;  // false: the sparse figures could not be built; dense figures only
  std::string note;      // e.g. why the row is not measured
  // Occupied leaf voxels (cells of level `depth`): the denominator of bytes per voxel.
  std::uint64_t voxels = 0;
  std::vector<std::uint64_t> occupied;  // occupied cells per level, [0] = the root .. [depth]
  // The plan's figures for the same scene and depth (src/octree/OctreePlan.h), made before the
  // build: its peak (build or frame) and whether every pool's allocation equals the plan's.
  std::uint64_t plannedPeakBytes = 0;
  bool planAgrees = false;
  // The dense store as built (src/dense, docs/dense.md): its textures and buffers measured
  // from the GL objects (densePools, when denseMeasured) and the formulas' total for the same
  // slot counts (denseFormulaBytes, also when it was not built: then for the fragment count).
  std::vector<PoolFigure> densePools;
  bool denseMeasured = false;
  std::uint64_t denseFormulaBytes = 0;
  std::string denseNote;  // why it was not built

  [[nodiscard]] std::uint64_t denseMeasuredBytes() const;
  [[nodiscard]] std::uint64_t totalAllocated() const;
  [[nodiscard]] std::uint64_t totalUsed() const;
};

// A dense grid of R = 2^depth texels per axis in two layouts:
//  (a) the seed thesis's: six directional RGBA8 3D textures, each with a full mip pyramid;
//  (b) a single mipmapped RGBA8 3D texture.
// Per texture: sum_{k=0}^{depth} 4 * (R >> k)^3 bytes = 4 * (8^(depth+1) - 1) / 7, about
// 8/7 * 4 * R^3. A layout is "computed only" when its total exceeds `allocatableBytes`: the
// figure comes from the formula, such a grid could not be allocated.
struct DenseFigures {
  std::uint64_t seedLayoutBytes = 0;
  std::uint64_t singleMipmappedBytes = 0;
  bool seedComputedOnly = false;
  bool singleComputedOnly = false;
};

inline constexpr int kMemoryReportMaxDepth = 16;

// Exact bytes of one mipmapped RGBA8 3D texture of 2^depth texels per axis.
// Throws std::invalid_argument when depth is outside 0..kMemoryReportMaxDepth.
[[nodiscard]] std::uint64_t mipmappedRgba8Bytes(int depth);
[[nodiscard]] DenseFigures denseGridBytes(int depth, std::uint64_t allocatableBytes);

// Fixed-width text table: scene, depth, R, allocated/used per pool (MiB, 3 decimals), totals,
// dense (a), dense (b) and the ratio dense (a) / sparse total allocated. Values computed by
// formula only are marked '*', explained by a legend line.
[[nodiscard]] std::string memoryTable(const std::vector<MemoryRow>& rows,
                                      std::uint64_t allocatableBytes);

// JSON (2-space indent): every figure in bytes, the formulas as strings, "resolution_meaning".
[[nodiscard]] std::string memoryJson(const std::vector<MemoryRow>& rows,
                                     std::uint64_t allocatableBytes);

// PNG bar chart, one group per row: sparse total allocated, sparse total used, dense (a),
// dense (b) on a log10 MiB axis; computed-only dense bars hatched. Atomic write; throws
// OutputError naming the path.
void writeMemoryChart(const std::filesystem::path& png, const std::vector<MemoryRow>& rows,
                      std::uint64_t allocatableBytes);

}  // namespace svo
