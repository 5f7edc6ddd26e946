// Cone tracing at listed points (tests and measurements): one thread per probe gathers the
// diffuse cones and traces one extra cone along the probe's direction.
#include "shared/bindings.h"
#include "shared/dispatch.h"
#include "shared/octree.h"

layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};

#include "lib/cone_gather.glsl"

struct Probe {
  vec4 position;   // world, w unused
  vec4 normal;     // world, w unused
  vec4 direction;  // xyz: the extra cone's direction, w: its full aperture (radians)
};
struct ProbeResult {
  vec4 diffuse;  // rgb: irradiance from the diffuse cones, a: ambient occlusion
  vec4 cone;     // rgb: radiance along the extra cone, a: its opacity
  uvec4 counts;  // x: samples, y: empty nodes skipped
};

layout(std430, binding = SVO_BIND_PROBES) readonly restrict buffer Probes { Probe probes[]; };
layout(std430, binding = SVO_BIND_PROBE_RESULTS) writeonly restrict buffer Results {
  ProbeResult results[];
};

uniform uint probeCount;

void main() {
  uint i = svoThreadIndex();
  if (i >= probeCount) return;
  Probe p = probes[i];
  vec3 n = normalize(p.normal.xyz);
  Gather g = gatherDiffuse(p.position.xyz, n);
  ConeResult c = traceFromSurface(p.position.xyz, n, normalize(p.direction.xyz), p.direction.w);
  results[i].diffuse = vec4(g.irradiance, g.ao);
  results[i].cone = vec4(c.radiance, c.opacity);
  results[i].counts = uvec4(g.samples + c.samples, g.skips + c.skips, c.samples, c.skips);
}
