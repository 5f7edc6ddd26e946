// The six radiance direction textures as images (SVO_IMG_RADIANCE_*), by name with a switch: an
// image array indexed in a loop is not read reliably by every driver (llvmpipe loads the
// first element).
#include "shared/bindings.h"
layout(r11f_g11f_b10f, binding = SVO_IMG_RADIANCE_XP) restrict uniform image3D radianceXp;
layout(r11f_g11f_b10f, binding = SVO_IMG_RADIANCE_XN) restrict uniform image3D radianceXn;
layout(r11f_g11f_b10f, binding = SVO_IMG_RADIANCE_YP) restrict uniform image3D radianceYp;
layout(r11f_g11f_b10f, binding = SVO_IMG_RADIANCE_YN) restrict uniform image3D radianceYn;
layout(r11f_g11f_b10f, binding = SVO_IMG_RADIANCE_ZP) restrict uniform image3D radianceZp;
layout(r11f_g11f_b10f, binding = SVO_IMG_RADIANCE_ZN) restrict uniform image3D radianceZn;

vec3 loadRadiance(int d, ivec3 t) {
  switch (d) {
    case 0: return imageLoad(radianceXp, t).rgb;
    case 1: return imageLoad(radianceXn, t).rgb;
    case 2: return imageLoad(radianceYp, t).rgb;
    case 3: return imageLoad(radianceYn, t).rgb;
    case 4: return imageLoad(radianceZp, t).rgb;
    default: return imageLoad(radianceZn, t).rgb;
  }
}

void storeRadiance(int d, ivec3 t, vec3 v) {
  switch (d) {
    case 0: imageStore(radianceXp, t, vec4(v, 0.0)); break;
    case 1: imageStore(radianceXn, t, vec4(v, 0.0)); break;
    case 2: imageStore(radianceYp, t, vec4(v, 0.0)); break;
    case 3: imageStore(radianceYn, t, vec4(v, 0.0)); break;
    case 4: imageStore(radianceZp, t, vec4(v, 0.0)); break;
    default: imageStore(radianceZn, t, vec4(v, 0.0)); break;
  }
}
