#include "dense/DenseDynamic.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gl/GlError.h"
#include "shared/brick.h"
#include "shared/radiance.h"

namespace svo {
namespace {

constexpr std::size_t kAccumulatorBytes = SVO_ACCUMULATOR_WORDS * 4;

// Reallocates the slot buffers for `capacity` slots, keeping the first `keep` slots' list.
void growSlots(DenseStore& s, std::uint32_t capacity, std::uint32_t keep) {
  gl::Buffer voxels("dense.voxels", 4 + 4 * std::size_t(capacity));
  voxels.clearToZero();
  glCopyNamedBufferSubData(s.voxels.id(), voxels.id(), 0, 0, GLsizeiptr(4 + 4 * std::size_t(keep)));
  s.voxels = std::move(voxels);
  s.accumulators = gl::Buffer("dense.accumulators", std::size_t(capacity) * kAccumulatorBytes);
  s.injection = gl::Buffer("dense.injection", std::size_t(capacity) * SVO_INJECTION_WORDS * 4);
  s.injection.clearToZero();
  s.slotCapacity = capacity;
}

}  // namespace

void DenseDynamic::setStatic(DenseStore& s) {
  if (!s.accumulators) {
    throw std::logic_error(
        "DenseDynamic::setStatic: the store was built without "
        "DenseBuildOptions::dynamic (its sums are gone)");
  }
  s.staticCount = s.voxelCount;
  const std::size_t bytes = std::max<std::size_t>(1, s.staticCount) * kAccumulatorBytes;
  s.staticAccumulators = gl::Buffer("dense.accumulators.static", bytes);
  glCopyNamedBufferSubData(s.accumulators.id(), s.staticAccumulators.id(), 0, 0,
                           GLsizeiptr(std::size_t(s.staticCount) * kAccumulatorBytes));
  ready_ = true;
  gl::checkErrors("dense.static");
}

DenseUpdateStats DenseDynamic::update(DenseStore& s, const FragmentList& dynamic,
                                      Profiler& profiler) {
  if (!ready_) throw std::logic_error("DenseDynamic::update before setStatic");
  const Grid& g = s.grid;
  if (dynamic.grid.depth != g.depth || dynamic.grid.origin != g.origin ||
      dynamic.grid.extent != g.extent) {
    throw std::invalid_argument(
        "dense update: the dynamic fragment list was voxelized on "
        "another grid (depth " +
        std::to_string(dynamic.grid.depth) + ", the store's " + std::to_string(g.depth) + ")");
  }
  auto scope = profiler.scope("dense.update");
  DenseUpdateStats stats;
  stats.dynamicFragments = dynamic.count;
  {
    // Last frame's dynamic voxels out: index 0, values 0.
    auto r = profiler.scope("dense.update.restore");
    builder_->assignSlots(s, s.staticCount, true);
    s.voxelCount = s.staticCount;
    const std::uint64_t need = std::uint64_t(s.staticCount) + dynamic.count;
    if (need > s.slotCapacity) {
      growSlots(s, std::uint32_t(std::min<std::uint64_t>(need + need / 4, 0xFFFFFFF0u)),
                s.staticCount);
      stats.grew = true;
    }
    s.voxels.upload(&s.voxelCount, sizeof s.voxelCount);
    glCopyNamedBufferSubData(s.staticAccumulators.id(), s.accumulators.id(), 0, 0,
                             GLsizeiptr(std::size_t(s.staticCount) * kAccumulatorBytes));
    const std::size_t from = std::size_t(s.staticCount) * kAccumulatorBytes;
    if (s.accumulators.size() > from) {
      glClearNamedBufferSubData(s.accumulators.id(), GL_R32UI, GLintptr(from),
                                GLsizeiptr(s.accumulators.size() - from), GL_RED_INTEGER,
                                GL_UNSIGNED_INT, nullptr);
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  }
  {
    auto m = profiler.scope("dense.update.voxels");
    s.voxelCount = builder_->mark(s, dynamic);
    builder_->assignSlots(s, s.staticCount, false);
    builder_->accumulate(s, dynamic);
    builder_->resolve(s);
  }
  builder_->occupancy(s, profiler);
  s.radianceStale = true;
  stats.newVoxels = s.voxelCount - s.staticCount;
  stats.voxels = s.voxelCount;
  gl::checkErrors("dense.update");
  return stats;
}

}  // namespace svo
