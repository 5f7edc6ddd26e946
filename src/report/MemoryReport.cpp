#include "report/MemoryReport.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "report/Chart.h"

namespace svo {

std::uint64_t totalAllocated(const std::vector<PoolFigure>& figures) {
  std::uint64_t sum = 0;
  for (const PoolFigure& p : figures) sum += p.allocatedBytes;
  return sum;
}
namespace {

constexpr double kMiB = 1024.0 * 1024.0;
constexpr int kSeedTextures = 6;

const char* const kResolutionMeaning =
    "R = 2^depth voxels per axis (the octree's leaves hold 2x2x2 of them); the dense grids "
    "compared have R^3 texels at level 0, one per voxel (docs/resolution.md)";
const char* const kFormulaSingle =
    "single mipmapped RGBA8 3D texture: sum_{k=0}^{depth} 4 * (R >> k)^3 bytes "
    "= 4 * (8^(depth+1) - 1) / 7, approximately 8/7 * 4 * R^3";
const char* const kFormulaSeed =
    "seed thesis layout: 6 directional RGBA8 3D textures, each with a full mip pyramid: "
    "6 * sum_{k=0}^{depth} 4 * (R >> k)^3 bytes, approximately 6 * 8/7 * 4 * R^3";
const char* const kFormulaComputedOnly =
    "a dense figure is computed only (by formula, not allocatable) when the layout's total bytes "
    "exceed allocatable_bytes";

std::string mib(std::uint64_t bytes) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3f", double(bytes) / kMiB);
  return buffer;
}

std::string ratio(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

// Pool names in the order of first appearance over all rows.
std::vector<std::string> poolNames(const std::vector<MemoryRow>& rows) {
  std::vector<std::string> names;
  for (const MemoryRow& row : rows) {
    for (const PoolFigure& pool : row.pools) {
      if (std::find(names.begin(), names.end(), pool.name) == names.end()) {
        names.push_back(pool.name);
      }
    }
  }
  return names;
}

const PoolFigure* findPool(const MemoryRow& row, const std::string& name) {
  for (const PoolFigure& pool : row.pools) {
    if (pool.name == name) return &pool;
  }
  return nullptr;
}

std::string resolutionText(int depth) {
  return std::to_string(std::uint64_t(1) << depth) + "^3";
}

void checkDepth(int depth) {
  if (depth < 0 || depth > kMemoryReportMaxDepth) {
    throw std::invalid_argument("memory report: depth " + std::to_string(depth) +
                                " not in range 0 to " + std::to_string(kMemoryReportMaxDepth));
  }
}

// Sparse-to-dense ratio, or a negative value when there is no sparse figure to compare with.
double denseToSparse(const MemoryRow& row, std::uint64_t denseBytes) {
  const std::uint64_t sparse = row.totalAllocated();
  if (!row.measured || sparse == 0) return -1.0;
  return double(denseBytes) / double(sparse);
}

}  // namespace

std::uint64_t MemoryRow::totalAllocated() const {
  std::uint64_t sum = 0;
  for (const PoolFigure& pool : pools) sum += pool.allocatedBytes;
  return sum;
}

std::uint64_t MemoryRow::denseMeasuredBytes() const {
  std::uint64_t sum = 0;
  for (const PoolFigure& pool : densePools) sum += pool.allocatedBytes;
  return sum;
}

std::uint64_t MemoryRow::totalUsed() const {
  std::uint64_t sum = 0;
  for (const PoolFigure& pool : pools) sum += pool.usedBytes;
  return sum;
}

std::uint64_t mipmappedRgba8Bytes(int depth) {
  checkDepth(depth);
  const std::uint64_t r = std::uint64_t(1) << depth;
  std::uint64_t bytes = 0;
  for (int k = 0; k <= depth; ++k) {
    const std::uint64_t side = r >> k;
    bytes += 4 * side * side * side;
  }
  return bytes;
}

DenseFigures denseGridBytes(int depth, std::uint64_t allocatableBytes) {
  DenseFigures dense;
  dense.singleMipmappedBytes = mipmappedRgba8Bytes(depth);
  dense.seedLayoutBytes = kSeedTextures * dense.singleMipmappedBytes;
  dense.seedComputedOnly = dense.seedLayoutBytes > allocatableBytes;
  dense.singleComputedOnly = dense.singleMipmappedBytes > allocatableBytes;
  return dense;
}

std::string memoryTable(const std::vector<MemoryRow>& rows, std::uint64_t allocatableBytes) {
  const std::vector<std::string> names = poolNames(rows);

  // Cells first, then widths from the longest cell of each column.
  std::vector<std::string> header = {"scene", "depth", "R"};
  for (const std::string& name : names) {
    header.push_back(name + " alloc");
    header.push_back(name + " used");
  }
  for (const char* h : {"total alloc", "total used", "peak", "plan", "B/voxel", "dense (a)",
                        "dense (b)", "(a)/alloc", "dense store", "formula", "store/alloc"}) {
    header.emplace_back(h);
  }

  std::vector<std::vector<std::string>> cells;
  bool anyComputed = false;
  for (const MemoryRow& row : rows) {
    const DenseFigures dense = denseGridBytes(row.depth, allocatableBytes);
    std::vector<std::string> line = {row.scene, std::to_string(row.depth),
                                     resolutionText(row.depth)};
    for (const std::string& name : names) {
      const PoolFigure* pool = row.measured ? findPool(row, name) : nullptr;
      line.push_back(pool != nullptr ? mib(pool->allocatedBytes) : "-");
      line.push_back(pool != nullptr ? mib(pool->usedBytes) : "-");
    }
    line.push_back(row.measured ? mib(row.totalAllocated()) : "-");
    line.push_back(row.measured ? mib(row.totalUsed()) : "-");
    line.push_back(row.plannedPeakBytes > 0 ? mib(row.plannedPeakBytes) : "-");
    line.push_back(!row.measured ? "-" : row.planAgrees ? "=" : "differs");
    line.push_back(row.measured && row.voxels > 0
                       ? ratio(double(row.totalAllocated()) / double(row.voxels))
                       : "-");
    line.push_back(mib(dense.seedLayoutBytes) + (dense.seedComputedOnly ? "*" : " "));
    line.push_back(mib(dense.singleMipmappedBytes) + (dense.singleComputedOnly ? "*" : " "));
    const double r = denseToSparse(row, dense.seedLayoutBytes);
    line.push_back(r < 0.0 ? "-" : ratio(r));
    line.push_back(row.denseMeasured ? mib(row.denseMeasuredBytes()) : "-");
    line.push_back(row.denseFormulaBytes == 0
                       ? "-"
                       : mib(row.denseFormulaBytes) + (row.denseMeasured ? " " : "*"));
    line.push_back(row.denseMeasured && row.measured && row.totalAllocated() > 0
                       ? ratio(double(row.denseMeasuredBytes()) / double(row.totalAllocated()))
                       : "-");
    anyComputed = anyComputed || dense.seedComputedOnly || dense.singleComputedOnly ||
                  (row.denseFormulaBytes > 0 && !row.denseMeasured);
    cells.push_back(std::move(line));
  }

  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& line : cells) width[c] = std::max(width[c], line[c].size());
  }
  const auto formatLine = [&](const std::vector<std::string>& line) {
    std::string out;
    for (std::size_t c = 0; c < line.size(); ++c) {
      const std::string pad(width[c] - line[c].size(), ' ');
      if (c > 0) out += "  ";
      out += c == 0 ? line[c] + pad : pad + line[c];  // scene left, numbers right
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out + "\n";
  };

  std::string out =
      "Memory in MiB (2^20 bytes); R = 2^depth voxels per axis (docs/resolution.md)\n";
  out += formatLine(header);
  std::size_t total = 0;
  for (std::size_t w : width) total += w;
  out += std::string(total + 2 * (width.size() - 1), '-') + "\n";
  for (const auto& line : cells) out += formatLine(line);
  out += "* computed by formula only: larger than the allocatable limit of " +
         mib(allocatableBytes) + " MiB, not allocated" +
         (anyComputed ? "" : " (no value in this table)") + "\n";
  out +=
      "dense (a): 6 directional RGBA8 3D textures with full mips (seed thesis layout); "
      "dense (b): one mipmapped RGBA8 3D texture\n";
  out +=
      "per texture: sum_{k=0}^{depth} 4*(R>>k)^3 bytes ~ 8/7 * 4 * R^3; "
      "(a)/alloc = dense (a) / sparse total allocated\n";
  out +=
      "total: every octree pool a frame keeps (nodes, neighbours, node "
      "positions, the opacity bricks, the leaf values, the six radiance directions and the injection "
      "sums); peak: the most the build or a frame holds at once (the build's leaf "
      "accumulators included), as planned before the build; plan: '=' when every pool "
      "as allocated equals the plan (src/octree/OctreePlan.h); B/voxel: total alloc per "
      "occupied voxel\n";
  out +=
      "dense store: the seed-layout store as built (docs/dense.md: six RGBA16F radiance mip "
      "chains, occupancy pyramid, voxel maps, slots), measured from its GL objects; formula: "
      "its formulas for the same slots (they must agree); store/alloc: dense store / sparse "
      "total allocated\n";
  for (const MemoryRow& row : rows) {
    if (!row.measured || !row.note.empty()) {
      out += "note: " + row.scene + " depth " + std::to_string(row.depth) + ": " +
             (row.measured ? "" : "sparse figures not measured") +
             (!row.measured && !row.note.empty() ? ": " : "") + row.note + "\n";
    }
    if (!row.denseNote.empty()) {
      out += "note: " + row.scene + " depth " + std::to_string(row.depth) +
             ": dense store: " + row.denseNote + "\n";
    }
  }
  return out;
}

std::string memoryJson(const std::vector<MemoryRow>& rows, std::uint64_t allocatableBytes) {
  nlohmann::json doc;
  doc["resolution_meaning"] = kResolutionMeaning;
  doc["allocatable_bytes"] = allocatableBytes;
  doc["formulas"] = {{"dense_single_mipmapped", kFormulaSingle},
                     {"dense_seed_layout", kFormulaSeed},
                     {"computed_only", kFormulaComputedOnly},
                     {"allocated", "GPU storage reserved for the pool"},
                     {"used", "the part of the pool holding live fragments, nodes or bricks"}};
  nlohmann::json out = nlohmann::json::array();
  for (const MemoryRow& row : rows) {
    const DenseFigures dense = denseGridBytes(row.depth, allocatableBytes);
    nlohmann::json j;
    j["scene"] = row.scene;
    j["depth"] = row.depth;
    j["resolution"] = std::uint64_t(1) << row.depth;
    j["measured"] = row.measured;
    j["note"] = row.note;
    nlohmann::json pools = nlohmann::json::array();
    for (const PoolFigure& pool : row.pools) {
      pools.push_back({{"name", pool.name},
                       {"allocated_bytes", pool.allocatedBytes},
                       {"used_bytes", pool.usedBytes},
                       {"bytes_per_voxel",
                        row.voxels > 0 ? nlohmann::json(double(pool.allocatedBytes) /
                                                        double(row.voxels))
                                       : nlohmann::json(nullptr)}});
    }
    j["pools"] = std::move(pools);
    j["total_allocated_bytes"] = row.totalAllocated();
    j["total_used_bytes"] = row.totalUsed();
    j["voxels"] = row.voxels;
    j["occupied_per_level"] = row.occupied;
    j["bytes_per_voxel"] = row.measured && row.voxels > 0
                               ? nlohmann::json(double(row.totalAllocated()) / double(row.voxels))
                               : nlohmann::json(nullptr);
    j["planned_peak_bytes"] = row.plannedPeakBytes;
    j["plan_agrees"] = row.planAgrees;
    j["dense_seed_layout_bytes"] = dense.seedLayoutBytes;
    j["dense_seed_layout_computed_only"] = dense.seedComputedOnly;
    j["dense_single_mipmapped_bytes"] = dense.singleMipmappedBytes;
    j["dense_single_mipmapped_computed_only"] = dense.singleComputedOnly;
    const double r = denseToSparse(row, dense.seedLayoutBytes);
    j["ratio_dense_seed_to_sparse_allocated"] =
        r < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(r);
    nlohmann::json densePools = nlohmann::json::array();
    for (const PoolFigure& pool : row.densePools) {
      densePools.push_back({{"name", pool.name},
                            {"allocated_bytes", pool.allocatedBytes},
                            {"used_bytes", pool.usedBytes}});
    }
    j["dense_store"] = {
        {"measured", row.denseMeasured},
        {"pools", std::move(densePools)},
        {"measured_bytes", row.denseMeasuredBytes()},
        {"formula_bytes", row.denseFormulaBytes},
        {"agree", row.denseMeasured && row.denseMeasuredBytes() == row.denseFormulaBytes},
        {"note", row.denseNote}};
    out.push_back(std::move(j));
  }
  doc["rows"] = std::move(out);
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void writeMemoryChart(const std::filesystem::path& png, const std::vector<MemoryRow>& rows,
                      std::uint64_t allocatableBytes) {
  BarChart chart;
  chart.title = "Memory: sparse octree vs dense grid";
  chart.yLabel = "MiB (log)";
  chart.footnote = "hatched: computed by formula only, above the allocatable limit";
  chart.series = {{"sparse allocated", {46, 110, 190}},
                  {"sparse used", {60, 160, 80}},
                  {"dense (a) 6 dir. + mips", {220, 120, 30}},
                  {"dense (b) 1 tex + mips", {150, 70, 160}},
                  {"dense store", {200, 40, 60}}};
  for (const MemoryRow& row : rows) {
    const DenseFigures dense = denseGridBytes(row.depth, allocatableBytes);
    ChartGroup group;
    group.label = row.scene + "\nD" + std::to_string(row.depth) + " " + resolutionText(row.depth) +
                  (row.measured ? "" : "\n(not built)");
    const double allocated = row.measured ? double(row.totalAllocated()) / kMiB : 0.0;
    const double used = row.measured ? double(row.totalUsed()) / kMiB : 0.0;
    group.bars = {
        {allocated, false},
        {used, false},
        {double(dense.seedLayoutBytes) / kMiB, dense.seedComputedOnly},
        {double(dense.singleMipmappedBytes) / kMiB, dense.singleComputedOnly},
        {double(row.denseMeasured ? row.denseMeasuredBytes() : row.denseFormulaBytes) / kMiB,
         !row.denseMeasured}};
    chart.groups.push_back(std::move(group));
  }
  writeBarChart(png, chart);
}

}  // namespace svo
