// `svo reference`: the ground truth of a scene from the renderer's camera, path traced on
// the CPU with Embree (src/reference, docs/reference.md): the parts `svo render --parts-dir`
// writes, as linear PFM of the same size and row order, with their noise, cached by scene,
// camera, size and settings.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "app/Commands.h"
#include "app/SceneSetup.h"
#include "reference/ReferenceCache.h"
#include "reference/ReferenceRenderer.h"
#include "render/Image.h"
#include "render/ToneMap.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "voxelize/Grid.h"

namespace svo::app {
namespace fs = std::filesystem;

namespace {

// Fails before any work when files cannot be made in `dir` (made if missing).
void checkFolder(const fs::path& dir, const char* flag) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError(std::string(flag) + ": " + dir.string() + " is a file, expected a folder");
  }
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(std::string(flag) + ": " + dir.string() +
                      ": cannot write, the folder does not exist and cannot be made");
  }
  const fs::path probe = dir / (".svo-write-probe" + std::to_string(std::random_device{}()));
  {
    std::ofstream out(probe);
    if (!out) {
      throw OutputError(std::string(flag) + ": " + dir.string() +
                        ": cannot write, the folder is not writable");
    }
  }
  fs::remove(probe, ec);
}

void checkFile(const fs::path& path, const char* flag) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw OutputError(std::string(flag) + ": " + path.string() + " is a folder, expected a file");
  }
  checkFolder(path.has_parent_path() ? path.parent_path() : fs::path("."), flag);
}

std::string duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  char buf[32];
  const long s = long(seconds + 0.5);
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%.1fs", seconds);
  }
  return buf;
}

std::string noiseLine(const std::vector<ReferencePart>& parts) {
  std::string out;
  for (const ReferencePart& p : parts) {
    if (!p.noisy) continue;
    char buf[64];
    if (p.litPixels == 0) {
      std::snprintf(buf, sizeof buf, " %s -", p.name.c_str());
    } else {
      std::snprintf(buf, sizeof buf, " %s %.2f%%", p.name.c_str(), 100.0 * p.rse);
    }
    out += buf;
  }
  return out;
}

// A progress bar with ETA on stderr: redrawn in place on a terminal, a line every 10 s
// otherwise (logs), and a line at the end of every round.
class ProgressBar {
 public:
  explicit ProgressBar(double target) : tty_(::isatty(2) != 0), target_(target) {}
  void operator()(const ReferenceProgress& p) {
    const double now = p.elapsedSeconds;
    if (!p.roundFinished && now - last_ < (tty_ ? 0.25 : 10.0)) return;
    last_ = now;
    const double overall =
        p.sppPredicted > 0
            ? std::min(1.0, (p.sppDone + (p.sppRoundEnd - p.sppDone) * p.roundFraction) /
                                double(p.sppPredicted))
            : 0.0;
    const int width = 24;
    const int filled = int(overall * width);
    std::string bar(std::size_t(filled), '#');
    bar += std::string(std::size_t(width - filled), '.');
    char line[256];
    if (p.roundFinished) {
      std::snprintf(line, sizeof line,
                    "reference: [%s] %4d spp, %s; rse (target %.2f%%):", bar.c_str(), p.sppDone,
                    duration(now).c_str(), 100.0 * target_);
      std::fprintf(stderr, "%s%s%s\n", tty_ ? "\r\033[K" : "", line, noiseLine(p.parts).c_str());
    } else {
      std::snprintf(line, sizeof line,
                    "reference: [%s] %3.0f%%  spp %d -> %d (~%d needed), %s, ETA %s", bar.c_str(),
                    100.0 * overall, p.sppDone, p.sppRoundEnd, p.sppPredicted,
                    duration(now).c_str(), duration(p.etaSeconds).c_str());
      std::fprintf(stderr, tty_ ? "\r\033[K%s" : "%s\n", line);
    }
    std::fflush(stderr);
  }

 private:
  bool tty_;
  double target_;
  double last_ = -1e9;
};

void writePreviews(const fs::path& dir, const ReferenceImages& r) {
  auto displayed = [](const glm::vec3& c) {
    return glm::vec3(srgbEncode(toneMap(c.x, ToneMap::AcesFitted)),
                     srgbEncode(toneMap(c.y, ToneMap::AcesFitted)),
                     srgbEncode(toneMap(c.z, ToneMap::AcesFitted)));
  };
  for (const char* name : {"direct", "indirect-diffuse", "glossy", "total"}) {
    const ImageRgb8 png = toRgb8(*r.image(name), displayed);
    writePng(dir / (std::string(name) + ".png"), png.width, png.height, 3, png.rgb);
  }
  const ImageRgb8 ao = toRgb8(r.ao, [](const glm::vec3& c) { return glm::vec3(c.x); });
  writePng(dir / "ao.png", ao.width, ao.height, 3, ao.rgb);
}

}  // namespace

CLI::App* addReferenceCommand(CLI::App& cli, ReferenceArgs& a) {
  CLI::App* cmd = cli.add_subcommand(
      "reference",
      "Path trace the ground truth on the CPU (Embree): direct, indirect-diffuse, glossy, ao "
      "and total as linear PFM, the parts render --parts-dir writes, with their noise; cached");
  cmd->add_option("scene", a.scene,
                  "Scene file (.json, .obj, .gltf, .glb); default: the embedded "
                  "Cornell box")
      ->check(CLI::ExistingFile);
  cmd->add_option("--camera-position", a.cameraPosition, "Camera position x,y,z")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--camera-target", a.cameraTarget, "Point the camera looks at x,y,z")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--fov", a.fovDegrees, "Vertical field of view in degrees")
      ->check(CLI::Range(1.0f, 179.0f));
  cmd->add_option("--width", a.width, "Image width")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  cmd->add_option("--height", a.height, "Image height")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  cmd->add_option("-d,--depth", a.depth,
                  "Octree depth whose grid cube bounds the AO rays (default: the scene's)")
      ->check(CLI::Range(kMinDepth, kMaxDepth));
  cmd->add_option("--bounces", a.bounces, "Bounces of indirect light")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--spp", a.spp, "Samples per pixel at most")
      ->check(CLI::Range(1, 1 << 24))
      ->capture_default_str();
  cmd->add_option("--target-rse", a.targetRse,
                  "Stop when every noisy part's relative standard error is at most this (0: "
                  "run --spp samples)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--ao-falloff", a.aoFalloff,
                  "AO distance falloff k: weight 1/(1+k t), t in grid units")
      ->check(CLI::Range(0.0f, 100.0f))
      ->capture_default_str();
  cmd->add_option("--ambient", a.ambient,
                  "Radiance of a uniform sky that escaping rays see, W/(m^2 sr)")
      ->check(CLI::Range(0.0f, 1e6f))
      ->capture_default_str();
  cmd->add_flag("!--no-default-light", a.defaultLight,
                "Trace a scene without lights as it is (else the point light render adds)");
  cmd->add_option("--seed", a.seed, "Random seed")->capture_default_str();
  cmd->add_option("--threads", a.threads, "Threads (0: all); the images do not depend on it")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--out-dir", a.outDir, "Folder for the PFMs, PNG previews and reference.json")
      ->capture_default_str();
  cmd->add_option("--cache-dir", a.cacheDir, "Folder of cached references")->capture_default_str();
  cmd->add_flag("!--no-cache", a.cache, "Neither read nor write the cache");
  cmd->add_option("--json", a.json, "Also write reference.json here");
  return cmd;
}

int runReference(const ReferenceArgs& args) {
  // Every path is checked before the scene is loaded: a bad one fails and writes nothing.
  checkFolder(args.outDir, "--out-dir");
  if (args.cache) checkFolder(args.cacheDir, "--cache-dir");
  if (!args.json.empty()) checkFile(args.json, "--json");

  Scene scene = loadSceneOrDefault(args.scene);
  Camera camera = cameraFor(scene);
  if (!scene.camera) {
    std::fprintf(stderr,
                 "camera: the scene has none: the renderer's default from (%.3g, %.3g, %.3g)\n",
                 camera.position.x, camera.position.y, camera.position.z);
  }
  if (!args.cameraPosition.empty()) {
    camera.position = {args.cameraPosition[0], args.cameraPosition[1], args.cameraPosition[2]};
  }
  if (!args.cameraTarget.empty()) {
    camera.target = {args.cameraTarget[0], args.cameraTarget[1], args.cameraTarget[2]};
  }
  if (args.fovDegrees > 0.0f) camera.fovYDegrees = args.fovDegrees;
  if (!(glm::length(camera.target - camera.position) > 0.0f)) {
    throw std::invalid_argument("--camera-target: the camera target equals its position");
  }
  if (const auto note = fixCameraUp(camera)) std::fprintf(stderr, "camera: %s\n", note->c_str());
  if (args.defaultLight) {
    if (const std::optional<std::string> note = addDefaultLight(scene)) {
      std::fprintf(stderr, "light: %s (--no-default-light: none)\n", note->c_str());
    }
  } else if (scene.lights.empty()) {
    std::fprintf(stderr, "warning: %s has no lights: only emission lights it\n",
                 scene.source.c_str());
  }

  ReferenceSettings settings;
  settings.width = args.width;
  settings.height = args.height;
  settings.gridDepth = args.depth > 0 ? args.depth : scene.voxels.depth;
  settings.bounces = args.bounces;
  settings.maxSpp = args.spp;
  settings.targetRse = args.targetRse;
  settings.aoFalloff = args.aoFalloff;
  settings.ambient = args.ambient;
  settings.seed = args.seed;
  settings.threads = args.threads;
  validate(settings);
  const Grid grid = makeGrid(scene, settings.gridDepth);

  ProgressBar bar(settings.targetRse);
  const ReferenceProgressFn progress = [&](const ReferenceProgress& p) { bar(p); };
  ReferenceImages images;
  std::string cacheNote = "off (--no-cache)";
  bool fromCache = false;
  if (args.cache) {
    CachedReference c = cachedReference(scene, camera, settings, args.cacheDir, progress);
    images = std::move(c.images);
    fromCache = c.fromCache;
    cacheNote = (c.fromCache ? "reused " : "stored ") + c.folder.string();
  } else {
    images = renderReference(scene, camera, settings, progress);
    images.key = referenceKey(scene, camera, settings);
  }
  const std::string json = referenceJson(images, scene, camera, settings);

  std::printf(
      "reference        %s, %dx%d, %d bounce%s, AO k %.3g in the cube at (%.3g, %.3g, %.3g) side "
      "%.3g\n",
      scene.source.c_str(), images.width, images.height, settings.bounces,
      settings.bounces == 1 ? "" : "s", double(settings.aoFalloff), grid.origin.x, grid.origin.y,
      grid.origin.z, double(grid.extent));
  std::printf(
      "samples          %d per pixel in %s%s (%.3g pixel samples/s)%s\n", images.spp,
      duration(images.seconds).c_str(), fromCache ? " when it was rendered" : "",
      images.seconds > 0.0 ? double(images.spp) * images.width * images.height / images.seconds
                           : 0.0,
      settings.targetRse > 0.0 && images.spp >= settings.maxSpp ? "; stopped at --spp" : "");
  std::printf("%-17s %-32s %9s %10s %8s\n", "part", "mean over hit pixels (r g b)", "rse",
              "mean rse", "lit px");
  for (const ReferencePart& p : images.parts) {
    char rse[32], meanRse[32];
    if (!p.noisy) {
      std::snprintf(rse, sizeof rse, "exact");
      std::snprintf(meanRse, sizeof meanRse, "exact");
    } else if (p.litPixels == 0) {
      std::snprintf(rse, sizeof rse, "none lit");
      std::snprintf(meanRse, sizeof meanRse, "-");
    } else {
      std::snprintf(rse, sizeof rse, "%.3f%%", 100.0 * p.rse);
      std::snprintf(meanRse, sizeof meanRse, "%.4f%%", 100.0 * p.imageMeanRse);
    }
    std::printf("%-17s %10.5g %10.5g %10.5g %9s %10s %8zu\n", p.name.c_str(), p.mean.x, p.mean.y,
                p.mean.z, rse, meanRse, p.litPixels);
  }
  std::printf("cache            %s\n", cacheNote.c_str());
  if (images.nonFiniteSamples > 0) {
    std::fprintf(stderr, "warning: %llu samples came out NaN or infinite and counted as 0\n",
                 static_cast<unsigned long long>(images.nonFiniteSamples));
  }

  const fs::path out = args.outDir;
  writeReference(out, images, json);
  writePreviews(out, images);
  std::printf(
      "wrote            %s/{direct,indirect-diffuse,glossy,ao,total,emission}.pfm, "
      "*-stderr.pfm, mesh-id.pfm, PNG previews, reference.json\n",
      out.string().c_str());
  if (!args.json.empty()) {
    writeFileAtomic(args.json, json);
    std::printf("wrote            %s\n", args.json.c_str());
  }
  return 0;
}

}  // namespace svo::app
