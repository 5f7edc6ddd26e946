// The leaf values buffer (shared/brick.h, SVO_LEAF_VALUE_WORDS): each leaf's own voxel value,
// rounded as its brick textures would hold it, by brick number. The border transfer writes it
// from the leaf write's accumulators; the border transfer's second step, the radiance passes
// and the attribute bricks read it.
#include "shared/bindings.h"
#include "shared/brick.h"

#ifndef SVO_LEAF_VALUES_ACCESS
#define SVO_LEAF_VALUES_ACCESS readonly
#endif
layout(std430, binding = SVO_BIND_LEAF_VALUES) SVO_LEAF_VALUES_ACCESS restrict buffer LeafValues {
  uint leafValues[];
};

// A leaf's own values, opacity-premultiplied (the brick pool's convention).
struct OwnValue {
  vec4 albedo;    // albedo rgb * opacity, opacity
  vec4 normal;    // (normal * 0.5 + 0.5) * opacity, opacity
  vec4 emission;  // emitted radiance rgb * opacity, 0 (the opacity is albedo's alpha)
  vec4 opacity;   // the isotropic opacity in every channel, as the opacity texture holds it
};

OwnValue emptyValue() {
  OwnValue o;
  o.albedo = vec4(0.0);
  o.normal = vec4(0.0);
  o.emission = vec4(0.0);
  o.opacity = vec4(0.0);
  return o;
}

OwnValue loadLeafValue(uint brickNumber) {
  uint base = brickNumber * SVO_LEAF_VALUE_WORDS;
  OwnValue o;
  // Rounded again: a driver may compute k / 255 otherwise than svoQuantizeUnorm8 does (in the
  // last bit), and the border transfer's sums must be the CPU reference's.
  o.albedo = svoQuantizeUnorm8(unpackUnorm4x8(leafValues[base]));
  o.normal = svoQuantizeUnorm8(unpackUnorm4x8(leafValues[base + 1u]));
  o.emission = vec4(unpackHalf2x16(leafValues[base + 2u]), unpackHalf2x16(leafValues[base + 3u]).x, 0.0);
  o.opacity = vec4(o.albedo.a);
  return o;
}

#ifdef SVO_LEAF_VALUES_WRITE
// Rounds each value as its texture's texel would (svoQuantizeUnorm8, svoQuantizeR11G11B10F),
// so the stored words are exact and every reader sees the values the CPU reference computes.
void storeLeafValue(uint brickNumber, vec4 albedo, vec4 normal, vec3 emission) {
  uint base = brickNumber * SVO_LEAF_VALUE_WORDS;
  vec3 e = svoQuantizeR11G11B10F(emission);
  leafValues[base] = packUnorm4x8(svoQuantizeUnorm8(albedo));
  leafValues[base + 1u] = packUnorm4x8(svoQuantizeUnorm8(normal));
  leafValues[base + 2u] = packHalf2x16(e.xy);
  leafValues[base + 3u] = packHalf2x16(vec2(e.z, 0.0));
}
#endif
