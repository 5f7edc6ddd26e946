// The subcommands of the `svo` program. Each returns the process exit code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/DepthPlan.h"
#include "app/StudyGrid.h"
#include "demo/DemoState.h"
#include "gi/FrameOptions.h"
#include "render/RenderSettings.h"
#include "voxelize/ReferenceVoxelizer.h"

namespace CLI {
class App;
}

namespace svo::app {

struct VoxelizeArgs {
  std::string scene;  // empty: the embedded default scene
  int depth = 0;      // 0: the scene's voxel depth
  VoxelMode mode = VoxelMode::Conservative;
  std::string image = "out/voxels.png";
  std::string json;  // empty: no JSON stats
  int width = 512;
  int height = 512;
  bool reference = false;  // also run the CPU reference and compare
  bool debug = false;
};
int runVoxelize(const VoxelizeArgs& args);

struct BenchVoxelizeArgs {
  std::vector<std::string> scenes;  // empty: the default scene and the shared bunny
  std::vector<int> depths{6, 7, 8, 9};
  int repeat = 3;
  bool cpu = true;
  std::string json;
};
int runBenchVoxelize(const BenchVoxelizeArgs& args);

struct MemoryArgs {
  std::vector<std::string> scenes;  // in addition to the default scene and the bunny
  std::vector<int> depths{6, 7, 8, 9, 10};
  std::string outDir = "out/memory";
  int budgetMiB = 2048;  // brick textures beyond this are not built; dense sizes beyond it
                         // are marked as computed
};
int runMemory(const MemoryArgs& args);

struct BenchOctreeArgs {
  std::vector<std::string> scenes;  // empty: the default scene and the bunny
  std::vector<int> depths{6, 7, 8, 9};
  int dynamicFrames = 10;  // 0: skip the dynamic-update measurement
  std::string json;
};
int runBenchOctree(const BenchOctreeArgs& args);

enum class VdbSource { Gpu, Reference };

struct ExportVdbArgs {
  std::string scene;  // empty: the embedded default scene
  int depth = 0;      // 0: the scene's voxel depth
  int level = 0;      // 1..depth, or 0 for every level
  VdbSource source = VdbSource::Gpu;
  std::string store = "octree";  // "dense": the dense store per mip level (GPU source only)
  std::string output = "out/octree.vdb";
  std::string octreeOutput;     // with --store dense: also the GPU octree, same run
  std::string referenceOutput;  // with the GPU source: also write the CPU reference here
  std::string provenance;       // "svo <version> <command line>"
  bool checkBounds = false;     // also check the leaves against OpenVDB's mesh-to-volume
  bool attributes = true;       // false: occupancy grids only (no bricks, no brick download)
  bool radiance = true;         // GPU source with attributes: inject the light, write radiance
  // The whole scene's transform (parseSceneTransform); empty: none.
  std::string scale, rotate, translate;
  bool debug = false;  // debug GL context
};
int runExportVdb(const ExportVdbArgs& args);

struct CompareVdbArgs {
  std::string a, b;
  std::string json;              // empty: no JSON
  double maxIouLoss = -1.0;      // < 0: not checked
  double maxError = -1.0;        // < 0: not checked; of the values as exported
  double maxStoredError = -1.0;  // < 0: not checked; of the values premultiplied by opacity
};
// Exit code 3 when a tolerance is exceeded.
int runCompareVdb(const CompareVdbArgs& args);

struct RenderArgs {
  std::string scene;                  // empty: the embedded default scene
  std::vector<float> cameraPosition;  // 3 values, or empty: the scene's camera
  std::vector<float> cameraTarget;    // 3 values, or empty: the scene's camera
  float fovDegrees = 0.0f;            // vertical; 0: the scene camera's
  int width = 512;
  int height = 512;
  bool defaultLight = true;  // a scene without lights gets SceneDefaults' point light
  // Voxel cone tracing (docs/cone-tracing.md).
  std::string store = "octree";   // "octree" or "dense" (docs/dense.md)
  bool densePlain = false;        // dense store: the seed's plain textureLod lookup
  DepthRequest depth;             // -d and --budget-mib (app/DepthPlan.h)
  FrameOptions frame;             // effects, cones, shadows, image: the shared table
  int frames = 1;                         // frames rendered; outputs and timings of the last
  std::string output = "out/render.png";  // empty: no PNG
  std::string pfm;                        // empty: no PFM of the final linear image
  std::string partsDir;                   // empty: no part images
  std::string json;                       // empty: no JSON stats
  bool debug = false;
};
int runRender(const RenderArgs& args);

struct BenchConesArgs {
  std::string scene;             // empty: the embedded default scene
  std::vector<std::string> stores{"octree", "dense"};  // timed in this order, ratios between
  std::vector<int> depths{7, 8, 9};
  std::vector<int> sizes{256, 512};
  int repeat = 3;                // timed cone passes per case (median kept)
  float glossyRoughness = 0.2f;  // of the glossy cone in the skipping comparison
  bool defaultLight = true;      // as in RenderArgs
  std::string json;
};
int runBenchCones(const BenchConesArgs& args);

struct DemoArgs {
  std::string scene;  // empty: the embedded default scene
  int width = 1280;   // window
  int height = 720;
  // As in RenderArgs.
  std::string store = "octree";  // "octree" or "dense"; the panel switches it
  DepthRequest depth;  // -d and --budget-mib (app/DepthPlan.h); checked at start
  FrameOptions frame = demo::demoFrameDefaults();
  // The demo's own.
  int renderScale = 1;
  int frames = 0;           // 0: until the window is closed
  std::string cameraPath;   // a file, or "orbit"
  std::string screenshot;   // PNG at the end and on F12
  bool animate = true;
  float timeStep = 0.0f;    // > 0: fixed animation step per frame
  std::string view = "final";
  int level = 0;            // voxel / box view level; 0: depth - 1
  bool cycleViews = false;
  bool ui = true;
  bool bench = false;
  int benchFrames = 10;
  std::string benchJson;  // --bench: also write the results as JSON here
  bool debug = false;
};
int runDemo(const DemoArgs& args);

struct ReferenceArgs {
  std::string scene;                  // empty: the embedded default scene
  std::vector<float> cameraPosition;  // 3 values, or empty: the scene's camera (as render)
  std::vector<float> cameraTarget;
  float fovDegrees = 0.0f;            // vertical; 0: the scene camera's
  int width = 256;
  int height = 256;
  int depth = 0;                      // the AO grid's depth; 0: the scene's
  int bounces = 1;
  int spp = 65536;                    // samples per pixel at most
  double targetRse = 0.01;            // relative standard error to stop at; 0: run --spp
  float aoFalloff = 2.0f;
  float ambient = 0.0f;               // sky radiance escaping rays see
  bool defaultLight = true;           // as in RenderArgs
  std::uint64_t seed = 1;
  int threads = 0;                    // 0: every hardware thread
  std::string outDir = "out/reference";
  std::string cacheDir = "out/reference-cache";
  bool cache = true;
  std::string json;                   // empty: only <out-dir>/reference.json
};
int runReference(const ReferenceArgs& args);
// Adds `svo reference` and its options to `cli` (src/app/ReferenceCommand.cpp).
CLI::App* addReferenceCommand(CLI::App& cli, ReferenceArgs& args);

struct ConeCheckArgs {
  std::string scene;  // empty: the embedded default scene
  int depth = 0;      // 0: the scene's
  int width = 128;    // the image the points come from
  int height = 128;
  int stride = 4;     // every stride-th pixel in x and y
  int coneRays = 256;
  int hemisphereRays = 1024;
  std::string coneSet = "7";
  float apertureDegrees = 60.0f;
  float stepFactor = 0.5f;  // cone step length / cone diameter (render's --step)
  VoxelMode voxelMode = VoxelMode::Conservative;  // app/VoxelModeFlag.h
  std::string store = "octree";
  std::uint64_t seed = 1;
  bool perCone = false;
  std::string json;
};
int runConeCheck(const ConeCheckArgs& args);
// Adds `svo cone-check` and its options to `cli` (src/app/ConeCheckCommand.cpp).
CLI::App* addConeCheckCommand(CLI::App& cli, ConeCheckArgs& args);

struct StabilityArgs {
  std::string scenesDir = "scenes/stability";
  std::vector<std::string> stores{"octree", "dense"};
  int stride = 4;
  int coneRays = 256;
  int motionSteps = 16;  // the motion case: steps of 1/8 voxel (16: two voxels)
  VoxelMode voxelMode = VoxelMode::Conservative;  // app/VoxelModeFlag.h
  std::string json;
};
int runStability(const StabilityArgs& args);
// Adds `svo stability` and its options to `cli` (src/app/StabilityCommand.cpp).
CLI::App* addStabilityCommand(CLI::App& cli, StabilityArgs& args);

struct StudyArgs {
  std::string scene;  // empty: the embedded default scene
  StudyGridArgs grid;
  // --depths as given: depths, or "auto" for the deepest whose pools fit --budget-mib; every
  // depth of the sweep is planned against the budget before any GPU work (gi/StorePlan.h).
  std::vector<std::string> depths{"5", "6", "7", "8"};
  int budgetMiB = 0;  // 0: the default budget
  int width = 128;
  int height = 128;
  int bounces = 1;
  int referenceSpp = 65536;
  double referenceRse = 0.01;
  float edgeJump = 0.0f;  // world units; 0: 5% of the camera's distance to the scene
  std::string outDir = "out/study";
  std::string cacheDir = "out/reference-cache";
  bool defaultLight = true;
};
int runStudy(const StudyArgs& args);
// Adds `svo study` and its options to `cli` (src/app/StudyCommand.cpp).
CLI::App* addStudyCommand(CLI::App& cli, StudyArgs& args);


int runInfo(bool debug);

}  // namespace svo::app
