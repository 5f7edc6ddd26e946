// Dynamic geometry in the octree (Crassin et al. 2011): the static part is built once and
// its node pool is kept up to a static watermark; every frame, the dynamic fragments are
// inserted from that watermark by the same flag / allocate / initialise steps. Static nodes
// that an update changes are listed and restored at the start of the next update, and the
// dynamic tiles above the watermark are simply reused, so an update costs what the dynamic
// fragments touch, not the scene. The node pool grows when the dynamic counts demand it.
// When the static octree comes with its values (OctreePipeline::buildValues), DynamicValues
// keeps the neighbours, bricks and filtered values up to date the same way.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/DynamicValues.h"
#include "octree/Octree.h"
#include "octree/OctreeBuilder.h"
#include "gl/Profiler.h"

namespace svo {

struct DynamicUpdateStats {
  std::uint32_t fragments = 0;  // dynamic voxel fragments inserted
  std::uint32_t newTiles = 0;   // tiles above the static watermark
  std::uint32_t touched = 0;    // static nodes changed (restored next update)
  std::uint32_t restored = 0;   // static nodes restored at the start of this update
  bool grew = false;            // the node pool had to grow
  bool values = false;          // the values were updated too
  DynamicValueStats valueStats;
};

class DynamicOctree {
 public:
  DynamicOctree(const gl::ShaderLibrary& shaders, OctreeBuilder& builder);

  // Takes `octree` (a static build) as the static part: keeps a copy of its node pool. When
  // it has its values (bricks, accumulators, neighbours and node positions, as
  // OctreePipeline::buildValues leaves them), updates keep the values up to date as well.
  void setStatic(const Octree& octree);

  // Replaces the previous dynamic content of `octree` with `dynamic` (same grid).
  DynamicUpdateStats update(Octree& octree, const FragmentList& dynamic, Profiler& profiler);

  [[nodiscard]] std::uint32_t staticTiles() const { return staticTiles_; }

 private:
  OctreeBuilder& builder_;
  DynamicValues values_;
  bool withValues_ = false;
  gl::Program restore_;
  gl::Buffer staticNodes_;  // the node pool below the watermark, as built
  std::uint32_t staticTiles_ = 0;
  std::vector<std::vector<Octree::TileRange>> staticRanges_;
  gl::Buffer touched_;  // static nodes the last update changed
  std::uint32_t touchedCount_ = 0;
  gl::Buffer bits_;  // the count step's bit grid, kept between updates
};

}  // namespace svo
