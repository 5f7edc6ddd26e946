// `svo cone-check`: where the indirect-diffuse error comes from, cone by cone. At the surface
// points the camera sees (every STRIDE-th pixel), three estimates of the one-bounce indirect
// irradiance E / pi, each over the same lighting (emission plus the punctual lights' reflected
// light of the surfaces seen, no sky):
//   1. the hemisphere: cosine-weighted rays over the whole hemisphere (the reference's
//      definition, estimated here by ray casting with Embree);
//   2. the cone model: the cone set's cones, each the uniform mean of the radiance over its
//      own solid angle by ray casting, times the cone's weight; directions below the surface
//      see nothing;
//   3. the cone tracer: the same cones traced through the voxel store on the GPU (the probe
//      pass, which is the render's code).
// 2 / 1 is the cone set's error (how well a few wide cones stand for the hemisphere), 3 / 2
// the voxels' error (how well a cone traced through the store sees what lies in it). Per
// cone of the set it also prints the mean radiance and opacity each sees against the rays'
// mean radiance and the fraction that hit something (docs/accuracy.md, "Where the error is").
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/FrameFlags.h"
#include "app/ConeCheck.h"
#include "app/Commands.h"
#include "app/InputChecks.h"
#include "app/VoxelModeFlag.h"
#include "app/SceneSetup.h"
#include "gi/ConeTracer.h"
#include "gi/GlobalIllumination.h"
#include "gl/Context.h"
#include "gl/ShaderLoader.h"
#include "reference/CameraRays.h"
#include "reference/Lights.h"
#include "reference/PathTracer.h"
#include "reference/RayScene.h"
#include "reference/Rng.h"
#include "reference/Sampling.h"
#include "reference/Surface.h"
#include "render/Renderer.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "voxelize/Grid.h"

namespace svo::app {

namespace {

constexpr double kPi = 3.14159265358979323846;

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// A surface point the camera sees.
struct Point {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0};
  int mesh = -1;
};

// Per-point results (luminance).
struct PointResult {
  double hemisphere = 0.0;
  double coneModel = 0.0;
  double tracer = 0.0;
  std::vector<double> truthL, truthHit, tracerL, tracerOpacity;  // per cone of the set
};

void addPoint(ConeCheckSums& s, const PointResult& r, double relFloor) {
  if (s.truthL.empty()) {
    s.truthL.assign(r.truthL.size(), 0.0);
    s.truthHit = s.tracerL = s.tracerOpacity = s.truthL;
  }
  ++s.points;
  s.hemisphere += r.hemisphere;
  s.coneModel += r.coneModel;
  s.tracer += r.tracer;
  if (relFloor > 0.0) {
    s.coneModelRelError += std::abs(r.coneModel - r.hemisphere) / (r.hemisphere + relFloor);
    s.tracerRelError += std::abs(r.tracer - r.hemisphere) / (r.hemisphere + relFloor);
  } else {
    s.relErrorDefined = false;
  }
  for (std::size_t c = 0; c < r.truthL.size(); ++c) {
    s.truthL[c] += r.truthL[c];
    s.truthHit[c] += r.truthHit[c];
    s.tracerL[c] += r.tracerL[c];
    s.tracerOpacity[c] += r.tracerOpacity[c];
  }
}

// The tangent frame of lib/cone_gather.glsl (z = the normal), so that the cones here are the
// renderer's cones.
void tangentFrame(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const glm::dvec3 helper = std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  t = glm::normalize(glm::cross(helper, n));
  b = glm::cross(n, t);
}

nlohmann::json sumsJson(const ConeCheckSums& s, const std::vector<Cone>& cones) {
  const double n = std::max(s.points, 1);
  nlohmann::json perCone = nlohmann::json::array();
  for (std::size_t c = 0; c < cones.size() && c < s.truthL.size(); ++c) {
    perCone.push_back({{"cone", c},
                       {"polar_degrees", std::acos(double(cones[c].direction.z)) * 180.0 / kPi},
                       {"weight", cones[c].weight},
                       {"truth_radiance", s.truthL[c] / n},
                       {"truth_hit_fraction", s.truthHit[c] / n},
                       {"tracer_radiance", s.tracerL[c] / n},
                       {"tracer_opacity", s.tracerOpacity[c] / n}});
  }
  return {{"points", s.points},
          {"hemisphere", s.hemisphere / n},
          {"cone_model", s.coneModel / n},
          {"tracer", s.tracer / n},
          {"cone_set_ratio", s.hemisphere > 0.0 ? s.coneModel / s.hemisphere : 0.0},
          {"voxel_ratio", s.coneModel > 0.0 ? s.tracer / s.coneModel : 0.0},
          {"total_ratio", s.hemisphere > 0.0 ? s.tracer / s.hemisphere : 0.0},
          {"cone_model_mean_relative_error",
           s.relErrorDefined ? nlohmann::json(s.coneModelRelError / n) : nlohmann::json()},
          {"tracer_mean_relative_error",
           s.relErrorDefined ? nlohmann::json(s.tracerRelError / n) : nlohmann::json()},
          {"cones", perCone}};
}

void printSums(const std::string& name, const ConeCheckSums& s, bool perCone) {
  const double n = std::max(s.points, 1);
  char errors[64] = "     n/a    n/a";  // no light anywhere: no relative error
  if (s.relErrorDefined) {
    std::snprintf(errors, sizeof errors, "%7.1f%% %5.1f%%", 100.0 * s.coneModelRelError / n,
                  100.0 * s.tracerRelError / n);
  }
  std::printf("%-16s %6d %10.4f %10.4f %10.4f   %6.3f %6.3f %6.3f  %s\n", name.c_str(),
              s.points, s.hemisphere / n, s.coneModel / n, s.tracer / n,
              s.hemisphere > 0.0 ? s.coneModel / s.hemisphere : 0.0,
              s.coneModel > 0.0 ? s.tracer / s.coneModel : 0.0,
              s.hemisphere > 0.0 ? s.tracer / s.hemisphere : 0.0, errors);
  if (!perCone) return;
  for (std::size_t c = 0; c < s.truthL.size(); ++c) {
    std::printf("    cone %zu: radiance rays %.4f tracer %.4f | hit fraction %.2f, opacity %.2f\n",
                c, s.truthL[c] / n, s.tracerL[c] / n, s.truthHit[c] / n, s.tracerOpacity[c] / n);
  }
}

}  // namespace

CLI::App* addConeCheckCommand(CLI::App& cli, ConeCheckArgs& args) {
  CLI::App* cmd = cli.add_subcommand(
      "cone-check",
      "Where the indirect-diffuse error comes from: at the pixels' surface points, the "
      "hemisphere's one-bounce light, the cone set's by ray casting and the cone tracer's, per "
      "surface and per cone");
  cmd->add_option("scene", args.scene, "Scene file; default: the embedded Cornell box")
      ->check(CLI::ExistingFile);
  cmd->add_option("-d,--depth", args.depth, "Octree depth D (default: the scene's)")
      ->check(CLI::Range(kMinDepth, kMaxDepth));
  cmd->add_option("--width", args.width, "Image width the points are taken from")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  cmd->add_option("--height", args.height, "Image height")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  cmd->add_option("--stride", args.stride, "Every STRIDE-th pixel in x and y is a point")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--cone-rays", args.coneRays, "Rays per cone and point")
      ->check(CLI::Range(16, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--hemisphere-rays", args.hemisphereRays, "Cosine-weighted rays per point")
      ->check(CLI::Range(16, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--cones", args.coneSet, frameHelp("--cones"))
      ->check(frameChoices("--cones"))
      ->capture_default_str();
  cmd->add_option("--aperture", args.apertureDegrees, frameHelp("--aperture"))
      ->check(frameRange("--aperture"))
      ->capture_default_str();
  cmd->add_option("--step", args.stepFactor, frameHelp("--step"))
      ->check(frameRange("--step"))
      ->capture_default_str();
  addVoxelModeOption(*cmd, "--voxel-mode", args.voxelMode);
  cmd->add_option("--store", args.store, "Voxel store: octree or dense")
      ->check(CLI::IsMember({"octree", "dense"}))
      ->capture_default_str();
  cmd->add_option("--seed", args.seed, "Seed of the rays")->capture_default_str();
  cmd->add_flag("--per-cone", args.perCone, "Also print each cone of the set per surface");
  cmd->add_option("--json", args.json, "Write the table as JSON");
  return cmd;
}

ConeCheckResult measureConeCheck(Scene scene, Camera camera, const ConeCheckArgs& args) {
  const SceneFit fit = fitScene(scene);
  if (const auto note = fixCameraUp(camera)) std::fprintf(stderr, "camera: %s\n", note->c_str());
  if (scene.lights.empty()) {
    const DefaultLight light = defaultLight(scene, fit);
    scene.lights.push_back(light.light);
    std::fprintf(stderr, "light: %s\n", light.note.c_str());
  }
  const int depth = args.depth > 0 ? args.depth : scene.voxels.depth;

  // The cone tracer's side: the store built and lit as `svo render` does it.
  gl::HeadlessContext context;
  Profiler profiler(context.info().timerQueries);
  gl::ShaderLibrary shaders;
  const TriangleSoup soup = flatten(scene);
  const std::unique_ptr<GpuGeometry> geometry = uploadGeometry(scene, soup, profiler);
  GlobalIllumination gi(shaders);
  const StoreKind store = parseStoreKind(args.store);
  gi.setVoxelMode(args.voxelMode);
  gi.build(scene, *geometry, depth, profiler, store);
  RenderSettings rs;
  rs.width = 64;
  rs.height = 64;
  rs.ambient = false;
  Renderer renderer(shaders, rs);
  IndirectSettings indirect;
  indirect.cones.set = parseConeSet(args.coneSet);
  indirect.cones.apertureDegrees = args.apertureDegrees;
  indirect.cones.stepFactor = args.stepFactor;
  gi.frame(renderer, scene, *geometry, camera, indirect, profiler);
  const std::vector<Cone> cones = diffuseCones(indirect.cones.set);
  const double aperture = double(args.apertureDegrees) * kPi / 180.0;

  // The rays' side.
  const reference::RayScene rays(soup);
  const reference::Surfaces surfaces(scene);
  const reference::Lights lights(scene.lights, scene.materials, rays.soup(), rays.bounds());
  const reference::PathTracer tracer(rays, surfaces, lights, reference::TracerSettings{});
  const reference::CameraRays cameraRays(camera, args.width, args.height);
  std::vector<int> meshOf;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    meshOf.insert(meshOf.end(), scene.meshes[m].triangleCount(), int(m));
  }
  std::vector<Point> points;
  for (int y = args.stride / 2; y < args.height; y += args.stride) {
    for (int x = args.stride / 2; x < args.width; x += args.stride) {
      const reference::PrimaryHit hit =
          tracer.primary(cameraRays.at(x, y), glm::dvec3(camera.position));
      if (!hit.hit) continue;
      const std::uint32_t t = hit.surface.triangle;
      points.push_back({hit.surface.position, hit.surface.normal,
                        t < meshOf.size() ? meshOf[t] : -1});
    }
  }
  if (points.empty()) {
    throw std::runtime_error("cone-check: " + scene.source +
                             ": the camera sees no surface (every primary ray misses)");
  }
  std::fprintf(stderr, "cone-check: %zu points, %zu cones, %d + %zu x %d rays each\n",
               points.size(), cones.size(), args.hemisphereRays, cones.size(), args.coneRays);

  // The tracer: one probe per point and cone, the extra cone along that cone's axis.
  std::vector<ConeProbe> probes;
  for (const Point& p : points) {
    glm::dvec3 t, b;
    tangentFrame(p.normal, t, b);
    for (const Cone& c : cones) {
      const glm::dvec3 d = glm::normalize(double(c.direction.x) * t + double(c.direction.y) * b +
                                          double(c.direction.z) * p.normal);
      probes.push_back({glm::vec3(p.position), glm::vec3(p.normal), glm::vec3(d), float(aperture)});
    }
  }
  const ConeTracer coneTracer(shaders);
  const std::vector<ConeProbeResult> traced =
      store == StoreKind::Dense
          ? coneTracer.probe(gi.dense(), indirect.cones, probes)
          : coneTracer.probe(gi.voxels().octree, gi.radiance(), indirect.cones, probes);

  // The rays, on every hardware thread.
  std::vector<PointResult> results(points.size());
  const double cosMax = std::cos(0.5 * aperture);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < points.size(); i = next++) {
      const Point& p = points[i];
      reference::Rng rng(args.seed, i, 0);
      const glm::dvec3 origin = p.position + p.normal * rays.epsilon(p.position);
      auto radianceAlong = [&](const glm::dvec3& w, bool* hit) {
        const std::optional<reference::SurfaceHit> h = rays.intersect(origin, w, 0.0, 1e30);
        *hit = h.has_value();
        if (!h) return 0.0;
        const reference::Shading s = surfaces.shade(*h, -w);
        return luminance(s.emission + tracer.direct(s, -w));
      };
      glm::dvec3 t, b;
      tangentFrame(p.normal, t, b);
      PointResult& r = results[i];
      double sum = 0.0;
      bool hit = false;
      for (int k = 0; k < args.hemisphereRays; ++k) {
        const glm::dvec3 l = reference::cosineHemisphere(rng.uniform2());
        sum += radianceAlong(glm::normalize(l.x * t + l.y * b + l.z * p.normal), &hit);
      }
      r.hemisphere = sum / args.hemisphereRays;  // E / pi for cosine-weighted rays
      for (std::size_t c = 0; c < cones.size(); ++c) {
        const glm::dvec3 axis = glm::normalize(double(cones[c].direction.x) * t +
                                               double(cones[c].direction.y) * b +
                                               double(cones[c].direction.z) * p.normal);
        glm::dvec3 e1, e2;
        tangentFrame(axis, e1, e2);
        double L = 0.0, hits = 0.0;
        for (int k = 0; k < args.coneRays; ++k) {
          const glm::dvec3 l = reference::uniformCone(rng.uniform2(), cosMax);
          const glm::dvec3 w = glm::normalize(l.x * e1 + l.y * e2 + l.z * axis);
          if (glm::dot(w, p.normal) <= 0.0) continue;  // below the surface: nothing
          L += radianceAlong(w, &hit);
          hits += hit ? 1.0 : 0.0;
        }
        L /= args.coneRays;
        r.truthL.push_back(L);
        r.truthHit.push_back(hits / args.coneRays);
        r.coneModel += double(cones[c].weight) * L / kPi;
        const ConeProbeResult& q = traced[i * cones.size() + c];
        const double g = luminance(glm::dvec3(q.coneRadiance));
        r.tracerL.push_back(g);
        r.tracerOpacity.push_back(double(q.coneOpacity));
        r.tracer += double(cones[c].weight) * g / kPi;
      }
    }
  };
  std::vector<std::thread> pool;
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned k = 0; k < threads; ++k) pool.emplace_back(work);
  for (std::thread& th : pool) th.join();

  ConeCheckResult out;
  out.depth = depth;
  out.voxels = store == StoreKind::Dense ? gi.dense().voxelCount : gi.voxels().octree.voxelCount();
  out.cones = cones;
  double hemisphereMean = 0.0;
  for (const PointResult& r : results) hemisphereMean += r.hemisphere;
  hemisphereMean /= double(results.size());
  const double relFloor = 0.01 * hemisphereMean;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int mesh = points[i].mesh;
    const std::string name = mesh >= 0 && std::size_t(mesh) < scene.meshes.size()
                                 ? scene.meshes[std::size_t(mesh)].name
                                 : std::string("?");
    addPoint(out.byMesh[name], results[i], relFloor);
    addPoint(out.all, results[i], relFloor);
  }
  return out;
}

int runConeCheck(const ConeCheckArgs& args) {
  if (!args.json.empty()) checkOutputs({{"the scene", args.scene}}, {{"--json", args.json}});
  const Scene scene = loadSceneOrDefault(args.scene);
  const ConeCheckResult result = measureConeCheck(scene, defaultCamera(scene, fitScene(scene)), args);
  const int depth = result.depth;
  const std::vector<Cone>& cones = result.cones;
  std::printf("one-bounce indirect E/pi (luminance), depth %d, %s store, %s voxelization "
              "(%llu voxels), %s cones %.0f deg, step %.2f:\n",
              depth, args.store.c_str(), voxelModeName(args.voxelMode),
              static_cast<unsigned long long>(result.voxels), args.coneSet.c_str(),
              double(args.apertureDegrees), double(args.stepFactor));
  std::printf("%-16s %6s %10s %10s %10s   %6s %6s %6s   %6s %6s\n", "surface", "points",
              "hemisphere", "cone model", "tracer", "set", "voxels", "total", "set MRE",
              "MRE");
  nlohmann::json surfacesJson = nlohmann::json::object();
  for (const auto& [name, s] : result.byMesh) {
    printSums(name, s, args.perCone);
    surfacesJson[name] = sumsJson(s, cones);
  }
  printSums("all", result.all, args.perCone);
  std::printf("(set = cone model / hemisphere: the cone set's error; voxels = tracer / cone "
              "model: the voxel store's; set MRE and MRE: the per-point mean relative error of "
              "the cone model and of the tracer against the hemisphere)\n");
  if (!args.json.empty()) {
    const nlohmann::json j{{"scene", scene.source},
                           {"depth", depth},
                           {"store", args.store},
                           {"cone_set", args.coneSet},
                           {"aperture_degrees", args.apertureDegrees},
                           {"step_factor", args.stepFactor},
                           {"voxel_mode", voxelModeName(args.voxelMode)},
                           {"voxels", result.voxels},
                           {"width", args.width},
                           {"height", args.height},
                           {"stride", args.stride},
                           {"cone_rays", args.coneRays},
                           {"hemisphere_rays", args.hemisphereRays},
                           {"all", sumsJson(result.all, cones)},
                           {"surfaces", surfacesJson}};
    writeFileAtomic(args.json, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace svo::app
