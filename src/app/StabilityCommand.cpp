// `svo stability`: the cases where voxel cone tracing is known to fail, measured against ray
// casting (docs/stability.md), both stores:
//   - light leaking: scenes/stability/leak-wall-*.json, two rooms split by a wall from a
//     quarter of a voxel to four voxels thick, the light in the left one. The right room's
//     one-bounce light is 0 by construction; the cones' light there, as a fraction of what
//     they gather in the left room, is the leak;
//   - per-surface cases: scenes/stability/case-*.json (an open box lit from outside, a step
//     with concave corners): each surface's one-bounce E/pi from the cones against the rays';
//   - motion: scenes/stability/motion-*.json, whose meshes named mover* (or, in
//     motion-light*.json, whose lights; in motion-camera*.json, its camera) move along +x by
//     1/8 voxel per step; each other surface's one-bounce E/pi at every step, rays and cones,
//     and how much each changes from step to step (flicker).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/ConeCheck.h"
#include "app/InputChecks.h"
#include "app/VoxelModeFlag.h"
#include "app/SceneSetup.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "scene/SceneLoader.h"

namespace svo::app {
namespace fs = std::filesystem;

namespace {

struct LeakCase {
  fs::path path;
  double voxels = 0.0;  // the wall's thickness in voxels, from the file name
};

// leak-wall-0p25.json -> 0.25
std::vector<LeakCase> leakCases(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::invalid_argument("--scenes-dir: " + dir.string() +
                                " is not a folder (expected the stability scenes, "
                                "scenes/stability in the source tree)");
  }
  std::vector<LeakCase> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const std::string prefix = "leak-wall-", suffix = ".json";
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.substr(name.size() - suffix.size()) != suffix) {
      continue;
    }
    std::string number = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    std::replace(number.begin(), number.end(), 'p', '.');
    try {
      out.push_back({e.path(), std::stod(number)});
    } catch (const std::exception&) {
      throw std::invalid_argument(e.path().string() +
                                  ": expected leak-wall-<voxels>.json, e.g. leak-wall-0p5.json");
    }
  }
  if (out.empty()) {
    throw std::invalid_argument("--scenes-dir: " + dir.string() +
                                " holds no leak-wall-*.json (tools/make-leak-scenes.py writes them)");
  }
  std::sort(out.begin(), out.end(),
            [](const LeakCase& a, const LeakCase& b) { return a.voxels < b.voxels; });
  return out;
}

// case-*.json, sorted by name.
std::vector<fs::path> surfaceCases(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("case-", 0) == 0 && e.path().extension() == ".json") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// motion-*.json, sorted by name.
std::vector<fs::path> motionCases(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("motion-", 0) == 0 && e.path().extension() == ".json") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool isMover(const std::string& mesh) { return mesh.rfind("mover", 0) == 0; }

// What a motion case moves: meshes named mover*, or, in motion-light*.json, its lights, or, in
// motion-camera*.json, its camera (position and target together).
enum class Moves { Meshes, Lights, Camera };
Moves movesOf(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name.rfind("motion-light", 0) == 0) return Moves::Lights;
  if (name.rfind("motion-camera", 0) == 0) return Moves::Camera;
  return Moves::Meshes;
}
const char* movesName(Moves m) {
  return m == Moves::Lights ? "lights" : m == Moves::Camera ? "camera" : "meshes";
}

// The motion case's step: 1/8 of a leaf voxel of the scene's own grid (its voxel bounds, made
// cubic, over 2^depth). Throws naming the file when the scene has no bounds or nothing to move
// (no mesh named mover*; in motion-light*.json, no point or spot light; in motion-camera*.json,
// no camera).
float motionStep(const Scene& scene, const fs::path& file) {
  if (!scene.voxels.bounds) {
    throw std::invalid_argument(file.string() + ": a motion case needs voxels.bounds (its step is "
                                "1/8 of a voxel of that grid)");
  }
  const Moves moves = movesOf(file);
  if (moves == Moves::Camera) {
    if (!scene.camera) {
      throw std::invalid_argument(file.string() + ": a camera motion case needs a camera to move; "
                                  "the scene has none");
    }
  } else if (moves == Moves::Lights) {
    if (scene.lights.empty()) {
      throw std::invalid_argument(file.string() + ": a light motion case needs a point or spot "
                                  "light to move; the scene has none");
    }
    if (std::any_of(scene.lights.begin(), scene.lights.end(),
                    [](const Light& l) { return l.type == LightType::Directional; })) {
      throw std::invalid_argument(file.string() + ": a light motion case needs point or spot "
                                  "lights only (a directional light has no position to move)");
    }
  } else if (std::none_of(scene.meshes.begin(), scene.meshes.end(),
                          [](const Mesh& m) { return isMover(m.name); })) {
    throw std::invalid_argument(file.string() + ": a motion case needs meshes named mover*");
  }
  const glm::vec3 size = scene.voxels.bounds->max - scene.voxels.bounds->min;
  const float extent = std::max(size.x, std::max(size.y, size.z));
  return extent / float(1 << scene.voxels.depth) / 8.0f;
}

// Step-to-step change of a series, as a fraction of its mean: mean |v[k+1] - v[k]| / mean v,
// and the largest single change / mean v.
struct Flicker {
  double mean = 0.0, meanStep = 0.0, maxStep = 0.0;
};
Flicker flicker(const std::vector<double>& v) {
  Flicker f;
  if (v.empty()) return f;
  for (double x : v) f.mean += x;
  f.mean /= double(v.size());
  if (v.size() < 2 || f.mean <= 0.0) return f;
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double d = std::abs(v[k] - v[k - 1]);
    f.meanStep += d;
    f.maxStep = std::max(f.maxStep, d);
  }
  f.meanStep /= double(v.size() - 1) * f.mean;
  f.maxStep /= f.mean;
  return f;
}

// Mean over the points of the meshes whose names start with `prefix`.
double roomMean(const ConeCheckResult& r, const std::string& prefix, bool tracer) {
  double sum = 0.0;
  int points = 0;
  for (const auto& [name, s] : r.byMesh) {
    if (name.rfind(prefix, 0) != 0) continue;
    sum += tracer ? s.tracer : s.hemisphere;
    points += s.points;
  }
  return points > 0 ? sum / points : 0.0;
}

// One measurement of `scene` in `store` from its camera, with the stability run's settings.
ConeCheckResult measure(const Scene& scene, const std::string& store, const StabilityArgs& args) {
  ConeCheckArgs a;
  a.stride = args.stride;
  a.coneRays = args.coneRays;
  a.hemisphereRays = args.coneRays;
  a.store = store;
  a.voxelMode = args.voxelMode;
  return measureConeCheck(scene, defaultCamera(scene, fitScene(scene)), a);
}

}  // namespace

CLI::App* addStabilityCommand(CLI::App& cli, StabilityArgs& args) {
  CLI::App* cmd = cli.add_subcommand(
      "stability",
      "Where voxel cone tracing fails, measured against ray casting, both stores: light leaking "
      "through walls from a quarter of a voxel to four voxels thick, an open box lit from "
      "outside, concave corners, the furnace, flicker while an object, the light or the camera moves "
      "(docs/stability.md)");
  cmd->add_option("--scenes-dir", args.scenesDir, "Folder of the stability scenes")
      ->capture_default_str();
  cmd->add_option("--store", args.stores, "Voxel stores to measure (octree, dense)")
      ->check(CLI::IsMember({"octree", "dense"}))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--stride", args.stride, "Every STRIDE-th pixel of the 128x128 view is a point")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--cone-rays", args.coneRays, "Rays per cone and point")
      ->check(CLI::Range(16, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--motion-steps", args.motionSteps,
                  "Motion cases: positions of the moving object or light, 1/8 voxel apart")
      ->check(CLI::Range(2, 256))
      ->capture_default_str();
  addVoxelModeOption(*cmd, "--voxel-mode", args.voxelMode);
  cmd->add_option("--json", args.json, "Write the table as JSON");
  return cmd;
}

int runStability(const StabilityArgs& args) {
  if (!args.json.empty()) checkOutputs({}, {{"--json", args.json}});
  const std::vector<LeakCase> cases = leakCases(args.scenesDir);
  const std::vector<fs::path> caseFiles = surfaceCases(args.scenesDir);
  const std::vector<fs::path> motionFiles = motionCases(args.scenesDir);
  // The motion scenes are loaded and checked before any measurement, so that a bad one stops
  // the run at once.
  std::vector<std::pair<Scene, float>> motionScenes;
  for (const fs::path& file : motionFiles) {
    Scene scene = loadScene(file);
    const float step = motionStep(scene, file);
    motionScenes.emplace_back(std::move(scene), step);
  }
  const std::size_t runs =
      (cases.size() + caseFiles.size() + motionFiles.size() * std::size_t(args.motionSteps)) *
      args.stores.size();
  nlohmann::json rows = nlohmann::json::array();
  std::printf("light leaking: the right room's one-bounce E/pi as a fraction of the left room's\n");
  std::printf("%-8s %-7s %12s %12s %10s %12s\n", "wall", "store", "left tracer", "right tracer",
              "leak", "rays' leak");
  int index = 0;
  for (const LeakCase& c : cases) {
    const Scene scene = loadScene(c.path);
    for (const std::string& store : args.stores) {
      ++index;
      std::fprintf(stderr, "stability: [%d/%zu] %s, %s store\n", index, runs,
                   c.path.filename().string().c_str(), store.c_str());
      const ConeCheckResult r = measure(scene, store, args);
      const double left = roomMean(r, "left_", true), right = roomMean(r, "right_", true);
      const double leftRays = roomMean(r, "left_", false), rightRays = roomMean(r, "right_", false);
      const double leak = left > 0.0 ? right / left : 0.0;
      const double raysLeak = leftRays > 0.0 ? rightRays / leftRays : 0.0;
      std::printf("%-8.2f %-7s %12.5f %12.5f %9.2f%% %11.2f%%\n", c.voxels, store.c_str(), left,
                  right, 100.0 * leak, 100.0 * raysLeak);
      rows.push_back({{"scene", c.path.filename().string()},
                      {"wall_voxels", c.voxels},
                      {"depth", r.depth},
                      {"store", store},
                      {"left_tracer", left},
                      {"right_tracer", right},
                      {"left_rays", leftRays},
                      {"right_rays", rightRays},
                      {"leak", leak},
                      {"rays_leak", raysLeak}});
    }
  }
  // The per-surface cases.
  nlohmann::json caseRows = nlohmann::json::array();
  for (const fs::path& file : caseFiles) {
    const Scene scene = loadScene(file);
    std::printf("\n%s: one-bounce E/pi per surface, rays and cones\n", file.filename().string().c_str());
    std::printf("%-16s %-7s %10s %10s %8s\n", "surface", "store", "rays", "cones", "ratio");
    for (const std::string& store : args.stores) {
      ++index;
      std::fprintf(stderr, "stability: [%d/%zu] %s, %s store\n", index, runs,
                   file.filename().string().c_str(), store.c_str());
      const ConeCheckResult r = measure(scene, store, args);
      nlohmann::json surfaces = nlohmann::json::object();
      for (const auto& [name, sums] : r.byMesh) {
        const double rays = sums.mean(sums.hemisphere), cones = sums.mean(sums.tracer);
        std::printf("%-16s %-7s %10.5f %10.5f %8.3f\n", name.c_str(), store.c_str(), rays, cones,
                    rays > 0.0 ? cones / rays : 0.0);
        surfaces[name] = {{"points", sums.points},
                          {"rays", rays},
                          {"cone_model", sums.mean(sums.coneModel)},
                          {"cones", cones},
                          {"ratio", rays > 0.0 ? cones / rays : 0.0}};
      }
      caseRows.push_back({{"scene", file.filename().string()},
                          {"store", store},
                          {"depth", r.depth},
                          {"surfaces", surfaces}});
    }
  }
  // The motion cases: the movers stepped along +x, every other surface measured at each step.
  nlohmann::json motionRows = nlohmann::json::array();
  for (std::size_t f = 0; f < motionFiles.size(); ++f) {
    const fs::path& file = motionFiles[f];
    const auto& [scene, step] = motionScenes[f];
    const Moves moves = movesOf(file);
    std::printf("\n%s: one-bounce E/pi per surface while %s %d steps of 1/8 voxel "
                "(%.3g mm);\nstep change = mean |E(k+1) - E(k)| / mean E, max = the largest\n",
                file.filename().string().c_str(),
                moves == Moves::Lights   ? "the lights move"
                : moves == Moves::Camera ? "the camera moves"
                                         : "mover* moves",
                args.motionSteps, double(step) * 1000.0);
    std::printf("%-10s %-7s %7s %10s %10s %10s %10s %9s %9s\n", "surface", "store", "points",
                "rays", "cones", "rays step", "cones step", "rays max", "cones max");
    for (const std::string& store : args.stores) {
      std::map<std::string, std::vector<double>> rays, cones;
      std::map<std::string, std::vector<int>> points;
      int depth = 0;
      for (int k = 0; k < args.motionSteps; ++k) {
        ++index;
        std::fprintf(stderr, "stability: [%d/%zu] %s, %s store, step %d\n", index, runs,
                     file.filename().string().c_str(), store.c_str(), k);
        Scene moved = scene;
        const glm::mat4 shift =
            glm::translate(glm::mat4(1.0f), glm::vec3(float(k) * step, 0.0f, 0.0f));
        if (moves == Moves::Lights) {
          for (Light& l : moved.lights) l.position.x += float(k) * step;
        } else if (moves == Moves::Camera) {
          moved.camera->position.x += float(k) * step;
          moved.camera->target.x += float(k) * step;
        } else {
          for (Mesh& m : moved.meshes) {
            if (isMover(m.name)) m.transform = shift * m.transform;
          }
        }
        const ConeCheckResult r = measure(moved, store, args);
        depth = r.depth;
        for (const auto& [name, sums] : r.byMesh) {
          if (isMover(name)) continue;
          rays[name].push_back(sums.mean(sums.hemisphere));
          cones[name].push_back(sums.mean(sums.tracer));
          points[name].push_back(sums.points);
        }
      }
      nlohmann::json surfaces = nlohmann::json::object();
      for (const auto& [name, series] : rays) {
        const Flicker fr = flicker(series), fc = flicker(cones[name]);
        const auto [lo, hi] = std::minmax_element(points[name].begin(), points[name].end());
        std::printf("%-10s %-7s %3d-%-3d %10.5f %10.5f %9.2f%% %9.2f%% %8.2f%% %8.2f%%\n",
                    name.c_str(), store.c_str(), *lo, *hi, fr.mean, fc.mean, 100.0 * fr.meanStep,
                    100.0 * fc.meanStep, 100.0 * fr.maxStep, 100.0 * fc.maxStep);
        surfaces[name] = {{"points", points[name]},
                          {"rays", series},
                          {"cones", cones[name]},
                          {"rays_mean", fr.mean},
                          {"cones_mean", fc.mean},
                          {"rays_step_change", fr.meanStep},
                          {"cones_step_change", fc.meanStep},
                          {"rays_max_change", fr.maxStep},
                          {"cones_max_change", fc.maxStep}};
      }
      motionRows.push_back({{"scene", file.filename().string()},
                            {"moves", movesName(moves)},
                            {"store", store},
                            {"depth", depth},
                            {"steps", args.motionSteps},
                            {"step_metres", step},
                            {"surfaces", surfaces}});
    }
  }
  if (!args.json.empty()) {
    const nlohmann::json out{{"voxel_mode", voxelModeName(args.voxelMode)},
                             {"leak", rows},
                             {"cases", caseRows},
                             {"motion", motionRows}};
    writeFileAtomic(args.json, out.dump(2) + "\n");
    std::printf("wrote %s\n", args.json.c_str());
  }
  return 0;
}

}  // namespace svo::app
