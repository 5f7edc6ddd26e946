// `svo render`: one headless frame of the renderer: the octree of the scene (voxelized and
// built once), shadow maps, light injection and the radiance mipmap, the G-buffer, cone
// tracing (indirect diffuse, glossy, AO, optional soft shadows), direct light and the
// composite; written as PNG, PFM and part images, with per-pass timings, memory and JSON.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include <glad/gl.h>
#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/FrameFlags.h"
#include "app/SceneSetup.h"
#include "gl/Context.h"
#include "gi/GlobalIllumination.h"
#include "gl/ShaderLoader.h"
#include "render/Image.h"
#include "render/PartUpsampler.h"
#include "render/Renderer.h"
#include "render/ToneMap.h"
#include "gl/Checks.h"
#include "gl/GlError.h"
#include "report/FrameSoak.h"
#include "report/OutputFiles.h"
#include "gl/Profiler.h"
#include "scene/SceneDefaults.h"
#include "scene/TriangleSoup.h"
#include "geometry/GpuGeometry.h"

namespace svo::app {
namespace fs = std::filesystem;

namespace {

// Fails before anything is rendered when `path` cannot be written: its folder is made if
// missing (as writeFileAtomic would), and a probe file is created and removed.
void checkWritable(const fs::path& path, const char* flag) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw OutputError(std::string(flag) + ": " + path.string() + " is a folder, expected a file");
  }
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(std::string(flag) + ": " + path.string() + ": cannot write, the folder " +
                      dir.string() + " does not exist and cannot be made");
  }
  const fs::path probe = dir / (".svo-write-probe" + std::to_string(std::random_device{}()));
  {
    std::ofstream out(probe);
    if (!out) {
      throw OutputError(std::string(flag) + ": " + path.string() +
                        ": cannot write, the folder is not writable");
    }
  }
  fs::remove(probe, ec);
}

const char* toneMapName(ToneMap op) {
  switch (op) {
    case ToneMap::AcesFitted:
      return "aces";
    case ToneMap::Reinhard:
      return "reinhard";
    case ToneMap::Clamp:
      return "clamp";
  }
  return "?";
}

const char* lightTypeName(LightType t) {
  return t == LightType::Point ? "point" : (t == LightType::Spot ? "spot" : "directional");
}

glm::vec3 vec3Of(const std::vector<float>& v) {
  return {v[0], v[1], v[2]};
}

struct PendingPng {
  fs::path path;
  ImageRgb8 image;
};

}  // namespace

int runRender(const RenderArgs& args) {
  // Everything that can be checked before the GPU work is checked first, so that a bad
  // argument or path leaves no output at all.
  if (!args.cameraPosition.empty() && args.cameraPosition.size() != 3) {
    throw std::invalid_argument("--camera-position: expected 3 numbers x,y,z");
  }
  if (!args.cameraTarget.empty() && args.cameraTarget.size() != 3) {
    throw std::invalid_argument("--camera-target: expected 3 numbers x,y,z");
  }
  if (args.output.empty() && args.pfm.empty() && args.partsDir.empty() && args.json.empty()) {
    throw std::invalid_argument("-o: nothing to write (give -o, --pfm, --parts-dir or --json)");
  }
  static const char* kParts[] = {"direct", "indirect-diffuse", "glossy", "ao"};
  if (!args.output.empty()) checkWritable(args.output, "-o");
  if (!args.pfm.empty()) checkWritable(args.pfm, "--pfm");
  if (!args.json.empty()) checkWritable(args.json, "--json");
  if (!args.partsDir.empty()) checkWritable(fs::path(args.partsDir) / "direct.png", "--parts-dir");

  Scene scene = loadSceneOrDefault(args.scene);
  const SceneFit fit = fitScene(scene);
  Camera camera = defaultCamera(scene, fit);
  if (!scene.camera) {
    std::fprintf(stderr, "camera: the scene has none: %s view from (%.3g, %.3g, %.3g)\n",
                 fit.inside ? "an inside" : "an outside", camera.position.x, camera.position.y,
                 camera.position.z);
  }
  if (!args.cameraPosition.empty()) camera.position = vec3Of(args.cameraPosition);
  if (!args.cameraTarget.empty()) camera.target = vec3Of(args.cameraTarget);
  if (args.fovDegrees > 0.0f) camera.fovYDegrees = args.fovDegrees;
  if (glm::length(camera.target - camera.position) <= 0.0f) {
    throw std::invalid_argument("--camera-target: the camera target equals its position");
  }
  if (const auto note = fixCameraUp(camera)) std::fprintf(stderr, "camera: %s\n", note->c_str());
  if (scene.lights.empty() && args.defaultLight) {
    const DefaultLight light = defaultLight(scene, fit);
    scene.lights.push_back(light.light);
    std::fprintf(stderr, "light: %s (--no-default-light: none)\n", light.note.c_str());
  } else if (scene.lights.empty()) {
    std::fprintf(stderr, "warning: %s has no lights: only emission and the ambient term show\n",
                 scene.source.c_str());
  }

  const FrameOptions& wanted = args.frame;
  const RenderSettings settings = renderSettingsOf(wanted, args.width, args.height);
  IndirectSettings cones = indirectSettingsOf(wanted);
  cones.cones.densePlain = args.densePlain;
  const StoreKind store = parseStoreKind(args.store);
  if (store == StoreKind::Dense && cones.bounces > 1) {
    throw std::invalid_argument("--bounces " + std::to_string(cones.bounces) +
                                ": more than one bounce needs the octree store (--store dense "
                                "has one)");
  }
  if (!wanted.shadows && !scene.lights.empty()) {
    std::fprintf(stderr,
                 "warning: --no-shadows: without light views no light is injected into "
                 "the octree; indirect light comes from emission only\n");
  }

  gl::ContextOptions options;
  options.debug = args.debug;
  gl::HeadlessContext context(options);
  Profiler profiler(context.info().timerQueries);
  gl::ShaderLibrary shaders;

  const TriangleSoup soup = flatten(scene);
  // The depth and its memory, planned on the CPU before any GPU work (app/DepthPlan.h).
  const int depth = planDepth("render", scene, soup, args.depth, store);
  const std::unique_ptr<GpuGeometry> geometry = uploadGeometry(scene, soup, profiler);
  // The octree: static geometry, voxelized and built once.
  GlobalIllumination gi(shaders);
  gi.build(scene, *geometry, depth, profiler, store);
  Renderer renderer(shaders, settings);
  FrameSoak soak;  // with --frames > 1: memory and wall time per frame, GL errors checked
  // A soak is a request for checking: GL errors are looked for after every frame even in a
  // release build, where gl::checkErrors is otherwise off (src/gl/Checks.h).
  if (args.frames > 1) gl::setChecks(true);
  for (int frame = 0; frame < args.frames; ++frame) {
    const auto start = std::chrono::steady_clock::now();
    {
      auto scope = profiler.scope("frame");
      gi.frame(renderer, scene, *geometry, camera, cones, profiler);
    }
    if (args.frames > 1) {
      glFinish();
      gl::checkErrors(("render frame " + std::to_string(frame + 1)).c_str());
      soak.sample(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                            start).count());
    }
  }
  const SoakSummary soakSummary = soak.summary();
  if (args.frames > 1) std::printf("%s\n", soakSummary.text().c_str());
  const SparseVoxels& voxels = gi.voxels();
  const RadiancePool& radiance = gi.radiance();
  const ConeTracePass& conePass = gi.cones();
  const IndirectStats& coneStats = gi.coneStats();
  const double coneMs = gi.coneMilliseconds();

  // Read back and encode everything, then write.
  ImageF linear, direct, normal, albedo;
  ImageRgb8 display;
  ImageF parts[4];
  {
    auto scope = profiler.scope("readback");
    display = readTextureRgb8(renderer.display());
    linear = readTexture(renderer.linear());
    if (!args.partsDir.empty()) {
      const IndirectInputs in = renderer.resolvedIndirect();
      parts[0] = readTexture(renderer.direct());
      // As the total shows them: traced smaller (--indirect-scale), upsampled by the
      // composite itself (render/PartUpsampler.h).
      PartUpsampler upsampler(shaders, args.width, args.height);
      parts[1] = upsampler.part("indirect-diffuse", in, renderer.gbuffer(), settings.composite);
      parts[2] = upsampler.part("glossy", in, renderer.gbuffer(), settings.composite);
      parts[3] = upsampler.part("ao", in, renderer.gbuffer(), settings.composite);
      normal = readTexture(renderer.gbuffer().normal);
      albedo = readTexture(renderer.gbuffer().albedo);
    }
  }
  const float ev = wanted.exposureEv;
  const ToneMap op = wanted.toneMap;
  std::vector<PendingPng> pngs;
  if (!args.output.empty()) pngs.push_back({args.output, display});
  if (!args.partsDir.empty()) {
    const fs::path dir = args.partsDir;
    auto displayed = [&](const glm::vec3& c) {
      const float s = std::exp2(ev);
      return glm::vec3(srgbEncode(toneMap(c.x * s, op)), srgbEncode(toneMap(c.y * s, op)),
                       srgbEncode(toneMap(c.z * s, op)));
    };
    for (int i = 0; i < 3; ++i)
      pngs.push_back({dir / (std::string(kParts[i]) + ".png"), toRgb8(parts[i], displayed)});
    pngs.push_back(
        {dir / "ao.png", toRgb8(parts[3], [](const glm::vec3& c) { return glm::vec3(c.x); })});
    pngs.push_back(
        {dir / "normal.png", toRgb8(normal, [](const glm::vec3& n) { return n * 0.5f + 0.5f; })});
    pngs.push_back({dir / "albedo.png", toRgb8(albedo, [](const glm::vec3& c) {
                      return glm::vec3(srgbEncode(c.x), srgbEncode(c.y), srgbEncode(c.z));
                    })});
  }

  // The store's bytes: the octree's pools (the fragment list is freed after the build) and
  // the radiance pool, or every texture and buffer of the dense store.
  std::uint64_t octreeBytes = 0, denseBytes = 0;
  if (store == StoreKind::Dense) {
    denseBytes = totalAllocated(denseMeasuredFigures(gi.dense()));
  } else {
    octreeBytes = totalAllocated(poolFigures(voxels));
  }
  const std::uint64_t radianceBytes =
      store == StoreKind::Dense ? 0 : radiance.textureBytes() + radiance.injectionBytes();
  const std::size_t gpuBytes = geometry->bytes() + renderer.targetBytes() +
                               renderer.lightViewBytes() + std::size_t(octreeBytes) +
                               std::size_t(radianceBytes) + std::size_t(denseBytes) +
                               conePass.bytes();
  const double samplesPerSecond =
      coneMs > 0.0 ? double(coneStats.coneSamples) / (coneMs / 1000.0) : 0.0;
  glm::dvec3 mean(0.0);
  for (std::size_t i = 0; i + 3 < linear.rgba.size(); i += 4) {
    mean += glm::dvec3(linear.rgba[i], linear.rgba[i + 1], linear.rgba[i + 2]);
  }
  mean /= double(std::max<std::size_t>(1, linear.rgba.size() / 4));

  std::printf("image            %dx%d, exposure %+.2f EV, tone map %s, ambient %s, shadows %s\n",
              args.width, args.height, double(ev), toneMapName(op), wanted.ambient ? "on" : "off",
              wanted.shadows ? "on" : "off");
  std::printf("lights           %zu\n", renderer.lightViews().size());
  for (const LightView& v : renderer.lightViews()) {
    std::printf("  %-11s      %d^2 x %d face%s, %.2f MiB\n", lightTypeName(v.light.type),
                v.resolution, v.faces, v.faces == 1 ? "" : "s", double(v.bytes()) / 1048576.0);
  }
  if (store == StoreKind::Dense) {
    std::printf(
        "dense store      %d^3, %u voxels, %.2f MiB (six RGBA16F radiance mip chains, "
        "occupancy pyramid, voxel maps, slots)%s\n",
        1 << depth, gi.dense().voxelCount, double(denseBytes) / 1048576.0,
        args.densePlain ? ", plain trilinear lookup" : "");
  } else {
    std::printf("octree           %d^3, %u tiles, %u bricks, %.2f MiB; radiance pool %.2f MiB\n",
                1 << depth, voxels.octree.tilesUsed(), voxels.octree.bricks().used,
                double(octreeBytes) / 1048576.0, double(radianceBytes) / 1048576.0);
  }
  std::printf(
      "cones            %s set, %.0f deg, step %.2f, skipping %s, indirect %s, glossy %s, "
      "AO %s, shadows %s; %llu samples, %llu empty nodes skipped, %.3g samples/s\n",
      wanted.coneSet == ConeSet::NormalPlusSix ? "normal + 6"
      : wanted.coneSet == ConeSet::Nineteen    ? "19"
                                              : "icosahedron 6",
      double(wanted.apertureDegrees), double(wanted.stepFactor), wanted.skipEmpty ? "on" : "off",
      wanted.indirect ? "on" : "off", wanted.glossy ? "on" : "off", wanted.ao ? "on" : "off",
      wanted.softShadows ? "cones" : "maps",
      static_cast<unsigned long long>(coneStats.coneSamples),
      static_cast<unsigned long long>(coneStats.skips), samplesPerSecond);
  std::printf("mean radiance    %.4g %.4g %.4g W/(m^2 sr)\n", mean.x, mean.y, mean.z);
  std::printf(
      "memory           %.2f MiB on the GPU: geometry %.2f, G-buffer and targets %.2f, "
      "light views %.2f, octree %.2f, radiance %.2f, dense store %.2f, cone targets %.2f\n",
      double(gpuBytes) / 1048576.0, double(geometry->bytes()) / 1048576.0,
      double(renderer.targetBytes()) / 1048576.0, double(renderer.lightViewBytes()) / 1048576.0,
      double(octreeBytes) / 1048576.0, double(radianceBytes) / 1048576.0,
      double(denseBytes) / 1048576.0, double(conePass.bytes()) / 1048576.0);
  std::printf("timings (frame %d of %d; the first allocates the shadow maps):\n%s", args.frames,
              args.frames, profiler.table().c_str());

  nlohmann::json stats = {{"scene", scene.source},
                          {"renderer", context.info().renderer},
                          {"width", args.width},
                          {"height", args.height},
                          {"frames", args.frames},
                          {"camera",
                           {{"position", {camera.position.x, camera.position.y, camera.position.z}},
                            {"target", {camera.target.x, camera.target.y, camera.target.z}},
                            {"fov_y_degrees", camera.fovYDegrees}}},
                          {"triangles", soup.size()},
                          {"lights", nlohmann::json::array()},
                          {"store", storeName(store)},
                          {"dense",
                           {{"resolution", 1 << depth},
                            {"voxels", gi.dense().voxelCount},
                            {"plain_lookup", args.densePlain}}},
                          {"octree",
                           {{"depth", depth},
                            {"tiles", voxels.octree.tilesUsed()},
                            {"bricks", voxels.octree.bricks().used}}},
                          {"cones",
                           {{"samples", coneStats.coneSamples},
                            {"skips", coneStats.skips},
                            {"samples_per_second", samplesPerSecond}}},
                          {"mean_linear_rgb", {mean.x, mean.y, mean.z}},
                          {"memory_bytes",
                           {{"geometry", geometry->bytes()},
                            {"targets", renderer.targetBytes()},
                            {"light_views", renderer.lightViewBytes()},
                            {"octree", octreeBytes},
                            {"radiance", radianceBytes},
                            {"dense", denseBytes},
                            {"cone_targets", conePass.bytes()},
                            {"total", gpuBytes}}},
                          {"clock", context.info().timerQueries ? "GPU timer" : "CPU+glFinish"}};
  // The frame options, from the shared table: "cones" (beside the cone statistics),
  // "effects" and "image".
  const nlohmann::json frameJson = frameOptionsJson(wanted);
  for (const auto& [group, values] : frameJson.items()) {
    for (const auto& [key, value] : values.items()) stats[group][key] = value;
  }
  for (const LightView& v : renderer.lightViews()) {
    stats["lights"].push_back({{"type", lightTypeName(v.light.type)},
                               {"resolution", v.resolution},
                               {"faces", v.faces},
                               {"bytes", v.bytes()}});
  }
  for (const PassTiming& p : profiler.passes()) stats["timings_ms"][p.name] = p.milliseconds;
  if (args.frames > 1) {
    stats["soak"] = {{"frames", soakSummary.frames},
                     {"fitted_from_frame", soakSummary.firstFitted + 1},
                     {"rss_first_mib", soakSummary.rssFirstMiB},
                     {"rss_last_mib", soakSummary.rssLastMiB},
                     {"rss_max_mib", soakSummary.rssMaxMiB},
                     {"rss_slope_kib_per_frame", soakSummary.slopeKiBPerFrame},
                     {"frame_ms_median", soakSummary.frameMsMedian},
                     {"frame_ms_p95", soakSummary.frameMsP95},
                     {"frame_ms_max", soakSummary.frameMsMax}};
  }

  for (const PendingPng& p : pngs) {
    writePng(p.path, p.image.width, p.image.height, 3, p.image.rgb);
    std::printf("wrote            %s\n", p.path.string().c_str());
  }
  if (!args.pfm.empty()) {
    writePfm(args.pfm, linear);
    std::printf("wrote            %s (linear radiance, before exposure)\n", args.pfm.c_str());
  }
  if (!args.partsDir.empty()) {
    for (int i = 0; i < 4; ++i)
      writePfm(fs::path(args.partsDir) / (std::string(kParts[i]) + ".pfm"), parts[i]);
    std::printf("wrote            %s/{direct,indirect-diffuse,glossy,ao}.pfm\n",
                args.partsDir.c_str());
  }
  if (!args.json.empty()) {
    writeFileAtomic(args.json, stats.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    std::printf("wrote            %s\n", args.json.c_str());
  }
  return 0;
}

}  // namespace svo::app
