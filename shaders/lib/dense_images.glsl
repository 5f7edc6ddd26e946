// The dense store's six radiance textures as images (SVO_IMG_RADIANCE_*, one mip level bound), by
// name with a switch, as lib/radiance_images.glsl does for the octree's (an image array
// indexed in a loop is not read reliably by every driver: llvmpipe loads the first element).
#include "shared/bindings.h"
layout(rgba16f, binding = SVO_IMG_RADIANCE_XP) writeonly restrict uniform image3D denseOutXp;
layout(rgba16f, binding = SVO_IMG_RADIANCE_XN) writeonly restrict uniform image3D denseOutXn;
layout(rgba16f, binding = SVO_IMG_RADIANCE_YP) writeonly restrict uniform image3D denseOutYp;
layout(rgba16f, binding = SVO_IMG_RADIANCE_YN) writeonly restrict uniform image3D denseOutYn;
layout(rgba16f, binding = SVO_IMG_RADIANCE_ZP) writeonly restrict uniform image3D denseOutZp;
layout(rgba16f, binding = SVO_IMG_RADIANCE_ZN) writeonly restrict uniform image3D denseOutZn;

void storeDense(int d, ivec3 t, vec4 v) {
  switch (d) {
    case 0: imageStore(denseOutXp, t, v); break;
    case 1: imageStore(denseOutXn, t, v); break;
    case 2: imageStore(denseOutYp, t, v); break;
    case 3: imageStore(denseOutYn, t, v); break;
    case 4: imageStore(denseOutZp, t, v); break;
    default: imageStore(denseOutZn, t, v); break;
  }
}
