// `svo demo`: the interactive demo (src/demo) with the options of `svo render` where they
// apply, and its benchmark (--bench).
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/Commands.h"
#include "app/SharedScenes.h"
#include "demo/DemoApp.h"
#include "gl/Checks.h"
#include "demo/DemoState.h"
#include "gi/ConeTracer.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "voxelize/Grid.h"

namespace svo::app {
namespace {

demo::View parseView(const std::string& name) {
  static const char* names[] = {"final",  "direct", "indirect", "glossy", "ao",
                                "normal", "albedo", "voxels",   "boxes",  "slice"};
  for (int i = 0; i < demo::kViewCount; ++i) {
    if (name == names[i]) return demo::View(i);
  }
  throw std::invalid_argument("--view: '" + name +
                              "' is not a view; expected final, direct, indirect, glossy, ao, "
                              "normal, albedo, voxels, boxes or slice");
}

}  // namespace

int runDemo(const DemoArgs& args) {
  demo::DemoControls c;
  c.frame = args.frame;
  c.store = parseStoreKind(args.store) == StoreKind::Dense ? demo::VoxelStore::DenseGrid
                                                           : demo::VoxelStore::SparseOctree;
  c.renderScale = args.renderScale;
  c.animate = args.animate;
  c.view = parseView(args.view);

  // The depth is planned for each scene once it is loaded, before any GPU work on it
  // (app/DepthPlan.h); a voxel level of 0 means depth - 1.
  const StoreKind store = parseStoreKind(args.store);
  c.voxelLevel = args.level;
  const auto planner = [store](const DepthRequest& request) {
    return [store, request](const Scene& scene) {
      return planDepth("demo", scene, flatten(scene), request, store);
    };
  };
  if (args.bench) {
    demo::BenchOptions b;
    b.scenes = args.scene.empty() ? defaultScenes("demo --bench") : std::vector<std::string>{args.scene};
    b.width = args.width;
    b.height = args.height;
    b.frames = args.benchFrames;
    b.json = args.benchJson;
    b.debug = args.debug;
    DepthRequest request = args.depth;
    if (request.depth.empty()) request.depth = "6";  // the bench's depth for every scene
    b.planDepth = planner(request);
    c.voxelLevel = 0;
    c.view = demo::View::Final;
    return demo::runDemoBench(b, c);
  }
  demo::DemoOptions o;
  o.planDepth = planner(args.depth);
  o.scene = args.scene;
  o.width = args.width;
  o.height = args.height;
  o.frames = args.frames;
  o.soak = args.frames > 1;
  // A soak is a request for checking, as in render: GL errors after every frame.
  if (o.soak) gl::setChecks(true);
  o.cameraPath = args.cameraPath;
  o.screenshot = args.screenshot;
  o.timeStep = args.timeStep;
  o.ui = args.ui;
  o.cycleViews = args.cycleViews;
  o.debug = args.debug;
  return demo::runDemo(o, c);
}

}  // namespace svo::app
