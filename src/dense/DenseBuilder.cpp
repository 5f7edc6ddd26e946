#include "dense/DenseBuilder.h"

#include <algorithm>
#include <string>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/radiance.h"

namespace svo {
namespace {

gl::Texture texture3d(const std::string& label, GLenum format, int levels, int n, bool linear) {
  gl::Texture t(label, GL_TEXTURE_3D);
  glTextureStorage3D(t.id(), levels, format, n, n, n);
  const GLint minFilter = linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST;
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, levels > 1 ? minFilter : GL_NEAREST);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, linear ? GL_LINEAR : GL_NEAREST);
  // Outside the cube is empty, as the octree's missing neighbours are (they count 0).
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    glTextureParameteri(t.id(), wrap, GL_CLAMP_TO_BORDER);
  }
  const float border[4] = {0, 0, 0, 0};
  glTextureParameterfv(t.id(), GL_TEXTURE_BORDER_COLOR, border);
  return t;
}

void clearLevel(const gl::Texture& t, int level, bool integer) {
  const std::uint32_t zero[4] = {0, 0, 0, 0};
  glClearTexImage(t.id(), level, integer ? GL_RGBA_INTEGER : GL_RGBA,
                  integer ? GL_UNSIGNED_INT : GL_FLOAT, zero);
}

void dispatch3d(int n) {
  const GLuint g = shared::svoTiles(GLuint(n), SVO_VOLUME_TILE);
  glDispatchCompute(g, g, g);
}

std::string mib(std::uint64_t bytes) {
  return std::to_string(bytes / 1048576) + " MiB (" + std::to_string(bytes) + " bytes)";
}

}  // namespace

void bindDenseSlots(const gl::Program& p, const DenseStore& s) {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_DENSE_VOXELS, s.voxels.id());
  glUniform1ui(p.uniform("slotCapacity"), s.slotCapacity);
  glUniform1ui(p.uniform("resolution"), GLuint(s.resolution()));
}

DenseBuilder::DenseBuilder(const gl::ShaderLibrary& shaders)
    : mark_(shaders.build("dense.mark", {"dense_mark.comp"})),
      slot_(shaders.build("dense.slot", {"dense_slot.comp"})),
      accumulate_(shaders.build("dense.accumulate", {"dense_accumulate.comp"})),
      resolve_(shaders.build("dense.resolve", {"dense_resolve.comp"})),
      occupancy_(shaders.build("dense.occupancy", {"dense_occupancy.comp"})) {}

DenseStore DenseBuilder::build(const Grid& grid, const std::vector<const FragmentList*>& lists,
                               Profiler& profiler, const DenseBuildOptions& options) const {
  auto scope = profiler.scope("dense.fill");
  std::uint64_t fragments = 0;
  for (std::size_t i = 0; i < lists.size(); ++i) {
    if (lists[i]->grid.depth != grid.depth || lists[i]->grid.origin != grid.origin ||
        lists[i]->grid.extent != grid.extent) {
      throw std::invalid_argument("dense store: fragment list " + std::to_string(i) +
                                  " was voxelized on another grid (depth " +
                                  std::to_string(lists[i]->grid.depth) + ", the store's " +
                                  std::to_string(grid.depth) + ")");
    }
    fragments += lists[i]->count;
  }
  const std::uint64_t slots = fragments + options.extraSlots;
  if (slots >= 0xFFFFFFF0u) {
    throw DenseAllocationError("dense store: " + std::to_string(slots) +
                               " voxel slots do not fit 32-bit indices");
  }
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  const std::uint64_t need = denseStoreBytes(grid.depth, slots, options.dynamic);
  const bool tooWide = grid.resolution() > max3d;
  if (tooWide || (options.limitBytes > 0 && need > options.limitBytes)) {
    int fits = 0;
    for (int d = grid.depth - 1; d >= 1 && fits == 0; --d) {
      if ((1 << d) <= max3d && (options.limitBytes == 0 ||
                                denseStoreBytes(d, slots, options.dynamic) <= options.limitBytes))
        fits = d;
    }
    throw DenseAllocationError(
        "dense store at " + std::to_string(grid.resolution()) + "^3 needs " + mib(need) +
        (tooWide ? ", and " + std::to_string(grid.resolution()) +
                       " texels per axis exceed GL_MAX_3D_TEXTURE_SIZE " + std::to_string(max3d)
                 : ", more than the limit of " + mib(options.limitBytes)) +
        "; the deepest level that fits is " + std::to_string(fits) +
        (fits > 0 ? " (" + std::to_string(1 << fits) + "^3)" : " (none)"));
  }

  DenseStore s;
  s.grid = grid;
  const int n = grid.resolution(), levels = grid.depth + 1;
  {
    auto a = profiler.scope("dense.allocate");
    s.index = texture3d("dense.index", GL_R32UI, 1, n, false);
    s.albedo = texture3d("dense.albedo", GL_RGBA8, 1, n, false);
    s.normal = texture3d("dense.normal", GL_RGBA8, 1, n, false);
    s.emission = texture3d("dense.emission", GL_RGBA16F, 1, n, false);
    static const char* names[6] = {"dense.radiance.x+", "dense.radiance.x-", "dense.radiance.y+",
                                   "dense.radiance.y-", "dense.radiance.z+", "dense.radiance.z-"};
    for (std::size_t d = 0; d < 6; ++d)
      s.radiance[d] = texture3d(names[d], GL_RGBA16F, levels, n, true);
    s.occupancy = texture3d("dense.occupancy", GL_R8UI, levels, n, false);
    s.slotCapacity = std::uint32_t(slots);
    s.voxels = gl::Buffer("dense.voxels", 4 + 4 * std::size_t(slots));
    s.voxels.clearToZero();
    clearLevel(s.index, 0, true);
    for (const gl::Texture* t : {&s.albedo, &s.normal, &s.emission}) clearLevel(*t, 0, false);
    gl::checkErrors("dense.allocate");
  }
  {
    auto m = profiler.scope("dense.mark");
    for (const FragmentList* list : lists) s.voxelCount = mark(s, *list);
    assignSlots(s, 0, false);
  }
  {
    auto a = profiler.scope("dense.accumulate");
    s.accumulators = gl::Buffer("dense.accumulators",
                                std::max<std::size_t>(1, slots) * SVO_ACCUMULATOR_WORDS * 4);
    s.accumulators.clearToZero();
    for (const FragmentList* list : lists) accumulate(s, *list);
  }
  {
    auto r = profiler.scope("dense.resolve");
    resolve(s);
  }
  occupancy(s, profiler);
  if (!options.dynamic) {
    // Trim the slot list to the occupied voxels; the sums are not needed again.
    gl::Buffer trimmed("dense.voxels", 4 + 4 * std::size_t(s.voxelCount));
    glCopyNamedBufferSubData(s.voxels.id(), trimmed.id(), 0, 0, GLsizeiptr(trimmed.size()));
    s.voxels = std::move(trimmed);
    s.slotCapacity = s.voxelCount;
    s.accumulators.reset();
  }
  s.injection = gl::Buffer("dense.injection",
                           std::max<std::size_t>(1, s.slotCapacity) * SVO_INJECTION_WORDS * 4);
  s.injection.clearToZero();
  s.radianceStale = true;
  gl::checkErrors("dense");
  return s;
}

std::uint32_t DenseBuilder::mark(DenseStore& s, const FragmentList& list) const {
  if (list.count > 0) {
    mark_.use();
    bindDenseSlots(mark_, s);
    glUniform1ui(mark_.uniform("fragmentCount"), list.count);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FRAGMENTS, list.buffer.id());
    glBindImageTexture(SVO_IMG_DENSE_INDEX, s.index.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);
    gl::dispatchThreads(list.count);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT |
                    GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  std::uint32_t count = 0;
  s.voxels.download(&count, sizeof count);
  if (count > s.slotCapacity) {
    throw std::runtime_error("dense.mark: " + std::to_string(count) +
                             " occupied voxels, but the "
                             "slot list holds " +
                             std::to_string(s.slotCapacity));
  }
  gl::checkErrors("dense.mark");
  return count;
}

void DenseBuilder::assignSlots(DenseStore& s, std::uint32_t first, bool clear) const {
  if (s.voxelCount <= first) return;
  slot_.use();
  bindDenseSlots(slot_, s);
  glUniform1ui(slot_.uniform("firstSlot"), first);
  glUniform1ui(slot_.uniform("slotCount"), s.voxelCount);
  glUniform1i(slot_.uniform("clearSlots"), clear ? 1 : 0);
  glBindImageTexture(SVO_IMG_DENSE_INDEX, s.index.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_R32UI);
  glBindImageTexture(SVO_IMG_DENSE_ALBEDO, s.albedo.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
  glBindImageTexture(SVO_IMG_DENSE_NORMAL, s.normal.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
  glBindImageTexture(SVO_IMG_DENSE_EMISSION, s.emission.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  gl::dispatchThreads(s.voxelCount - first);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  gl::checkErrors("dense.slot");
}

void DenseBuilder::accumulate(DenseStore& s, const FragmentList& list) const {
  if (list.count == 0) return;
  accumulate_.use();
  bindDenseSlots(accumulate_, s);
  glUniform1ui(accumulate_.uniform("fragmentCount"), list.count);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FRAGMENTS, list.buffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_ACCUMULATORS, s.accumulators.id());
  glBindImageTexture(SVO_IMG_DENSE_INDEX, s.index.id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  gl::dispatchThreads(list.count);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  gl::checkErrors("dense.accumulate");
}

void DenseBuilder::resolve(DenseStore& s) const {
  clearLevel(s.occupancy, 0, true);
  if (s.voxelCount > 0) {
    resolve_.use();
    bindDenseSlots(resolve_, s);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_LEAF_ACCUMULATORS, s.accumulators.id());
    glBindImageTexture(SVO_IMG_DENSE_ALBEDO, s.albedo.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
    glBindImageTexture(SVO_IMG_DENSE_NORMAL, s.normal.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA8);
    glBindImageTexture(SVO_IMG_DENSE_EMISSION, s.emission.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY,
                       GL_RGBA16F);
    glBindImageTexture(SVO_IMG_DENSE_OCCUPANCY, s.occupancy.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY,
                       GL_R8UI);
    gl::dispatchThreads(s.voxelCount);
  }
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  gl::checkErrors("dense.resolve");
}

void DenseBuilder::occupancy(DenseStore& s, Profiler& profiler) const {
  auto scope = profiler.scope("dense.occupancy");
  occupancy_.use();
  glBindTextureUnit(SVO_TEX_OCCUPANCY_PYRAMID, s.occupancy.id());
  for (int level = 0; level <= s.depth(); ++level) {
    const int n = s.resolution() >> level;
    glUniform1i(occupancy_.uniform("level"), level);
    glUniform1i(occupancy_.uniform("size"), n);
    glBindImageTexture(SVO_IMG_OCCUPANCY_PYRAMID, s.occupancy.id(), level, GL_TRUE, 0,
                       GL_WRITE_ONLY, GL_R8UI);
    for (int nearStep = level == 0 ? 1 : 0; nearStep <= 1; ++nearStep) {
      glUniform1i(occupancy_.uniform("nearStep"), nearStep);
      dispatch3d(n);
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
  }
  gl::checkErrors("dense.occupancy");
}

}  // namespace svo
