#include "scene/SceneFileParts.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/TextureLoader.h"

namespace svo::detail {

namespace {

// Voxel bounds: coordinates beyond this (scene units) are rejected, so that the extent and
// voxel size stay finite and meaningful in float.
constexpr float kMaxBoundsCoordinate = 1e6f;

float numberIn(const JsonNode& node, float lo, float hi, bool openLo, bool openHi) {
  const float v = node.asFloat();
  const bool below = openLo ? v <= lo : v < lo;
  const bool above = openHi ? v >= hi : v > hi;
  if (below || above) {
    node.fail("got " + node.value().dump(), std::string("a number in ") + (openLo ? "(" : "[") +
                                                formatNumber(lo) + ", " + formatNumber(hi) +
                                                (openHi ? ")" : "]"));
  }
  return v;
}

glm::vec3 nonNegativeVec3(const JsonNode& node) {
  const glm::vec3 v = node.asVec3();
  if (v.x < 0.0f || v.y < 0.0f || v.z < 0.0f) {
    node.fail("got " + node.value().dump(), "3 numbers >= 0");
  }
  return v;
}

glm::vec3 unitVec3(const JsonNode& node) {
  const glm::vec3 v = node.asVec3();
  if (glm::dot(v, v) <= 1e-20f) node.fail("got the zero vector", "a non-zero direction");
  return glm::normalize(v);
}

glm::mat4 parseRotation(const JsonNode& node) {
  float degrees = 0.0f;
  glm::vec3 axis(0.0f, 1.0f, 0.0f);
  if (node.value().is_array()) {
    const std::vector<JsonNode> v =
        node.items("[degrees, axis x, axis y, axis z] or {\"axis\", \"degrees\"}", 4);
    degrees = v[0].asFloat();
    axis = glm::vec3(v[1].asFloat(), v[2].asFloat(), v[3].asFloat());
  } else if (node.value().is_object()) {
    node.allowKeys({"axis", "degrees"});
    axis = node.get("axis").asVec3();
    degrees = node.get("degrees").asFloat();
  } else {
    node.failType("[degrees, axis x, axis y, axis z] or {\"axis\": [x,y,z], \"degrees\": a}");
  }
  if (glm::dot(axis, axis) <= 1e-20f) node.fail("the rotation axis is zero", "a non-zero axis");
  return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(axis));
}

}  // namespace

glm::mat4 parseTransform(const JsonNode& node) {
  node.allowKeys({"translate", "rotate", "scale"});
  glm::vec3 scale(1.0f);
  if (auto s = node.find("scale")) {
    if (s->value().is_number()) {
      scale = glm::vec3(s->asFloat());
    } else if (s->value().is_array()) {
      const std::vector<JsonNode> v = s->items("a number or an array of 3 numbers", 3);
      scale = glm::vec3(v[0].asFloat(), v[1].asFloat(), v[2].asFloat());
    } else {
      s->failType("a number or an array of 3 numbers");
    }
    if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f) {
      s->fail("got " + s->value().dump(), "non-zero scale factors");
    }
  }
  glm::mat4 rotation(1.0f);
  if (auto r = node.find("rotate")) rotation = parseRotation(*r);
  glm::vec3 translation(0.0f);
  if (auto t = node.find("translate")) translation = t->asVec3();
  return glm::translate(glm::mat4(1.0f), translation) * rotation *
         glm::scale(glm::mat4(1.0f), scale);
}

Material parseMaterial(const JsonNode& node, const std::string& name,
                       const std::filesystem::path& baseDir, Scene& scene) {
  node.allowKeys({"albedo", "texture", "emission", "specular", "roughness"});
  Material m;
  m.name = name;
  if (auto a = node.find("albedo")) {
    m.albedo = a->asVec3();
    if (glm::any(glm::lessThan(m.albedo, glm::vec3(0.0f))) ||
        glm::any(glm::greaterThan(m.albedo, glm::vec3(1.0f)))) {
      a->fail("got " + a->value().dump(), "3 numbers in [0, 1]");
    }
  }
  if (auto e = node.find("emission")) m.emission = nonNegativeVec3(*e);
  if (auto s = node.find("specular")) m.specular = numberIn(*s, 0.0f, 1.0f, false, false);
  if (auto r = node.find("roughness")) m.roughness = numberIn(*r, 0.0f, 1.0f, false, false);
  if (auto t = node.find("texture")) {
    const std::string path = t->asString();
    if (path.empty()) t->fail("got an empty string", "a texture file path");
    m.texture = addTextureFile(scene, baseDir / path, node.file() + ": " + node.where());
  }
  return m;
}

Camera parseCamera(const JsonNode& node) {
  node.allowKeys({"position", "target", "up", "fov_y_degrees", "near", "far"});
  Camera c;
  c.position = node.get("position").asVec3();
  c.target = node.get("target").asVec3();
  if (auto up = node.find("up")) c.up = unitVec3(*up);
  if (auto fov = node.find("fov_y_degrees"))
    c.fovYDegrees = numberIn(*fov, 0.0f, 180.0f, true, true);
  if (auto n = node.find("near")) c.nearPlane = numberIn(*n, 0.0f, 1e30f, true, false);
  if (auto f = node.find("far")) c.farPlane = numberIn(*f, 0.0f, 1e30f, true, false);
  const glm::vec3 view = c.target - c.position;
  if (glm::dot(view, view) <= 1e-20f) node.fail("position and target are equal", "distinct points");
  if (glm::length(glm::cross(glm::normalize(view), c.up)) < 1e-6f) {
    node.fail("\"up\" is parallel to the view direction", "an up vector across the view");
  }
  if (c.farPlane <= c.nearPlane) {
    node.fail("far (" + formatNumber(c.farPlane) + ") <= near (" + formatNumber(c.nearPlane) + ")",
              "far > near");
  }
  return c;
}

Light parseLight(const JsonNode& node) {
  node.expectObject("a light object");
  const std::string type = node.get("type").asString();
  Light l;
  if (type == "point") {
    l.type = LightType::Point;
    node.allowKeys({"type", "color", "intensity", "position"});
  } else if (type == "spot") {
    l.type = LightType::Spot;
    node.allowKeys({"type", "color", "intensity", "position", "direction", "inner_angle_degrees",
                    "outer_angle_degrees"});
  } else if (type == "directional") {
    l.type = LightType::Directional;
    node.allowKeys({"type", "color", "intensity", "direction"});
  } else {
    node.get("type").fail("unknown light type \"" + type + "\"",
                          "\"point\", \"spot\" or \"directional\"");
  }
  if (auto c = node.find("color")) l.color = nonNegativeVec3(*c);
  if (auto i = node.find("intensity")) l.intensity = numberIn(*i, 0.0f, 1e30f, false, false);
  if (l.type != LightType::Directional) l.position = node.get("position").asVec3();
  if (l.type != LightType::Point) l.direction = unitVec3(node.get("direction"));
  if (l.type == LightType::Spot) {
    if (auto a = node.find("inner_angle_degrees")) {
      l.innerAngleDegrees = numberIn(*a, 0.0f, 90.0f, false, false);
    }
    if (auto a = node.find("outer_angle_degrees")) {
      l.outerAngleDegrees = numberIn(*a, 0.0f, 90.0f, true, false);
    }
    if (l.innerAngleDegrees > l.outerAngleDegrees) {
      node.fail("inner_angle_degrees (" + formatNumber(l.innerAngleDegrees) +
                    ") > outer_angle_degrees (" + formatNumber(l.outerAngleDegrees) + ")",
                "inner <= outer");
    }
  }
  return l;
}

VoxelSettings parseVoxels(const JsonNode& node) {
  node.allowKeys({"bounds", "depth"});
  VoxelSettings v;
  if (auto d = node.find("depth")) {
    v.depth = d->asInt();
    if (v.depth < 4 || v.depth > 10) d->fail("got " + d->value().dump(), "an integer in 4..10");
  }
  if (auto b = node.find("bounds")) {
    b->allowKeys({"min", "max"});
    Bounds bounds;
    bounds.min = b->get("min").asVec3();
    bounds.max = b->get("max").asVec3();
    // Float range alone is not enough: min -3.4e38, max 3.4e38 has an infinite extent.
    for (int k = 0; k < 3; ++k) {
      for (const JsonNode& corner : {b->get("min"), b->get("max")}) {
        if (std::fabs(corner.asVec3()[k]) > kMaxBoundsCoordinate) {
          corner.fail("coordinate " + formatNumber(corner.asVec3()[k]) + " on axis " + "xyz"[k] +
                          " is too large",
                      "coordinates within +-" + formatNumber(kMaxBoundsCoordinate));
        }
      }
    }
    for (int k = 0; k < 3; ++k) {
      if (bounds.min[k] >= bounds.max[k]) {
        b->fail("min " + b->get("min").value().dump() + " is not below max " +
                    b->get("max").value().dump() + " on axis " + "xyz"[k],
                "min < max on every axis");
      }
    }
    v.bounds = bounds;
  }
  return v;
}

}  // namespace svo::detail
