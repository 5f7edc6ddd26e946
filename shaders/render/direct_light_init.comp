// Direct lighting, first step: the ambient (constant sky) term, or zero. A surface reflects
// (1 - F0) albedo L_sky (a Lambertian surface under a uniform sky of radiance L_sky); the
// background shows L_sky itself.
#include "shared/bindings.h"
#include "shared/dispatch.h"
layout(local_size_x = SVO_IMAGE_TILE, local_size_y = SVO_IMAGE_TILE) in;

layout(binding = SVO_TEX_G_POSITION) uniform sampler2D gPosition;
layout(binding = SVO_TEX_G_ALBEDO) uniform sampler2D gAlbedo;
layout(rgba32f, binding = SVO_IMG_DIRECT) uniform writeonly restrict image2D directImage;
layout(location = 0) uniform vec3 uAmbientRadiance;  // 0 when the term is off

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(px, imageSize(directImage)))) return;
  vec3 value = uAmbientRadiance;
  if (texelFetch(gPosition, px, 0).w != 0.0) {
    vec4 albedoF0 = texelFetch(gAlbedo, px, 0);
    value = (1.0 - albedoF0.a) * albedoF0.rgb * uAmbientRadiance;
  }
  imageStore(directImage, px, vec4(value, 1.0));
}
