// Helpers of the renderer tests: small scenes of quads, one frame rendered and read back.
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "render/Image.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace svo::test {

// A scene of axis-aligned or arbitrary quads (corners in order), one material each.
struct QuadSceneBuilder {
  Scene scene;
  QuadSceneBuilder();
  QuadSceneBuilder& quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                         const glm::vec3& d, const Material& material);
  // A horizontal square at height y, centred on (cx, cz), half-size h.
  QuadSceneBuilder& horizontal(float y, float cx, float cz, float h, const Material& material);
};

struct RenderedFrame {
  ImageF position, normal, albedo, direct, linear;
  ImageRgb8 display;
  glm::vec3 cameraPosition{0.0f};
};

// Renders one frame of `scene` (its lights) from `camera` and reads every target back.
RenderedFrame renderFrame(const Scene& scene, const Camera& camera, const RenderSettings& settings);

// Settings for exact comparisons: no ambient term, shadows on, exposure 0.
RenderSettings testSettings(int width, int height);

}  // namespace svo::test
