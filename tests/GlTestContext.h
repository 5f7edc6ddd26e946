// One headless OpenGL 4.5 context per test process, made on first use, plus helpers to run
// the GPU voxelization on raw grid-space triangles.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "gl/Context.h"
#include "gl/ShaderLoader.h"
#include "scene/Scene.h"
#include "shared/voxel_fragment.h"
#include "voxelize/ReferenceVoxelizer.h"
#include "voxelize/VoxelizePass.h"

namespace svo::test {

gl::HeadlessContext& glContext();
const gl::ShaderLibrary& shaderLibrary();

// A scene with one static mesh holding `positions` (three per triangle) and one material.
Scene sceneFromTriangles(const std::vector<glm::vec3>& positions,
                         const Material& material = Material{});

// The grid whose grid space equals world space: origin 0, one world unit per voxel.
Grid identityGrid(int depth);

struct GpuVoxels {
  std::vector<shared::VoxelFragment> fragments;
  std::uint32_t counted = 0;
};

GpuVoxels voxelizeOnGpu(const Scene& scene, const Grid& grid, VoxelMode mode);

}  // namespace svo::test
