#include "voxelize/VoxelizePass.h"

#include <vector>

#include <stdexcept>
#include <string>

#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/voxelize_params.h"

namespace svo {

std::vector<shared::VoxelFragment> FragmentList::download() const {
  return buffer.read<shared::VoxelFragment>(count);
}

VoxelizePass::VoxelizePass(const gl::ShaderLibrary& shaders)
    : count_(shaders.build("voxelize.count", {"voxelize.vert", "voxelize.geom", "voxelize.frag"},
                           {{"SVO_VOXELIZE_COUNT", "1"}})),
      writeConservative_(shaders.build("voxelize.write.conservative",
                                       {"voxelize.vert", "voxelize.geom", "voxelize.frag"},
                                       {{"SVO_VOXELIZE_COVERAGE", "1"}})),
      writeThin_(shaders.build("voxelize.write.thin", {"voxelize.vert", "voxelize.geom", "voxelize.frag"})),
      framebuffer_("voxelize.framebuffer"),
      params_("voxelize.params", sizeof(shared::VoxelizeParams)),
      counter_("voxelize.counter", sizeof(std::uint32_t)) {}

void VoxelizePass::draw(const GpuGeometry& geometry, const Grid& grid, VoxelMode mode,
                        std::uint32_t capacity, bool write) {
  const int R = grid.resolution();
  glNamedFramebufferParameteri(framebuffer_.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, R);
  glNamedFramebufferParameteri(framebuffer_.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, R);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glViewport(0, 0, R, R);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_MULTISAMPLE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  counter_.clearToZero();
  (!write ? count_ : mode == VoxelMode::Conservative ? writeConservative_ : writeThin_).use();
  glBindVertexArray(geometry.vertexArray().id());
  glBindBufferBase(GL_UNIFORM_BUFFER, SVO_BIND_VOXELIZE_PARAMS, params_.id());
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, SVO_BIND_FRAGMENT_COUNTER, counter_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_SCENE_VERTICES, geometry.vertexBuffer().id());
  for (const DrawRange& r : geometry.ranges()) {
    const Material& m = geometry.materials()[r.material];
    shared::VoxelizeParams p{};
    p.gridOriginScale = glm::vec4(grid.origin, grid.scale());
    p.albedo = glm::vec4(m.albedo, geometry.hasTexture(r.material) ? 1.0f : 0.0f);
    p.emission = glm::vec4(m.emission, 0.0f);
    p.resolution = std::uint32_t(R);
    p.mode = std::uint32_t(mode);
    p.capacity = capacity;
    p.writeFragments = write ? 1u : 0u;
    p.firstTriangle = r.firstVertex / 3;
    params_.upload(&p, sizeof p);
    glBindTextureUnit(SVO_TEX_MATERIAL_ALBEDO, geometry.albedoTexture(r.material).id());
    glDrawArrays(GL_TRIANGLES, GLint(r.firstVertex), GLsizei(r.vertexCount));
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_ATOMIC_COUNTER_BARRIER_BIT |
                  GL_BUFFER_UPDATE_BARRIER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(0);
}

FragmentList VoxelizePass::run(const GpuGeometry& geometry, const Grid& grid, VoxelMode mode,
                               Profiler& profiler) {
  GLint maxWidth = 0, maxHeight = 0;
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &maxWidth);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &maxHeight);
  if (grid.resolution() > maxWidth || grid.resolution() > maxHeight) {
    throw std::runtime_error("voxelize: a " + std::to_string(grid.resolution()) +
                             "^2 framebuffer exceeds this driver's limit of " +
                             std::to_string(maxWidth) + "x" + std::to_string(maxHeight));
  }
  FragmentList list;
  list.grid = grid;
  list.mode = mode;
  {
    auto scope = profiler.scope("voxelize.count");
    draw(geometry, grid, mode, 0, false);
    counter_.download(&list.counted, sizeof list.counted);
  }
  gl::checkErrors("voxelize.count");

  const std::uint64_t bytes = std::uint64_t(list.counted) * sizeof(shared::VoxelFragment);
  GLint64 maxSsbo = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxSsbo);
  if (list.counted == 0xFFFFFFFFu || bytes > std::uint64_t(maxSsbo)) {
    throw std::runtime_error("voxelize: the fragment list needs " + std::to_string(bytes) +
                             " bytes (" + std::to_string(list.counted) + " fragments), over the " +
                             std::to_string(maxSsbo) +
                             "-byte shader storage limit; use a smaller depth");
  }
  const bool forced = capacityForTest > 0 && capacityForTest < list.counted;
  const std::uint32_t capacity = forced ? capacityForTest : list.counted;
  const std::size_t fragmentBytes = sizeof(shared::VoxelFragment);
  const std::size_t guardBytes = forced ? kGuardFragments * fragmentBytes : 0;
  list.buffer = gl::Buffer("voxelize.fragments", std::size_t(capacity) * fragmentBytes + guardBytes);
  if (glGetError() == GL_OUT_OF_MEMORY) {
    throw std::runtime_error("voxelize: out of GPU memory allocating the fragment list of " +
                             std::to_string(bytes) + " bytes; use a smaller depth");
  }
  const std::uint32_t pattern = 0xA5C3F00Du;
  if (forced) {
    glClearNamedBufferSubData(list.buffer.id(), GL_R32UI, GLintptr(capacity) * GLintptr(fragmentBytes),
                              GLsizeiptr(guardBytes), GL_RED_INTEGER, GL_UNSIGNED_INT, &pattern);
  }
  {
    auto scope = profiler.scope("voxelize.write");
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_FRAGMENTS, list.buffer.id());
    draw(geometry, grid, mode, capacity, true);
    std::uint32_t written = 0;
    counter_.download(&written, sizeof written);
    list.count = std::min(written, capacity);
    if (forced) {
      std::vector<std::uint32_t> guard(guardBytes / sizeof(std::uint32_t));
      glGetNamedBufferSubData(list.buffer.id(), GLintptr(capacity) * GLintptr(fragmentBytes),
                              GLsizeiptr(guardBytes), guard.data());
      for (std::uint32_t word : guard) {
        if (word != pattern) {
          throw std::runtime_error("voxelize: the writing pass wrote past the fragment list's " +
                                   std::to_string(capacity) + " fragments");
        }
      }
    }
    // More fragments than the list holds (the counting and writing passes disagree): the
    // shader kept within the list, so what it holds is a part of the voxels, not all.
    if (written > capacity) {
      throw std::runtime_error("voxelize: the writing pass found " + std::to_string(written) +
                               " fragments, more than the " + std::to_string(capacity) +
                               " the list holds (the counting pass found " +
                               std::to_string(list.counted) + ")");
    }
    if (written != list.counted) {
      throw std::runtime_error("voxelize: the writing pass found " + std::to_string(written) +
                               " fragments but the counting pass " + std::to_string(list.counted));
    }
  }
  gl::checkErrors("voxelize.write");
  return list;
}

}  // namespace svo
