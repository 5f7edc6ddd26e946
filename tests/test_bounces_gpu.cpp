// Bounces of indirect light beyond the first (RadianceBounce, shaders/radiance_bounce.comp)
// against the closed form of a white furnace: inside a closed box whose walls emit Le and
// reflect rho, the radiance after k bounces is Le (1 + rho + ... + rho^(k-1)). A leaf gathers
// around its mean normal (one-sided, as in Crassin et al. 2011), so the walls face inwards.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ConeTestUtil.h"
#include "GlTestContext.h"
#include "gi/ConeTracer.h"
#include "gi/RadianceBounce.h"
#include "gi/RadiancePool.h"

using namespace svo;

namespace {

constexpr float kPi = 3.14159265358979f;

}  // namespace

// The cones of this renderer gather a fraction f < 1 of a closed box's radiance (a known
// failure, "a point inside a closed emissive box gathers the walls' radiance"): so each bounce
// adds rho f of the one before, L_k = Le (1 + rho f + ... + (rho f)^(k-1)) at the walls, and
// a point's gather G_k = f L_k. Checked: G_2 / G_1 = 1 + rho f with f = G_1 / Le, measured at
// the same points (the leaves gather with the same cones from their centres, so within 0.05);
// every bounce adds light, less each time (the series converges); and no bounce count passes
// the closed form's energy, G_k <= Le (1 + rho + ... + rho^(k-1)).
TEST_CASE("bounces in a white furnace add rho f of the bounce before and stay within energy",
          "[gl][cone][bounces]") {
  const int depth = 6;
  const float R = float(1 << depth);
  const float rho = 0.5f, le = 1.0f;
  const float lo = 2.5f, hi = R - lo;
  test::PlaneScene s(depth, glm::vec3(rho), glm::vec3(le));
  for (int axis = 0; axis < 3; ++axis) {
    s.plane(axis, lo, glm::vec2(lo - 0.5f), glm::vec2(hi + 0.5f));
    s.plane(axis, hi, glm::vec2(lo - 0.5f), glm::vec2(hi + 0.5f), true);  // facing in
  }
  test::Traced t = test::build(s.scene, StoreKind::Octree);
  std::vector<ConeProbe> probes;
  for (const float f : {0.2f, 0.45f, 0.7f}) {
    const float a = lo + f * (hi - lo), b = lo + (1.0f - f) * (hi - lo);
    probes.push_back({glm::vec3(a, lo, b), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), kPi / 3.0f});
    probes.push_back({glm::vec3(lo, a, b), glm::vec3(1, 0, 0), glm::vec3(1, 0, 0), kPi / 3.0f});
    probes.push_back({glm::vec3(a, b, hi), glm::vec3(0, 0, -1), glm::vec3(0, 0, -1), kPi / 3.0f});
  }
  const auto gathered = [&] {
    double sum = 0.0;
    for (const ConeProbeResult& p : t.probe(ConeSettings{}, probes)) sum += p.irradiance.x / kPi;
    return sum / double(probes.size());
  };
  static RadianceBounce bounce(test::shaderLibrary());
  static RadianceBuilder builder(test::shaderLibrary());
  Profiler profiler(false);
  std::vector<double> g{gathered()};
  for (int k = 2; k <= 4; ++k) {
    bounce.gather(t.voxels.octree, t.radiance, ConeSettings{}, profiler);
    builder.run(t.voxels.octree, t.radiance, profiler);
    g.push_back(gathered());
  }
  const double f = g[0] / double(le);
  double closed = 0.0, term = 1.0;
  std::printf("[bounces] white furnace rho %.2f, walls at %.1f and %.1f of %d: f = %.3f;", double(rho),
              double(lo), double(hi), int(R), f);
  for (std::size_t k = 0; k < g.size(); ++k) {
    closed += term;
    term *= double(rho);
    std::printf(" G_%zu %.4f (closed form %.4f)", k + 1, g[k], closed);
    INFO("bounce " << k + 1 << ": gathered " << g[k] << ", closed form " << closed);
    CHECK(g[k] <= double(le) * closed * 1.001);
    if (k > 0) CHECK(g[k] > g[k - 1]);
    if (k > 1) CHECK(g[k] - g[k - 1] < g[k - 1] - g[k - 2]);
  }
  std::printf("\n");
  CHECK(f > 0.5);  // the gather itself (the known failure's own bound is in its test)
  CHECK(g[1] / g[0] == Approx(1.0 + double(rho) * f).margin(0.05));
}
