#include "octree/DynamicValues.h"

#include <stdexcept>

#include <algorithm>
#include <string>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "octree/OctreeBuilder.h"
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/work_list.h"

namespace svo {
namespace {

// work_list.comp's modes, named in shared/work_list.h for both sides.
enum ListMode : std::uint32_t {
  kKept = SVO_WORK_LIST_KEPT,
  kLeaves = SVO_WORK_LIST_LEAVES,
  kReaders = SVO_WORK_LIST_READERS,
  kRing = SVO_WORK_LIST_RING,
  kClear = SVO_WORK_LIST_CLEAR,
  kPrepare = SVO_WORK_LIST_PREPARE,
};

constexpr GLbitfield kListBarrier = GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT;

std::uint32_t clampTo(std::uint64_t v, std::uint32_t limit) {
  return std::uint32_t(std::min<std::uint64_t>(v, limit));
}

}  // namespace

DynamicValues::DynamicValues(const gl::ShaderLibrary& shaders)
    : writer_(shaders),
      border_(shaders),
      mipmapper_(shaders),
      lists_(shaders.build("dynamic.lists", {"work_list.comp"})),
      neighbours_(shaders.build("dynamic.neighbours", {"dynamic_neighbours.comp"})),
      allocate_(shaders.build("dynamic.bricks", {"brick_allocate.comp"})) {}

void DynamicValues::setStatic(const Octree& octree, std::uint32_t staticTiles) {
  if (!octree.bricks().slotsPerBrick) {
    // A voxel the dynamic geometry fills later needs its slot in the leaf values.
    throw std::logic_error(
        "DynamicValues: the static octree's leaf values have slots for its occupied voxels only; "
        "build them with VoxelSlots::PerBrick");
  }
  staticTiles_ = staticTiles;
  staticBricks_ = octree.bricks().used;
  marks_ = gl::Buffer("dynamic.marks", (octree.nodeCount() + 31) / 32 * 4);
  marks_.clearToZero();
  const int D = octree.depth();
  for (std::vector<WorkList>* lists : {&r_, &b_, &prevR_, &prevB_}) {
    lists->clear();
    lists->resize(std::size_t(D) + 2);
  }
  changedCapacity_ = 0;
  changed_ = {};
  previousList_ = {};
  havePrevious_ = false;
}

void DynamicValues::nodePoolGrew(Octree& octree) {
  gl::Buffer neighbours("octree.neighbours", octree.nodeCount() * 6 * sizeof(std::uint32_t));
  glCopyNamedBufferSubData(octree.neighbourPool().id(), neighbours.id(), 0, 0,
                           GLsizeiptr(std::min(octree.neighbourPool().size(), neighbours.size())));
  octree.edit("the neighbour pool's growth",
              [&](Octree::Contents& c) { c.neighbourPool = std::move(neighbours); });
  marks_ = gl::Buffer("dynamic.marks", (octree.nodeCount() + 31) / 32 * 4);
  marks_.clearToZero();
}

void DynamicValues::beginUpdate(Octree& octree, Profiler& profiler) {
  if (!havePrevious_) return;
  auto scope = profiler.scope("dynamic.values.remove");
  writer_.accumulate(octree, previousList_, -1);
  std::uint32_t header[4] = {0, 0, 0, 0};
  changed_.download(header, sizeof header);
  if (header[2] != 0) {
    throw std::logic_error("dynamic update: the list of changed neighbour pointers overflowed");
  }
  if (header[0] > 0) {
    neighbours_.use();
    glUniform1ui(neighbours_.uniform("mode"), SVO_DYNAMIC_NEIGHBOURS_RESET);
    glUniform1ui(neighbours_.uniform("threads"), header[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL,
                     octree.neighbourPool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_CHANGED, changed_.id());
    gl::dispatchThreads(header[0]);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
  gl::checkErrors("dynamic.values.remove");
}

void DynamicValues::resetList(WorkList& list, std::uint32_t capacity, const char* label) {
  capacity = std::max(capacity, 1u);
  if (capacity > list.capacity) {
    list.buffer = gl::Buffer(label, (SVO_WORK_LIST_HEADER_WORDS + capacity) * 4);
    list.capacity = capacity;
  }
  shared::WorkListHeader header{};
  header.capacity = list.capacity;
  list.buffer.upload(&header, sizeof header);
  list.count = 0;
}

void DynamicValues::buildStep(std::uint32_t mode, int level, const WorkList& target,
                              const WorkList* source, std::uint32_t threads) {
  glUniform1ui(lists_.uniform("mode"), mode);
  glUniform1ui(lists_.uniform("level"), GLuint(level));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_WORK_LIST, target.buffer.id());
  if (mode == kPrepare) {
    glDispatchCompute(1, 1, 1);
  } else if (mode == kLeaves) {
    gl::dispatchThreads(threads);
  } else {
    const gl::Buffer& args = mode == kClear ? target.buffer : source->buffer;
    if (source != nullptr)
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_SOURCE_LIST, source->buffer.id());
    dispatchIndirect(args);
  }
  glMemoryBarrier(kListBarrier);
}

DynamicValueStats DynamicValues::finishUpdate(Octree& octree, const FragmentList& dynamic,
                                              const gl::Buffer& touched,
                                              std::uint32_t touchedCount,
                                              const std::vector<Octree::TileRange>& newTiles,
                                              Profiler& profiler) {
  const int D = octree.depth();
  DynamicValueStats stats;
  auto scope = profiler.scope("dynamic.values");
  const std::uint32_t newNodes = (octree.tilesUsed() - staticTiles_) * 8;

  // Neighbours of the new tiles, top-down.
  {
    auto s = profiler.scope("dynamic.neighbours");
    const std::uint32_t capacity = 6 * newNodes + 1;
    if (capacity > changedCapacity_) {
      changed_ = gl::Buffer("dynamic.changed.neighbours", (4 + std::size_t(capacity)) * 4);
      changedCapacity_ = capacity;
    }
    const std::uint32_t header[4] = {0, changedCapacity_, 0, 0};
    changed_.upload(header, sizeof header);
    neighbours_.use();
    glUniform1ui(neighbours_.uniform("staticTiles"), staticTiles_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL,
                     octree.neighbourPool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TOUCHED_NODES, touched.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_CHANGED, changed_.id());
    for (int l = 2; l <= D; ++l) {
      glUniform1ui(neighbours_.uniform("level"), GLuint(l));
      const Octree::TileRange& range = newTiles[std::size_t(l - 1)];
      if (range.count > 0) {
        glUniform1ui(neighbours_.uniform("mode"), SVO_DYNAMIC_NEIGHBOURS_NEW_TILES);
        glUniform1ui(neighbours_.uniform("firstNode"), range.start * 8);
        glUniform1ui(neighbours_.uniform("threads"), range.count * 8);
        gl::dispatchThreads(std::uint64_t(range.count) * 8);
      }
      if (touchedCount > 0) {
        const Octree::TileRange& parents = octree.levelRanges()[std::size_t(l - 1)].front();
        glUniform1ui(neighbours_.uniform("mode"), SVO_DYNAMIC_NEIGHBOURS_TOUCHED);
        glUniform1ui(neighbours_.uniform("threads"), touchedCount);
        glUniform1ui(neighbours_.uniform("parentTileStart"), parents.start);
        glUniform1ui(neighbours_.uniform("parentTileEnd"), parents.start + parents.count);
        gl::dispatchThreads(touchedCount);
      }
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    gl::checkErrors("dynamic.neighbours");
  }

  // Bricks for the new content, above the static bricks.
  octree.edit("the dynamic brick allocation", [&](Octree::Contents& c) {
    BrickPool& pool = c.bricks;
    auto s = profiler.scope("dynamic.bricks");
    // The update changes leaf values; attribute bricks made before would be stale.
    dropAttributeTextures(pool);
    if (c.brickBound > pool.capacity()) {
      const std::uint32_t oldCapacity = pool.capacity();
      growBrickPool(pool, std::max<std::uint64_t>(c.brickBound, c.brickBound * 5 / 4));
      // Per voxel, 8 per brick (bricks keep their numbers, so the old ones copy as they are).
      gl::Buffer accumulators("bricks.accumulators", std::size_t(pool.capacity()) * SVO_VOXELS_PER_LEAF *
                                                         SVO_ACCUMULATOR_WORDS * sizeof(int));
      accumulators.clearToZero();
      glCopyNamedBufferSubData(
          c.leafAccumulators.id(), accumulators.id(), 0, 0,
          GLsizeiptr(std::size_t(oldCapacity) * SVO_VOXELS_PER_LEAF * SVO_ACCUMULATOR_WORDS * 4));
      c.leafAccumulators = std::move(accumulators);
      stats.brickPoolGrew = true;
    }
    const std::uint32_t counter[2] = {staticBricks_, 0};
    gl::Buffer brickCounter("dynamic.bricks.counter", sizeof counter, counter);
    allocate_.use();
    glUniform3ui(allocate_.uniform("brickGrid"), pool.grid.x, pool.grid.y, pool.grid.z);
    // Both kinds from the static bricks on: past that point the pool holds leaves and
    // subdivided nodes mixed (RadianceBuilder::prepare sizes the radiance textures for it).
    glUniform1ui(allocate_.uniform("kinds"), SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF);
    pool.mixedFrom = std::min(pool.mixedFrom, staticBricks_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, c.nodePool.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_BRICK_COUNTER, brickCounter.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TOUCHED_NODES, touched.id());
    glUniform1ui(allocate_.uniform("useTouched"), 0u);
    glUniform1ui(allocate_.uniform("firstNode"), staticTiles_ * 8);
    glUniform1ui(allocate_.uniform("nodeCount"), newNodes);
    gl::dispatchThreads(newNodes);
    glUniform1ui(allocate_.uniform("useTouched"), 1u);
    glUniform1ui(allocate_.uniform("firstNode"), 0u);
    glUniform1ui(allocate_.uniform("nodeCount"), touchedCount);
    gl::dispatchThreads(touchedCount);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    std::uint32_t result[2] = {0, 0};
    brickCounter.download(result, sizeof result);
    if (result[1] != 0 || result[0] > pool.capacity()) {
      throw OctreeAllocationError("octree: the dynamic update asked for " +
                                  std::to_string(result[0]) + " bricks but the pool holds " +
                                  std::to_string(pool.capacity()));
    }
    pool.used = result[0];
    stats.bricksUsed = result[0];
    gl::checkErrors("dynamic.bricks");
  });

  // This frame's fragments into the accumulators.
  {
    auto s = profiler.scope("dynamic.leaf.accumulate");
    writer_.accumulate(octree, dynamic, +1);
  }

  // The work lists and the passes over them, bottom-up.
  stats.levelNodes.assign(std::size_t(D) + 1, 0);
  for (int l = 1; l <= D; ++l) {
    std::uint64_t n = 0;
    for (const Octree::TileRange& r : octree.levelRanges()[std::size_t(l)])
      n += std::uint64_t(r.count) * 8;
    stats.levelNodes[std::size_t(l)] = std::uint32_t(n);
  }
  const auto bindLists = [&] {
    lists_.use();
    glUniform1ui(lists_.uniform("depth"), GLuint(D));
    glUniform1ui(lists_.uniform("nodeCount"), GLuint(octree.nodeCount()));
    glUniform1ui(lists_.uniform("staticNodeCount"), staticTiles_ * 8);
    glUniform1ui(lists_.uniform("fragmentCount"), dynamic.count);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FRAGMENTS, dynamic.buffer.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NEIGHBOUR_POOL,
                     octree.neighbourPool().id());
    glUniform1i(lists_.uniform("neighbourPointers"), octree.neighbourPool() ? 1 : 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POSITIONS,
                     octree.nodePositions().id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_MARKS, marks_.id());
  };
  for (int l = D; l >= 1; --l) {
    auto s = profiler.scope("dynamic.level" + std::to_string(l));
    const std::uint32_t levelNodes = stats.levelNodes[std::size_t(l)];
    WorkList& R = r_[std::size_t(l)];
    WorkList& B = b_[std::size_t(l)];
    const WorkList& keptR = prevR_[std::size_t(l)];
    const WorkList& keptB = prevB_[std::size_t(l)];
    // The level below's nodes whose final values may have changed: its border list at the
    // leaves, its recomputed list above (interior levels have no border transfer).
    const WorkList* changedBelow = l == D ? nullptr : l + 1 == D ? &b_[std::size_t(l + 1)] : &r_[std::size_t(l + 1)];
    const std::uint64_t fresh = l == D ? dynamic.count : 8ull * changedBelow->capacity;
    resetList(R, clampTo(std::uint64_t(havePrevious_ ? keptR.count : 0) + fresh, levelNodes),
              "dynamic.list.values");
    bindLists();
    if (havePrevious_ && keptR.count > 0) buildStep(kKept, l, R, &keptR);
    if (l == D) {
      if (dynamic.count > 0) buildStep(kLeaves, l, R, nullptr, dynamic.count);
    } else {
      buildStep(kReaders, l, R, changedBelow);
    }
    buildStep(kPrepare, l, R, nullptr);
    // Leaves need no pass of their own: the border transfer below reads their accumulators.
    if (l < D) mipmapper_.filterList(octree, l, R.buffer, profiler);
    bindLists();
    buildStep(kClear, l, R, nullptr);
    if (l < D) continue;
    // Leaves: a leaf's final samples depend on the own values of its 26 neighbours.
    resetList(B,
              clampTo(std::uint64_t(havePrevious_ ? keptB.count : 0) + 27ull * R.capacity,
                      levelNodes),
              "dynamic.list.border");
    if (havePrevious_ && keptB.count > 0) buildStep(kKept, l, B, &keptB);
    buildStep(kRing, l, B, &R);
    buildStep(kPrepare, l, B, nullptr);
    border_.runList(octree, l, B.buffer, profiler);
    bindLists();
    buildStep(kClear, l, B, nullptr);
  }
  gl::checkErrors("dynamic.values");

  // Read the list counts back (one copy each into one buffer), for the next frame's list
  // sizes and the report; an overflow would mean the bounds above are wrong.
  std::vector<WorkList*> all;
  for (int l = 1; l <= D; ++l) all.push_back(&r_[std::size_t(l)]);
  all.push_back(&b_[std::size_t(D)]);
  gl::Buffer counts("dynamic.list.counts", all.size() * 16);
  for (std::size_t i = 0; i < all.size(); ++i) {
    glCopyNamedBufferSubData(all[i]->buffer.id(), counts.id(), 16, GLintptr(i * 16), 16);
  }
  const std::vector<std::uint32_t> c = counts.read<std::uint32_t>(all.size() * 4);
  stats.recomputed.assign(std::size_t(D) + 1, 0);
  stats.bordered.assign(std::size_t(D) + 1, 0);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (c[i * 4 + 2] != 0) {
      marks_.clearToZero();
      throw std::logic_error("dynamic update: a work list overflowed its bound");
    }
    all[i]->count = c[i * 4];
    if (i < std::size_t(D)) {
      stats.recomputed[i + 1] = c[i * 4];
      // An interior node's mipmap writes its final values: no transfer follows.
      if (i + 1 < std::size_t(D)) stats.bordered[i + 1] = c[i * 4];
    } else {
      stats.bordered[std::size_t(D)] = c[i * 4];
    }
  }
  std::uint32_t header[4] = {0, 0, 0, 0};
  changed_.download(header, sizeof header);
  stats.neighbourPointers = header[0];

  // Keep this frame's lists and fragments for the next update.
  std::swap(r_, prevR_);
  std::swap(b_, prevB_);
  if (previousList_.buffer.size() < std::max<std::size_t>(dynamic.bytes(), 16)) {
    previousList_.buffer = gl::Buffer("dynamic.previous.fragments",
                                      std::max<std::size_t>(dynamic.bytes(), 16));
  }
  if (dynamic.count > 0) {
    glCopyNamedBufferSubData(dynamic.buffer.id(), previousList_.buffer.id(), 0, 0,
                             GLsizeiptr(dynamic.bytes()));
  }
  previousList_.count = dynamic.count;
  previousList_.grid = dynamic.grid;
  havePrevious_ = true;
  return stats;
}

}  // namespace svo
