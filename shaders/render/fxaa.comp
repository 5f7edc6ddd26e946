// Anti-aliasing of the display image (shared/fxaa.h), one thread per pixel: reads the
// composite's RGBA8 sRGB image, writes the anti-aliased one. Neighbours past the image's
// border are clamped to it.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/fxaa.h"

layout(local_size_x = SVO_IMAGE_TILE, local_size_y = SVO_IMAGE_TILE) in;

layout(binding = SVO_TEX_FXAA_SOURCE) uniform sampler2D source;
layout(rgba8, binding = SVO_IMG_FXAA_OUTPUT) uniform writeonly restrict image2D outputImage;

vec3 at(ivec2 p, ivec2 size) { return texelFetch(source, clamp(p, ivec2(0), size - 1), 0).rgb; }

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = textureSize(source, 0);
  if (any(greaterThanEqual(px, size))) return;
  vec3 c = at(px, size);
  vec3 cn = at(px + ivec2(0, 1), size), cs = at(px + ivec2(0, -1), size);
  vec3 cw = at(px + ivec2(-1, 0), size), ce = at(px + ivec2(1, 0), size);
  FxaaBlend b = svoFxaaBlend(svoFxaaLuma(c), svoFxaaLuma(cn), svoFxaaLuma(cs), svoFxaaLuma(cw),
                             svoFxaaLuma(ce), svoFxaaLuma(at(px + ivec2(-1, 1), size)),
                             svoFxaaLuma(at(px + ivec2(1, 1), size)),
                             svoFxaaLuma(at(px + ivec2(-1, -1), size)),
                             svoFxaaLuma(at(px + ivec2(1, -1), size)));
  vec3 other = b.neighbour == SVO_FXAA_NORTH ? cn
             : b.neighbour == SVO_FXAA_SOUTH ? cs
             : b.neighbour == SVO_FXAA_WEST  ? cw
             : b.neighbour == SVO_FXAA_EAST  ? ce
                                             : c;
  float weight = b.weight;
  if (b.neighbour != SVO_FXAA_NONE) {
    // Follow the edge both ways for its ends: along x for a neighbour above or below.
    ivec2 across = b.neighbour == SVO_FXAA_NORTH ? ivec2(0, 1)
                 : b.neighbour == SVO_FXAA_SOUTH ? ivec2(0, -1)
                 : b.neighbour == SVO_FXAA_WEST  ? ivec2(-1, 0)
                                                 : ivec2(1, 0);
    ivec2 along = across.y != 0 ? ivec2(1, 0) : ivec2(0, 1);
    float m = svoFxaaLuma(c), l = svoFxaaLuma(other);
    float edge = 0.5 * (m + l), threshold = 0.25 * abs(l - m);
    int dist[2] = int[2](SVO_FXAA_SEARCH_STEPS + 1, SVO_FXAA_SEARCH_STEPS + 1);
    float delta[2] = float[2](0.0, 0.0);
    for (int side = 0; side < 2; ++side) {
      ivec2 step = side == 0 ? -along : along;
      for (int k = 1; k <= SVO_FXAA_SEARCH_STEPS; ++k) {
        ivec2 q = px + k * step;
        float d = 0.5 * (svoFxaaLuma(at(q, size)) + svoFxaaLuma(at(q + across, size))) - edge;
        if (abs(d) >= threshold) {
          dist[side] = k;
          delta[side] = d;
          break;
        }
      }
    }
    weight = max(weight, svoFxaaEndWeight(m, l, dist[0], delta[0], dist[1], delta[1]));
  }
  vec3 result = mix(c, other, weight);
  // Rounded here: the store's own float-to-unorm conversion may truncate.
  imageStore(outputImage, px, vec4(floor(clamp(result, 0.0, 1.0) * 255.0 + 0.5) / 255.0, 1.0));
}
