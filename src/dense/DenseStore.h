// The dense store: the baseline of the seed thesis (Dinse 2015) behind the same cone tracer
// as the octree. Dense 3D textures on the N^3 grid of the octree's leaves (N = 2^D), filled
// from the same voxel fragment list: albedo, normal and emission at level 0, six directional
// radiance textures with full mip chains (rgb premultiplied radiance, a directional opacity),
// and an occupancy pyramid for empty-space skipping. The layout is in shaders/shared/dense.h,
// the passes in DenseBuilder (fill), DenseRadiance (light injection, pre-integration) and
// DenseDynamic (dynamic geometry); docs/dense.md explains the choices and the memory.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl/Handles.h"
#include "report/MemoryReport.h"
#include "voxelize/Grid.h"

namespace svo {

// A dense store that does not fit (the driver's 3D texture size, or a byte limit): names the
// bytes it needs and the deepest level that fits.
class DenseAllocationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DenseStore {
  Grid grid;
  gl::Texture index;                    // R32UI, level 0: 0 empty, else 1 + slot
  gl::Texture albedo;                   // RGBA8, level 0: albedo * opacity, opacity
  gl::Texture normal;                   // RGBA8, level 0: (n * 0.5 + 0.5) * opacity, opacity
  gl::Texture emission;                 // RGBA16F, level 0: radiance * opacity, opacity
  std::array<gl::Texture, 6> radiance;  // RGBA16F, D + 1 levels: X+, X-, Y+, Y-, Z+, Z-
  gl::Texture occupancy;                // R8UI, D + 1 levels (shaders/shared/dense.h)
  gl::Buffer voxels;                    // uint count, then the packed position per slot
  gl::Buffer accumulators;              // SVO_ACCUMULATOR_WORDS ints per slot (fill, dynamic)
  gl::Buffer injection;                 // SVO_INJECTION_WORDS per slot
  gl::Buffer staticAccumulators;        // dynamic geometry: the static part's sums
  std::uint32_t slotCapacity = 0;       // slots the voxel list holds
  std::uint32_t voxelCount = 0;         // occupied voxels (slots in use)
  std::uint32_t staticCount = 0;        // slots of the static part (dynamic geometry)
  bool radianceStale = true;            // level 0 of the radiance must be cleared first

  [[nodiscard]] int depth() const { return grid.depth; }
  [[nodiscard]] int resolution() const { return grid.resolution(); }
  [[nodiscard]] int levels() const { return grid.depth + 1; }
  [[nodiscard]] explicit operator bool() const { return bool(index); }
};

// Texels of one texture of 2^depth per axis with levels 0..depth (a full mip chain):
// (8^(depth + 1) - 1) / 7.
[[nodiscard]] std::uint64_t mipChainTexels(int depth);

// What the dense store allocates, from the formulas (bytes per texel of shaders/shared/dense.h,
// mipChainTexels) for depth D and the slot counts: one figure per texture and buffer, used =
// allocated for the textures (a dense grid is all in use), the slots in use for the buffers.
// `accumulators`: whether the sums are kept (dynamic geometry); `staticSlots` of them twice.
std::vector<PoolFigure> denseFormulaFigures(int depth, std::uint64_t slotCapacity,
                                            std::uint64_t voxelCount, bool accumulators,
                                            std::uint64_t staticSlots);

// The same figures measured from the GL objects: each texture's levels as the driver reports
// them (size and component bits, glGetTextureLevelParameteriv), each buffer's size.
std::vector<PoolFigure> denseMeasuredFigures(const DenseStore& store);

// The formula's total for a store of `depth` that fits `slots` voxels: what build() checks
// against its limit before allocating.
std::uint64_t denseStoreBytes(int depth, std::uint64_t slots, bool accumulators);

}  // namespace svo
