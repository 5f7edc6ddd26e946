#include "reference/RayScene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <embree3/rtcore.h>

namespace svo::reference {
namespace {

RTCDevice asDevice(void* p) {
  return static_cast<RTCDevice>(p);
}
RTCScene asScene(void* p) {
  return static_cast<RTCScene>(p);
}

const char* errorName(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unknown error";
}

void check(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("reference: Embree: ") + what + ": " + errorName(e));
  }
}

void fillRay(RTCRay& ray, const glm::dvec3& o, const glm::dvec3& d, double tnear, double tfar) {
  ray.org_x = float(o.x);
  ray.org_y = float(o.y);
  ray.org_z = float(o.z);
  ray.dir_x = float(d.x);
  ray.dir_y = float(d.y);
  ray.dir_z = float(d.z);
  ray.tnear = float(tnear);
  ray.tfar = std::isfinite(tfar) ? float(tfar) : std::numeric_limits<float>::infinity();
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
}

}  // namespace

RayScene::RayScene(TriangleSoup soup) : soup_(std::move(soup)) {
  for (const glm::vec3& p : soup_.positions) bounds_.extend(p);
  const double diagonal = bounds_.empty() ? 1.0 : double(glm::length(bounds_.size()));
  epsilonFloor_ = 1e-7 * (diagonal > 0.0 ? diagonal : 1.0);

  RTCDevice device = rtcNewDevice(nullptr);
  if (device == nullptr) {
    throw std::runtime_error(std::string("reference: Embree: rtcNewDevice failed: ") +
                             errorName(rtcGetDeviceError(nullptr)));
  }
  device_ = device;
  RTCScene scene = rtcNewScene(device);
  scene_ = scene;
  check(device, "rtcNewScene");
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  const std::size_t triangles = soup_.size();
  if (triangles > 0) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * triangles));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles));
    check(device, "rtcSetNewGeometryBuffer");
    for (std::size_t i = 0; i < 3 * triangles; ++i) {
      vertices[3 * i + 0] = soup_.positions[i].x;
      vertices[3 * i + 1] = soup_.positions[i].y;
      vertices[3 * i + 2] = soup_.positions[i].z;
      indices[i] = unsigned(i);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene);
  check(device, "rtcCommitScene");
}

RayScene::~RayScene() {
  if (scene_ != nullptr) rtcReleaseScene(asScene(scene_));
  if (device_ != nullptr) rtcReleaseDevice(asDevice(device_));
}

std::optional<SurfaceHit> RayScene::intersect(const glm::dvec3& origin, const glm::dvec3& dir,
                                              double tnear, double tfar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fillRay(rh.ray, origin, dir, tnear, tfar);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(asScene(scene_), &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  SurfaceHit h;
  h.distance = double(rh.ray.tfar);
  h.triangle = rh.hit.primID;
  const std::size_t i = 3 * std::size_t(h.triangle);
  const double u = double(rh.hit.u), v = double(rh.hit.v), w = 1.0 - u - v;
  const glm::dvec3 p0(soup_.positions[i]), p1(soup_.positions[i + 1]), p2(soup_.positions[i + 2]);
  h.position = w * p0 + u * p1 + v * p2;
  const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
  const double faceLength = glm::length(face);
  h.faceNormal = faceLength > 0.0 ? face / faceLength : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 n = w * glm::dvec3(soup_.normals[i]) + u * glm::dvec3(soup_.normals[i + 1]) +
                       v * glm::dvec3(soup_.normals[i + 2]);
  const double nLength = glm::length(n);
  h.normal = nLength > 1e-12 ? n / nLength : h.faceNormal;
  h.uv = w * glm::dvec2(soup_.uvs[i]) + u * glm::dvec2(soup_.uvs[i + 1]) +
         v * glm::dvec2(soup_.uvs[i + 2]);
  h.material = soup_.materials[h.triangle];
  return h;
}

bool RayScene::occluded(const glm::dvec3& origin, const glm::dvec3& dir, double tnear,
                        double tfar) const {
  if (!(tfar > tnear)) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  fillRay(ray, origin, dir, tnear, tfar);
  rtcOccluded1(asScene(scene_), &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

double RayScene::epsilon(const glm::dvec3& p) const {
  const glm::dvec3 a = glm::abs(p);
  return 1e-5 * std::max({a.x, a.y, a.z}) + epsilonFloor_;
}

glm::dvec3 RayScene::offset(const SurfaceHit& hit, const glm::dvec3& towards) const {
  const double side = glm::dot(hit.faceNormal, towards) >= 0.0 ? 1.0 : -1.0;
  return hit.position + side * epsilon(hit.position) * hit.faceNormal;
}

}  // namespace svo::reference
