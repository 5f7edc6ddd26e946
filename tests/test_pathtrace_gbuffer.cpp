// The reference's primary rays are the G-buffer's pixels: on the default Cornell box at 64x64,
// the surface point each primary ray hits is the position the G-buffer pass rasterizes at
// that pixel, with the same normal and albedo, except at geometric edges (a pixel whose
// neighbours see another mesh, or nothing), where raster and ray casting may pick a
// different surface for the same pixel centre.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "GlTestContext.h"
#include "ReferenceTestUtil.h"
#include "reference/CameraRays.h"
#include "scene/SceneLoader.h"

using namespace svo;

TEST_CASE("reference: the primary hits are the G-buffer's surface points", "[gl][pathtracer]") {
  test::glContext();
  const Scene scene = loadDefaultScene();
  REQUIRE(scene.camera.has_value());
  const Camera cam = *scene.camera;
  const int w = 64, h = 48;  // not square: the aspect ratio must be the renderer's too
  const test::RenderedFrame frame = test::renderFrame(scene, cam, test::testSettings(w, h));

  const test::Probe probe(scene, reference::TracerSettings{});
  const reference::CameraRays rays(cam, w, h);
  std::vector<reference::PrimaryHit> hits(std::size_t(w * h));
  std::vector<int> mesh(std::size_t(w * h), -1);
  std::vector<int> meshOf;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    meshOf.insert(meshOf.end(), scene.meshes[m].triangleCount(), int(m));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = std::size_t(y * w + x);
      hits[p] = probe.tracer().primary(rays.at(x, y), glm::dvec3(cam.position));
      if (hits[p].hit) mesh[p] = meshOf[hits[p].surface.triangle];
    }
  }
  int compared = 0, edges = 0, coverageMismatch = 0;
  double worstPosition = 0.0, worstNormal = 0.0, worstAlbedo = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = std::size_t(y * w + x);
      bool edge = false;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = std::clamp(x + dx, 0, w - 1), ny = std::clamp(y + dy, 0, h - 1);
        const std::size_t q = std::size_t(ny * w + nx);
        // Another mesh, or another face of the same block.
        edge = edge || mesh[q] != mesh[p] ||
               (hits[p].hit && glm::dot(hits[q].surface.normal, hits[p].surface.normal) < 0.999);
      }
      if (edge) {
        ++edges;
        continue;
      }
      const bool rasterHit = frame.position.at(x, y).w > 0.5f;
      if (rasterHit != hits[p].hit) ++coverageMismatch;
      if (!rasterHit || !hits[p].hit) continue;
      ++compared;
      const glm::dvec3 gPos(glm::vec3(frame.position.at(x, y)));
      const glm::dvec3 gNormal(glm::normalize(glm::vec3(frame.normal.at(x, y))));
      const glm::dvec3 gAlbedo(glm::vec3(frame.albedo.at(x, y)));
      worstPosition = std::max(worstPosition, glm::length(gPos - hits[p].surface.position));
      worstNormal = std::max(worstNormal, glm::length(gNormal - hits[p].surface.normal));
      const glm::dvec3 da = glm::abs(gAlbedo - hits[p].surface.albedo);
      worstAlbedo = std::max({worstAlbedo, da.x, da.y, da.z});
    }
  }
  INFO("compared " << compared << " pixels, " << edges << " edge pixels masked; worst position "
                   << worstPosition << " m, normal " << worstNormal << ", albedo " << worstAlbedo);
  // At 64x48 the box fills the middle of the picture (the rest sees nothing) and about 900
  // pixels lie on an edge.
  CHECK(compared > 1200);
  CHECK(coverageMismatch == 0);
  // A pixel's footprint is about 9 mm here: 10 um is 1/900 of it (a pixel-centre mistake of
  // half a pixel would be 4 mm); measured 3.5e-7 m, float rounding. The G-buffer stores
  // normals and albedo as half floats.
  CHECK(worstPosition < 1e-5);
  CHECK(worstNormal < 2e-3);
  CHECK(worstAlbedo < 1e-3);
}
