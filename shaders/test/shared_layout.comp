// Test kernel: evaluates the shared C++/GLSL helpers on inputs from the host, so a test can
// compare them with the same functions compiled as C++.
#include "shared/bindings.h"
#include "shared/tri_box_overlap.h"
#include "shared/voxel_fragment.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

struct TriBoxCase {
  vec4 a;  // xyz vertex, w: mode
  vec4 b;
  vec4 c;
  vec4 voxel;  // xyz voxel, w unused
};

layout(std430, binding = SVO_BIND_TEST_INPUTS) readonly buffer Inputs { TriBoxCase cases[]; };
layout(std430, binding = SVO_BIND_TEST_RESULTS) writeonly buffer Results { uint results[]; };
layout(std430, binding = SVO_BIND_TEST_COLOURS) readonly buffer Colours { vec4 colours[]; };
layout(std430, binding = SVO_BIND_TEST_PACKED) writeonly buffer Packed {
  VoxelFragment packedFragments[];
};

uniform uint caseCount;
uniform uint colourCount;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < caseCount) {
    TriBoxCase t = cases[i];
    TriBoxSetup s = svoTriBoxSetup(t.a.xyz, t.b.xyz, t.c.xyz, 0.0f, 1.0f, uint(t.a.w));
    results[i] = svoTriBoxOverlap(s, t.voxel.xyz);
  }
  if (i < colourCount) {
    vec4 c = colours[i];
    VoxelFragment f;
    f.position = svoPackPosition(uvec3(i % 1024u, (i * 7u) % 1024u, (i * 13u) % 1024u));
    f.albedo = packUnorm4x8(clamp(c, 0.0, 1.0));
    f.normal = packSnorm4x8(vec4(normalize(c.xyz - 0.5), 0.0));
    f.emission = svoPackRgb9e5(c.xyz * 100.0);
    packedFragments[i] = f;
  }
}
