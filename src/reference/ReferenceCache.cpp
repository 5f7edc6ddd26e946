#include "reference/ReferenceCache.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "report/OutputFiles.h"
#include "scene/TriangleSoup.h"
#include "voxelize/Grid.h"

namespace svo {
namespace fs = std::filesystem;

namespace {

// Bump when the path tracer's results change, so that old cache entries are not reused.
constexpr int kReferenceVersion = 2;

// FNV-1a, 64 bits.
class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001B3ull;
    }
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    value(v.size());
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value(s.size());
    bytes(s.data(), s.size());
  }
  [[nodiscard]] std::uint64_t digest() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

// The parts and their files, in order.
struct ImageFile {
  const char* file;
  ImageF ReferenceImages::*image;
};
const ImageFile kFiles[] = {
    {"direct.pfm", &ReferenceImages::direct},
    {"indirect-diffuse.pfm", &ReferenceImages::indirectDiffuse},
    {"glossy.pfm", &ReferenceImages::glossy},
    {"ao.pfm", &ReferenceImages::ao},
    {"total.pfm", &ReferenceImages::total},
    {"emission.pfm", &ReferenceImages::emission},
    {"indirect-diffuse-stderr.pfm", &ReferenceImages::indirectDiffuseError},
    {"glossy-stderr.pfm", &ReferenceImages::glossyError},
    {"ao-stderr.pfm", &ReferenceImages::aoError},
    {"total-stderr.pfm", &ReferenceImages::totalError},
    {"mesh-id.pfm", &ReferenceImages::meshId},
};

const char* strategyName(ReferenceStrategy s) {
  switch (s) {
    case ReferenceStrategy::BsdfOnly:
      return "bsdf";
    case ReferenceStrategy::LightOnly:
      return "light";
    case ReferenceStrategy::Mis:
      break;
  }
  return "mis";
}

nlohmann::json vec3Json(const glm::dvec3& v) {
  return {v.x, v.y, v.z};
}
nlohmann::json vec3Json(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}

}  // namespace

std::string referenceKey(const Scene& scene, const Camera& camera, const ReferenceSettings& s) {
  Hasher h;
  h.value(kReferenceVersion);
  const TriangleSoup soup = flatten(scene);
  h.vector(soup.positions);
  h.vector(soup.normals);
  h.vector(soup.uvs);
  h.vector(soup.materials);
  h.value(scene.materials.size());
  for (const Material& m : scene.materials) {
    h.value(m.albedo);
    h.value(m.texture);
    h.value(m.emission);
    h.value(m.specular);
    h.value(m.roughness);
  }
  h.value(scene.textures.size());
  for (const Texture& t : scene.textures) {
    h.value(t.width);
    h.value(t.height);
    h.vector(t.rgba);
  }
  h.value(scene.lights.size());
  for (const Light& l : scene.lights) {
    h.value(l.type);
    h.value(l.color);
    h.value(l.intensity);
    h.value(l.position);
    h.value(l.direction);
    h.value(l.innerAngleDegrees);
    h.value(l.outerAngleDegrees);
  }
  h.value(camera.position);
  h.value(camera.target);
  h.value(camera.up);
  h.value(camera.fovYDegrees);
  h.value(camera.nearPlane);
  h.value(camera.farPlane);
  // The AO cube, not the depth: the cube does not change with it, so references for the
  // renderer at every depth share one entry.
  const Grid grid = makeGrid(scene, s.gridDepth > 0 ? s.gridDepth : scene.voxels.depth);
  h.value(grid.origin);
  h.value(grid.extent);
  for (int v : {s.width, s.height, s.bounces, s.maxSpp, s.firstRoundSpp, s.lightRays, s.aoRays}) {
    h.value(v);
  }
  h.value(s.targetRse);
  for (float v : {s.aoFalloff, s.aoMaxDistance, s.ambient}) h.value(v);
  h.value(s.seed);
  h.value(s.emitterSampling);
  h.value(s.lightPathSampling);

  std::string stem = scene.source == "<default>" || scene.source.empty()
                         ? std::string("default")
                         : fs::path(scene.source).stem().string();
  for (char& c : stem) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    if (!ok) c = '_';
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.digest()));
  return stem + "-" + std::to_string(s.width) + "x" + std::to_string(s.height) + "-" + hex;
}

std::string referenceJson(const ReferenceImages& images, const Scene& scene, const Camera& camera,
                          const ReferenceSettings& s) {
  const Grid grid = makeGrid(scene, s.gridDepth > 0 ? s.gridDepth : scene.voxels.depth);
  nlohmann::json j;
  j["key"] = images.key;
  j["scene"] = scene.source;
  j["width"] = images.width;
  j["height"] = images.height;
  j["camera"] = {{"position", vec3Json(camera.position)},
                 {"target", vec3Json(camera.target)},
                 {"up", vec3Json(camera.up)},
                 {"fov_y_degrees", camera.fovYDegrees},
                 {"near", camera.nearPlane},
                 {"far", camera.farPlane}};
  j["settings"] = {{"bounces", s.bounces},
                   {"max_spp", s.maxSpp},
                   {"first_round_spp", s.firstRoundSpp},
                   {"target_rse", s.targetRse},
                   {"ao_falloff", s.aoFalloff},
                   {"ao_max_distance_grid_units", s.aoMaxDistance},
                   {"ao_cube", {{"origin", vec3Json(grid.origin)}, {"extent", grid.extent}}},
                   {"ambient", s.ambient},
                   {"light_rays", s.lightRays},
                   {"ao_rays", s.aoRays},
                   {"seed", s.seed},
                   {"emitter_sampling", strategyName(s.emitterSampling)},
                   {"light_path_sampling", strategyName(s.lightPathSampling)}};
  j["spp"] = images.spp;
  j["seconds"] = images.seconds;
  j["non_finite_samples"] = images.nonFiniteSamples;
  j["parts"] = nlohmann::json::object();
  for (const ReferencePart& p : images.parts) {
    j["parts"][p.name] = {{"mean", vec3Json(p.mean)},
                          {"rse", p.noisy ? nlohmann::json(p.rse) : nlohmann::json(0.0)},
                          {"image_mean_rse", p.imageMeanRse},
                          {"lit_pixels", p.litPixels},
                          {"noisy", p.noisy}};
  }
  j["mesh_names"] = images.meshNames;
  j["files"] = nlohmann::json::array();
  for (const ImageFile& f : kFiles) j["files"].push_back(f.file);
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void writeReference(const fs::path& folder, const ReferenceImages& images,
                    const std::string& json) {
  for (const ImageFile& f : kFiles) writePfm(folder / f.file, images.*(f.image));
  writeFileAtomic(folder / "reference.json", json);
}

std::optional<ReferenceImages> readReference(const fs::path& folder, const std::string& key) {
  std::error_code ec;
  const fs::path jsonPath = folder / "reference.json";
  if (!fs::is_regular_file(jsonPath, ec)) return std::nullopt;
  for (const ImageFile& f : kFiles) {
    if (!fs::is_regular_file(folder / f.file, ec)) return std::nullopt;
  }
  std::ifstream in(jsonPath);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw OutputError(jsonPath.string() + ": not valid JSON: " + e.what());
  }
  ReferenceImages images;
  try {
    images.key = j.at("key").get<std::string>();
    if (!key.empty() && images.key != key) return std::nullopt;
    images.width = j.at("width").get<int>();
    images.height = j.at("height").get<int>();
    images.spp = j.at("spp").get<int>();
    images.seconds = j.at("seconds").get<double>();
    images.nonFiniteSamples = j.value("non_finite_samples", std::uint64_t(0));
    images.meshNames = j.at("mesh_names").get<std::vector<std::string>>();
    for (const std::string& name : referencePartNames()) {
      const nlohmann::json& p = j.at("parts").at(name);
      ReferencePart part;
      part.name = name;
      const std::vector<double> mean = p.at("mean").get<std::vector<double>>();
      if (mean.size() == 3) part.mean = glm::dvec3(mean[0], mean[1], mean[2]);
      part.rse = p.at("rse").is_number() ? p.at("rse").get<double>() : 0.0;
      part.imageMeanRse =
          p.at("image_mean_rse").is_number() ? p.at("image_mean_rse").get<double>() : 0.0;
      part.litPixels = p.at("lit_pixels").get<std::size_t>();
      part.noisy = p.at("noisy").get<bool>();
      images.parts.push_back(part);
    }
  } catch (const nlohmann::json::exception& e) {
    throw OutputError(jsonPath.string() + ": " + e.what() +
                      ", expected what writeReference writes");
  }
  for (const ImageFile& f : kFiles) {
    ImageF image = readPfm(folder / f.file);
    if (image.width != images.width || image.height != images.height) {
      throw OutputError((folder / f.file).string() + ": " + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + ", expected " +
                        std::to_string(images.width) + "x" + std::to_string(images.height));
    }
    images.*(f.image) = std::move(image);
  }
  // The hit mask (alpha) from the mesh ids: PFM has no alpha channel.
  for (std::size_t p = 0; p < images.meshId.rgba.size() / 4; ++p) {
    const float alpha = images.meshId.rgba[4 * p] >= 0.0f ? 1.0f : 0.0f;
    for (const ImageFile& f : kFiles) (images.*(f.image)).rgba[4 * p + 3] = alpha;
  }
  return images;
}

CachedReference cachedReference(const Scene& scene, const Camera& camera,
                                const ReferenceSettings& settings, const fs::path& cacheDir,
                                const ReferenceProgressFn& progress) {
  CachedReference out;
  const std::string key = referenceKey(scene, camera, settings);
  out.folder = cacheDir / key;
  if (std::optional<ReferenceImages> cached = readReference(out.folder, key)) {
    out.images = std::move(*cached);
    out.fromCache = true;
    return out;
  }
  out.images = renderReference(scene, camera, settings, progress);
  out.images.key = key;
  const std::string json = referenceJson(out.images, scene, camera, settings);
  const fs::path staging = cacheDir / (key + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(staging, ec);
  writeReference(staging, out.images, json);
  fs::remove_all(out.folder, ec);  // an incomplete entry (a file missing) left by a crash
  fs::rename(staging, out.folder, ec);
  if (ec) {
    // Another process stored the same key first: keep its entry.
    fs::remove_all(staging, ec);
  }
  return out;
}

}  // namespace svo
