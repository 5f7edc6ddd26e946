// Reading the leaf write's accumulators: the exact mean of a leaf's voxel fragments.
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/octree.h"
#include "shared/voxel_fragment.h"

layout(std430, binding = SVO_BIND_LEAF_ACCUMULATORS) restrict buffer LeafAccumulators {
  int accumulators[];
};

uniform uvec3 brickGrid;

struct LeafValue {
  vec4 albedo;    // rgb albedo * opacity, opacity
  vec4 normal;    // (normal * 0.5 + 0.5) * opacity, opacity
  vec4 emission;  // radiance * opacity, opacity
};

uint brickNumber(uint brickWord) { return svoBrickIndex(svoUnpackBrick(brickWord), brickGrid); }

// The mean of the accumulator at accumulators[base] (the dense store reads its slots' this way).
LeafValue leafMeanAt(uint base) {
  float count = float(accumulators[base + 10u]);
  LeafValue v;
  if (count <= 0.0) {
    v.albedo = vec4(0.0);
    v.normal = vec4(0.0);
    v.emission = vec4(0.0);
    return v;
  }
  // Opacity: the fragments' coverage of the voxel (their albedo alpha), summed, at most 1;
  // albedo the coverage-weighted mean (shared/brick.h).
  float coverage = float(accumulators[base + 3u]);
  float opacity = min(coverage / 255.0, 1.0);
  vec3 albedo = vec3(accumulators[base], accumulators[base + 1u], accumulators[base + 2u]) /
                max(coverage, 1.0);
  vec3 n = vec3(accumulators[base + 4u], accumulators[base + 5u], accumulators[base + 6u]);
  n = dot(n, n) > 0.0 ? normalize(n) : vec3(0.0);
  // Emitted radiance, premultiplied: the emitters' radiance times their coverage, over their
  // coverage where it adds up to more than the whole voxel (shared/brick.h).
  // It is divided by the opacity and multiplied again, as the CPU reference does.
  float emitting = max(float(accumulators[base + 12u]) / 255.0, 1.0);
  vec3 e = opacity > 0.0 ? vec3(accumulators[base + 7u], accumulators[base + 8u], accumulators[base + 9u]) /
                               (SVO_EMISSION_SCALE * emitting) / opacity
                         : vec3(0.0);
  v.albedo = vec4(albedo * opacity, opacity);
  v.normal = vec4((n * 0.5 + 0.5) * opacity, opacity);
  v.emission = vec4(e * opacity, opacity);
  return v;
}

// The mean of voxel `slot` (svoVoxelSlot) of the leaf with brick word `brickWord`.
LeafValue leafMean(uint brickWord, uint slot) {
  return leafMeanAt((brickNumber(brickWord) * SVO_VOXELS_PER_LEAF + slot) * SVO_ACCUMULATOR_WORDS);
}

// Adds (weightSign +1) or takes out (-1) fragment f in the accumulator at accumulators[base]:
// its stored values, as integers of their encodings. Returns the fragment count before.
int leafAccumulate(uint base, VoxelFragment f, int weightSign) {
  uvec4 a = uvec4(f.albedo & 255u, (f.albedo >> 8u) & 255u, (f.albedo >> 16u) & 255u, f.albedo >> 24u);
  ivec3 n = ivec3(int(f.normal << 24u) >> 24, int(f.normal << 16u) >> 24, int(f.normal << 8u) >> 24);
  // Albedo, normal and emission (in 1/SVO_EMISSION_SCALE) weighted by the fragment's coverage
  // (a.w / 255), in integers, so that the CPU reference (ReferenceOctree) makes the same sums.
  int w = int(a.w);
  ivec3 rgb = (ivec3(a.xyz) * w + ivec3(127)) / 255;
  n = sign(n) * ((abs(n) * w + ivec3(8)) / 16);  // in 1/(127 * 16), rounded symmetrically
  ivec3 e = ivec3(round(svoUnpackRgb9e5(f.emission) * SVO_EMISSION_SCALE));
  bool emits = any(greaterThan(e, ivec3(0)));
  e = (e * w + ivec3(127)) / 255;
  atomicAdd(accumulators[base + 0u], weightSign * rgb.x);
  atomicAdd(accumulators[base + 1u], weightSign * rgb.y);
  atomicAdd(accumulators[base + 2u], weightSign * rgb.z);
  atomicAdd(accumulators[base + 3u], weightSign * int(a.w));
  atomicAdd(accumulators[base + 4u], weightSign * n.x);
  atomicAdd(accumulators[base + 5u], weightSign * n.y);
  atomicAdd(accumulators[base + 6u], weightSign * n.z);
  atomicAdd(accumulators[base + 7u], weightSign * e.x);
  atomicAdd(accumulators[base + 8u], weightSign * e.y);
  atomicAdd(accumulators[base + 9u], weightSign * e.z);
  int before = atomicAdd(accumulators[base + 10u], weightSign);
  if (emits) atomicAdd(accumulators[base + 12u], weightSign * int(a.w));
  // The same for all its fragments; a subtraction leaves it (the next writer replaces it).
  if (weightSign > 0) atomicExchange(accumulators[base + 11u], int(f.position));
  return before;
}
