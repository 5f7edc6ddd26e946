// The radiance pool (Crassin et al. 2011; seed thesis eq. 3.1): beside the brick pool, six
// R11F_G11F_B10F 3D textures of the same layout, one per direction a cone travels in
// (index = axis * 2 + (negative ? 1 : 0), the neighbour order X+, X-, Y+, Y-, Z+, Z-). Each
// holds the opacity-premultiplied radiance seen by a cone travelling that way: equal in all
// six at a leaf's own samples, composed front to back across faces (shared/slab.h) and at
// interior levels.
// The opacity that goes with it is the brick pool's directional opacity (opacity texture:
// x, y, z; the same for + and -), so the radiance textures need no alpha channel.
//
// Light injection adds, per leaf, the irradiance of the light-view texels that land in it:
//   [0..2] irradiance rgb, W/m^2, float bits (added with a compare-and-swap loop: a texel
//   next to a point light can see 10^5 W/m^2, more than fixed point in 32 bits holds
//   summed), [3] texel count (an integer).
#ifndef SVO_RADIANCE_H
#define SVO_RADIANCE_H
#include "shared/common.h"

#define SVO_RADIANCE_DIRECTIONS 6
#define SVO_INJECTION_WORDS 4u

#endif
