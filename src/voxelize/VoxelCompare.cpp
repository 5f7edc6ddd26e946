#include "voxelize/VoxelCompare.h"

#include <algorithm>
#include <cstdio>

#include "voxelize/VoxelSet.h"

namespace svo {

std::string VoxelComparison::summary() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "fragments gpu %zu cpu %zu | voxels gpu %zu cpu %zu both %zu | only gpu %zu "
                "(boundary %zu) only cpu %zu (boundary %zu) | unexplained %zu | boundary pairs "
                "cpu %zu",
                gpuFragments, cpuFragments, gpuVoxels, cpuVoxels, both, onlyGpu, boundaryOnlyGpu,
                onlyCpu, boundaryOnlyCpu, unexplained.size(), boundaryPairsCpu);
  return buf;
}

std::vector<std::uint32_t> distinctPositions(const std::vector<shared::VoxelFragment>& fragments) {
  std::vector<std::uint32_t> p(fragments.size());
  for (std::size_t i = 0; i < fragments.size(); ++i) p[i] = fragments[i].position;
  return distinctSorted(std::move(p));
}

namespace {

// Whether any triangle touches voxel `key` with the box grown by `epsilon`.
bool anyTouches(const std::vector<glm::vec3>& tris, std::uint32_t key, VoxelMode mode,
                float epsilon) {
  const glm::ivec3 v(shared::svoUnpackPosition(key));
  const glm::vec3 lo = glm::vec3(v) - glm::vec3(1.0f), hi = glm::vec3(v) + glm::vec3(2.0f);
  for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
    const glm::vec3 tmin = glm::min(tris[t], glm::min(tris[t + 1], tris[t + 2]));
    const glm::vec3 tmax = glm::max(tris[t], glm::max(tris[t + 1], tris[t + 2]));
    if (glm::any(glm::lessThan(tmax, lo)) || glm::any(glm::greaterThan(tmin, hi))) continue;
    if (triangleTouchesVoxel(tris[t], tris[t + 1], tris[t + 2], v, mode, epsilon)) return true;
  }
  return false;
}

}  // namespace

VoxelComparison compareWithReference(const std::vector<shared::VoxelFragment>& gpu,
                                     const ReferenceResult& cpu,
                                     const std::vector<glm::vec3>& gridTriangles, VoxelMode mode,
                                     float epsilon) {
  VoxelComparison c;
  c.gpuFragments = gpu.size();
  c.cpuFragments = cpu.fragments.size();
  const std::vector<std::uint32_t> gpuVoxels = distinctPositions(gpu);
  c.gpuVoxels = gpuVoxels.size();
  c.cpuVoxels = cpu.voxels.size();
  const SetDiff d = diffSorted(gpuVoxels, cpu.voxels);
  c.both = d.both;
  c.onlyGpu = d.onlyA.size();
  c.onlyCpu = d.onlyB.size();
  // Only on the GPU: boundary if some triangle touches the grown box.
  for (std::uint32_t key : d.onlyA) {
    if (anyTouches(gridTriangles, key, mode, epsilon)) {
      ++c.boundaryOnlyGpu;
    } else {
      c.unexplained.push_back(key);
    }
  }
  // Only on the CPU: boundary if no triangle touches the shrunk box.
  for (std::uint32_t key : d.onlyB) {
    if (!anyTouches(gridTriangles, key, mode, -epsilon)) {
      ++c.boundaryOnlyCpu;
    } else {
      c.unexplained.push_back(key);
    }
  }
  // Reference pairs that only touch within epsilon: the GPU may decide those either way.
  for (const ReferenceFragment& f : cpu.fragments) {
    const std::size_t t = std::size_t(f.triangle) * 3;
    const glm::ivec3 v(shared::svoUnpackPosition(f.position));
    if (!triangleTouchesVoxel(gridTriangles[t], gridTriangles[t + 1], gridTriangles[t + 2], v, mode,
                              -epsilon)) {
      ++c.boundaryPairsCpu;
    }
  }
  return c;
}

}  // namespace svo
