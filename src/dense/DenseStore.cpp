#include "dense/DenseStore.h"

#include "gl/TextureMemory.h"

#include "shared/brick.h"
#include "shared/dense.h"
#include "shared/radiance.h"

namespace svo {

std::uint64_t mipChainTexels(int depth) {
  std::uint64_t texels = 0;
  for (int k = 0; k <= depth; ++k) {
    const std::uint64_t n = std::uint64_t(1) << (depth - k);
    texels += n * n * n;
  }
  return texels;
}

namespace {

constexpr std::uint64_t kSlotBytes = 4;  // one packed position per slot
constexpr std::uint64_t kAccumulatorBytes = SVO_ACCUMULATOR_WORDS * 4;
constexpr std::uint64_t kInjectionBytes = SVO_INJECTION_WORDS * 4;
const char* kRadianceNames[6] = {"dense radiance x+", "dense radiance x-", "dense radiance y+",
                                 "dense radiance y-", "dense radiance z+", "dense radiance z-"};

}  // namespace

std::vector<PoolFigure> denseFormulaFigures(int depth, std::uint64_t slotCapacity,
                                            std::uint64_t voxelCount, bool accumulators,
                                            std::uint64_t staticSlots) {
  const std::uint64_t n = std::uint64_t(1) << depth;
  const std::uint64_t level0 = n * n * n, chain = mipChainTexels(depth);
  std::vector<PoolFigure> f;
  const auto texture = [&](const char* name, std::uint64_t bytes) {
    f.push_back({name, bytes, bytes});
  };
  for (const char* name : kRadianceNames) texture(name, chain * SVO_DENSE_RADIANCE_BYTES);
  texture("dense occupancy", chain * SVO_DENSE_OCCUPANCY_BYTES);
  texture("dense albedo", level0 * SVO_DENSE_ALBEDO_BYTES);
  texture("dense normal", level0 * SVO_DENSE_NORMAL_BYTES);
  texture("dense emission", level0 * SVO_DENSE_EMISSION_BYTES);
  texture("dense index", level0 * SVO_DENSE_INDEX_BYTES);
  f.push_back({"dense voxel list", 4 + kSlotBytes * slotCapacity, 4 + kSlotBytes * voxelCount});
  f.push_back(
      {"dense injection sums", kInjectionBytes * slotCapacity, kInjectionBytes * voxelCount});
  if (accumulators) {
    f.push_back(
        {"dense accumulators", kAccumulatorBytes * slotCapacity, kAccumulatorBytes * voxelCount});
    f.push_back({"dense static accumulators", kAccumulatorBytes * staticSlots,
                 kAccumulatorBytes * staticSlots});
  }
  return f;
}

std::vector<PoolFigure> denseMeasuredFigures(const DenseStore& s) {
  std::vector<PoolFigure> f;
  const auto texture = [&](const char* name, const gl::Texture& t) {
    const std::uint64_t b = measuredTextureBytes(t);
    f.push_back({name, b, b});
  };
  for (std::size_t d = 0; d < 6; ++d) texture(kRadianceNames[d], s.radiance[d]);
  texture("dense occupancy", s.occupancy);
  texture("dense albedo", s.albedo);
  texture("dense normal", s.normal);
  texture("dense emission", s.emission);
  texture("dense index", s.index);
  f.push_back({"dense voxel list", s.voxels.size(), 4 + kSlotBytes * s.voxelCount});
  f.push_back({"dense injection sums", s.injection.size(), kInjectionBytes * s.voxelCount});
  if (s.accumulators) {
    f.push_back({"dense accumulators", s.accumulators.size(), kAccumulatorBytes * s.voxelCount});
    f.push_back(
        {"dense static accumulators", s.staticAccumulators.size(), s.staticAccumulators.size()});
  }
  return f;
}

std::uint64_t denseStoreBytes(int depth, std::uint64_t slots, bool accumulators) {
  return totalAllocated(denseFormulaFigures(depth, slots, slots, accumulators, 0));
}

}  // namespace svo
