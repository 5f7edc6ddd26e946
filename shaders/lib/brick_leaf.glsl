// Reading the leaf write's accumulators: the exact mean of a leaf's voxel fragments.
#include "shared/brick.h"
#include "shared/octree.h"

layout(std430, binding = 7) restrict buffer LeafAccumulators { int accumulators[]; };

uniform uvec3 brickGrid;

struct LeafValue {
  vec4 albedo;    // rgb albedo * opacity, opacity
  vec4 normal;    // (normal * 0.5 + 0.5) * opacity, opacity
  vec4 emission;  // radiance * opacity, opacity
};

uint brickNumber(uint brickWord) { return svoBrickIndex(svoUnpackBrick(brickWord), brickGrid); }

LeafValue leafMean(uint brickWord) {
  uint base = brickNumber(brickWord) * SVO_ACCUMULATOR_WORDS;
  float count = float(accumulators[base + 10u]);
  LeafValue v;
  if (count <= 0.0) {
    v.albedo = vec4(0.0);
    v.normal = vec4(0.0);
    v.emission = vec4(0.0);
    return v;
  }
  float opacity = float(accumulators[base + 3u]) / (255.0 * count);
  vec3 albedo = vec3(accumulators[base], accumulators[base + 1u], accumulators[base + 2u]) /
                (255.0 * count);
  vec3 n = vec3(accumulators[base + 4u], accumulators[base + 5u], accumulators[base + 6u]);
  n = dot(n, n) > 0.0 ? normalize(n) : vec3(0.0);
  float emitting = float(accumulators[base + 12u]);
  vec3 e = emitting > 0.0 ? vec3(accumulators[base + 7u], accumulators[base + 8u], accumulators[base + 9u]) /
                                (SVO_EMISSION_SCALE * emitting)
                          : vec3(0.0);
  // Fragments are opaque (opacity 1); the premultiplication matters once empty space mixes in.
  v.albedo = vec4(albedo * opacity, opacity);
  v.normal = vec4((n * 0.5 + 0.5) * opacity, opacity);
  v.emission = vec4(e * opacity, opacity);
  return v;
}
