// One frame of global illumination with the deferred renderer, in order: shadow maps (the
// light views), light injection into the octree, the radiance mipmap, the G-buffer, the cone
// tracing pass, direct light (with cone soft shadows when asked) and the composite. The
// octree of the static geometry is built once, by build(); with buildDynamic() the scene's
// dynamic meshes (Mesh::dynamic) are kept apart and re-inserted every frame by
// updateDynamic() through DynamicOctree (node pool, neighbours, bricks and values of what
// they touch). With StoreKind::Dense the same frame runs over the dense store of the seed
// thesis instead (src/dense, docs/dense.md): the same fragments, light views, cone pass and
// pass names; dynamic meshes are re-voxelized into it and its mips rebuilt (DenseDynamic).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dense/DenseBuilder.h"
#include "dense/DenseDynamic.h"
#include "gi/DenseRadiance.h"
#include "dense/DenseStore.h"
#include "gi/ConeTracePass.h"
#include "gi/StoreKind.h"
#include "gi/LightInjection.h"
#include "gi/RadianceBounce.h"
#include "gi/RadiancePool.h"
#include "gl/ShaderLoader.h"
#include "octree/DynamicOctree.h"
#include "octree/OctreeBuilder.h"
#include "octree/OctreePipeline.h"
#include "render/Renderer.h"
#include "gl/Profiler.h"
#include "scene/Scene.h"
#include "geometry/GpuGeometry.h"
#include "voxelize/VoxelizePass.h"

namespace svo {

class GlobalIllumination {
 public:
  explicit GlobalIllumination(const gl::ShaderLibrary& shaders);
  ~GlobalIllumination();
  GlobalIllumination(const GlobalIllumination&) = delete;
  GlobalIllumination& operator=(const GlobalIllumination&) = delete;

  // The voxelization every later build and dynamic update uses (docs/voxelization.md):
  // conservative (the default, the renderer's) or thin. A change takes effect at the next
  // build, buildDynamic or updateDynamic.
  void setVoxelMode(VoxelMode mode) { voxelMode_ = mode; }
  [[nodiscard]] VoxelMode voxelMode() const { return voxelMode_; }

  // Voxelizes `geometry` and builds the octree at `depth`, and sizes the radiance pool (pass
  // "octree"); or, with StoreKind::Dense, fills the dense store at 2^depth per axis (pass
  // "dense"). The other store is released.
  void build(const Scene& scene, const GpuGeometry& geometry, int depth, Profiler& profiler,
             StoreKind store = StoreKind::Octree);

  // Like build(), but only the scene's static meshes make the static octree (built with its
  // values and the buffers a dynamic update needs), and the dynamic meshes are inserted
  // where they are now (updateDynamic). The grid is fitted to the whole scene as it is now
  // and stays fixed: dynamic content that moves out of it is clipped.
  void buildDynamic(const Scene& scene, int depth, Profiler& profiler,
                    StoreKind store = StoreKind::Octree);

  // Re-voxelizes the scene's dynamic meshes where they are now and replaces the previous
  // dynamic content of the octree; resizes the radiance pool when the brick pool grew.
  // Needs buildDynamic() first (throws std::logic_error otherwise).
  // With the dense store the returned stats hold the fragment count only; denseUpdate() the rest.
  DynamicUpdateStats updateDynamic(const Scene& scene, Profiler& profiler);
  [[nodiscard]] bool dynamic() const { return dynamic_ != nullptr || denseDynamic_ != nullptr; }
  [[nodiscard]] const DenseUpdateStats& denseUpdate() const { return denseUpdate_; }
  // The dynamic fragments of the last update (count 0 before any or without dynamic meshes).
  [[nodiscard]] const FragmentList& dynamicFragments() const { return dynamicList_; }
  // World-space bounds of the voxels of dynamicFragments() (empty when there are none);
  // reads the list back.
  [[nodiscard]] Bounds dynamicFragmentBounds() const;

  // Whether frame() updates the radiance (light injection and the radiance mipmap) on every
  // frame, or only when what it is made from changed since the last update: the lights, the
  // shadow settings, the bounce count (and the cones of the bounces), the store or its
  // contents (build, buildDynamic, updateDynamic, reloadShaders). The shadow maps are drawn on every frame either way (the direct light
  // reads them, and they follow the geometry passed in).
  enum class RadianceUpdate { EveryFrame, WhenChanged };

  // Renders one frame into `renderer` (its display() and linear() hold the result).
  void frame(Renderer& renderer, const Scene& scene, const GpuGeometry& geometry,
             const Camera& camera, const IndirectSettings& settings, Profiler& profiler,
             RadianceUpdate update = RadianceUpdate::EveryFrame);
  // Whether the last frame() kept the radiance of an earlier frame (RadianceUpdate::WhenChanged
  // with nothing changed): no injection or radiance pass ran.
  [[nodiscard]] bool radianceKept() const { return radianceKept_; }

  // The cone-tracing pass alone, on the G-buffer of the last frame (benchmarks): returns its
  // wall time in ms after glFinish; its statistics replace coneStats().
  double traceOnly(const Renderer& renderer, const Scene& scene, const IndirectSettings& settings,
                   Profiler& profiler);

  // Rebuilds the per-frame programs (light injection, radiance, cones) from `shaders`. All
  // are compiled before any is replaced: on a gl::ShaderError (rethrown) the old ones stay.
  // The octree build passes are compiled again by the next build.
  void reloadShaders(const gl::ShaderLibrary& shaders);

  [[nodiscard]] StoreKind store() const { return store_; }
  // The octree (empty while the dense store is built) and the dense store (empty otherwise).
  [[nodiscard]] const SparseVoxels& voxels() const { return voxels_; }
  // Makes the octree's albedo, normal and emission bricks, which no frame reads
  // (OctreePipeline::attributes), for a view that shows them; a no-op where they exist.
  void brickAttributes(Profiler& profiler) { pipeline_.attributes(voxels_.octree, profiler); }
  [[nodiscard]] const DenseStore& dense() const { return dense_; }
  [[nodiscard]] const RadiancePool& radiance() const { return radiance_; }
  [[nodiscard]] const ConeTracePass& cones() const { return cones_; }
  [[nodiscard]] const IndirectStats& coneStats() const { return stats_; }
  [[nodiscard]] double coneMilliseconds() const { return coneMs_; }  // wall time, last frame
  // Whether frame() gathers the statistics above: the cone pass's sample counts are read
  // back and its wall time taken between two glFinish calls, so a frame with them waits
  // for the GPU. On by default (the command-line reports print them); a real-time loop
  // switches them off, and its frame then reads nothing back (traceOnly() always does).
  void setStatistics(bool on) { statistics_ = on; }
  [[nodiscard]] bool statistics() const { return statistics_; }

 private:
  void buildDense(const Scene& scene, const GpuGeometry* geometry, int depth, Profiler& profiler,
                  bool dynamic);
  void makeDensePasses();
  IndirectInputs traceCones(const Renderer& renderer, const Scene& scene,
                            const IndirectSettings& settings, Profiler& profiler,
                            IndirectStats* stats);
  // What the radiance of the last update was made from (RadianceUpdate::WhenChanged).
  struct RadianceInputs {
    std::uint64_t contents = 0;  // contents_ at the update
    StoreKind store = StoreKind::Octree;
    std::vector<Light> lights;
    ShadowSettings shadows;
    int bounces = 1;
    ConeSettings bounceCones;  // the bounces' cones (default with one bounce)
    bool operator==(const RadianceInputs&) const = default;
  };
  // Counts the changes of the store's contents and of the per-frame programs.
  std::uint64_t contents_ = 0;
  std::optional<RadianceInputs> radianceInputs_;
  bool radianceKept_ = false;
  const gl::ShaderLibrary* shaders_;
  OctreePipeline pipeline_;
  RadianceBuilder radianceBuilder_;
  RadianceBounce bounce_;
  LightInjection injection_;
  ConeTracePass cones_;
  SparseVoxels voxels_;
  RadiancePool radiance_;
  IndirectStats stats_;
  double coneMs_ = 0.0;
  bool statistics_ = true;
  // Dynamic geometry (buildDynamic): made on first use.
  std::unique_ptr<VoxelizePass> voxelize_;
  std::unique_ptr<OctreeBuilder> builder_;
  std::unique_ptr<DynamicOctree> dynamic_;
  FragmentList dynamicList_;
  // The dense store (StoreKind::Dense): passes made on first use.
  StoreKind store_ = StoreKind::Octree;
  VoxelMode voxelMode_ = VoxelMode::Conservative;
  std::unique_ptr<DenseBuilder> denseBuilder_;
  std::unique_ptr<DenseRadiance> denseRadiance_;
  std::unique_ptr<DenseDynamic> denseDynamic_;
  DenseStore dense_;
  DenseUpdateStats denseUpdate_;
};

}  // namespace svo
