#include "vdb/DenseVdbExport.h"

#include <algorithm>

#include "dense/DenseReadback.h"
#include "shared/dense.h"
#include "shared/voxel_fragment.h"

namespace svo {
namespace {

// The 2x2x2 box mean of a level.
DenseLevel boxMean(const DenseLevel& below) {
  DenseLevel out;
  out.n = below.n / 2;
  out.texels.assign(std::size_t(out.n) * std::size_t(out.n) * std::size_t(out.n), glm::vec4(0.0f));
  for (int z = 0; z < out.n; ++z)
    for (int y = 0; y < out.n; ++y)
      for (int x = 0; x < out.n; ++x) {
        glm::vec4 sum(0.0f);
        for (int c = 0; c < 8; ++c)
          sum += below.at(2 * x + (c & 1), 2 * y + ((c >> 1) & 1), 2 * z + (c >> 2));
        out.at(x, y, z) = sum / 8.0f;
      }
  return out;
}

}  // namespace

OctreeLevels denseLevels(const DenseStore& store, bool attributes, bool radiance) {
  const int depth = store.depth(), n = store.resolution();
  OctreeLevels out;
  out.depth = depth;
  out.attributes = attributes;
  out.radiance = attributes && radiance;
  out.source = "dense";
  out.levels.resize(std::size_t(depth) + 1);
  DenseLevel albedo, normal, emission;
  for (int l = depth; l >= 1; --l) {
    const int lod = depth - l, m = n >> lod;
    const std::vector<std::uint32_t> occ = readDenseIntegers(store.occupancy, m, lod);
    OctreeLevels::Level& level = out.levels[std::size_t(l)];
    std::vector<std::size_t> texel;
    for (int z = 0; z < m; ++z)
      for (int y = 0; y < m; ++y)
        for (int x = 0; x < m; ++x) {
          const std::size_t i =
              (std::size_t(z) * std::size_t(m) + std::size_t(y)) * std::size_t(m) + std::size_t(x);
          if ((occ[i] & SVO_DENSE_OCCUPIED) == 0u) continue;
          level.occupied.push_back(shared::svoPackPosition(glm::uvec3(x, y, z)));
          texel.push_back(i);
        }
    // Sorted by packed position, as the octree's levels are (z major, then y, then x: the
    // loop order above already is).
    if (!attributes) continue;
    if (l == depth) {
      albedo = readDenseLevel(store.albedo, n, 0);
      normal = readDenseLevel(store.normal, n, 0);
      emission = readDenseLevel(store.emission, n, 0);
    } else {
      albedo = boxMean(albedo);
      normal = boxMean(normal);
      emission = boxMean(emission);
    }
    level.centres.resize(texel.size());
    for (std::size_t c = 0; c < texel.size(); ++c) {
      level.centres[c].albedo = albedo.texels[texel[c]];
      level.centres[c].normal = normal.texels[texel[c]];
      level.centres[c].emission = emission.texels[texel[c]];
    }
    if (!out.radiance) continue;
    for (const gl::Texture& direction : store.radiance) {
      const DenseLevel r = readDenseLevel(direction, m, lod);
      for (std::size_t c = 0; c < texel.size(); ++c) {
        level.centres[c].radiance += glm::vec3(r.texels[texel[c]]) / 6.0f;
      }
    }
  }
  return out;
}

}  // namespace svo
