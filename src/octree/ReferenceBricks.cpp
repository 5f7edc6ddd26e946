#include "octree/ReferenceBricks.h"

#include <glm/gtc/packing.hpp>

#include "shared/voxel_fragment.h"

namespace svo {
namespace {

using Map = std::unordered_map<std::uint32_t, ReferenceBrick>;

glm::vec4 unorm8(glm::vec4 v) {
  return glm::round(glm::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
}
glm::vec4 half(glm::vec4 v) {
  return glm::unpackHalf4x16(glm::packHalf4x16(v));
}
int sampleIndex(glm::ivec3 s) {
  return s.x + 3 * s.y + 9 * s.z;
}
std::uint32_t key(glm::ivec3 p) {
  return shared::svoPackPosition(glm::uvec3(p));
}

// Every sample becomes the mean over the nodes sharing it (2 on a face, 4 on an edge, 8 at a
// corner), nodes without a brick counting 0; summed in the GPU's order.
Map transfer(const Map& own, glm::vec4 (*quantize)(glm::vec4)) {
  Map out;
  for (const auto& [k, brick] : own) {
    const glm::ivec3 p(shared::svoUnpackPosition(k));
    ReferenceBrick b{};
    for (int s = 0; s < 27; ++s) {
      const glm::ivec3 o = glm::ivec3(s % 3, (s / 3) % 3, s / 9) - 1;
      const glm::ivec3 self = glm::ivec3(glm::lessThan(o, glm::ivec3(0)));
      glm::vec4 sum(0.0f);
      int members = 0;
      for (int g = 0; g < 8; ++g) {
        const glm::ivec3 beta(g & 1, (g >> 1) & 1, (g >> 2) & 1);
        if (glm::any(glm::greaterThan(beta, glm::abs(o)))) continue;
        ++members;
        const glm::ivec3 delta = beta - self;
        const glm::ivec3 q = p + delta;
        if (glm::any(glm::lessThan(q, glm::ivec3(0)))) continue;
        auto it = own.find(key(q));
        if (it == own.end()) continue;
        sum += it->second[std::size_t(sampleIndex(o - 2 * delta + 1))];
      }
      b[std::size_t(s)] = quantize(sum / float(members));
    }
    out[k] = b;
  }
  return out;
}

// Lattice point a (0..4 per axis) of cell p's children: from the first child with a brick.
glm::vec4 lattice(const Map& below, glm::ivec3 p, glm::ivec3 a) {
  const glm::ivec3 lo(glm::greaterThanEqual(a, glm::ivec3(3)));
  const glm::ivec3 hi(glm::greaterThanEqual(a, glm::ivec3(2)));
  for (int cz = lo.z; cz <= hi.z; ++cz) {
    for (int cy = lo.y; cy <= hi.y; ++cy) {
      for (int cx = lo.x; cx <= hi.x; ++cx) {
        const glm::ivec3 c(cx, cy, cz);
        auto it = below.find(key(2 * p + c));
        if (it != below.end()) return it->second[std::size_t(sampleIndex(a - 2 * c))];
      }
    }
  }
  return glm::vec4(0.0f);
}

float weight(int d) {
  return d == 0 ? 0.5f : 0.25f;
}
bool inLattice(glm::ivec3 a) {
  return !glm::any(glm::lessThan(a, glm::ivec3(0))) &&
         !glm::any(glm::greaterThan(a, glm::ivec3(4)));
}

// The [1 2 1]/4 Gaussian of one parent sample over the lattice points inside it.
glm::vec4 gaussian(const Map& below, glm::ivec3 p, glm::ivec3 centre) {
  glm::vec4 sum(0.0f);
  float total = 0.0f;
  for (int n = 0; n < 27; ++n) {
    const glm::ivec3 d = glm::ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
    if (!inLattice(centre + d)) continue;
    const float w = weight(d.x) * weight(d.y) * weight(d.z);
    sum += w * lattice(below, p, centre + d);
    total += w;
  }
  return sum / total;
}

// Directional opacity along `axis`: each lattice row through the sample composed front to
// back from its two half-steps, then the Gaussian across the rows.
float directional(const Map& below, glm::ivec3 p, glm::ivec3 centre, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  float sum = 0.0f, total = 0.0f;
  for (int du = -1; du <= 1; ++du) {
    for (int dv = -1; dv <= 1; ++dv) {
      glm::ivec3 base = centre;
      base[u] += du;
      base[v] += dv;
      if (!inLattice(base)) continue;
      const float r0 = lattice(below, p, base)[axis];
      glm::ivec3 lo = base, hi = base;
      lo[axis] -= 1;
      hi[axis] += 1;
      const float rm = lo[axis] >= 0 ? lattice(below, p, lo)[axis] : r0;
      const float rp = hi[axis] <= 4 ? lattice(below, p, hi)[axis] : r0;
      const float a1 = 0.5f * (rm + r0), a2 = 0.5f * (r0 + rp);
      sum += weight(du) * weight(dv) * (a1 + (1.0f - a1) * a2);
      total += weight(du) * weight(dv);
    }
  }
  return sum / total;
}

}  // namespace

ReferenceBricks::ReferenceBricks(const ReferenceOctree& octree) {
  const int D = octree.depth();
  levels_.resize(std::size_t(D) + 1);
  ReferenceBrickLevel own;
  for (const auto& leaf : octree.leaves()) {
    const float a = leaf.opacity;
    ReferenceBrick albedo, normal, emission, opacity;
    albedo.fill(unorm8(glm::vec4(leaf.albedo * a, a)));
    normal.fill(unorm8(glm::vec4((leaf.normal * 0.5f + 0.5f) * a, a)));
    emission.fill(half(glm::vec4(leaf.emission * a, a)));
    opacity.fill(unorm8(glm::vec4(a)));
    own.albedo[leaf.position] = albedo;
    own.normal[leaf.position] = normal;
    own.emission[leaf.position] = emission;
    own.opacity[leaf.position] = opacity;
  }
  auto finish = [&](const ReferenceBrickLevel& staged, int l) {
    ReferenceBrickLevel& out = levels_[std::size_t(l)];
    out.albedo = transfer(staged.albedo, unorm8);
    out.normal = transfer(staged.normal, unorm8);
    out.emission = transfer(staged.emission, half);
    out.opacity = transfer(staged.opacity, unorm8);
  };
  finish(own, D);
  for (int l = D - 1; l >= 1; --l) {
    const ReferenceBrickLevel& below = levels_[std::size_t(l) + 1];
    ReferenceBrickLevel staged;
    for (std::uint32_t k : octree.occupied(l)) {
      const glm::ivec3 p(shared::svoUnpackPosition(k));
      ReferenceBrick albedo, normal, emission, opacity;
      for (int s = 0; s < 27; ++s) {
        const glm::ivec3 centre = 2 * glm::ivec3(s % 3, (s / 3) % 3, s / 9);
        albedo[std::size_t(s)] = unorm8(gaussian(below.albedo, p, centre));
        normal[std::size_t(s)] = unorm8(gaussian(below.normal, p, centre));
        emission[std::size_t(s)] = half(gaussian(below.emission, p, centre));
        opacity[std::size_t(s)] = unorm8(glm::vec4(
            directional(below.opacity, p, centre, 0), directional(below.opacity, p, centre, 1),
            directional(below.opacity, p, centre, 2), gaussian(below.opacity, p, centre).w));
      }
      staged.albedo[k] = albedo;
      staged.normal[k] = normal;
      staged.emission[k] = emission;
      staged.opacity[k] = opacity;
    }
    finish(staged, l);
  }
}

}  // namespace svo
