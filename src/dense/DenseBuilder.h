// The dense store's fill from voxel fragment lists (shaders/dense_*.comp), the same lists the
// octree is built from: mark each fragment's voxel and hand out one slot per occupied voxel,
// add the fragments to their slot's accumulator with the octree leaf write's integer sums,
// resolve the means into level 0 of the albedo, normal and emission textures, and build the
// occupancy pyramid for empty-space skipping. The radiance passes are DenseRadiance's.
#pragma once

#include <cstdint>
#include <vector>

#include "dense/DenseStore.h"
#include "gl/ShaderLoader.h"
#include "gl/Profiler.h"
#include "voxelize/VoxelizePass.h"

namespace svo {

struct DenseBuildOptions {
  // Bytes the store may take (all textures and buffers); 0: no limit beyond the driver's 3D
  // texture size. Checked against the formula before anything is allocated.
  std::uint64_t limitBytes = 0;
  // Keep the accumulators and room for `extraSlots` more voxels (dynamic geometry); without
  // it the buffers are trimmed to the occupied voxels once the fill is done.
  bool dynamic = false;
  std::uint32_t extraSlots = 0;
};

class DenseBuilder {
 public:
  explicit DenseBuilder(const gl::ShaderLibrary& shaders);

  // A store for `grid`, filled from every list (pass "dense.fill"). Throws DenseAllocationError
  // naming the bytes and the deepest level that fits when the store is too large, and
  // std::invalid_argument naming the list when a list's grid is not `grid`.
  DenseStore build(const Grid& grid, const std::vector<const FragmentList*>& lists,
                   Profiler& profiler, const DenseBuildOptions& options = {}) const;

  // The steps, for DenseDynamic. mark() hands out slots to the list's new voxels and returns
  // the slot count (one readback); it throws std::runtime_error on an overflow of the slots.
  std::uint32_t mark(DenseStore& store, const FragmentList& list) const;
  // Index entries of slots [first, store.voxelCount); with `clear`, index and values 0.
  void assignSlots(DenseStore& store, std::uint32_t first, bool clear) const;
  void accumulate(DenseStore& store, const FragmentList& list) const;
  // Level 0 of albedo, normal, emission and occupancy from every slot's accumulator (the
  // occupancy's level 0 is cleared first).
  void resolve(DenseStore& store) const;
  // The occupancy pyramid's other levels and every level's near bit, from level 0.
  void occupancy(DenseStore& store, Profiler& profiler) const;

 private:
  gl::Program mark_, slot_, accumulate_, resolve_, occupancy_;
};

// Binds the slot list (SVO_BIND_DENSE_VOXELS) and sets the slot uniforms every dense pass reads.
void bindDenseSlots(const gl::Program& program, const DenseStore& store);

}  // namespace svo
