// Procedural closed (watertight) triangle meshes for tests: three positions per triangle,
// counter-clockwise seen from outside. Shared vertices are computed once and copied, so
// adjacent triangles hold bit-identical coordinates on their common edge.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace svo::test {

// Icosahedron subdivided `subdivisions` times (20 * 4^subdivisions triangles), vertices on the
// sphere of `radius` around `centre`.
std::vector<glm::vec3> icosphere(int subdivisions, const glm::vec3& centre = glm::vec3(0.0f),
                                 float radius = 1.0f);

// The axis-aligned box [lo, hi]: 12 triangles.
std::vector<glm::vec3> box(const glm::vec3& lo, const glm::vec3& hi);

// Torus around the z axis through `centre`: tube of radius `minorRadius` around the circle of
// radius `majorRadius`; majorSegments * minorSegments * 2 triangles.
std::vector<glm::vec3> torus(float majorRadius, float minorRadius, int majorSegments,
                             int minorSegments, const glm::vec3& centre = glm::vec3(0.0f));

// Every position mapped through the affine transform m (a point: w = 1).
std::vector<glm::vec3> transformed(std::vector<glm::vec3> positions, const glm::mat4& m);

}  // namespace svo::test
