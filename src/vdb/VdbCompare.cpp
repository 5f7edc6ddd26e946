// Level-by-level comparison of two read-back .vdb files (no OpenVDB headers needed).
#include <algorithm>
#include <cmath>

#include "vdb/VdbExport.h"

namespace svo {

namespace {

double maxDiff(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = glm::abs(a - b);
  return double(std::max(d.x, std::max(d.y, d.z)));
}

VdbComparison compareLevel(const VdbLevel& a, const VdbLevel& b) {
  VdbComparison c;
  c.level = a.level;
  c.attributes = a.hasAttributes && b.hasAttributes;
  c.radiance = a.hasRadiance && b.hasRadiance;
  std::array<double, 4> sum{}, storedSum{};
  double radianceSum = 0.0, radianceStoredSum = 0.0, radianceB = 0.0;
  for (const auto& [key, va] : a.voxels) {
    const auto it = b.voxels.find(key);
    if (it == b.voxels.end()) {
      ++c.onlyA;
      continue;
    }
    ++c.both;
    if (!c.attributes) continue;
    const VdbVoxel& vb = it->second;
    const std::array<double, 4> err{
        maxDiff(va.albedo, vb.albedo), double(std::fabs(va.opacity - vb.opacity)),
        maxDiff(va.normal, vb.normal), maxDiff(va.emission, vb.emission)};
    const float wa = va.opacity, wb = vb.opacity;
    const std::array<double, 4> storedErr{
        maxDiff(va.albedo * wa, vb.albedo * wb), err[1],
        maxDiff((va.normal * 0.5f + 0.5f) * wa, (vb.normal * 0.5f + 0.5f) * wb),
        maxDiff(va.emission * wa, vb.emission * wb)};
    if (c.radiance) {
      const double e = maxDiff(va.radiance, vb.radiance);
      const double es = maxDiff(va.radiance * wa, vb.radiance * wb);
      radianceSum += e;
      radianceStoredSum += es;
      radianceB += double(std::max(vb.radiance.x, std::max(vb.radiance.y, vb.radiance.z)));
      c.radianceError.max = std::max(c.radianceError.max, e);
      c.radianceStored.max = std::max(c.radianceStored.max, es);
    }
    for (std::size_t i = 0; i < 4; ++i) {
      sum[i] += err[i];
      c.channels[i].max = std::max(c.channels[i].max, err[i]);
      storedSum[i] += storedErr[i];
      c.stored[i].max = std::max(c.stored[i].max, storedErr[i]);
    }
  }
  c.onlyB = b.voxels.size() - c.both;
  const std::size_t all = c.both + c.onlyA + c.onlyB;
  c.iou = all == 0 ? 1.0 : double(c.both) / double(all);
  if (c.both > 0) {
    for (std::size_t i = 0; i < 4; ++i) {
      c.channels[i].mean = sum[i] / double(c.both);
      c.stored[i].mean = storedSum[i] / double(c.both);
    }
    c.radianceError.mean = radianceSum / double(c.both);
    c.radianceStored.mean = radianceStoredSum / double(c.both);
    c.radianceMeanB = radianceB / double(c.both);
  }
  return c;
}

}  // namespace

std::vector<VdbComparison> compareVdb(const VdbFile& a, const VdbFile& b) {
  std::vector<VdbComparison> out;
  for (const VdbLevel& la : a.levels) {
    const auto it = std::find_if(b.levels.begin(), b.levels.end(),
                                 [&](const VdbLevel& lb) { return lb.level == la.level; });
    if (it != b.levels.end()) out.push_back(compareLevel(la, *it));
  }
  if (out.empty()) {
    throw VdbError(a.path.string() + " and " + b.path.string() + " share no octree level");
  }
  return out;
}

}  // namespace svo
