// The scene's world-space triangles in an Embree 3 BVH (one triangle geometry, robust
// traversal): closest hits with the attributes the path tracer shades with, and shadow rays.
// Embree is private to this file pair; nothing else in svo sees it.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "scene/TriangleSoup.h"

namespace svo::reference {

struct SurfaceHit {
  double distance = 0.0;       // along the (unit) ray direction
  std::uint32_t triangle = 0;  // index into the soup
  glm::dvec3 position{0.0};    // barycentric interpolation of the triangle's corners
  glm::dvec3 faceNormal{0.0};  // unit, from the winding (cross(v1 - v0, v2 - v0))
  glm::dvec3 normal{0.0};      // unit interpolated vertex normal (the face normal without)
  glm::dvec2 uv{0.0};
  std::uint32_t material = 0;  // the soup's material index
};

class RayScene {
 public:
  // Builds the BVH over `soup` (world space), which the scene keeps. Throws
  // std::runtime_error naming Embree's error when the device or the build fails.
  explicit RayScene(TriangleSoup soup);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // The closest hit of origin + t dir for t in (tnear, tfar); dir must be unit length.
  [[nodiscard]] std::optional<SurfaceHit> intersect(const glm::dvec3& origin, const glm::dvec3& dir,
                                                    double tnear, double tfar) const;
  // Whether anything lies on origin + t dir for t in (tnear, tfar).
  [[nodiscard]] bool occluded(const glm::dvec3& origin, const glm::dvec3& dir, double tnear,
                              double tfar) const;

  [[nodiscard]] const TriangleSoup& soup() const { return soup_; }
  [[nodiscard]] const Bounds& bounds() const { return bounds_; }
  // How far ray origins at p are moved off a surface (along its face normal) against
  // self-intersection: 1e-5 of p's largest coordinate (100 times the rounding of a float hit
  // there) plus 1e-7 of the scene's bounding-box diagonal.
  [[nodiscard]] double epsilon(const glm::dvec3& p) const;
  // A point just off the surface of `hit` on the side that `towards` points to.
  [[nodiscard]] glm::dvec3 offset(const SurfaceHit& hit, const glm::dvec3& towards) const;

 private:
  TriangleSoup soup_;
  Bounds bounds_;
  double epsilonFloor_ = 1e-7;
  void* device_ = nullptr;  // RTCDevice
  void* scene_ = nullptr;   // RTCScene
};

}  // namespace svo::reference
