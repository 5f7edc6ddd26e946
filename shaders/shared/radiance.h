// The radiance pool (Crassin et al. 2011; seed thesis eq. 3.1): beside the brick pool, six
// R11F_G11F_B10F 3D textures of the same layout, one per direction a cone travels in
// (index = axis * 2 + (negative ? 1 : 0), the neighbour order X+, X-, Y+, Y-, Z+, Z-). Each
// holds the opacity-premultiplied radiance seen by a cone travelling that way: equal in all
// six at a leaf's own samples, composed front to back across faces (shared/slab.h) and at
// interior levels.
// The opacity that goes with it is the brick pool's directional opacity (opacity texture:
// x, y, z; the same for + and -), so the radiance textures need no alpha channel.
//
// Light injection, per leaf, 7 words (float bits unless said):
//   [0..2] irradiance rgb, W/m^2: the sum over the lights of each light's irradiance;
//   [3..5] the current light's texel sums, [6] its texel count (an integer): each light-view
//   texel that lands in the leaf adds the irradiance at the surface point it sees (with a
//   compare-and-swap loop: a texel next to a point light can see 10^5 W/m^2, more than fixed
//   point in 32 bits holds summed). After each light, the resolve adds the mean over its
//   texels to [0..2] (or, where no texel landed, the light evaluated at the leaf with a
//   shadow-map test) and clears [3..6]. After the last light, a bounce
//   (radiance_bounce.comp) writes the irradiance the leaf gathered with the diffuse cones into
//   [3..5], which the leaf radiance pass adds to [0..2]; the next injection clears them.
#ifndef SVO_RADIANCE_H
#define SVO_RADIANCE_H
#include "shared/common.h"

#define SVO_RADIANCE_DIRECTIONS 6
#define SVO_INJECTION_WORDS 7u

#endif
