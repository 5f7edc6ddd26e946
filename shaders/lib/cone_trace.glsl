// Voxel cone tracing through the octree (Crassin et al. 2011). Positions are in grid units:
// u in [0, 1)^3 spans the octree's cube. For each sample the cone's diameter picks a
// fractional level; the node of each of the two levels around it is found by descent from
// the root, its brick sampled with hardware trilinear filtering, and the two blended
// (quadrilinear). Radiance comes from the six direction textures, weighted by the squared
// direction components, and opacity from the brick pool's directional opacity; samples are
// composed front to back with opacity corrected for the step length. Where the descent meets
// an empty node at or above the sample's coarser level, the cone jumps to where it leaves
// that node (empty-space skipping), unless switched off: to the first position of its step
// sequence past the exit, so the samples it does take are the ones it takes without skipping.
//
// Needs the node pool (SVO_BIND_NODE_POOL, OctreeNode nodes[]) declared by the including shader.
#include "shared/bindings.h"
#include "shared/brick.h"
#include "shared/octree.h"

// The six radiance directions (units 8..13, SVO_TEX_CONE_*) by name, then the brick pool's
// opacity: the direction a sample reads depends on the cone's direction, which differs
// between invocations, and a sampler array may only be indexed uniformly.
layout(binding = SVO_TEX_CONE_XP) uniform sampler3D coneXp;
layout(binding = SVO_TEX_CONE_XN) uniform sampler3D coneXn;
layout(binding = SVO_TEX_CONE_YP) uniform sampler3D coneYp;
layout(binding = SVO_TEX_CONE_YN) uniform sampler3D coneYn;
layout(binding = SVO_TEX_CONE_ZP) uniform sampler3D coneZp;
layout(binding = SVO_TEX_CONE_ZN) uniform sampler3D coneZn;
layout(binding = SVO_TEX_CONE_OPACITY) uniform sampler3D coneOpacity;

uniform uint coneDepth;         // D: 2^D voxels per axis (positions and distances are in voxels)
uniform uint coneLeafLevel;     // the finest level with bricks: D - 1 in the octree (a leaf holds 2x2x2 voxels), D in the dense store
uniform vec3 conePoolTexels;    // size of the pool textures in texels (the opacity's)
uniform float coneStepFactor;   // step length / cone diameter
uniform int coneSkipEmpty;      // empty-space skipping on (1) or off (0)
uniform float coneAoFalloff;    // occlusion weight 1 / (1 + falloff * distance in grid units)
uniform float coneClearance;    // least height of a surface cone's sample above the surface, in node sizes

struct ConeResult {
  vec3 radiance;    // radiance gathered along the cone
  float opacity;    // accumulated opacity
  float occlusion;  // accumulated opacity with the distance falloff (ambient occlusion)
  uint samples;     // samples taken (cone samples per second)
  uint skips;       // empty nodes jumped over
};

#ifdef SVO_DENSE_STORE
// Dense-store hook (docs/dense.md): compiled with SVO_DENSE_STORE, the dense store's
// coneLookup and coneSampleNode (textureLod in its mip chains) replace the three octree
// functions below; everything else in this file is shared by both stores.
#include "lib/dense_sample.glsl"
#else
bool coneHasContent(uint node) {
  return (nodes[node].child & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) != 0u;
}

// Descends at leaf position p to level `fine`, recording the nodes of levels `coarse` and
// `fine` (SVO_NO_NEIGHBOUR where empty). Returns the level of the first node without
// content on the way, or 0 when the descent reached `fine`.
uint coneLookup(uvec3 p, uint coarse, uint fine, out uint nodeCoarse, out uint nodeFine) {
  nodeCoarse = SVO_NO_NEIGHBOUR;
  nodeFine = SVO_NO_NEIGHBOUR;
  uint node = svoChildIndex(p, coneDepth, 0u);
  for (uint l = 1u; l <= fine; ++l) {
    uint word = nodes[node].child;
    if ((word & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) == 0u) return l;
    if (l == coarse) nodeCoarse = node;
    if (l == fine) {
      nodeFine = node;
      return 0u;
    }
    node = (word & SVO_NODE_CHILD_MASK) * 8u + svoChildIndex(p, coneDepth, l);
  }
  return 0u;
}

// Premultiplied radiance (rgb) and opacity (a) of `node` of `level` at u, seen by a cone
// travelling along dir.
layout(binding = SVO_TEX_CONE_LEAF) uniform sampler3D coneLeafColour;
uniform vec3 coneDirectionTexels;  // size of the six direction textures (the first layers)
uniform vec3 coneLeafTexels;       // size of the leaf colour texture
uniform float coneLeafTexel0;      // the pool's z texel where the leaf colour texture starts

vec4 coneSampleNode(uint node, uint level, vec3 u, vec3 dir) {
  if (node == SVO_NO_NEIGHBOUR) return vec4(0.0);
  vec3 local = fract(u * float(1u << level));
  vec3 texel = vec3(svoUnpackBrick(nodes[node].brick) * SVO_BRICK_SIZE) + 0.5 + 2.0 * local;
  vec3 w = dir * dir;
  vec4 o = textureLod(coneOpacity, texel / conePoolTexels, 0.0);
  float a = dot(w, o.xyz);
  if (level == coneLeafLevel) {
    // A leaf's colour (its radiance per opacity), premultiplied by the isotropic opacity: each
    // direction's radiance is the colour times that axis's opacity, so their mix is the colour
    // times the mixed opacity.
    vec3 iso = textureLod(coneLeafColour, (texel - vec3(0.0, 0.0, coneLeafTexel0)) / coneLeafTexels, 0.0).rgb;
    return vec4(o.w > 1e-6 ? iso * (a / o.w) : vec3(0.0), a);
  }
  vec3 t = texel / coneDirectionTexels;
  vec3 rx = dir.x < 0.0 ? textureLod(coneXn, t, 0.0).rgb : textureLod(coneXp, t, 0.0).rgb;
  vec3 ry = dir.y < 0.0 ? textureLod(coneYn, t, 0.0).rgb : textureLod(coneYp, t, 0.0).rgb;
  vec3 rz = dir.z < 0.0 ? textureLod(coneZn, t, 0.0).rgb : textureLod(coneZp, t, 0.0).rgb;
  return vec4(w.x * rx + w.y * ry + w.z * rz, a);
}

#endif  // SVO_DENSE_STORE

// Whether leaf position q lies in the cell of `level` that holds leaf position p.
bool coneSameCell(uvec3 q, uvec3 p, uint level) {
  return all(equal(q >> (coneDepth - level), p >> (coneDepth - level)));
}

// Distance along dir from u (inside the unit cube) to the cube's boundary.
float coneVolumeExit(vec3 u, vec3 dir) {
  vec3 t;
  for (int i = 0; i < 3; ++i) {
    t[i] = dir[i] > 1e-8 ? (1.0 - u[i]) / dir[i] : dir[i] < -1e-8 ? -u[i] / dir[i] : 1e30;
  }
  return max(min(t.x, min(t.y, t.z)), 0.0);
}

// The level a sample of a cone of `diameter` reads: the one whose node size matches the
// diameter, fractional, clamped to the levels that have bricks (1..coneLeafLevel); the finer of the two
// around it is `fine`. `nodeSize` is the node size of that fractional level: the diameter,
// or the coarsest node where the cone is wider.
struct ConeLevel {
  uint fine;
  uint coarse;
  float coarseWeight;
  float nodeSize;
};

ConeLevel coneLevel(float diameter, float leaf) {
  ConeLevel c;
  float level = clamp(float(coneDepth) - log2(diameter / leaf), 1.0, float(coneLeafLevel));
  c.fine = uint(ceil(level));
  c.coarse = max(c.fine, 2u) - 1u;
  c.coarseWeight = c.fine == c.coarse || c.fine == 1u ? 0.0 : float(c.fine) - level;
  c.nodeSize = exp2(float(coneDepth) - level) * leaf;
  return c;
}

// Composes sample s, which holds for a slab one node thick (shared/slab.h), over a step of
// `stepLength`: its opacity corrected to 1 - (1 - a)^(step / node size), front to back.
void coneComposite(inout ConeResult r, vec4 s, float stepLength, float nodeSize, float t) {
  ++r.samples;
  float alpha = 1.0 - pow(max(1.0 - s.a, 0.0), stepLength / nodeSize);
  vec3 colour = s.a > 1e-6 ? s.rgb * (alpha / s.a) : vec3(0.0);
  r.radiance += (1.0 - r.opacity) * colour;
  // The occlusion is the expected falloff weight at the first hit of the cone's rays: each
  // sample's share is what reaches it, the transmittance 1 - opacity (not 1 - occlusion,
  // which counted a sample behind a partly occluding one for more than reached it).
  r.occlusion += (1.0 - r.opacity) * alpha / (1.0 + coneAoFalloff * t);
  r.opacity += (1.0 - r.opacity) * alpha;
}

// A surface cone (ConeSurface): the surface's normal and the origin's height above it (grid
// units); a zero normal for cones that do not start at a surface.
struct ConeSurface {
  vec3 normal;
  float height;
};

// Where the sample at distance t of a cone of node size s is taken: on the axis, lifted along
// the surface's normal until it is at least coneClearance node sizes above the surface. A
// plane's voxels reach one node above it at every level (docs/cone-tracing.md, "Self-
// illumination"), so a sample nearer to its own surface than that reads the surface itself.
// Only cones into the surface's front hemisphere and at least 30 degrees off its normal are
// lifted: one along the normal would only be moved forward.
vec3 conePoint(vec3 origin, vec3 dir, float t, float s, ConeSurface surface) {
  vec3 u = origin + t * dir;
  float along = dot(dir, surface.normal);
  if (along <= 0.0 || along > 0.866) return u;
  return u + surface.normal * max(0.0, coneClearance * s - (surface.height + t * along));
}

bool coneInside(vec3 u) { return all(greaterThanEqual(u, vec3(0.0))) && all(lessThan(u, vec3(1.0))); }

// Traces one cone from `origin` (grid units, inside the cube) along unit `dir` with full
// aperture angle `aperture` (radians), from distance `start` up to `maxDistance`.
ConeResult traceCone(vec3 origin, vec3 dir, float aperture, float start, float maxDistance,
                     ConeSurface surface) {
  ConeResult r;
  r.radiance = vec3(0.0);
  r.opacity = 0.0;
  r.occlusion = 0.0;
  r.samples = 0u;
  r.skips = 0u;
  float R = float(1u << coneDepth);
  float leaf = 1.0 / R;
  float tanHalf = tan(0.5 * aperture);
  float end = min(maxDistance, coneVolumeExit(origin, dir));
  // A point on a cell face belongs to the cell ahead of it along the cone.
  vec3 ahead = vec3(lessThan(dir, vec3(0.0))) * 1e-4;
  float t = start;
  bool left = false;  // a lifted sample left the cube before the axis did
  vec3 last = origin + start * dir;
  for (int guard = 0; guard < 4096 && t < end && r.opacity < 0.99; ++guard) {
    ConeLevel c = coneLevel(max(2.0 * t * tanHalf, leaf), leaf);
    vec3 u = conePoint(origin, dir, t, c.nodeSize, surface);
    if (!coneInside(u)) {
      left = true;
      break;
    }
    last = u;
    uvec3 p = uvec3(clamp(u * R - ahead, vec3(0.0), vec3(R - 1.0)));
    uint nodeCoarse, nodeFine;
    uint empty = coneLookup(p, c.coarse, c.fine, nodeCoarse, nodeFine);
    float stepLength = min(c.nodeSize * coneStepFactor, end - t);
    if (coneSkipEmpty != 0 && empty != 0u && empty <= c.coarse) {
      // Both samples read empty space (0), and so does every later sample of the regular step
      // sequence that lies in the same empty node while the cone is no wider than it: jump to
      // the first one that does not. Skipping changes which samples are taken, not where.
      t += stepLength;
      while (t < end) {
        ConeLevel k = coneLevel(max(2.0 * t * tanHalf, leaf), leaf);
        if (k.coarse < empty) break;
        vec3 v = conePoint(origin, dir, t, k.nodeSize, surface);
        if (!coneInside(v) || !coneSameCell(uvec3(clamp(v * R - ahead, vec3(0.0), vec3(R - 1.0))), p, empty)) break;
        t += min(k.nodeSize * coneStepFactor, end - t);
      }
      ++r.skips;
      continue;
    }
    vec4 s = mix(coneSampleNode(nodeFine, c.fine, u, dir), coneSampleNode(nodeCoarse, c.coarse, u, dir),
                 c.coarseWeight);
    coneComposite(r, s, stepLength, c.nodeSize, t);
    t += stepLength;
  }
  // The cube's boundary: the samples on its faces hold slabs half outside it, where nothing
  // is, so they describe what lies just inside. Trilinear filtering lets the cone see them
  // over the half lattice spacing before the face only; the half after it, where the field
  // would fall from the face's value to the next point's, lies outside. One last sample at
  // the exit adds that missing part: a quarter of a node (docs/cone-tracing.md).
  if (r.opacity < 0.99 && (left || (t >= end && end < maxDistance))) {
    float te = left ? t : end;
    ConeLevel c = coneLevel(max(2.0 * te * tanHalf, leaf), leaf);
    // The last point inside, moved onto the face it leaves by (in the cell behind the face).
    vec3 u = clamp(left ? conePoint(origin, dir, te, c.nodeSize, surface) : origin + end * dir, vec3(0.0),
                   vec3(1.0 - 1e-6));
    uvec3 p = uvec3(clamp(u * R, vec3(0.0), vec3(R - 1.0)));
    uint nodeCoarse, nodeFine;
    coneLookup(p, c.coarse, c.fine, nodeCoarse, nodeFine);
    vec4 s = mix(coneSampleNode(nodeFine, c.fine, u, dir), coneSampleNode(nodeCoarse, c.coarse, u, dir),
                 c.coarseWeight);
    coneComposite(r, s, 0.25 * c.nodeSize, c.nodeSize, te);
  }
  return r;
}
