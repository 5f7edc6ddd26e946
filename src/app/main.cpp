// svo: sparse voxel octree global illumination. The command-line entry point.
#include <cstdio>
#include <exception>
#include <map>
#include <optional>

#include <CLI/CLI.hpp>

#include "app/Commands.h"
#include "app/DepthPlan.h"
#include "app/FrameFlags.h"
#include "app/InputChecks.h"
#include "app/VdbCli.h"
#include "app/VoxelModeFlag.h"
#include "voxelize/Grid.h"

int main(int argc, char** argv) {
  using namespace svo;
  CLI::App cli{"svo: a sparse voxel octree renderer with voxel cone tracing (OpenGL 4.5)"};
  cli.require_subcommand(1);

  app::VoxelizeArgs vox;
  CLI::App* voxelize = cli.add_subcommand(
      "voxelize", "Voxelize a scene on the GPU, print counts and timings, write a picture");
  voxelize
      ->add_option("scene", vox.scene,
                   "Scene file (.json, .obj, .gltf, .glb); default: the "
                   "embedded Cornell box")
      ->check(CLI::ExistingFile);
  voxelize
      ->add_option("-d,--depth", vox.depth,
                   "Octree depth D: 2^D voxels per axis (default: "
                   "the scene's)")
      ->check(CLI::Range(kMinDepth, kMaxDepth));
  app::addVoxelModeOption(*voxelize, "-m,--mode", vox.mode);
  voxelize->add_option("-o,--image", vox.image, "PNG picture of the voxels")->capture_default_str();
  voxelize->add_option("--width", vox.width, "Picture width")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  voxelize->add_option("--height", vox.height, "Picture height")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  voxelize->add_option("--json", vox.json, "Write the counts and timings as JSON here");
  voxelize->add_flag("--reference", vox.reference,
                     "Also run the CPU reference voxelizer and compare: voxels, fragments per "
                     "voxel and mean values (exit 2 on a difference)");
  voxelize->add_flag("--debug", vox.debug, "Debug GL context; KHR_debug messages to stderr");

  app::BenchVoxelizeArgs bench;
  CLI::App* benchCmd = cli.add_subcommand(
      "bench-voxelize", "Voxel fragments per second of the GPU pass and the CPU reference");
  benchCmd
      ->add_option("--scene", bench.scenes,
                   "Scenes to measure (default: the Cornell box and "
                   "the Stanford bunny)")
      ->check(CLI::ExistingFile);
  benchCmd->add_option("--depths", bench.depths, "Depths to measure")
      ->check(CLI::Range(kMinDepth, kMaxDepth))
      ->delimiter(',')
      ->capture_default_str();
  benchCmd->add_option("--repeat", bench.repeat, "Timed repetitions per case (median is kept)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  benchCmd->add_flag("!--no-cpu", bench.cpu, "Skip the CPU reference");
  benchCmd->add_option("--json", bench.json, "Write the results as JSON here");

  app::BenchOctreeArgs benchOctree;
  CLI::App* benchOctreeCmd =
      cli.add_subcommand("bench-octree", "Octree build time per stage and per level");
  benchOctreeCmd
      ->add_option("--scene", benchOctree.scenes, "Scenes (default: the Cornell box and the bunny)")
      ->check(CLI::ExistingFile);
  benchOctreeCmd->add_option("--depths", benchOctree.depths, "Depths to measure")
      ->check(CLI::Range(kMinDepth, kMaxDepth))
      ->delimiter(',')
      ->capture_default_str();
  benchOctreeCmd
      ->add_option("--dynamic-frames", benchOctree.dynamicFrames,
                   "Frames of the dynamic update against a full rebuild (0: skip)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  benchOctreeCmd->add_option("--json", benchOctree.json, "Write the results as JSON here");

  app::MemoryArgs memory;
  CLI::App* memoryCmd = cli.add_subcommand(
      "memory", "Measured octree pool sizes against a dense grid: table, JSON and PNG chart");
  memoryCmd
      ->add_option("scenes", memory.scenes, "More scenes, after the default scene and the bunny")
      ->check(CLI::ExistingFile);
  memoryCmd->add_option("--depths", memory.depths, "Depths to measure")
      ->check(CLI::Range(kMinDepth, kMaxDepth))
      ->delimiter(',')
      ->capture_default_str();
  memoryCmd->add_option("--out-dir", memory.outDir, "Folder for memory.json and memory.png")
      ->capture_default_str();
  memoryCmd
      ->add_option(
          "--budget-mib", memory.budgetMiB,
          "A row whose planned peak (every octree pool, the build's "
          "accumulators included) is larger is not built; dense grids larger are computed by "
          "formula only")
      ->check(CLI::Range(16, 1 << 20))
      ->capture_default_str();

  app::VdbCommands vdb;
  app::addVdbCommands(cli, vdb, "svo", argc, argv);

  app::RenderArgs render;
  CLI::App* renderCmd = cli.add_subcommand(
      "render",
      "Render one frame headless with global illumination: octree, light injection, radiance "
      "mipmap, cone tracing (indirect diffuse, glossy, AO, soft shadows), direct light, "
      "compositing");
  renderCmd
      ->add_option("scene", render.scene,
                   "Scene file (.json, .obj, .gltf, .glb); default: the embedded Cornell box")
      ->check(CLI::ExistingFile);
  renderCmd->add_option("--camera-position", render.cameraPosition, "Camera position x,y,z")
      ->delimiter(',')
      ->expected(3);
  renderCmd->add_option("--camera-target", render.cameraTarget, "Point the camera looks at x,y,z")
      ->delimiter(',')
      ->expected(3);
  renderCmd->add_option("--fov", render.fovDegrees, "Vertical field of view in degrees")
      ->check(CLI::Range(1.0f, 179.0f));
  renderCmd->add_option("--width", render.width, "Image width")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  renderCmd->add_option("--height", render.height, "Image height")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  renderCmd->add_flag("!--no-default-light", render.defaultLight,
                      "Render a scene without lights as it is (else a point light is added)");
  renderCmd
      ->add_option("--store", render.store,
                   "Voxel store the cones sample: octree (sparse voxel octree) or dense "
                   "(the seed thesis's mipmapped 3D textures, docs/dense.md)")
      ->check(CLI::IsMember({"octree", "dense"}))
      ->capture_default_str();
  renderCmd->add_flag("--dense-plain", render.densePlain,
                      "Dense store: the seed's plain trilinear lookup (empty cells read their "
                      "neighbours) instead of empty cells reading 0 as in the octree");
  app::addDepthOptions(*renderCmd, render.depth, "Octree depth");
  // Effects, cones, shadows and image: the table render, demo and study share.
  app::addFrameOptions(*renderCmd, render.frame);
  renderCmd
      ->add_option("--frames", render.frames,
                   "Frames to render; timings are the last frame's (the first one also "
                   "allocates the shadow maps). Above 1: a soak, with GL errors checked "
                   "after every frame and memory and frame time reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  renderCmd->add_option("-o,--output", render.output, "PNG of the final image (sRGB)")
      ->capture_default_str();
  renderCmd->add_option("--pfm", render.pfm, "PFM of the final linear radiance");
  renderCmd->add_option("--parts-dir", render.partsDir,
                        "Folder for the parts: direct, indirect-diffuse, glossy, ao (PNG and "
                        "PFM), normal and albedo (PNG)");
  renderCmd->add_option("--json", render.json, "Write the settings, timings and memory as JSON");
  renderCmd->add_flag("--debug", render.debug, "Debug GL context; KHR_debug messages to stderr");

  app::BenchConesArgs benchCones;
  CLI::App* benchConesCmd = cli.add_subcommand(
      "bench-cones", "Per-pass times and cone samples per second; empty-space skipping on and off");
  benchConesCmd
      ->add_option("scene", benchCones.scene, "Scene file; default: the embedded Cornell box")
      ->check(CLI::ExistingFile);
  benchConesCmd->add_flag("!--no-default-light", benchCones.defaultLight,
                          "Measure a scene without lights as it is (else a point light is added)");
  benchConesCmd
      ->add_option("--store", benchCones.stores,
                   "Voxel stores to time, in this run (octree, dense); ratios between "
                   "the first two")
      ->check(CLI::IsMember({"octree", "dense"}))
      ->delimiter(',')
      ->capture_default_str();
  benchConesCmd->add_option("--depths", benchCones.depths, "Octree depths (2^D voxels per axis)")
      ->check(CLI::Range(kMinDepth, kMaxDepth))
      ->delimiter(',')
      ->capture_default_str();
  benchConesCmd->add_option("--sizes", benchCones.sizes, "Square image sizes")
      ->check(CLI::Range(16, 4096))
      ->delimiter(',')
      ->capture_default_str();
  benchConesCmd
      ->add_option("--repeat", benchCones.repeat, "Timed cone passes per case (median kept)")
      ->check(CLI::Range(1, 50))
      ->capture_default_str();
  benchConesCmd
      ->add_option("--glossy-roughness", benchCones.glossyRoughness,
                   "Roughness of the glossy cone in the skipping comparison")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  benchConesCmd->add_option("--json", benchCones.json, "Write the results as JSON here");

  app::DemoArgs demo;
  CLI::App* demoCmd = cli.add_subcommand(
      "demo",
      "Interactive window: every effect live, a moving dynamic object re-voxelized each frame, "
      "an ImGui panel, profiler, memory and voxel views (docs/demo.md)");
  demoCmd->add_option("scene", demo.scene, "Scene file; default: the embedded Cornell box")
      ->check(CLI::ExistingFile);
  demoCmd->add_option("--width", demo.width, "Window width (--bench: frame width, 640)")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  demoCmd->add_option("--height", demo.height, "Window height (--bench: 360)")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  demoCmd
      ->add_option("--store", demo.store,
                   "Voxel store at start: octree or dense (the panel "
                   "switches it without a restart)")
      ->check(CLI::IsMember({"octree", "dense"}))
      ->capture_default_str();
  app::addDepthOptions(*demoCmd, demo.depth, "Octree depth at start");
  app::addFrameOptions(*demoCmd, demo.frame);
  demoCmd->add_option("--render-scale", demo.renderScale, "Render at the window size / this")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  demoCmd->add_option("--frames", demo.frames, "Frames to render, then close (0: until closed)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  demoCmd->add_option("--camera-path", demo.cameraPath,
                      "Scripted camera: a file of 'time px py pz tx ty tz' lines, or 'orbit' "
                      "(a quarter turn about the scene in 8 s)");
  demoCmd->add_option("--screenshot", demo.screenshot,
                      "PNG of the window after the last frame (also written by F12)");
  demoCmd->add_flag("--animate,!--no-animate", demo.animate,
                    "Move the dynamic object (default on)");
  demoCmd
      ->add_option("--time-step", demo.timeStep,
                   "Seconds of animation and camera path per frame (0: real time)")
      ->check(CLI::Range(0.0f, 10.0f))
      ->capture_default_str();
  demoCmd
      ->add_option("--view", demo.view,
                   "Start view: final, direct, indirect, glossy, ao, normal, albedo, voxels, "
                   "boxes or slice")
      ->capture_default_str();
  demoCmd->add_option("--level", demo.level, "Octree level of the voxel and box views, 1..D-1 (0: D-1, the leaves, which hold 2x2x2 voxels)")
      ->check(CLI::Range(0, kMaxDepth));
  demoCmd->add_flag("--cycle-views", demo.cycleViews, "Show each view in turn, one per frame");
  demoCmd->add_flag("!--no-ui", demo.ui, "No ImGui windows");
  demoCmd->add_flag("--bench", demo.bench,
                    "Benchmark: frame time and per-pass split, the dynamic object still and "
                    "moving, on the default scene and the bunny (or SCENE)");
  demoCmd->add_option("--bench-frames", demo.benchFrames, "Timed frames per benchmark case")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  demoCmd->add_option("--bench-json", demo.benchJson,
                      "--bench: also write the results as JSON here");
  demoCmd->add_flag("--debug", demo.debug, "Debug GL context; KHR_debug messages to stderr");

  app::ReferenceArgs reference;
  CLI::App* referenceCmd = app::addReferenceCommand(cli, reference);

  app::StudyArgs study;
  CLI::App* studyCmd = app::addStudyCommand(cli, study);

  app::ConeCheckArgs coneCheck;
  CLI::App* coneCheckCmd = app::addConeCheckCommand(cli, coneCheck);

  app::StabilityArgs stability;
  CLI::App* stabilityCmd = app::addStabilityCommand(cli, stability);

  bool infoDebug = false;
  CLI::App* info = cli.add_subcommand("info", "Print the OpenGL context svo gets on this machine");
  info->add_flag("--debug", infoDebug, "Debug GL context");

  app::requireFiniteNumbers(cli);
  CLI11_PARSE(cli, argc, argv);
  try {
    // An output that is an input of the same run (or a folder) is refused before any work.
    if (*voxelize) {
      app::checkOutputs({{"the scene", vox.scene}}, {{"-o", vox.image}, {"--json", vox.json}});
    }
    if (*renderCmd) {
      app::checkOutputs({{"the scene", render.scene}},
                        {{"-o", render.output}, {"--pfm", render.pfm}, {"--json", render.json}});
    }
    if (*voxelize) return app::runVoxelize(vox);
    if (*benchCmd) return app::runBenchVoxelize(bench);
    if (*memoryCmd) return app::runMemory(memory);
    if (*benchOctreeCmd) return app::runBenchOctree(benchOctree);
    if (const std::optional<int> rc = app::runVdbCommands(vdb)) return *rc;
    if (*renderCmd) return app::runRender(render);
    if (*benchConesCmd) return app::runBenchCones(benchCones);
    if (*demoCmd) {
      if (demo.bench && demoCmd->count("--width") == 0) demo.width = 640;
      if (demo.bench && demoCmd->count("--height") == 0) demo.height = 360;
      return app::runDemo(demo);
    }
    if (*referenceCmd) return app::runReference(reference);
    if (*studyCmd) return app::runStudy(study);
    if (*coneCheckCmd) return app::runConeCheck(coneCheck);
    if (*stabilityCmd) return app::runStability(stability);
    if (*info) return app::runInfo(infoDebug);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "svo: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
