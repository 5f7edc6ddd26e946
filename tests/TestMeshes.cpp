#include "TestMeshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>

namespace svo::test {

std::vector<glm::vec3> icosphere(int subdivisions, const glm::vec3& centre, float radius) {
  const float t = (1.0f + std::sqrt(5.0f)) * 0.5f;
  std::vector<glm::vec3> verts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                  {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                  {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (glm::vec3& v : verts) v = glm::normalize(v);
  std::vector<std::array<std::uint32_t, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::pair<std::uint32_t, std::uint32_t> key(std::min(a, b), std::max(a, b));
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      verts.push_back(glm::normalize(verts[a] + verts[b]));
      const auto index = static_cast<std::uint32_t>(verts.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(faces.size() * 4);
    for (const auto& f : faces) {
      const std::uint32_t ab = midpoint(f[0], f[1]);
      const std::uint32_t bc = midpoint(f[1], f[2]);
      const std::uint32_t ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  std::vector<glm::vec3> out;
  out.reserve(faces.size() * 3);
  for (const auto& f : faces) {
    for (std::uint32_t i : f) out.push_back(centre + radius * verts[i]);
  }
  return out;
}

std::vector<glm::vec3> box(const glm::vec3& lo, const glm::vec3& hi) {
  // Corner k has x from bit 0, y from bit 1, z from bit 2.
  auto c = [&](int k) {
    return glm::vec3((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y,
                     (k & 4) != 0 ? hi.z : lo.z);
  };
  // Each face as a quad, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<glm::vec3> out;
  out.reserve(36);
  for (const auto& q : quads) {
    for (int i : {q[0], q[1], q[2], q[0], q[2], q[3]}) out.push_back(c(i));
  }
  return out;
}

std::vector<glm::vec3> torus(float majorRadius, float minorRadius, int majorSegments,
                             int minorSegments, const glm::vec3& centre) {
  const float twoPi = 2.0f * std::numbers::pi_v<float>;
  std::vector<glm::vec3> grid(std::size_t(majorSegments) * std::size_t(minorSegments));
  for (int i = 0; i < majorSegments; ++i) {
    const float u = twoPi * float(i) / float(majorSegments);
    for (int j = 0; j < minorSegments; ++j) {
      const float v = twoPi * float(j) / float(minorSegments);
      const float ring = majorRadius + minorRadius * std::cos(v);
      grid[std::size_t(i * minorSegments + j)] =
          centre + glm::vec3(ring * std::cos(u), ring * std::sin(u), minorRadius * std::sin(v));
    }
  }
  auto at = [&](int i, int j) {
    return grid[std::size_t((i % majorSegments) * minorSegments + (j % minorSegments))];
  };
  std::vector<glm::vec3> out;
  out.reserve(std::size_t(majorSegments) * std::size_t(minorSegments) * 6);
  for (int i = 0; i < majorSegments; ++i) {
    for (int j = 0; j < minorSegments; ++j) {
      const glm::vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      for (const glm::vec3& p : {a, b, c, a, c, d}) out.push_back(p);
    }
  }
  return out;
}

std::vector<glm::vec3> transformed(std::vector<glm::vec3> positions, const glm::mat4& m) {
  for (glm::vec3& p : positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
  return positions;
}

}  // namespace svo::test
