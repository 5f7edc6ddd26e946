#include "octree/OctreeBuilder.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/octree_build.h"

namespace svo {
namespace {

void setCommonUniforms(const gl::Program& p, std::uint32_t fragments, int depth, int level) {
  p.use();
  glUniform1ui(p.uniform("fragmentCount"), fragments);
  glUniform1ui(p.uniform("depth"), GLuint(depth));
  glUniform1ui(p.uniform("level"), GLuint(level));
}

}  // namespace

std::vector<std::uint32_t> OctreeBuilder::countCells(const FragmentList& list,
                                                     gl::Buffer* keepBits) {
  const int D = list.grid.depth;
  std::vector<GLuint> bitOffset(16, 0);
  std::uint64_t bits = 0;
  for (int l = 1; l < D; ++l) {
    bitOffset[std::size_t(l)] = GLuint(bits);
    bits += std::uint64_t(1) << (3 * l);
  }
  gl::Buffer local;
  gl::Buffer& occupancy = keepBits != nullptr ? *keepBits : local;
  if (occupancy.size() < std::size_t((bits + 31) / 32) * 4) {
    occupancy = gl::Buffer("octree.count.bits", std::size_t((bits + 31) / 32) * 4);
    occupancy.clearToZero();
  }
  gl::Buffer counts("octree.count.levels", 16 * sizeof(std::uint32_t));
  counts.clearToZero();
  if (list.count > 0 && D > 1) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FRAGMENTS, list.buffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_OCCUPANCY_BITS, occupancy.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEVEL_COUNTS, counts.id());
    for (GLuint clear : {0u, 1u}) {
      // A kept bit grid is cleared again by the same fragments, so reuse costs what they do.
      if (clear == 1u && keepBits == nullptr) break;
      setCommonUniforms(count_, list.count, D, 0);
      glUniform1uiv(count_.uniform("levelBitOffset"), 16, bitOffset.data());
      glUniform1ui(count_.uniform("clearBits"), clear);
      if (clear == 1u) {
        const std::vector<std::uint32_t> c = counts.read<std::uint32_t>(16);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        gl::dispatchThreads(list.count);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        return c;
      }
      gl::dispatchThreads(list.count);
      glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    }
  }
  return counts.read<std::uint32_t>(16);
}

void OctreeBuilder::bindLevelBuffers(const FragmentList& list, const Octree::Contents& octree,
                                     const gl::Buffer& state, const gl::Buffer& flagged,
                                     const gl::Buffer& touched) {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FRAGMENTS, list.buffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_BUILD_STATE, state.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS, octree.nodePositions.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FLAGGED_NODES, flagged.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TOUCHED_NODES, touched.id());
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, state.id());
}

void OctreeBuilder::runLevels(const FragmentList& list, int D, std::uint32_t staticNodes,
                              Profiler& profiler) {
  auto uniforms = [&](const gl::Program& p, int level) {
    setCommonUniforms(p, list.count, D, level);
    glUniform1ui(p.uniform("staticNodeCount"), staticNodes);
  };
  for (int l = 1; l <= D && list.count > 0; ++l) {
    auto levelScope = profiler.scope("octree.level" + std::to_string(l));
    uniforms(flag_, l);
    gl::dispatchThreads(list.count);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    if (l == D) break;
    uniforms(prepare_, l);
    glUniform1ui(prepare_.uniform("mode"), SVO_PREPARE_BEFORE_ALLOCATE);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    uniforms(allocate_, l);
    glDispatchComputeIndirect(0);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    uniforms(prepare_, l);
    glUniform1ui(prepare_.uniform("mode"), SVO_PREPARE_AFTER_ALLOCATE);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    uniforms(init_, l + 1);
    glDispatchComputeIndirect(0);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

OctreeBuilder::OctreeBuilder(const gl::ShaderLibrary& shaders)
    : count_(shaders.build("octree.count", {"octree_count.comp"})),
      flag_(shaders.build("octree.flag", {"octree_flag.comp"})),
      allocate_(shaders.build("octree.allocate", {"octree_allocate.comp"})),
      init_(shaders.build("octree.init", {"octree_init.comp"})),
      prepare_(shaders.build("octree.prepare", {"octree_prepare.comp"})) {}

Octree OctreeBuilder::build(const FragmentList& list, Profiler& profiler,
                            const OctreeBuildOptions& options) {
  // A leaf holds 2x2x2 voxels: the tree's leaves are at level L = D - 1 (shared/octree.h).
  const int D = list.grid.depth;
  if (D < 2) {
    throw OctreeAllocationError("octree: depth " + std::to_string(D) +
                                " has no leaf level (a leaf holds 2x2x2 voxels: depth 2 or more)");
  }
  const int L = D - int(SVO_LEAF_VOXEL_SHIFT);
  Octree::Contents c;
  c.grid = list.grid;
  c.occupied.assign(std::size_t(L) + 1, 0);
  c.occupied[0] = list.count > 0 ? 1 : 0;

  // Counting step: occupied cells of levels 1..L (the voxels' levels 1..D-1), one bit per cell.
  {
    auto scope = profiler.scope("octree.count");
    const std::vector<std::uint32_t> counts = countCells(list, nullptr);
    for (int l = 1; l < L; ++l) c.occupied[std::size_t(l)] = counts[std::size_t(l)];
  }
  gl::checkErrors("octree.count");

  // The pool, sized exactly: tile 0 for the root's children, one tile per occupied cell of
  // levels 1..L-1.
  std::uint64_t tiles = 1;
  for (int l = 1; l < L; ++l) tiles += c.occupied[std::size_t(l)];
  const std::uint64_t bytes = tiles * 8 * sizeof(shared::OctreeNode);
  GLint64 maxSsbo = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxSsbo);
  const std::uint64_t limit =
      options.nodePoolLimitBytes > 0 ? options.nodePoolLimitBytes : std::uint64_t(maxSsbo);
  if (bytes > limit || tiles > SVO_NODE_CHILD_MASK) {
    // The deepest depth whose pool would fit: pools of shallower trees need the counts of
    // the levels above their leaves only (a tree of leaf level l is depth l + 1).
    std::uint64_t t = 1;
    int deepest = 0;
    for (int l = 1; l <= L; ++l) {
      if (t * 8 * sizeof(shared::OctreeNode) > limit) break;
      deepest = l + int(SVO_LEAF_VOXEL_SHIFT);
      if (l < L) t += c.occupied[std::size_t(l)];
    }
    throw OctreeAllocationError("octree: the node pool needs " + std::to_string(bytes) +
                                " bytes (" + std::to_string(tiles) + " tiles) but " +
                                std::to_string(limit) +
                                " bytes are available; the deepest "
                                "depth that fits is " +
                                std::to_string(deepest));
  }
  const std::uint64_t countedTiles = tiles;
  if (options.tileCapacityForTest > 0 && options.tileCapacityForTest < tiles) {
    tiles = options.tileCapacityForTest;
  }
  c.tileCapacity = std::uint32_t(tiles);
  // With a test capacity, guard tiles filled with a pattern follow the pool: after the build
  // they must still hold it (nothing was written past the pool).
  constexpr std::size_t kGuardTiles = 8;
  const std::size_t tileBytes = 8 * sizeof(shared::OctreeNode);
  const std::size_t guardBytes = options.tileCapacityForTest > 0 ? kGuardTiles * tileBytes : 0;
  const std::vector<std::uint8_t> guardPattern(std::size_t(tiles) * tileBytes + guardBytes,
                                               std::uint8_t(0xA5));
  c.nodePool = gl::Buffer("octree.nodes", std::size_t(tiles) * tileBytes + guardBytes,
                          guardBytes > 0 ? guardPattern.data() : nullptr);
  if (glGetError() == GL_OUT_OF_MEMORY) {
    throw OctreeAllocationError("octree: out of GPU memory allocating the node pool of " +
                                std::to_string(bytes) + " bytes");
  }

  c.nodePositions = gl::Buffer("octree.positions", std::size_t(tiles) * 8 * sizeof(std::uint32_t));

  std::uint32_t widest = 1;
  for (int l = 1; l < L; ++l) widest = std::max(widest, c.occupied[std::size_t(l)]);
  shared::OctreeBuildState initial{};
  initial.tileCounter = 1;
  initial.tileCapacity = c.tileCapacity;
  initial.flaggedCapacity = widest;
  initial.levelStart[1] = 0;
  initial.levelEnd[1] = 1;
  gl::Buffer state("octree.build.state", sizeof initial, &initial);
  gl::Buffer flagged("octree.build.flagged", std::size_t(widest) * sizeof(std::uint32_t));
  gl::Buffer touched("octree.build.touched", sizeof(std::uint32_t));
  {
    auto scope = profiler.scope("octree.build");
    // Tile 0 (the root's children) is cleared by the initialise step like any other.
    bindLevelBuffers(list, c, state, flagged, touched);
    setCommonUniforms(init_, list.count, L, 1);
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    runLevels(list, L, 0, profiler);
  }
  gl::checkErrors("octree.build");

  // One readback after the loop, for the report.
  shared::OctreeBuildState final{};
  state.download(&final, sizeof final);
  if (guardBytes > 0) {
    const std::vector<std::uint8_t> guard =
        c.nodePool.read<std::uint8_t>(guardBytes, std::size_t(tiles) * tileBytes);
    if (guard != std::vector<std::uint8_t>(guardBytes, std::uint8_t(0xA5))) {
      throw OctreeAllocationError("octree: the build wrote past the node pool of " +
                                  std::to_string(tiles) + " tiles");
    }
  }
  if (final.overflow != 0) {
    // The allocate step counts every request, also those past the pool, and writes none of
    // those: tileCounter is the number of tiles the build needed.
    throw OctreeAllocationError("octree: the node pool of " + std::to_string(c.tileCapacity) +
                                " tiles overflowed: the build asked for " +
                                std::to_string(final.tileCounter) +
                                " tiles (the counting step found " + std::to_string(countedTiles) +
                                "); no node past the pool was written");
  }
  c.tilesUsed = final.tileCounter;
  c.occupied[std::size_t(L)] = final.leafCount;
  c.levelTiles.assign(std::size_t(L) + 1, 0);
  c.levelStart.assign(std::size_t(L) + 1, 0);
  for (int l = 1; l <= L; ++l) {
    c.levelStart[std::size_t(l)] = final.levelStart[l];
    c.levelTiles[std::size_t(l)] = final.levelEnd[l] - final.levelStart[l];
    c.levelRanges.resize(std::size_t(L) + 1);
    c.levelRanges[std::size_t(l)] = {{final.levelStart[l], c.levelTiles[std::size_t(l)]}};
  }
  return Octree(std::move(c), "the build");
}

}  // namespace svo
