// Dynamic geometry in the dense store, the seed thesis's way: every update re-voxelizes the
// dynamic part into the grid and rebuilds what depends on it. The static part's slots and
// accumulated sums are kept; an update takes last frame's dynamic voxels out again (index and
// values 0), restores the static sums, adds the new dynamic fragments (new voxels get slots
// after the static ones), resolves every slot, and rebuilds the occupancy pyramid; the
// radiance (level 0 and the full mip chains) is rebuilt by the next frame's radiance pass
// anyway. The octree's DynamicOctree updates only what the dynamic content touches; the
// difference in cost is what `svo bench-octree` measures.
#pragma once

#include <cstdint>

#include "dense/DenseBuilder.h"
#include "dense/DenseStore.h"
#include "gl/Profiler.h"
#include "voxelize/VoxelizePass.h"

namespace svo {

struct DenseUpdateStats {
  std::uint32_t dynamicFragments = 0;
  std::uint32_t newVoxels = 0;  // dynamic voxels no static voxel holds
  std::uint32_t voxels = 0;     // occupied voxels after the update
  bool grew = false;            // the slot buffers were reallocated
};

class DenseDynamic {
 public:
  explicit DenseDynamic(const DenseBuilder& builder) : builder_(&builder) {}

  // Takes `store` (built with DenseBuildOptions::dynamic) as the static part: copies its sums.
  void setStatic(DenseStore& store);

  // Replaces the previous dynamic content by `dynamic` (pass "dense.update"). The list must be
  // on the store's grid (std::invalid_argument otherwise); needs setStatic first
  // (std::logic_error).
  DenseUpdateStats update(DenseStore& store, const FragmentList& dynamic, Profiler& profiler);

 private:
  const DenseBuilder* builder_;
  bool ready_ = false;
};

}  // namespace svo
