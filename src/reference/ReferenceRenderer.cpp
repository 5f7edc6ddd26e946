#include "reference/ReferenceRenderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

#include "reference/CameraRays.h"
#include "reference/PathTracer.h"
#include "reference/PixelStats.h"
#include "scene/TriangleSoup.h"
#include "voxelize/Grid.h"

namespace svo {
namespace {

using reference::PartAccumulator;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

reference::Strategy strategyOf(ReferenceStrategy s) {
  switch (s) {
    case ReferenceStrategy::BsdfOnly:
      return reference::Strategy::BsdfOnly;
    case ReferenceStrategy::LightOnly:
      return reference::Strategy::LightOnly;
    case ReferenceStrategy::Mis:
      break;
  }
  return reference::Strategy::Mis;
}

// Runs rowWork(y) for every row on `threads` threads (rows handed out in order; this thread
// is one of them), calling tick(rowsDone) from this thread at most four times a second.
// Rethrows a worker's exception.
template <class RowWork, class Tick>
void forEachRow(int height, int threads, RowWork&& rowWork, Tick&& tick) {
  std::atomic<int> next{0}, done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto worker = [&](bool reports) {
    Clock::time_point last = Clock::now();
    for (;;) {
      const int y = next.fetch_add(1);
      if (y >= height || failed.load()) return;
      try {
        rowWork(y);
      } catch (...) {
        if (!failed.exchange(true)) failure = std::current_exception();
        return;
      }
      done.fetch_add(1);
      if (reports && secondsSince(last) >= 0.25) {
        last = Clock::now();
        tick(done.load());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, false);
  worker(true);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

ImageF blankImage(int w, int h, float value) {
  ImageF image{w, h, std::vector<float>(std::size_t(w) * std::size_t(h) * 4, value)};
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 0.0f;
  return image;
}

void setPixel(ImageF& image, std::size_t p, const glm::dvec3& c, float alpha) {
  image.rgba[4 * p + 0] = float(c.x);
  image.rgba[4 * p + 1] = float(c.y);
  image.rgba[4 * p + 2] = float(c.z);
  image.rgba[4 * p + 3] = alpha;
}

bool finite(const reference::PartSample& v) {
  const double sum = v.diffuse.x + v.diffuse.y + v.diffuse.z + v.glossy.x + v.glossy.y +
                     v.glossy.z + v.total.x + v.total.y + v.total.z + v.ao;
  return std::isfinite(sum);
}

// Which mesh each soup triangle came from: flatten() appends every mesh's triangles in order.
std::vector<int> triangleMeshes(const Scene& scene) {
  std::vector<int> out;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    out.insert(out.end(), scene.meshes[m].triangleCount(), int(m));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& referencePartNames() {
  static const std::vector<std::string> names{"direct", "indirect-diffuse", "glossy", "ao",
                                              "total",  "emission"};
  return names;
}

const ReferencePart* ReferenceImages::part(const std::string& name) const {
  for (const ReferencePart& p : parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const ImageF* ReferenceImages::image(const std::string& name) const {
  if (name == "direct") return &direct;
  if (name == "indirect-diffuse") return &indirectDiffuse;
  if (name == "glossy") return &glossy;
  if (name == "ao") return &ao;
  if (name == "total") return &total;
  if (name == "emission") return &emission;
  return nullptr;
}

void validate(const ReferenceSettings& s) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("reference: " + what); };
  if (s.width < 1 || s.height < 1 || s.width > 8192 || s.height > 8192) {
    fail("image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
         ", expected 1 to 8192 pixels per side");
  }
  if (s.bounces < 1 || s.bounces > 64) {
    fail("bounces " + std::to_string(s.bounces) + ", expected 1 to 64");
  }
  if (s.maxSpp < 1) fail("samples per pixel " + std::to_string(s.maxSpp) + ", expected >= 1");
  if (s.firstRoundSpp < 1) fail("first round samples per pixel must be >= 1");
  if (!(s.targetRse >= 0.0)) fail("target relative standard error must be >= 0");
  if (!(s.aoFalloff >= 0.0f)) fail("AO falloff must be >= 0");
  if (!(s.aoMaxDistance > 0.0f)) fail("AO distance must be > 0");
  if (!(s.ambient >= 0.0f)) fail("ambient radiance must be >= 0");
  if (s.threads < 0) fail("threads must be >= 0");
  if (s.aoRays < 1 || s.aoRays > 64) {
    fail("AO rays per sample " + std::to_string(s.aoRays) + ", expected 1 to 64");
  }
  if (s.lightRays < 1 || s.lightRays > reference::kMaxLightVertices) {
    fail("light rays per sample " + std::to_string(s.lightRays) + ", expected 1 to " +
         std::to_string(reference::kMaxLightVertices));
  }
}

ReferenceImages renderReference(const Scene& scene, const Camera& camera,
                                const ReferenceSettings& settings,
                                const ReferenceProgressFn& progress) {
  validate(settings);
  const Clock::time_point start = Clock::now();
  const int w = settings.width, h = settings.height;
  const std::size_t pixels = std::size_t(w) * std::size_t(h);
  const int threads = settings.threads > 0 ? settings.threads
                                           : std::max(1, int(std::thread::hardware_concurrency()));

  const Grid grid =
      makeGrid(scene, settings.gridDepth > 0 ? settings.gridDepth : scene.voxels.depth);
  const reference::RayScene rays(flatten(scene));
  const reference::Surfaces surfaces(scene);
  const reference::Lights lights(scene.lights, scene.materials, rays.soup(), rays.bounds());
  reference::TracerSettings ts;
  ts.bounces = settings.bounces;
  ts.aoFalloff = double(settings.aoFalloff);
  ts.aoMaxDistance = double(settings.aoMaxDistance);
  ts.aoOrigin = glm::dvec3(grid.origin);
  ts.aoExtent = double(grid.extent);
  ts.sky = glm::dvec3(double(settings.ambient));
  ts.lightVertices = settings.lightRays;
  ts.aoRays = settings.aoRays;
  ts.emitters = strategyOf(settings.emitterSampling);
  ts.lightPaths = strategyOf(settings.lightPathSampling);
  const reference::PathTracer tracer(rays, surfaces, lights, ts);
  const reference::CameraRays cameraRays(camera, w, h);

  // Primary hits, direct light and emission: deterministic, once.
  std::vector<reference::PrimaryHit> primary(pixels);
  forEachRow(
      h, threads,
      [&](int y) {
        for (int x = 0; x < w; ++x) {
          primary[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
              tracer.primary(cameraRays.at(x, y), glm::dvec3(camera.position));
        }
      },
      [](int) {});
  std::size_t hitPixels = 0;
  for (const reference::PrimaryHit& p : primary) hitPixels += p.hit ? 1 : 0;

  // Indirect diffuse, glossy, AO and total: rounds of samples until the target is met.
  std::vector<PartAccumulator> diffuse(pixels), glossy(pixels), ao(pixels), total(pixels);
  std::atomic<std::uint64_t> nonFinite{0};
  ReferenceProgress state;
  state.sppPredicted = settings.maxSpp;
  int spp = 0;
  for (;;) {
    const int begin = spp;
    const int end = std::min(
        settings.maxSpp, spp == 0 ? settings.firstRoundSpp : std::max(state.sppPredicted, spp + 1));
    state.sppRoundEnd = end;
    const double elapsedBefore = secondsSince(start);
    const double work = double(end - begin);
    auto tick = [&](int rowsDone) {
      if (!progress) return;
      state.roundFraction = double(rowsDone) / double(h);
      state.elapsedSeconds = secondsSince(start);
      const double roundSeconds = state.elapsedSeconds - elapsedBefore;
      const double doneSpp = double(begin) + work * state.roundFraction;
      const double rate =
          state.roundFraction > 0.0 ? work * state.roundFraction / roundSeconds : 0.0;
      state.etaSeconds = rate > 0.0 ? (double(state.sppPredicted) - doneSpp) / rate : 0.0;
      state.roundFinished = false;
      progress(state);
    };
    forEachRow(
        h, threads,
        [&](int y) {
          for (int x = 0; x < w; ++x) {
            const std::size_t p = std::size_t(y) * std::size_t(w) + std::size_t(x);
            if (!primary[p].hit) continue;
            for (int s = begin; s < end; ++s) {
              reference::Rng rng(settings.seed, p, std::uint64_t(s));
              reference::PartSample v = tracer.sample(primary[p], rng);
              if (!finite(v)) {
                // A numerical accident must not poison the pixel: it counts as 0 and is
                // reported (ReferenceImages::nonFiniteSamples).
                nonFinite.fetch_add(1);
                v = reference::PartSample{};
              }
              const std::uint64_t n = std::uint64_t(s) + 1;
              diffuse[p].add(v.diffuse, n);
              glossy[p].add(v.glossy, n);
              ao[p].add(glm::dvec3(v.ao), n);
              total[p].add(v.total, n);
            }
          }
        },
        tick);
    spp = end;

    state.parts = {reference::deterministicPart("direct", primary, true),
                   reference::measurePart("indirect-diffuse", diffuse, primary, spp),
                   reference::measurePart("glossy", glossy, primary, spp),
                   reference::measurePart("ao", ao, primary, spp),
                   reference::measurePart("total", total, primary, spp),
                   reference::deterministicPart("emission", primary, false)};
    double worst = 0.0;
    for (const ReferencePart& part : state.parts) {
      if (part.noisy) worst = std::max(worst, std::isfinite(part.rse) ? part.rse : 1e9);
    }
    const bool converged = settings.targetRse > 0.0 && spp >= 2 && worst <= settings.targetRse;
    // The noise falls as 1 / sqrt(spp): predict the samples the worst part needs (10% more,
    // at most 8 times as many as now per round).
    if (settings.targetRse > 0.0 && spp >= 2) {
      const double need = double(spp) * std::pow(worst / settings.targetRse, 2.0) * 1.1;
      state.sppPredicted =
          int(std::min<double>(settings.maxSpp, std::clamp(need, spp * 1.25, spp * 8.0)));
    } else {
      state.sppPredicted = std::min(settings.maxSpp, std::max(spp * 8, 2));
    }
    state.sppDone = spp;
    state.roundFraction = 1.0;
    state.elapsedSeconds = secondsSince(start);
    state.etaSeconds = 0.0;
    state.roundFinished = true;
    if (converged || spp >= settings.maxSpp) state.sppPredicted = spp;
    if (progress) progress(state);
    if (converged || spp >= settings.maxSpp) break;
  }

  ReferenceImages out;
  out.width = w;
  out.height = h;
  out.spp = spp;
  out.nonFiniteSamples = nonFinite.load();
  out.parts = state.parts;
  for (ImageF* image :
       {&out.direct, &out.indirectDiffuse, &out.glossy, &out.total, &out.emission,
        &out.indirectDiffuseError, &out.glossyError, &out.aoError, &out.totalError}) {
    *image = blankImage(w, h, 0.0f);
  }
  out.ao = blankImage(w, h, 1.0f);
  out.meshId = blankImage(w, h, -1.0f);
  for (const Mesh& m : scene.meshes) out.meshNames.push_back(m.name);
  const std::vector<int> meshOf = triangleMeshes(scene);
  const glm::dvec3 sky(double(settings.ambient));
  for (std::size_t p = 0; p < pixels; ++p) {
    const reference::PrimaryHit& x = primary[p];
    if (!x.hit) {
      setPixel(out.total, p, sky, 0.0f);
      continue;
    }
    setPixel(out.direct, p, x.direct, 1.0f);
    setPixel(out.emission, p, x.emission, 1.0f);
    setPixel(out.indirectDiffuse, p, diffuse[p].mean, 1.0f);
    setPixel(out.glossy, p, glossy[p].mean, 1.0f);
    setPixel(out.ao, p, ao[p].mean, 1.0f);
    setPixel(out.total, p, total[p].mean, 1.0f);
    setPixel(out.indirectDiffuseError, p, glm::dvec3(diffuse[p].standardError(spp)), 1.0f);
    setPixel(out.glossyError, p, glm::dvec3(glossy[p].standardError(spp)), 1.0f);
    setPixel(out.aoError, p, glm::dvec3(ao[p].standardError(spp)), 1.0f);
    setPixel(out.totalError, p, glm::dvec3(total[p].standardError(spp)), 1.0f);
    const std::uint32_t t = x.surface.triangle;
    setPixel(out.meshId, p, glm::dvec3(t < meshOf.size() ? double(meshOf[t]) : -1.0), 1.0f);
  }
  out.seconds = secondsSince(start);
  return out;
}

}  // namespace svo
