// The leaf write (shaders/brick_writer_accumulate.comp): every voxel fragment adds its
// albedo, opacity, normal and emission into its voxel's accumulator (8 per leaf) with
// integer atomics.
// Fixed-point integer sums make the mean exact to the fragments' own encodings and
// independent of fragment order. BorderTransfer then writes every leaf brick of the pool from
// the means of the leaves around it, read from these accumulators.
#pragma once

#include <vector>

#include "gl/ShaderLoader.h"
#include "octree/BrickPool.h"
#include "octree/Octree.h"
#include "gl/Profiler.h"
#include "voxelize/VoxelizePass.h"

namespace svo {

class BrickWriter {
 public:
  explicit BrickWriter(const gl::ShaderLibrary& shaders);

  // Needs the node pool and the bricks allocated; fills octree.leafAccumulators()
  // (SVO_ACCUMULATOR_WORDS ints per voxel, SVO_VOXELS_PER_LEAF voxels per brick), counts
  // the occupied voxels (Octree::voxelCount) and makes the pool's voxel map and its leaf
  // values (zero) with a slot for each occupied voxel (shaders/voxel_map.comp) or 8 per brick.
  // Every list's fragments go into the same accumulators (a static and a dynamic list, say).
  void run(Octree& octree, const std::vector<const FragmentList*>& lists, Profiler& profiler,
           VoxelSlots slots = VoxelSlots::Occupied);

  // A dynamic update's piece: adds (sign +1) or takes out again (sign -1) one list's
  // fragments in the existing accumulators.
  void accumulate(Octree& octree, const FragmentList& list, int sign);

 private:
  gl::Program accumulate_;
  gl::Program voxelMap_;
  gl::Buffer voxelCount_;  // one uint: the voxels the accumulations made occupied
};

}  // namespace svo
