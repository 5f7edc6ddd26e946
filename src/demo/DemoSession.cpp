#include "demo/DemoSession.h"

#include "gl/GlError.h"
#include "octree/OctreePipeline.h"
#include "scene/TriangleSoup.h"

namespace svo::demo {

DemoSession::DemoSession(const gl::ShaderLibrary& shaders, DemoScene scene,
                         const DemoControls& controls, glm::ivec2 frame, Profiler& profiler)
    : shaders_(shaders),
      scene_(std::move(scene)),
      gi_(shaders),
      renderer_(std::make_unique<Renderer>(shaders, renderSettings(controls, frame.x, frame.y))),
      views_(std::make_unique<DemoViews>(shaders)) {
  gi_.setStatistics(false);  // the demo shows no cone statistics: its frames read nothing back
  {
    auto s = profiler.scope("upload.geometry");
    geometry_ = std::make_unique<GpuGeometry>(scene_.scene, flatten(scene_.scene));
  }
  rebuild(controls.depth, controls.store, profiler);
}

void DemoSession::rebuild(int depth, VoxelStore store, Profiler& profiler) {
  gi_.buildDynamic(scene_.scene, depth, profiler,
                   store == VoxelStore::DenseGrid ? StoreKind::Dense : StoreKind::Octree);
  depth_ = depth;
  store_ = store;
  update_ = {};
  ++updates_;
}

void DemoSession::render(const DemoControls& controls, const Camera& camera, float time,
                         glm::ivec2 frame, Profiler& profiler) {
  auto scope = profiler.scope("render");
  if (!scene_.scene.lights.empty()) applyLight(controls.light, scene_.scene.lights[0]);
  const RenderSettings settings = renderSettings(controls, frame.x, frame.y);
  if (frame.x != renderer_->settings().width || frame.y != renderer_->settings().height) {
    auto s = profiler.scope("targets.resize");
    renderer_ = std::make_unique<Renderer>(shaders_, settings);
  } else {
    renderer_->setSettings(settings);
  }
  if (controls.depth != depth_ || controls.store != store_) {
    rebuild(controls.depth, controls.store, profiler);
  }
  if (time != time_) {
    time_ = time;
    offset_ = animationOffset(time, 1.0f, scene_.amplitude, scene_.towards);
    scene_.place(offset_);
    {
      auto s = profiler.scope("dynamic.geometry");
      geometry_ = std::make_unique<GpuGeometry>(scene_.scene, flatten(scene_.scene));
    }
    {
      auto s = profiler.scope("dynamic.octree");
      update_ = gi_.updateDynamic(scene_.scene, profiler);
      ++updates_;
    }
  }
  // A frame in which nothing the radiance is made from changed (the camera moved, or
  // nothing did) keeps the last radiance: the cone pass alone.
  gi_.frame(*renderer_, scene_.scene, *geometry_, camera, indirectSettings(controls), profiler,
            GlobalIllumination::RadianceUpdate::WhenChanged);
  gl::checkErrors("demo.render");
}

void DemoSession::show(const DemoControls& controls, glm::ivec2 viewport, Profiler& profiler) {
  auto scope = profiler.scope("view");
  // The voxel view and the slices of albedo, normal and emission show attribute bricks, which
  // the octree makes only when asked (a dynamic update drops them again).
  const bool attributes =
      controls.view == View::Voxels ||
      (controls.view == View::BrickSlice && controls.brickTexture != BrickTexture::Opacity &&
       controls.brickTexture != BrickTexture::RadianceXp);
  if (attributes && gi_.voxels().octree.bricks().used > 0) gi_.brickAttributes(profiler);
  views_->show(controls, *renderer_, gi_, viewport, profiler);
}

std::string DemoSession::reloadShaders() {
  try {
    auto renderer = std::make_unique<Renderer>(shaders_, renderer_->settings());
    auto views = std::make_unique<DemoViews>(shaders_);
    gi_.reloadShaders(shaders_);  // last: replaces its programs only when all compiled
    renderer_ = std::move(renderer);
    views_ = std::move(views);
  } catch (const gl::ShaderError& e) {
    return e.what();
  }
  return {};
}

std::vector<MemoryLine> DemoSession::memory() const {
  std::vector<MemoryLine> lines;
  if (gi_.store() == StoreKind::Dense) {
    for (const PoolFigure& f : denseMeasuredFigures(gi_.dense())) {
      lines.push_back({f.name, f.allocatedBytes, f.usedBytes});
    }
    const FragmentList& dyn = gi_.dynamicFragments();
    lines.push_back({"dynamic fragment list", dyn.buffer.size(), dyn.bytes()});
    lines.push_back({"renderer targets", renderer_->targetBytes(), renderer_->targetBytes()});
    lines.push_back({"light views", renderer_->lightViewBytes(), renderer_->lightViewBytes()});
    lines.push_back({"cone targets", gi_.cones().bytes(), gi_.cones().bytes()});
    lines.push_back({"geometry", geometry_->bytes(), geometry_->bytes()});
    lines.push_back({"demo views", views_->bytes(), views_->bytes()});
    return lines;
  }
  for (const PoolFigure& f : poolFigures(gi_.voxels())) {
    lines.push_back({f.name, f.allocatedBytes, f.usedBytes});
  }
  const FragmentList& dyn = gi_.dynamicFragments();
  lines.push_back({"dynamic fragment list", dyn.buffer.size(), dyn.bytes()});
  const std::uint64_t acc = gi_.voxels().octree.leafAccumulators().size();
  lines.push_back({"leaf accumulators (dynamic)", acc, acc});
  const RadiancePool& r = gi_.radiance();
  const BrickPool& b = gi_.voxels().octree.bricks();
  lines.push_back({"radiance pool (6 directions, leaf colour)", r.textureBytes(),
                   r.textureBytes() * b.used / std::max<std::uint32_t>(1, b.capacity())});
  lines.push_back({"radiance injection sums", r.injectionBytes(), r.injectionBytes()});
  lines.push_back({"renderer targets", renderer_->targetBytes(), renderer_->targetBytes()});
  lines.push_back({"light views", renderer_->lightViewBytes(), renderer_->lightViewBytes()});
  lines.push_back({"cone targets", gi_.cones().bytes(), gi_.cones().bytes()});
  lines.push_back({"geometry", geometry_->bytes(), geometry_->bytes()});
  lines.push_back({"demo views", views_->bytes(), views_->bytes()});
  return lines;
}

}  // namespace svo::demo
