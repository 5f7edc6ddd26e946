// The GPU voxelization of Crassin & Green 2012: all triangles are drawn into a framebuffer
// with no attachments at R x R, each projected along its dominant axis, and the fragment
// stage appends one voxel fragment per (triangle, voxel) overlap to a fragment list. A
// counting pass sizes the list exactly; the writing pass fills it.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "gl/Profiler.h"
#include "geometry/GpuGeometry.h"
#include "voxelize/Grid.h"
#include "voxelize/ReferenceVoxelizer.h"
#include "shared/voxel_fragment.h"

namespace svo {

struct FragmentList {
  gl::Buffer buffer;          // VoxelFragment[count], std430
  std::uint32_t count = 0;    // fragments written (== the counting pass's count)
  std::uint32_t counted = 0;  // fragments the counting pass found
  Grid grid;
  VoxelMode mode = VoxelMode::Conservative;

  [[nodiscard]] std::size_t bytes() const {
    return std::size_t(count) * sizeof(shared::VoxelFragment);
  }
  [[nodiscard]] std::vector<shared::VoxelFragment> download() const;
};

class VoxelizePass {
 public:
  explicit VoxelizePass(const gl::ShaderLibrary& shaders);

  // Voxelizes `geometry` into a new fragment list sized to it. Throws GlError naming the
  // pass on a GL error, and std::runtime_error naming the bytes when the list cannot be
  // allocated.
  FragmentList run(const GpuGeometry& geometry, const Grid& grid, VoxelMode mode,
                   Profiler& profiler);

  // Tests only: when non-zero and below the counted fragments, the list is made this many
  // fragments long, with a guard of kGuardFragments after it filled with a pattern, so that a
  // test can force the writing pass past the list's end: run must then throw, naming both
  // counts, with the guard intact (the shader's bound check held).
  std::uint32_t capacityForTest = 0;
  static constexpr std::uint32_t kGuardFragments = 64;

 private:
  void draw(const GpuGeometry& geometry, const Grid& grid, VoxelMode mode, std::uint32_t capacity,
            bool write);
  // Three builds of the same shaders: the counting pass (no writing code), the conservative
  // writing pass (with the voxels' coverage) and the thin one (coverage 1, its code left out).
  gl::Program count_;
  gl::Program writeConservative_;
  gl::Program writeThin_;
  gl::Framebuffer framebuffer_;
  gl::Buffer params_;
  gl::Buffer counter_;
};

}  // namespace svo
