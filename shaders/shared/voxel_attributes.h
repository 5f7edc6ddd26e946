// The attributes of one voxel fragment, from its triangle: shared by the GPU voxelization
// fragment shader and the CPU reference (src/voxelize/ReferenceValues.cpp), so that both give
// a (triangle, voxel) pair the same values, not only the same voxels.
//
// Attributes are evaluated at the voxel centre's projection onto the triangle's plane, with
// barycentric coordinates clamped to [0, 1], so that they never extrapolate. Everything is
// SVO_PRECISE and written out (svoDot3) for the reason given in tri_box_overlap.h: the same
// expression, rounded the same way, on both sides.
#ifndef SVO_VOXEL_ATTRIBUTES_H
#define SVO_VOXEL_ATTRIBUTES_H
#include "shared/common.h"
#include "shared/tri_box_overlap.h"

SVO_NAMESPACE_BEGIN

// Barycentric coordinates of p's projection onto the plane of (a, b, c), each clamped to
// [0, 1]; (1/3, 1/3, 1/3) for a triangle with no area.
SVO_INLINE vec3 svoBarycentric(vec3 p, vec3 a, vec3 b, vec3 c) {
  SVO_PRECISE vec3 e0 = b - a;
  SVO_PRECISE vec3 e1 = c - a;
  SVO_PRECISE vec3 d = p - a;
  SVO_PRECISE float d00 = svoDot3(e0, e0);
  SVO_PRECISE float d01 = svoDot3(e0, e1);
  SVO_PRECISE float d11 = svoDot3(e1, e1);
  SVO_PRECISE float d20 = svoDot3(d, e0);
  SVO_PRECISE float d21 = svoDot3(d, e1);
  SVO_PRECISE float den = d00 * d11 - d01 * d01;
  if (!(den > 0.0f)) return vec3(1.0f / 3.0f);
  SVO_PRECISE float v = (d11 * d20 - d01 * d21) / den;
  SVO_PRECISE float w = (d00 * d21 - d01 * d20) / den;
  SVO_PRECISE vec3 r = clamp(vec3(1.0f - v - w, v, w), vec3(0.0f), vec3(1.0f));
  return r;
}

// v / |v| with |v| = sqrt(v . v) written out (GLSL's normalize may use an approximate
// reciprocal square root).
SVO_INLINE vec3 svoNormalized(vec3 v) {
  SVO_PRECISE float len = sqrt(svoDot3(v, v));
  SVO_PRECISE vec3 r = v / len;
  return r;
}

// The fragment's unit normal: the vertex normals n0, n1, n2 interpolated at `bc` and
// normalised, or the normalised face normal where they cancel (or are missing).
SVO_INLINE vec3 svoFragmentNormal(vec3 bc, vec3 n0, vec3 n1, vec3 n2, vec3 faceNormal) {
  SVO_PRECISE vec3 n = bc.x * n0 + bc.y * n1 + bc.z * n2;
  SVO_PRECISE float len = sqrt(svoDot3(n, n));
  if (len > 1.0e-6f) {
    SVO_PRECISE vec3 r = n / len;
    return r;
  }
  return svoNormalized(faceNormal);
}

// How much of voxel `voxel` (its integer corner; the box [voxel, voxel + 1]) the triangle
// (a, b, c) covers: the area of the triangle's part inside the box, projected onto the face
// across the triangle's dominant axis (the largest component of its normal), as a fraction of
// that face, in [0, 1]. The triangle is clipped against the box's six planes (Sutherland and
// Hodgman) and the polygon's area taken along the dominant axis. A voxel crossed by a large
// face covers 1; one that the conservative test keeps because the triangle touches its box at
// an edge or a corner only covers 0; the pieces of a plane in the voxels of one column along
// the dominant axis add up to 1. The leaf write weights opacity and emission by it
// (shared/brick.h, "coverage"). Grid coordinates are shifted to the voxel's corner first
// (exact), so the clip errs by about 1e-7 of a voxel.
SVO_INLINE float svoVoxelCoverage(vec3 a, vec3 b, vec3 c, vec3 voxel) {
  SVO_PRECISE vec3 n = svoCross(b - a, c - a);
  vec3 an = abs(n);
  int w = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
  if (!(an[w] > 0.0f)) return 0.0f;
  // The usual case inside a large face: the voxel's square across the dominant axis lies inside
  // the triangle's projection and the plane stays within the voxel's depth over it; then the
  // clip is the whole square, coverage 1.
  {
    int u = w == 0 ? 1 : 0;
    int v = w == 2 ? 1 : 2;
    SVO_PRECISE vec3 a0 = a - voxel;
    SVO_PRECISE vec3 b0 = b - voxel;
    SVO_PRECISE vec3 c0 = c - voxel;
    bool whole = true;
    for (int corner = 0; corner < 4; ++corner) {
      float pu = float(corner & 1);
      float pv = float(corner >> 1);
      SVO_PRECISE float e0 = (b0[u] - a0[u]) * (pv - a0[v]) - (b0[v] - a0[v]) * (pu - a0[u]);
      SVO_PRECISE float e1 = (c0[u] - b0[u]) * (pv - b0[v]) - (c0[v] - b0[v]) * (pu - b0[u]);
      SVO_PRECISE float e2 = (a0[u] - c0[u]) * (pv - c0[v]) - (a0[v] - c0[v]) * (pu - c0[u]);
      bool within = (e0 >= 0.0f && e1 >= 0.0f && e2 >= 0.0f) || (e0 <= 0.0f && e1 <= 0.0f && e2 <= 0.0f);
      // The plane's depth at the corner: n . (p - a0) = 0 solved for p[w].
      SVO_PRECISE float depth = a0[w] - (n[u] * (pu - a0[u]) + n[v] * (pv - a0[v])) / n[w];
      whole = whole && within && depth >= 0.0f && depth <= 1.0f;
    }
    if (whole) return 1.0f;
  }
  vec3 poly[12];
  vec3 next[12];
  poly[0] = a - voxel;
  poly[1] = b - voxel;
  poly[2] = c - voxel;
  int count = 3;
  for (int k = 0; k < 6; ++k) {
    int axis = k >> 1;
    bool upper = (k & 1) != 0;
    // A plane that every vertex is inside of changes nothing (the usual case for most of the
    // six): skip its copy.
    bool inside = true;
    for (int i = 0; i < count; ++i) inside = inside && (upper ? poly[i][axis] <= 1.0f : poly[i][axis] >= 0.0f);
    if (inside) continue;
    int m = 0;
    for (int i = 0; i < count; ++i) {
      vec3 p = poly[i];
      vec3 q = poly[(i + 1) % count];
      SVO_PRECISE float dp = upper ? 1.0f - p[axis] : p[axis];
      SVO_PRECISE float dq = upper ? 1.0f - q[axis] : q[axis];
      if (dp >= 0.0f && m < 12) {
        next[m] = p;
        ++m;
      }
      if ((dp >= 0.0f) != (dq >= 0.0f) && m < 12) {
        SVO_PRECISE float t = dp / (dp - dq);
        SVO_PRECISE vec3 r = p + t * (q - p);
        r[axis] = upper ? 1.0f : 0.0f;
        next[m] = r;
        ++m;
      }
    }
    count = m;
    if (count < 3) return 0.0f;
    for (int i = 0; i < count; ++i) poly[i] = next[i];
  }
  SVO_PRECISE float twice = 0.0f;
  for (int i = 1; i + 1 < count; ++i) {
    SVO_PRECISE vec3 s = svoCross(poly[i] - poly[0], poly[i + 1] - poly[0]);
    twice += s[w];
  }
  return clamp(0.5f * abs(twice), 0.0f, 1.0f);
}

SVO_NAMESPACE_END

#endif
