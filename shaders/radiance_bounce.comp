// Another bounce of indirect light (Crassin et al. 2011, section 6): one thread per leaf
// gathers, for each of its voxels, the diffuse cone set (lib/cone_gather.glsl, the frame's own
// cones and settings) from the voxel's centre around its mean normal, through the radiance
// pool as it stands, and writes the irradiance it gathered into the voxel's bounce words of the
// injection sums (shared/radiance.h, [3..5]). The leaf radiance pass then adds it to the lights' irradiance,
// so that after the mipmap the pool holds one bounce more. A voxel without a normal (its
// fragments' normals cancel) or without opacity gathers nothing.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/octree.h"
#include "shared/radiance.h"
#include "shared/voxel_fragment.h"
#include "lib/work_nodes.glsl"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_NODE_POSITIONS) readonly restrict buffer NodePositions {
  uint positions[];
};
layout(std430, binding = SVO_BIND_INJECTION) restrict buffer Injection { uint injection[]; };
#include "lib/leaf_values.glsl"
#include "lib/cone_gather.glsl"

uniform uvec3 brickGrid;

void main() {
  uint node;
  if (!workNode(node)) return;
  if ((nodes[node].child & SVO_NODE_LEAF) == 0u) return;
  uint brick = svoBrickIndex(svoUnpackBrick(nodes[node].brick), brickGrid);
  uvec3 first = svoUnpackPosition(positions[node]) << SVO_LEAF_VOXEL_SHIFT;
  for (uint slot = 0u; slot < SVO_VOXELS_PER_LEAF; ++slot) {
    uint voxel = voxelIndex(brick, slot);
    if (voxel == SVO_NO_VOXEL) continue;
    OwnValue own = loadLeafValue(voxel);
    vec3 e = vec3(0.0);
    if (own.normal.a > 0.0) {
      vec3 n = (own.normal.rgb / own.normal.a) * 2.0 - 1.0;
      if (dot(n, n) > 0.01) {
        n = normalize(n);
        // The voxel's centre in world units (coneGridPoint's inverse; coneDepth is the voxels').
        uvec3 p = first + uvec3(slot & 1u, (slot >> 1u) & 1u, (slot >> 2u) & 1u);
        vec3 u = (vec3(p) + 0.5) / float(1u << coneDepth);
        Gather g = gatherDiffuse(coneGridOrigin + u / coneGridScale, n);
        e = g.irradiance;
      }
    }
    uint base = voxel * SVO_INJECTION_WORDS;
    injection[base + 3u] = floatBitsToUint(e.r);
    injection[base + 4u] = floatBitsToUint(e.g);
    injection[base + 5u] = floatBitsToUint(e.b);
  }
}
