// The CPU reference voxelizer and the shared Schwarz-Seidel triangle/box test it runs:
// against an independent Akenine-Moller separating-axis test, against a literal reading of
// the 6-separating criterion, scan against exhaustive, analytic cases, thread independence
// and closedness of voxelized closed meshes.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "TestMeshes.h"
#include "shared/tri_box_overlap.h"
#include "shared/voxel_fragment.h"
#include "voxelize/ReferenceVoxelizer.h"
#include "voxelize/VoxelSet.h"

namespace {

using glm::dvec2;
using glm::dvec3;
using glm::ivec3;
using glm::vec3;

constexpr float kBoundaryEps = 1.0e-5f;

ivec3 unpack(std::uint32_t p) {
  return ivec3(svo::shared::svoUnpackPosition(p));
}

std::uint32_t pack(const ivec3& p) {
  return svo::shared::svoPackPosition(glm::uvec3(p));
}

// --- Akenine-Moller 2001, "Fast 3D triangle-box overlap testing", in double -----------------
// Separating axes: 9 edge x box-axis cross products, the 3 box normals, the triangle normal.
// Closed boxes: touching counts as overlap, so only a strict gap separates.
bool akenineMoller(const vec3 tri[3], const ivec3& voxel) {
  const dvec3 c = dvec3(voxel) + 0.5;
  const double h = 0.5;
  const dvec3 v[3] = {dvec3(tri[0]) - c, dvec3(tri[1]) - c, dvec3(tri[2]) - c};
  const dvec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (const dvec3& edge : e) {
    for (int k = 0; k < 3; ++k) {
      dvec3 unit(0.0);
      unit[k] = 1.0;
      const dvec3 axis = glm::cross(edge, unit);
      const double p0 = glm::dot(axis, v[0]), p1 = glm::dot(axis, v[1]);
      const double p2 = glm::dot(axis, v[2]);
      const double r = h * (std::abs(axis.x) + std::abs(axis.y) + std::abs(axis.z));
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (std::min({v[0][k], v[1][k], v[2][k]}) > h) return false;
    if (std::max({v[0][k], v[1][k], v[2][k]}) < -h) return false;
  }
  const dvec3 n = glm::cross(e[0], e[1]);
  const double d = -glm::dot(n, v[0]);
  dvec3 vmin, vmax;
  for (int k = 0; k < 3; ++k) {
    vmin[k] = n[k] > 0.0 ? -h : h;
    vmax[k] = -vmin[k];
  }
  if (glm::dot(n, vmin) + d > 0.0) return false;
  if (glm::dot(n, vmax) + d < 0.0) return false;
  return true;
}

// --- The 6-separating criterion, read literally, in double ----------------------------------
// Inside the triangle's bounding box; the plane passes within h ||n||_inf of the voxel centre
// (it meets the inscribed diamond of half-size h = 0.5); in each axis projection the
// projected centre is on the inner side of every edge line, or closer to it than h ||m||_inf
// (m: the edge's normal). The inner side is the side of the opposite vertex; a degenerate
// projection has both. `grow` widens the voxel by that much on every side (as
// triangleTouchesVoxel's epsilon does).
bool literalThin(const vec3 tri[3], const ivec3& voxel, double grow = 0.0) {
  const dvec3 v[3] = {dvec3(tri[0]), dvec3(tri[1]), dvec3(tri[2])};
  for (int k = 0; k < 3; ++k) {
    if (double(voxel[k]) + 1.0 + grow < std::min({v[0][k], v[1][k], v[2][k]})) return false;
    if (double(voxel[k]) - grow > std::max({v[0][k], v[1][k], v[2][k]})) return false;
  }
  const double h = 0.5 + grow;
  const dvec3 c = dvec3(voxel) + 0.5;
  const dvec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
  const double nInf = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
  if (std::abs(glm::dot(n, c - v[0])) > h * nInf) return false;
  const int planes[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (const auto& pl : planes) {
    auto proj = [&](const dvec3& q) { return dvec2(q[pl[0]], q[pl[1]]); };
    const dvec2 cc = proj(c);
    for (int i = 0; i < 3; ++i) {
      const dvec2 a = proj(v[i]), b = proj(v[(i + 1) % 3]), k = proj(v[(i + 2) % 3]);
      const dvec2 m(-(b - a).y, (b - a).x);
      if (m.x == 0.0 && m.y == 0.0) continue;
      const double side = glm::dot(m, k - a);
      const double dist = glm::dot(m, cc - a);
      const double limit = h * std::max(std::abs(m.x), std::abs(m.y));
      if (side > 0.0 && dist < -limit) return false;
      if (side < 0.0 && -dist < -limit) return false;
      if (side == 0.0 && std::abs(dist) > limit) return false;
    }
  }
  return true;
}

// How far (in voxels) float rounding can move the thin test's decision at voxel p: the test
// uses the float cross product of float edges, whose direction is off the exact normal by an
// angle that for a sliver (|n| << L^2) is far above 1e-5 rad; the plane test turns that angle
// into a distance over the way from the vertex to the voxel. Measured, not bounded: the
// float normal is computed here as the shared test computes it.
double floatTolerance(const vec3 tri[3], const ivec3& p) {
  const vec3 nf = glm::cross(tri[1] - tri[0], tri[2] - tri[1]);
  const dvec3 v[3] = {dvec3(tri[0]), dvec3(tri[1]), dvec3(tri[2])};
  const dvec3 nd = glm::cross(v[1] - v[0], v[2] - v[0]);
  const double angle = glm::length(glm::normalize(dvec3(nf)) - glm::normalize(nd));
  const double reach = glm::length(dvec3(p) + 0.5 - v[0]) + 1.0;
  double coord = 1.0;
  for (const dvec3& q : v) coord = std::max({coord, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  return std::max(double(kBoundaryEps), 2.0 * angle * reach + 16.0 * coord * std::ldexp(1.0, -24));
}

bool svoTest(const vec3 tri[3], const ivec3& voxel, svo::VoxelMode mode) {
  const auto s = svo::shared::svoTriBoxSetup(tri[0], tri[1], tri[2], 0.0f, 1.0f,
                                             static_cast<std::uint32_t>(mode));
  return svo::shared::svoTriBoxOverlap(s, vec3(voxel)) != 0u;
}

bool isBoundary(const vec3 tri[3], const ivec3& voxel, svo::VoxelMode mode) {
  return svo::triangleTouchesVoxel(tri[0], tri[1], tri[2], voxel, mode, kBoundaryEps) &&
         !svo::triangleTouchesVoxel(tri[0], tri[1], tri[2], voxel, mode, -kBoundaryEps);
}

// Random triangles of several kinds around [lo, hi]^3; degenerate ones are never returned.
struct TriangleGen {
  std::mt19937 rng;
  float lo, hi;
  float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
  vec3 point() { return vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }
  vec3 offset(float r) { return vec3(uniform(-r, r), uniform(-r, r), uniform(-r, r)); }
  float snap(float x, float step) { return std::round(x / step) * step; }

  void next(vec3 t[3]) {
    for (;;) {
      const int kind = std::uniform_int_distribution<int>(0, 5)(rng);
      const vec3 c = point();
      if (kind == 0) {  // general, up to a few voxels
        for (int i = 0; i < 3; ++i) t[i] = c + offset(4.0f);
      } else if (kind == 1) {  // tiny, sometimes right at a voxel corner
        const vec3 base = (rng() & 1u) != 0 ? glm::round(c) : c;
        for (int i = 0; i < 3; ++i) t[i] = base + offset(1.0e-3f);
      } else if (kind == 2) {  // sliver: the third vertex nearly on the first edge
        t[0] = c + offset(5.0f);
        t[1] = c + offset(5.0f);
        t[2] = glm::mix(t[0], t[1], uniform(-0.2f, 1.2f)) + offset(1.0e-3f);
      } else if (kind == 3) {  // axis-aligned plane, often at an integer or half-integer
        const int axis = std::uniform_int_distribution<int>(0, 2)(rng);
        const float level = (rng() & 1u) != 0 ? snap(c[axis], 0.5f) : c[axis];
        for (int i = 0; i < 3; ++i) {
          t[i] = c + offset(3.0f);
          t[i][axis] = level;
        }
      } else if (kind == 4) {  // vertices on a quarter-voxel lattice: many exact contacts
        for (int i = 0; i < 3; ++i) {
          const vec3 q = c + offset(3.0f);
          t[i] = vec3(snap(q.x, 0.25f), snap(q.y, 0.25f), snap(q.z, 0.25f));
        }
      } else {  // an edge along an axis
        const int axis = std::uniform_int_distribution<int>(0, 2)(rng);
        t[0] = c;
        t[1] = c;
        t[1][axis] += uniform(0.5f, 5.0f);
        t[2] = c + offset(3.0f);
      }
      const vec3 n = glm::cross(t[1] - t[0], t[2] - t[1]);
      if (n != vec3(0.0f) && std::isfinite(n.x + n.y + n.z)) return;
    }
  }
};

// Voxels to test against a triangle: the whole bounding box grown by one voxel when it is
// small, else voxels around random points of the triangle.
std::vector<ivec3> voxelsNear(const vec3 t[3], std::mt19937& rng) {
  const ivec3 lo = ivec3(glm::floor(glm::min(t[0], glm::min(t[1], t[2])))) - 1;
  const ivec3 hi = ivec3(glm::floor(glm::max(t[0], glm::max(t[1], t[2])))) + 1;
  const ivec3 size = hi - lo + 1;
  std::vector<ivec3> out;
  if (size.x * size.y * size.z <= 512) {
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) out.emplace_back(x, y, z);
    return out;
  }
  std::uniform_real_distribution<float> u(0.0f, 1.0f), o(-1.5f, 1.5f);
  for (int i = 0; i < 256; ++i) {
    float r = u(rng), s = u(rng);
    if (r + s > 1.0f) r = 1.0f - r, s = 1.0f - s;
    const vec3 q = t[0] + r * (t[1] - t[0]) + s * (t[2] - t[0]) + vec3(o(rng), o(rng), o(rng));
    out.push_back(ivec3(glm::floor(q)));
  }
  return out;
}

svo::ReferenceResult voxelize(const std::vector<vec3>& tris, int r, svo::VoxelMode mode,
                              bool exhaustive = false, int threads = 0) {
  svo::ReferenceOptions o;
  o.mode = mode;
  o.exhaustive = exhaustive;
  o.threads = threads;
  return svo::voxelizeReference(tris, r, o);
}

bool sameFragments(const svo::ReferenceResult& a, const svo::ReferenceResult& b) {
  return a.voxels == b.voxels && a.fragments.size() == b.fragments.size() &&
         std::equal(a.fragments.begin(), a.fragments.end(), b.fragments.begin(),
                    [](const auto& x, const auto& y) {
                      return x.position == y.position && x.triangle == y.triangle;
                    });
}

constexpr svo::VoxelMode kModes[2] = {svo::VoxelMode::Conservative, svo::VoxelMode::Thin};

}  // namespace

// Triangles near the origin and near the far end of a 1024^3 grid, where float coordinates
// keep only 13 bits of fraction.
constexpr float kRanges[2][2] = {{0.0f, 24.0f}, {996.0f, 1020.0f}};

TEST_CASE("conservative test agrees with Akenine-Moller SAT up to boundary cases",
          "[cpu][reference]") {
  for (const auto& range : kRanges) {
    TriangleGen gen{std::mt19937(20100625u), range[0], range[1]};
    std::mt19937 rng(7u);
    std::size_t triangles = 0, tests = 0, inside = 0, differ = 0, boundary = 0;
    for (; triangles < 8000; ++triangles) {
      vec3 t[3];
      gen.next(t);
      for (const ivec3& p : voxelsNear(t, rng)) {
        ++tests;
        const bool ref = akenineMoller(t, p);
        const bool got = svoTest(t, p, svo::VoxelMode::Conservative);
        inside += ref ? 1 : 0;
        if (ref == got) continue;
        ++differ;
        const bool b = isBoundary(t, p, svo::VoxelMode::Conservative);
        boundary += b ? 1 : 0;
        INFO("triangle " << t[0].x << ' ' << t[0].y << ' ' << t[0].z << " / " << t[1].x << ' '
                         << t[1].y << ' ' << t[1].z << " / " << t[2].x << ' ' << t[2].y << ' '
                         << t[2].z << " voxel " << p.x << ' ' << p.y << ' ' << p.z << " reference "
                         << ref);
        CHECK(b);
      }
    }
    std::cout << "[reference] Akenine-Moller vs conservative, coordinates " << range[0] << ".."
              << range[1] << ": " << triangles << " triangles, " << tests << " voxel tests, "
              << inside << " overlaps, " << differ << " differences, " << boundary
              << " of them boundary cases (1e-5)\n";
    CHECK(differ == boundary);
    CHECK(inside > tests / 20);
  }
}

TEST_CASE("thin test is the literal 6-separating criterion and lies inside conservative",
          "[cpu][reference]") {
  for (const auto& range : kRanges) {
    TriangleGen gen{std::mt19937(6u), range[0], range[1]};
    std::mt19937 rng(11u);
    std::size_t triangles = 0, tests = 0, inside = 0, differ = 0, boundary = 0, conditioned = 0;
    std::size_t notSubset = 0, notSubsetBoundary = 0;
    for (; triangles < 8000; ++triangles) {
      vec3 t[3];
      gen.next(t);
      for (const ivec3& p : voxelsNear(t, rng)) {
        ++tests;
        const bool ref = literalThin(t, p);
        const bool got = svoTest(t, p, svo::VoxelMode::Thin);
        inside += ref ? 1 : 0;
        if (got && !svoTest(t, p, svo::VoxelMode::Conservative)) {
          // Only where the voxel touches the triangle's closed box: rounding of a contact.
          ++notSubset;
          notSubsetBoundary += isBoundary(t, p, svo::VoxelMode::Conservative) ? 1 : 0;
        }
        if (ref == got) continue;
        ++differ;
        if (isBoundary(t, p, svo::VoxelMode::Thin)) {
          ++boundary;
        } else {
          // Not within 1e-5: allowed only within the float tolerance of this triangle.
          const double tol = floatTolerance(t, p);
          const bool near = literalThin(t, p, tol) && !literalThin(t, p, -tol);
          conditioned += near ? 1 : 0;
          INFO("voxel " << p.x << ' ' << p.y << ' ' << p.z << " reference " << ref << " tolerance "
                        << tol);
          CHECK(near);
        }
      }
    }
    std::cout << "[reference] literal 6-separating vs thin, coordinates " << range[0] << ".."
              << range[1] << ": " << triangles << " triangles, " << tests << " voxel tests, "
              << inside << " thin voxels, " << differ << " differences: " << boundary
              << " within 1e-5, " << conditioned
              << " more within the float tolerance of their (sliver) triangle; thin not in "
              << "conservative: " << notSubset << ", " << notSubsetBoundary
              << " of them contacts within 1e-5\n";
    CHECK(differ == boundary + conditioned);
    CHECK(notSubset == notSubsetBoundary);
    CHECK(conditioned * 10000 <= tests);
  }
}

TEST_CASE("column scan finds exactly the voxels of the exhaustive bounding-box scan",
          "[cpu][reference]") {
  TriangleGen gen{std::mt19937(99u), -4.0f, 36.0f};  // partly outside the grid: clipping
  std::vector<vec3> tris;
  for (int i = 0; i < 3000; ++i) {
    vec3 t[3];
    gen.next(t);
    tris.insert(tris.end(), t, t + 3);
  }
  // Far from the origin float coordinates keep fewer bits: the scan's margin must cover it.
  TriangleGen far{std::mt19937(98u), 990.0f, 1030.0f};
  std::vector<vec3> farTris;
  for (int i = 0; i < 3000; ++i) {
    vec3 t[3];
    far.next(t);
    farTris.insert(farTris.end(), t, t + 3);
  }
  const auto sphere = svo::test::icosphere(3, vec3(16.3f, 15.8f, 16.1f), 11.7f);
  for (svo::VoxelMode mode : kModes) {
    CAPTURE(static_cast<int>(mode));
    const auto scan = voxelize(tris, 32, mode);
    const auto full = voxelize(tris, 32, mode, true);
    CHECK(scan.fragments.size() > 10000);
    CHECK(sameFragments(scan, full));
    CHECK(sameFragments(voxelize(sphere, 32, mode), voxelize(sphere, 32, mode, true)));
    const auto farScan = voxelize(farTris, 1024, mode);
    CHECK(farScan.fragments.size() > 5000);
    CHECK(sameFragments(farScan, voxelize(farTris, 1024, mode, true)));
  }
}

TEST_CASE("analytic cases", "[cpu][reference]") {
  using svo::VoxelMode;
  auto count = [](std::vector<vec3> t, VoxelMode m) { return voxelize(t, 32, m).voxels.size(); };
  auto layers = [](std::vector<vec3> t, VoxelMode m) {
    std::vector<int> z;
    for (std::uint32_t p : voxelize(t, 32, m).voxels) z.push_back(unpack(p).z);
    return svo::distinctSorted(std::vector<std::uint32_t>(z.begin(), z.end()));
  };
  SECTION("axis-aligned right triangle inside the layer z = 3") {
    // x >= 1, y >= 1, x + y <= 6. Conservative: boxes with i, j in [0, 5] and i + j <= 6
    // (closed boxes touch the legs at x = 1 and y = 1). Thin: the centre must be within
    // 0.5 (inf-norm distance) of the triangle: i + j <= 5.
    const std::vector<vec3> t = {{1, 1, 3.5f}, {5, 1, 3.5f}, {1, 5, 3.5f}};
    CHECK(count(t, VoxelMode::Conservative) == 26u);
    CHECK(count(t, VoxelMode::Thin) == 21u);
    CHECK(layers(t, VoxelMode::Conservative) == std::vector<std::uint32_t>{3});
  }
  SECTION("triangle exactly on the plane z = 4 touches layers 3 and 4") {
    const std::vector<vec3> t = {{1, 1, 4}, {5, 1, 4}, {1, 5, 4}};
    CHECK(count(t, VoxelMode::Conservative) == 52u);
    CHECK(layers(t, VoxelMode::Conservative) == std::vector<std::uint32_t>{3, 4});
    CHECK(count(t, VoxelMode::Thin) == 42u);  // both centres are 0.5 away: on the diamonds
  }
  SECTION("45 degree triangle in the plane z = x") {
    const std::vector<vec3> t = {{2, 2, 2}, {10, 2, 10}, {2, 10, 2}};
    const vec3 tri[3] = {t[0], t[1], t[2]};
    std::size_t expected = 0;
    for (int z = 0; z < 16; ++z)
      for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) expected += akenineMoller(tri, {x, y, z}) ? 1 : 0;
    const auto cons = voxelize(t, 32, VoxelMode::Conservative).voxels;
    const auto thin = voxelize(t, 32, VoxelMode::Thin).voxels;
    CHECK(cons.size() == expected);
    for (std::uint32_t p : cons) CHECK(std::abs(unpack(p).x - unpack(p).z) <= 1);
    for (std::uint32_t p : thin) CHECK(unpack(p).x == unpack(p).z);  // |x - z| <= 0.5
    CHECK(thin.size() < cons.size());
  }
  SECTION("triangle inside one voxel") {
    const std::vector<vec3> t = {{3.4f, 4.4f, 5.5f}, {3.6f, 4.45f, 5.5f}, {3.5f, 4.6f, 5.55f}};
    CHECK(voxelize(t, 32, VoxelMode::Conservative).voxels == std::vector{pack({3, 4, 5})});
    CHECK(voxelize(t, 32, VoxelMode::Thin).voxels == std::vector{pack({3, 4, 5})});
  }
  SECTION("sub-voxel triangle around a voxel corner touches all 8 voxels") {
    // Centroid exactly (4, 4, 4), dyadic coordinates: float arithmetic is exact here.
    const std::vector<vec3> t = {
        {3.75f, 3.875f, 4.25f}, {4.25f, 3.875f, 3.875f}, {4.0f, 4.25f, 3.875f}};
    const auto v = voxelize(t, 32, VoxelMode::Conservative).voxels;
    REQUIRE(v.size() == 8u);
    for (std::uint32_t p : v)
      CHECK(glm::all(glm::lessThanEqual(glm::abs(unpack(p) - 3), ivec3(1))));
    // Some of them only through the corner point: boundary cases.
    int shrunk = 0;
    for (std::uint32_t p : v)
      shrunk += svo::triangleTouchesVoxel(t[0], t[1], t[2], unpack(p), VoxelMode::Conservative,
                                          -kBoundaryEps)
                    ? 1
                    : 0;
    CHECK(shrunk < 8);
  }
  SECTION("slivers") {
    const std::vector<vec3> alongX = {{1.5f, 2.5f, 3.5f}, {20.5f, 2.5f, 3.5f}, {10, 2.5001f, 3.5f}};
    CHECK(count(alongX, VoxelMode::Conservative) == 20u);
    CHECK(count(alongX, VoxelMode::Thin) == 20u);
    const std::vector<vec3> diagonal = {
        {1.2f, 1.3f, 1.1f}, {25.7f, 20.1f, 14.9f}, {13.45f, 10.7002f, 8.0f}};
    const auto d = voxelize(diagonal, 32, VoxelMode::Conservative).voxels;
    const vec3 tri[3] = {diagonal[0], diagonal[1], diagonal[2]};
    std::size_t expected = 0;
    for (int z = 0; z < 32; ++z)
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) expected += akenineMoller(tri, {x, y, z}) ? 1 : 0;
    CHECK(d.size() == expected);
  }
  SECTION("degenerate and non-finite triangles are skipped, outside voxels clipped") {
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<vec3> t = {{1, 1, 1},        {2, 2, 2},        {3, 3, 3},  // zero area
                                 {1, 1, 1},        {inf, 2, 2},      {3, 1, 3},  // non-finite
                                 {-5, 0.5f, 0.5f}, {40, 0.5f, 0.5f}, {-5, 0.6f, 0.5f}};
    const auto r = voxelize(t, 32, VoxelMode::Conservative);
    CHECK(r.voxels.size() == 32u);  // the row y = z = 0 only, clipped to [0, 32)
    for (const auto& f : r.fragments) CHECK(f.triangle == 2u);
  }
}

TEST_CASE("results do not depend on the thread count", "[cpu][reference]") {
  const auto sphere = svo::test::icosphere(4, vec3(31.7f, 32.2f, 32.05f), 27.3f);
  for (svo::VoxelMode mode : kModes) {
    const auto one = voxelize(sphere, 64, mode, false, 1);
    CHECK(sameFragments(one, voxelize(sphere, 64, mode, false, 2)));
    CHECK(sameFragments(one, voxelize(sphere, 64, mode, false, 3)));
    CHECK(std::is_sorted(one.fragments.begin(), one.fragments.end(), [](auto& a, auto& b) {
      return a.position != b.position ? a.position < b.position : a.triangle < b.triangle;
    }));
  }
}

TEST_CASE("voxelized closed meshes leave no 6-connected hole", "[cpu][reference]") {
  const glm::mat4 rot =
      glm::rotate(glm::rotate(glm::mat4(1.0f), 0.61f, vec3(1, 0, 0)), 0.37f, vec3(0, 1, 0.3f));
  struct Case {
    const char* name;
    std::vector<vec3> mesh;
    int r;
    ivec3 inner;  // a cell that must be enclosed
    double volume;
  };
  const glm::mat4 at32 = glm::translate(glm::mat4(1.0f), vec3(32.1f, 31.8f, 32.3f));
  const std::vector<Case> cases = {
      {"icosphere",
       svo::test::icosphere(3, vec3(16.2f, 15.9f, 16.1f), 10.0f),
       32,
       {16, 16, 16},
       4.0 / 3.0 * 3.14159 * 1000.0},
      {"rotated box",
       svo::test::transformed(svo::test::box(vec3(-12, -9, -6), vec3(12, 9, 6)), at32 * rot),
       64,
       {32, 32, 32},
       24.0 * 18.0 * 12.0},
      {"torus", svo::test::transformed(svo::test::torus(18.0f, 6.0f, 48, 24), at32 * rot), 64,
       ivec3(glm::round(vec3(at32 * rot * glm::vec4(18, 0, 0, 1)))),
       2.0 * 3.14159 * 3.14159 * 18.0 * 36.0}};
  for (const Case& c : cases) {
    for (svo::VoxelMode mode : kModes) {
      CAPTURE(c.name, static_cast<int>(mode));
      const svo::DenseOccupancy occ(c.r, voxelize(c.mesh, c.r, mode).voxels);
      std::vector<std::uint8_t> reached;
      const std::size_t outside = svo::floodFillOutside6(occ, &reached);
      const std::size_t enclosed = countEnclosedEmpty6(occ);
      CHECK(outside + enclosed + occ.count() ==
            std::size_t(c.r) * std::size_t(c.r) * std::size_t(c.r));
      CHECK_FALSE(occ.at(c.inner.x, c.inner.y, c.inner.z));
      CHECK(reached[occ.index(c.inner.x, c.inner.y, c.inner.z)] == 0);
      // The interior, less the cells that the surface's voxels take.
      CHECK(double(enclosed) > 0.6 * c.volume);
      CHECK(double(enclosed) < c.volume);
    }
  }
}

TEST_CASE("the hole checker finds a missing triangle", "[cpu][reference]") {
  // Subdivided once, the triangles are about 6 voxels wide: too wide a hole for the voxels of
  // the neighbouring triangles to plug.
  auto sphere = svo::test::icosphere(1, vec3(16.2f, 15.9f, 16.1f), 10.0f);
  for (svo::VoxelMode mode : kModes) {
    CAPTURE(static_cast<int>(mode));
    CHECK(svo::countEnclosedEmpty6(svo::DenseOccupancy(32, voxelize(sphere, 32, mode).voxels)) >
          1000u);
    std::vector<vec3> holed(sphere.begin() + 3, sphere.end());
    CHECK(svo::countEnclosedEmpty6(svo::DenseOccupancy(32, voxelize(holed, 32, mode).voxels)) ==
          0u);
  }
}

TEST_CASE("test meshes are closed and face outwards", "[cpu][reference]") {
  const glm::mat4 m = glm::rotate(glm::mat4(1.0f), 0.7f, vec3(0.3f, 1, 0.2f));
  const std::vector<std::vector<vec3>> meshes = {
      svo::test::icosphere(2), svo::test::box(vec3(-1, -2, -3), vec3(3, 2, 1)),
      svo::test::torus(3.0f, 1.0f, 12, 8), svo::test::transformed(svo::test::icosphere(1), m)};
  for (const auto& mesh : meshes) {
    // Every directed edge appears once and its reverse once: closed, consistently oriented.
    auto key = [](const vec3& a, const vec3& b) {
      return std::array<float, 6>{a.x, a.y, a.z, b.x, b.y, b.z};
    };
    std::map<std::array<float, 6>, int> edges;
    double volume = 0.0;  // divergence theorem: positive for outward normals
    for (std::size_t t = 0; t < mesh.size(); t += 3) {
      for (int i = 0; i < 3; ++i) ++edges[key(mesh[t + i], mesh[t + (i + 1) % 3])];
      volume += glm::dot(dvec3(mesh[t]), glm::cross(dvec3(mesh[t + 1]), dvec3(mesh[t + 2]))) / 6.0;
    }
    bool closed = true;
    for (const auto& [e, n] : edges) {
      const auto it = edges.find({e[3], e[4], e[5], e[0], e[1], e[2]});
      closed = closed && n == 1 && it != edges.end() && it->second == 1;
    }
    CHECK(closed);
    CHECK(volume > 0.0);
  }
  CHECK(svo::test::icosphere(3).size() == 3u * 1280u);
  CHECK(svo::test::torus(3.0f, 1.0f, 12, 8).size() == 3u * 192u);
}

TEST_CASE("thin voxelization is thinner than conservative", "[cpu][reference]") {
  const auto sphere = svo::test::icosphere(3, vec3(16.2f, 15.9f, 16.1f), 10.0f);
  const auto thin = voxelize(sphere, 32, svo::VoxelMode::Thin).voxels;
  const auto cons = voxelize(sphere, 32, svo::VoxelMode::Conservative).voxels;
  const svo::SetDiff d = svo::diffSorted(thin, cons);
  CHECK(thin.size() < cons.size());
  CHECK(d.onlyA.empty());  // thin is a subset
  std::cout << "[reference] icosphere r = 10 at 32^3: thin " << thin.size() << " voxels, "
            << "conservative " << cons.size() << "\n";
}

TEST_CASE("reference voxelizer throughput (prints, no timing assertion)", "[cpu][reference]") {
  const auto sphere = svo::test::icosphere(5, vec3(128.3f, 127.6f, 128.1f), 100.0f);
  for (svo::VoxelMode mode : kModes) {
    double best = 1.0e30;
    svo::ReferenceResult r;
    for (int run = 0; run < 2; ++run) {  // best of two: the first one also pays page faults
      const auto t0 = std::chrono::steady_clock::now();
      r = voxelize(sphere, 256, mode, false, 2);
      best = std::min(best,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::cout << "[reference] icosphere " << sphere.size() / 3 << " triangles at 256^3, "
              << (mode == svo::VoxelMode::Thin ? "thin" : "conservative")
              << ", 2 threads: " << r.fragments.size() << " fragments, " << r.voxels.size()
              << " voxels in " << best << " s = " << double(r.fragments.size()) / best / 1.0e6
              << " M fragments/s\n";
    CHECK(!r.voxels.empty());
  }
}
