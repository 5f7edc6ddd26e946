// What the demo window shows (shaders/demo/): a renderer texture through view.frag (the final
// image or a part), the voxels of one octree level ray marched through the node pool
// (voxels.comp), wireframe boxes of one level's nodes (boxes.vert, GL_LINES from the node
// pool and node positions), and a z slice of a brick-pool texture.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "demo/DemoState.h"
#include "gi/GlobalIllumination.h"
#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "render/Renderer.h"
#include "gl/Profiler.h"

namespace svo::demo {

class DemoViews {
 public:
  // Compiles the programs; throws gl::ShaderError naming the file and line.
  explicit DemoViews(const gl::ShaderLibrary& shaders);

  // Draws controls.view into the viewport (0, 0, viewport) of the bound draw framebuffer
  // (pass "view").
  void show(const DemoControls& controls, const Renderer& renderer, const GlobalIllumination& gi,
            glm::ivec2 viewport, Profiler& profiler);

  // The number of z slices of the brick pool (the slice slider's range).
  static int brickSlices(const GlobalIllumination& gi);
  [[nodiscard]] std::size_t bytes() const;

 private:
  void blit(const gl::Texture& texture, int mode, const DemoControls& controls,
            glm::ivec2 viewport) const;
  void voxels(const DemoControls& controls, const Renderer& renderer, const GlobalIllumination& gi,
              Profiler& profiler);
  void boxes(const DemoControls& controls, const Renderer& renderer, const GlobalIllumination& gi,
             glm::ivec2 viewport, Profiler& profiler) const;

  gl::Program view_;
  gl::Program voxels_;
  gl::Program boxes_;
  gl::VertexArray vao_;
  gl::Sampler linear_;
  gl::Texture voxelImage_;
  glm::ivec2 voxelSize_{0};
};

}  // namespace svo::demo
