// Reference images on disk, and the cache that lets later runs (and the sweep) reuse them.
//
// A reference is stored as a folder of linear PFMs, the same size and row order as
// `svo render --parts-dir` writes (direct, indirect-diffuse, glossy, ao, total, emission; the
// per-pixel standard errors *-stderr.pfm; mesh-id.pfm) and reference.json (settings, samples
// per pixel, noise and mean per part, time). The cache keeps one such folder per key under
// the cache folder; the key hashes everything the images depend on: the loaded scene's
// content (triangles, normals, uvs, materials, textures, lights), the camera, the size, the
// AO cube and every setting but the thread count.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "reference/ReferenceRenderer.h"
#include "scene/Scene.h"

namespace svo {

// "<scene stem>-<W>x<H>-<16 hex digits>", e.g. "default-256x256-3f09c2d1a4b5e677".
std::string referenceKey(const Scene& scene, const Camera& camera,
                         const ReferenceSettings& settings);

// reference.json's text for these images.
std::string referenceJson(const ReferenceImages& images, const Scene& scene, const Camera& camera,
                          const ReferenceSettings& settings);

// Writes every image and reference.json into `folder` (made if missing), each file
// atomically. Throws OutputError naming the file.
void writeReference(const std::filesystem::path& folder, const ReferenceImages& images,
                    const std::string& json);

// Reads a folder writeReference wrote. Returns nothing when a file is missing or its key
// is not `key` (an empty `key` accepts any); throws OutputError for a malformed file.
std::optional<ReferenceImages> readReference(const std::filesystem::path& folder,
                                             const std::string& key = {});

struct CachedReference {
  ReferenceImages images;
  bool fromCache = false;
  std::filesystem::path folder;  // where the cache holds it
};

// The cached reference for these inputs, or a fresh one, rendered and stored in
// `cacheDir` / key (written to a temporary folder first and renamed, so a cache entry is
// either whole or absent).
CachedReference cachedReference(const Scene& scene, const Camera& camera,
                                const ReferenceSettings& settings,
                                const std::filesystem::path& cacheDir,
                                const ReferenceProgressFn& progress = {});

}  // namespace svo
