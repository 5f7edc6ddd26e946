// svoVoxelCoverage (shaders/shared/voxel_attributes.h): a voxel's coverage by a triangle,
// against closed forms.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <glm/glm.hpp>

#include "shared/voxel_attributes.h"

namespace {

using glm::vec3;

float coverage(vec3 a, vec3 b, vec3 c, vec3 voxel) {
  return svo::shared::svoVoxelCoverage(a, b, c, voxel);
}

}  // namespace

TEST_CASE("voxel coverage: a large face covers the voxels it crosses", "[cpu][voxelize]") {
  // The plane z = 2.3, as a triangle far larger than the voxels.
  const vec3 a(-10.0f, -10.0f, 2.3f), b(30.0f, -10.0f, 2.3f), c(-10.0f, 30.0f, 2.3f);
  CHECK(coverage(a, b, c, vec3(1.0f, 1.0f, 2.0f)) == Approx(1.0f).margin(1e-6));
  CHECK(coverage(a, b, c, vec3(1.0f, 1.0f, 1.0f)) == 0.0f);  // below: not crossed
  CHECK(coverage(a, b, c, vec3(1.0f, 1.0f, 3.0f)) == 0.0f);  // above
  // Winding does not matter.
  CHECK(coverage(a, c, b, vec3(4.0f, 5.0f, 2.0f)) == Approx(1.0f).margin(1e-6));
}

TEST_CASE("voxel coverage: a triangle that only touches the box covers nothing", "[cpu][voxelize]") {
  // The edge x = 3 of a face lying at z = 0.5 in x >= 3: the voxel at x = 2 touches it along
  // its face x = 3 only (the conservative test keeps it), the voxel at x = 3 holds the face.
  const vec3 a(3.0f, -5.0f, 0.5f), b(10.0f, -5.0f, 0.5f), c(3.0f, 10.0f, 0.5f);
  CHECK(coverage(a, b, c, vec3(2.0f, 0.0f, 0.0f)) == 0.0f);
  CHECK(coverage(a, b, c, vec3(3.0f, 0.0f, 0.0f)) == Approx(1.0f).margin(1e-6));
  // Only a corner of the voxel at (2, 11, 0) meets a vertex: nothing.
  CHECK(coverage(vec3(3.0f, 11.0f, 0.5f), vec3(5.0f, 11.0f, 0.5f), vec3(3.0f, 13.0f, 0.5f),
                 vec3(2.0f, 10.0f, 0.0f)) == 0.0f);
}

TEST_CASE("voxel coverage: part of a face, a small triangle, a slanted plane", "[cpu][voxelize]") {
  // A face ending at x = 0.25 inside the voxel: a quarter of it.
  CHECK(coverage(vec3(-10.0f, -10.0f, 0.5f), vec3(0.25f, -10.0f, 0.5f), vec3(0.25f, 30.0f, 0.5f),
                 vec3(0.0f)) == Approx(0.25f).margin(1e-5));
  // A right triangle of legs 0.5 inside the voxel: 0.125 of its face.
  CHECK(coverage(vec3(0.2f, 0.2f, 0.7f), vec3(0.7f, 0.2f, 0.7f), vec3(0.2f, 0.7f, 0.7f), vec3(0.0f)) ==
        Approx(0.125f).margin(1e-6));
  // The plane z = x / 2 + 0.25 crosses voxel (0, 0, 0) from z = 0.25 to 0.75: it all lies
  // inside, projected along z (its dominant axis) it covers the whole face.
  auto slanted = [](float x, float y) { return vec3(x, y, 0.5f * x + 0.25f); };
  CHECK(coverage(slanted(-10.0f, -10.0f), slanted(20.0f, -10.0f), slanted(-10.0f, 20.0f), vec3(0.0f)) ==
        Approx(1.0f).margin(1e-5));
  // The plane z = x + 0.5 (45 degrees): in the voxel (0, 0, 0) it runs from z = 0.5 at x = 0 up
  // to z = 1 at x = 0.5: half of the face.
  auto steep = [](float x, float y) { return vec3(x, y, x + 0.5f); };
  const vec3 a = steep(-10.0f, -10.0f), b = steep(20.0f, -10.0f), c = steep(-10.0f, 20.0f);
  const float lower = coverage(a, b, c, vec3(0.0f, 0.0f, 0.0f));
  CHECK(lower == Approx(0.5f).margin(1e-5));
  // Dominant axis: |n| = (1, 0, 1), x first; projected along x the pieces of the column of
  // voxels along x add up to 1 as well.
  CHECK(lower + coverage(a, b, c, vec3(-1.0f, 0.0f, 0.0f)) == Approx(1.0f).margin(1e-5));
}

TEST_CASE("voxel coverage: the pieces of any plane in one column add up to 1", "[cpu][voxelize]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    vec3 n(u(rng), u(rng), u(rng));
    if (glm::length(n) < 0.1f) continue;
    n = glm::normalize(n);
    // Dominant axis w; the plane through (2.5, 2.5, 2.5) + a random offset.
    const vec3 an = glm::abs(n);
    const int w = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    const vec3 p0 = vec3(2.5f) + 0.5f * vec3(u(rng), u(rng), u(rng));
    // A large triangle in the plane: two tangents.
    vec3 t0 = glm::normalize(glm::cross(n, std::fabs(n.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0)));
    vec3 t1 = glm::cross(n, t0);
    const vec3 a = p0 + 40.0f * t0, b = p0 - 20.0f * t0 + 35.0f * t1, c = p0 - 20.0f * t0 - 35.0f * t1;
    // The column through voxel (2, 2, *) along w.
    double sum = 0.0;
    for (int k = -40; k < 45; ++k) {
      vec3 voxel(2.0f);
      voxel[w] = float(k);
      const float cv = coverage(a, b, c, voxel);
      REQUIRE(cv >= 0.0f);
      REQUIRE(cv <= 1.0f);
      sum += double(cv);
    }
    CHECK(sum == Approx(1.0).margin(1e-4));
  }
}

TEST_CASE("voxel coverage: a triangle with no area covers nothing", "[cpu][voxelize]") {
  CHECK(coverage(vec3(0.5f), vec3(0.5f), vec3(0.5f), vec3(0.0f)) == 0.0f);
  CHECK(coverage(vec3(0.1f, 0.1f, 0.1f), vec3(0.5f, 0.5f, 0.5f), vec3(0.9f, 0.9f, 0.9f), vec3(0.0f)) == 0.0f);
}
