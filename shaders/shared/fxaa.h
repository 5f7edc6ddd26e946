// Anti-aliasing of the display image, after the idea of FXAA (Lottes 2009, docs/references.md):
// an edge is found from the luma of a pixel's 3x3 neighbourhood, and the pixel is blended
// with the neighbour across it by how much the pixel stands out from its neighbourhood's
// mean (a sub-pixel feature or a staircase step stands out; a pixel inside a smooth gradient
// does not); and, as FXAA's "quality" part, by where it lies on the edge: the edge is followed
// both ways for up to SVO_FXAA_SEARCH_STEPS pixels to its ends (where the mean luma of the pair
// of pixels straddling it departs from the pixel's pair by a quarter of their difference), and
// a pixel near the end on its own side takes more of its neighbour (svoFxaaEndWeight), which
// smooths long, nearly axis-aligned staircases. Shared by shaders/render/fxaa.comp and the
// CPU reference (src/render/Fxaa.cpp), on sRGB-encoded colour in [0, 1].
#ifndef SVO_FXAA_H
#define SVO_FXAA_H
#include "shared/common.h"

// Luma is an integer, 299 r + 587 g + 114 b of the 8-bit values (0 .. 255000), held in a
// float: every sum and comparison below is exact, so the GPU and the CPU take the same
// decisions (which neighbour, whether to blend) and differ only in the weight's last bits.
// A pixel is left alone when its neighbourhood's luma range is below
// max(SVO_FXAA_MIN_CONTRAST, SVO_FXAA_RELATIVE_CONTRAST * the brightest luma).
#define SVO_FXAA_MIN_CONTRAST 7956.0f  // 0.0312 of the largest luma
#define SVO_FXAA_RELATIVE_CONTRAST 0.125f
// The largest share of the neighbour a pixel takes (FXAA's sub-pixel quality 0.75).
#define SVO_FXAA_SUBPIXEL 0.75f

// Pixels followed along an edge each way for its ends.
#define SVO_FXAA_SEARCH_STEPS 8

// Neighbours, as FxaaBlend::neighbour names them.
#define SVO_FXAA_NONE 0
#define SVO_FXAA_NORTH 1  // +y (the row above in a bottom-up GL image)
#define SVO_FXAA_SOUTH 2
#define SVO_FXAA_WEST 3
#define SVO_FXAA_EAST 4

SVO_NAMESPACE_BEGIN

struct FxaaBlend {
  int neighbour;  // SVO_FXAA_*: the pixel across the edge
  float weight;   // the output is mix(pixel, neighbour, weight)
};

SVO_INLINE float svoFxaaLuma(vec3 c) {
  vec3 q = floor(clamp(c, vec3(0.0f), vec3(1.0f)) * 255.0f + vec3(0.5f));
  return 299.0f * q.x + 587.0f * q.y + 114.0f * q.z;
}

// The blend of the pixel with luma m, from the lumas of its eight neighbours.
SVO_INLINE FxaaBlend svoFxaaBlend(float m, float n, float s, float w, float e, float nw, float ne,
                                  float sw, float se) {
  FxaaBlend b;
  b.neighbour = SVO_FXAA_NONE;
  b.weight = 0.0f;
  float hi = max(max(max(n, s), max(w, e)), m);
  float lo = min(min(min(n, s), min(w, e)), m);
  float range = hi - lo;
  if (range < max(SVO_FXAA_MIN_CONTRAST, SVO_FXAA_RELATIVE_CONTRAST * hi)) return b;
  // Second differences across x (a vertical edge) and across y (a horizontal one), the middle
  // row or column counted twice.
  float acrossX = abs(nw + ne - 2.0f * n) + 2.0f * abs(w + e - 2.0f * m) + abs(sw + se - 2.0f * s);
  float acrossY = abs(nw + sw - 2.0f * w) + 2.0f * abs(n + s - 2.0f * m) + abs(ne + se - 2.0f * e);
  if (acrossY >= acrossX) {
    b.neighbour = abs(n - m) >= abs(s - m) ? SVO_FXAA_NORTH : SVO_FXAA_SOUTH;
  } else {
    b.neighbour = abs(e - m) >= abs(w - m) ? SVO_FXAA_EAST : SVO_FXAA_WEST;
  }
  // How far the pixel lies from its neighbourhood's low-pass mean, relative to the range.
  float mean = (2.0f * (n + s + w + e) + (nw + ne + sw + se)) / 12.0f;
  float t = clamp(abs(mean - m) / range, 0.0f, 1.0f);
  float ease = t * t * (3.0f - 2.0f * t);
  b.weight = ease * ease * SVO_FXAA_SUBPIXEL;
  return b;
}

// The weight of the search along the edge (FXAA's "quality" part) for the pixel with luma m
// whose neighbour across the edge has luma `across`: distNeg and distPos are the steps to the
// edge's ends each way (SVO_FXAA_SEARCH_STEPS + 1 where none was found), deltaNeg and deltaPos
// the straddling pair's mean luma there less the pixel's pair's. The nearer end counts when the
// edge moves towards the pixel's side there (the pixel is the last of its run); its weight is
// 0.5 at the end, falling to 0 half-way along the edge. Symmetric in the two ways (a tie takes
// either end that counts), so the GPU, whose rows run bottom-up, and the CPU agree.
SVO_INLINE float svoFxaaEndWeight(float m, float across, int distNeg, float deltaNeg, int distPos,
                                  float deltaPos) {
  int d = min(distNeg, distPos);
  if (d > SVO_FXAA_SEARCH_STEPS) return 0.0f;
  bool darker = m - 0.5f * (m + across) < 0.0f;
  bool neg = distNeg == d && ((deltaNeg < 0.0f) != darker);
  bool pos = distPos == d && ((deltaPos < 0.0f) != darker);
  if (!neg && !pos) return 0.0f;
  return 0.5f - float(d) / float(distNeg + distPos);
}

SVO_NAMESPACE_END

#endif
