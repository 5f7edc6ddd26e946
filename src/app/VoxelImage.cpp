#include "app/VoxelImage.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include <glm/gtc/matrix_transform.hpp>

namespace svo {
namespace {

struct VoxelColor {
  glm::vec3 albedo{0.0f};
  glm::vec3 emission{0.0f};
  glm::vec3 normal{0.0f};
};

struct VoxelMap {
  int R = 0;
  std::vector<std::uint64_t> bits;  // occupancy, one bit per voxel
  std::vector<std::uint32_t> keys;  // sorted distinct packed positions
  std::vector<VoxelColor> colors;   // parallel to keys

  [[nodiscard]] std::size_t index(int x, int y, int z) const {
    return (std::size_t(z) * std::size_t(R) + std::size_t(y)) * std::size_t(R) + std::size_t(x);
  }
  [[nodiscard]] bool occupied(int x, int y, int z) const {
    const std::size_t i = index(x, y, z);
    return (bits[i >> 6] >> (i & 63)) & 1u;
  }
  [[nodiscard]] const VoxelColor& color(int x, int y, int z) const {
    const std::uint32_t key = shared::svoPackPosition(glm::uvec3(x, y, z));
    auto it = std::lower_bound(keys.begin(), keys.end(), key);
    return colors[std::size_t(it - keys.begin())];
  }
};

VoxelMap buildMap(const std::vector<shared::VoxelFragment>& fragments, int R) {
  std::vector<std::uint32_t> order(fragments.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return fragments[a].position < fragments[b].position;
  });
  VoxelMap map;
  map.R = R;
  map.bits.assign((std::size_t(R) * std::size_t(R) * std::size_t(R) + 63) / 64, 0);
  std::size_t i = 0;
  while (i < order.size()) {
    const std::uint32_t key = fragments[order[i]].position;
    VoxelColor c;
    std::size_t n = 0;
    for (; i < order.size() && fragments[order[i]].position == key; ++i, ++n) {
      c.albedo += glm::vec3(shared::unpackUnorm4x8(fragments[order[i]].albedo));
      c.emission += shared::svoUnpackRgb9e5(fragments[order[i]].emission);
      c.normal += glm::vec3(shared::unpackSnorm4x8(fragments[order[i]].normal));
    }
    c.albedo /= float(n);
    c.emission /= float(n);
    c.normal = glm::length(c.normal) > 1e-6f ? glm::normalize(c.normal) : glm::vec3(0.0f);
    map.keys.push_back(key);
    map.colors.push_back(c);
    const glm::uvec3 p = shared::svoUnpackPosition(key);
    const std::size_t bit = map.index(int(p.x), int(p.y), int(p.z));
    map.bits[bit >> 6] |= std::uint64_t(1) << (bit & 63);
  }
  return map;
}

float toSrgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// Traverses the grid along o + t d (grid space); returns the shaded colour or a background.
glm::vec3 trace(const VoxelMap& map, glm::vec3 o, glm::vec3 d, bool& hit) {
  const float R = float(map.R);
  // Clip the ray to the grid cube.
  float t0 = 0.0f, t1 = 1e30f;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (o[a] < 0.0f || o[a] > R) return glm::vec3(0.05f);
      continue;
    }
    float ta = (0.0f - o[a]) / d[a], tb = (R - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return glm::vec3(0.05f);
  glm::vec3 p = o + d * (t0 + 1e-4f);
  glm::ivec3 cell = glm::clamp(glm::ivec3(glm::floor(p)), glm::ivec3(0), glm::ivec3(map.R - 1));
  glm::ivec3 step;
  glm::vec3 tMax, tDelta;
  for (int a = 0; a < 3; ++a) {
    step[a] = d[a] > 0.0f ? 1 : -1;
    const float next = d[a] > 0.0f ? float(cell[a] + 1) : float(cell[a]);
    tMax[a] = std::abs(d[a]) < 1e-12f ? 1e30f : (next - p[a]) / d[a];
    tDelta[a] = std::abs(d[a]) < 1e-12f ? 1e30f : std::abs(1.0f / d[a]);
  }
  int axis = 0;
  for (int guard = 0; guard < 3 * map.R + 3; ++guard) {
    if (map.occupied(cell.x, cell.y, cell.z)) {
      hit = true;
      const VoxelColor& c = map.color(cell.x, cell.y, cell.z);
      // The averaged surface normal, lit by a key light above the camera and a headlight;
      // the face the ray entered through darkens slightly so the voxels read as cubes.
      glm::vec3 n = c.normal;
      const glm::vec3 view = -glm::normalize(d);
      if (glm::dot(n, view) < 0.0f) n = -n;
      const float key =
          std::max(0.0f, glm::dot(n, glm::normalize(view + glm::vec3(0.3f, 0.8f, 0.2f))));
      const float head = std::max(0.0f, glm::dot(n, view));
      const float face = axis == 1 ? 1.0f : 0.85f;
      return c.albedo * (0.15f + 0.5f * key + 0.35f * head) * face + c.emission;
    }
    axis = tMax.x < tMax.y ? (tMax.x < tMax.z ? 0 : 2) : (tMax.y < tMax.z ? 1 : 2);
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= map.R) break;
    tMax[axis] += tDelta[axis];
  }
  return glm::vec3(0.05f);
}

}  // namespace

VoxelImage renderVoxels(const std::vector<shared::VoxelFragment>& fragments, const Grid& grid,
                        const Camera& camera, int width, int height) {
  const VoxelMap map = buildMap(fragments, grid.resolution());
  VoxelImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(std::size_t(width) * std::size_t(height) * 3, 0);
  const glm::vec3 forward = glm::normalize(camera.target - camera.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  const float tanHalf = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
  const float aspect = float(width) / float(height);
  const glm::vec3 origin = grid.toGrid(camera.position);

  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::size_t> hits(threads, 0);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      for (int y = int(t); y < height; y += int(threads)) {
        for (int x = 0; x < width; ++x) {
          const float u = (2.0f * (float(x) + 0.5f) / float(width) - 1.0f) * tanHalf * aspect;
          const float v = (1.0f - 2.0f * (float(y) + 0.5f) / float(height)) * tanHalf;
          const glm::vec3 dirWorld = glm::normalize(forward + u * right + v * up);
          bool hit = false;
          const glm::vec3 c = trace(map, origin, dirWorld * grid.scale(), hit);
          hits[t] += hit ? 1 : 0;
          std::uint8_t* px = &image.rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
          for (int k = 0; k < 3; ++k) px[k] = std::uint8_t(std::lround(toSrgb(c[k]) * 255.0f));
        }
      }
    });
  }
  for (auto& th : pool) th.join();
  for (std::size_t h : hits) image.voxelsHit += h;
  return image;
}

}  // namespace svo
