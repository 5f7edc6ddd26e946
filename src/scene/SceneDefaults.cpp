#include "scene/SceneDefaults.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "scene/TriangleSoup.h"

namespace svo {

namespace {

// Brute-force ray casting against the scene's triangles (Moller-Trumbore). A few thousand
// rays over at most a few hundred thousand triangles: fast enough without a BVH.
class Rays {
 public:
  explicit Rays(const Scene& scene) {
    const TriangleSoup soup = flatten(scene);
    tris_.reserve(soup.size());
    for (std::size_t t = 0; t < soup.size(); ++t) {
      Tri tri;
      tri.a = soup.positions[3 * t];
      tri.e1 = soup.positions[3 * t + 1] - tri.a;
      tri.e2 = soup.positions[3 * t + 2] - tri.a;
      tri.n = soup.normals[3 * t] + soup.normals[3 * t + 1] + soup.normals[3 * t + 2];
      tris_.push_back(tri);
    }
  }

  struct Hit {
    float t = std::numeric_limits<float>::infinity();
    bool front = false;  // the surface's normal faces the ray's origin
  };

  [[nodiscard]] Hit cast(const glm::vec3& origin, const glm::vec3& dir) const {
    Hit hit;
    for (const Tri& tri : tris_) {
      const glm::vec3 p = glm::cross(dir, tri.e2);
      const float det = glm::dot(tri.e1, p);
      if (std::abs(det) < 1e-20f) continue;
      const float inv = 1.0f / det;
      const glm::vec3 s = origin - tri.a;
      const float u = glm::dot(s, p) * inv;
      if (u < 0.0f || u > 1.0f) continue;
      const glm::vec3 q = glm::cross(s, tri.e1);
      const float v = glm::dot(dir, q) * inv;
      if (v < 0.0f || u + v > 1.0f) continue;
      const float t = glm::dot(tri.e2, q) * inv;
      if (t > 0.0f && t < hit.t) {
        hit.t = t;
        hit.front = glm::dot(tri.n, dir) < 0.0f;
      }
    }
    return hit;
  }

 private:
  struct Tri {
    glm::vec3 a, e1, e2, n;
  };
  std::vector<Tri> tris_;
};

std::vector<glm::vec3> directions26() {
  std::vector<glm::vec3> dirs;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x != 0 || y != 0 || z != 0) dirs.push_back(glm::normalize(glm::vec3(x, y, z)));
      }
    }
  }
  return dirs;
}

// 128 directions spread evenly over the sphere (a Fibonacci lattice), in an order that
// alternates between hemispheres so that an open side is met early.
std::vector<glm::vec3> directions128() {
  constexpr int n = 128;
  std::vector<glm::vec3> dirs;
  for (int j = 0; j < n; ++j) {
    const int i = (j * 37) % n;  // 37 is prime to 128: a permutation
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.39996323f * float(i);  // the golden angle
    dirs.emplace_back(r * std::cos(phi), z, r * std::sin(phi));
  }
  return dirs;
}

// Enclosed: every ray hits, and at least 3/4 of the hits are front faces. Returns the mean
// free distance (the openness of the point), or a negative value when not enclosed.
float enclosure(const Rays& rays, const glm::vec3& p, const std::vector<glm::vec3>& dirs) {
  int front = 0;
  double sum = 0.0;
  int back = 0;
  for (const glm::vec3& d : dirs) {
    const Rays::Hit h = rays.cast(p, d);
    if (!std::isfinite(h.t)) return -1.0f;
    front += h.front ? 1 : 0;
    back += h.front ? 0 : 1;
    if (4 * back > int(dirs.size())) return -1.0f;  // inside a solid
    sum += h.t;
  }
  if (4 * front < 3 * int(dirs.size())) return -1.0f;
  return float(sum / double(dirs.size()));
}

}  // namespace

SceneFit fitScene(const Scene& scene) {
  SceneFit fit;
  fit.bounds = scene.worldBounds();
  if (fit.bounds.empty()) return fit;
  const Rays rays(scene);
  std::vector<glm::vec3> dirs = directions26();  // the axes first: most points fail early
  const std::vector<glm::vec3> more = directions128();
  dirs.insert(dirs.end(), more.begin(), more.end());
  const glm::vec3 lo = fit.bounds.min;
  const glm::vec3 size = fit.bounds.size();
  // Candidate points: a 3x3x3 lattice over the middle of the bounds; the most open wins.
  float best = -1.0f;
  for (int i = 0; i < 27; ++i) {
    const glm::vec3 f(0.25f + 0.25f * float(i % 3), 0.25f + 0.25f * float(i / 3 % 3),
                      0.25f + 0.25f * float(i / 9));
    const glm::vec3 p = lo + f * size;
    const float open = enclosure(rays, p, dirs);
    if (open > best) {
      best = open;
      fit.point = p;
    }
  }
  if (best < 0.0f) return fit;
  fit.inside = true;
  // Into the middle of the room: the midpoint of the free run along z, x and y in turn (each
  // midpoint of a free segment is free), twice, so that a point found under a gallery or
  // beside a pillar moves out into the open.
  const glm::vec3 axes[3] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  for (int pass = 0; pass < 2; ++pass) {
    for (const glm::vec3& axis : axes) {
      const float plus = rays.cast(fit.point, axis).t;
      const float minus = rays.cast(fit.point, -axis).t;
      if (std::isfinite(plus) && std::isfinite(minus)) fit.point += axis * (0.5f * (plus - minus));
    }
  }
  fit.floor = rays.cast(fit.point, {0.0f, -1.0f, 0.0f}).t;
  fit.ceiling = rays.cast(fit.point, {0.0f, 1.0f, 0.0f}).t;
  float longest = -1.0f;
  for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)}) {
    const float plus = rays.cast(fit.point, axis).t;
    const float minus = rays.cast(fit.point, -axis).t;
    if (plus + minus > longest) {
      longest = plus + minus;
      // Look the longer way, standing back against the shorter.
      fit.look = plus >= minus ? axis : -axis;
      fit.ahead = std::max(plus, minus);
      fit.behind = std::min(plus, minus);
    }
  }
  return fit;
}

Camera defaultCamera(const Scene& scene, const SceneFit& fit) {
  if (scene.camera) return *scene.camera;
  Camera c;
  const Bounds& b = fit.bounds;
  const float radius = 0.5f * std::max(1e-6f, glm::length(b.size()));
  if (!fit.inside) {
    c.target = b.center();
    const float distance = radius / std::tan(glm::radians(c.fovYDegrees) * 0.5f);
    c.position = c.target + glm::vec3(0.0f, 0.25f * radius, 1.05f * distance);
    c.nearPlane = distance * 0.01f;
    c.farPlane = distance * 4.0f;
    return c;
  }
  c.fovYDegrees = 60.0f;
  const float height = fit.floor + fit.ceiling;
  c.position = fit.point - fit.look * (0.8f * fit.behind);
  c.position.y = fit.point.y - fit.floor + height / 3.0f;
  c.target = c.position + fit.look * (0.5f * (fit.ahead + 0.8f * fit.behind));
  c.nearPlane = radius * 0.002f;
  c.farPlane = radius * 4.0f;
  return c;
}

Camera defaultCamera(const Scene& scene) {
  if (scene.camera) return *scene.camera;
  return defaultCamera(scene, fitScene(scene));
}

DefaultLight defaultLight(const Scene& scene, const SceneFit& fit) {
  DefaultLight d;
  Light& l = d.light;
  l.type = LightType::Point;
  l.color = glm::vec3(1.0f, 0.9f, 0.75f);
  const Bounds& b = fit.bounds;
  const glm::vec3 size = b.size();
  const float largest = std::max({size.x, size.y, size.z, 1e-3f});
  float distance = 0.0f;
  if (fit.inside) {
    l.position = fit.point + glm::vec3(0.0f, (2.0f / 3.0f) * fit.ceiling, 0.0f);
    distance = fit.floor + (2.0f / 3.0f) * fit.ceiling;  // to the floor below
  } else {
    l.position =
        b.center() + glm::vec3(0.25f * size.x, 0.45f * size.y + 0.3f * largest, 0.25f * size.z);
    distance = glm::length(l.position - b.center());
  }
  l.intensity = 4.0f * distance * distance;  // 4 W/m^2 at `distance`
  char text[256];
  std::snprintf(text, sizeof text,
                "%s has no light: added a point light %s at (%.3g, %.3g, %.3g), %.3g W/sr",
                scene.source.c_str(), fit.inside ? "inside it" : "above it", l.position.x,
                l.position.y, l.position.z, l.intensity);
  d.note = text;
  return d;
}

std::optional<std::string> addDefaultLight(Scene& scene) {
  if (!scene.lights.empty()) return std::nullopt;
  DefaultLight d = defaultLight(scene, fitScene(scene));
  scene.lights.push_back(d.light);
  return d.note;
}

std::optional<std::string> fixCameraUp(Camera& camera) {
  const glm::vec3 view = camera.target - camera.position;
  const float viewLength = glm::length(view);
  const float upLength = glm::length(camera.up);
  if (!(viewLength > 0.0f) || !(upLength > 0.0f)) return std::nullopt;
  const glm::vec3 d = view / viewLength;
  if (glm::length(glm::cross(d, camera.up / upLength)) >= 1e-3f) return std::nullopt;
  const glm::vec3 old = camera.up;
  // Looking down (or up) the y axis: -z (or +z) as up keeps +x to the right, as a top view.
  const glm::vec3 a = glm::abs(d);
  glm::vec3 up(0.0f);
  if (a.y >= a.x && a.y >= a.z) {
    up = glm::vec3(0.0f, 0.0f, d.y < 0.0f ? -1.0f : 1.0f);
  } else {
    up = glm::vec3(0.0f, 1.0f, 0.0f);
    if (glm::length(glm::cross(d, up)) < 1e-3f) up = glm::vec3(0.0f, 0.0f, 1.0f);
  }
  camera.up = up;
  char note[256];
  std::snprintf(note, sizeof note,
                "the camera's up (%g, %g, %g) is parallel to its view direction (%g, %g, %g): "
                "using up (%g, %g, %g)",
                double(old.x), double(old.y), double(old.z), double(d.x), double(d.y),
                double(d.z), double(up.x), double(up.y), double(up.z));
  return std::string(note);
}

}  // namespace svo
