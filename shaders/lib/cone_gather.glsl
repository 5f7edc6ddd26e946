// Gathering with cones at a surface point (lib/cone_trace.glsl): the diffuse cone set, with
// weights that sum to pi so that uniform incoming radiance L gives irradiance pi L, ambient
// occlusion from the same cones, and one glossy cone. World positions map to grid units with
// coneGridOrigin and coneGridScale (1 / the cube's side).
#include "lib/cone_trace.glsl"

#define SVO_MAX_CONES 24

uniform vec3 coneGridOrigin;
uniform float coneGridScale;
uniform int coneCount;
uniform vec4 coneSet[SVO_MAX_CONES];  // xyz: direction in the tangent frame (z = normal), w: weight
uniform float coneAperture;           // full angle of the diffuse cones, radians
uniform float coneOffset;             // origin offset along the normal, in leaf voxels
uniform float coneMaxDistance;        // in grid units

struct Gather {
  vec3 irradiance;  // sum of weight * cone radiance
  float ao;         // 1 - sum of weight * cone occlusion / pi
  uint samples;
  uint skips;
};

vec3 coneGridPoint(vec3 world) { return (world - coneGridOrigin) * coneGridScale; }

// The cone origin for a surface point: offset along the normal by coneOffset leaf voxels
// (at least a voxel diagonal, so the surface's own voxels do not occlude it).
vec3 coneOrigin(vec3 world, vec3 n) {
  float leaf = 1.0 / float(1u << coneDepth);
  return coneGridPoint(world) + n * coneOffset * leaf;
}

// The surface a cone from coneOrigin(world, n) starts at: its samples keep clear of it.
ConeSurface coneSurface(vec3 n) {
  ConeSurface s;
  s.normal = n;
  s.height = coneOffset / float(1u << coneDepth);
  return s;
}

Gather gatherDiffuse(vec3 world, vec3 n) {
  Gather g;
  g.irradiance = vec3(0.0);
  g.ao = 1.0;
  g.samples = 0u;
  g.skips = 0u;
  vec3 helper = abs(n.z) < 0.9 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 tangent = normalize(cross(helper, n));
  vec3 bitangent = cross(n, tangent);
  vec3 origin = coneOrigin(world, n);
  float leaf = 1.0 / float(1u << coneDepth);
  ConeSurface surface = coneSurface(n);
  float occlusion = 0.0;
  for (int i = 0; i < coneCount; ++i) {
    vec3 d = normalize(coneSet[i].x * tangent + coneSet[i].y * bitangent + coneSet[i].z * n);
    ConeResult r = traceCone(origin, d, coneAperture, leaf, coneMaxDistance, surface);
    g.irradiance += coneSet[i].w * r.radiance;
    occlusion += coneSet[i].w * r.occlusion;
    g.samples += r.samples;
    g.skips += r.skips;
  }
  g.ao = clamp(1.0 - occlusion / 3.14159265358979, 0.0, 1.0);
  return g;
}

// One cone along `dir` (e.g. the reflected view direction) from a surface point.
ConeResult traceFromSurface(vec3 world, vec3 n, vec3 dir, float aperture) {
  float leaf = 1.0 / float(1u << coneDepth);
  return traceCone(coneOrigin(world, n), dir, aperture, leaf, coneMaxDistance, coneSurface(n));
}
