#include "octree/ReferenceBricks.h"

#include <glm/gtc/packing.hpp>

#include "shared/brick.h"
#include "shared/slab.h"
#include "shared/voxel_fragment.h"

namespace svo {
namespace {

using Map = std::unordered_map<std::uint32_t, ReferenceBrick>;

glm::vec4 unorm8(glm::vec4 v) {
  return glm::round(glm::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
}
// The emission texture is GL_R11F_G11F_B10F: rgb only, read back with alpha 1.
glm::vec4 packedFloat(glm::vec4 v) {
  return glm::vec4(shared::svoQuantizeR11G11B10F(glm::vec3(v)), 1.0f);
}
int sampleIndex(glm::ivec3 s) {
  return s.x + 3 * s.y + 9 * s.z;
}
std::uint32_t key(glm::ivec3 p) {
  return shared::svoPackPosition(glm::uvec3(p));
}

// The leaves' border transfer (border_transfer.comp): every sample becomes the mean over the
// leaves sharing it (2 on a face, 4 on an edge, 8 at a corner), leaves without a brick counting
// 0, summed in the GPU's order; for the directional opacity along an axis on which the sample
// lies on a face, the two voxels' halves of its slab compose along that axis (shared/slab.h),
// averaged over the pairs across the other shared axes.
Map transfer(const Map& own, glm::vec4 (*quantize)(glm::vec4), bool directional) {
  Map out;
  for (const auto& [k, brick] : own) {
    const glm::ivec3 p(shared::svoUnpackPosition(k));
    ReferenceBrick b{};
    for (int s = 0; s < 27; ++s) {
      const glm::ivec3 o = glm::ivec3(s % 3, (s / 3) % 3, s / 9) - 1;
      const glm::ivec3 self = glm::ivec3(glm::lessThan(o, glm::ivec3(0)));
      const glm::ivec3 span = glm::abs(o);
      std::array<glm::vec4, 8> member{};  // by side bits, 0 for non-members and empty leaves
      glm::vec4 sum(0.0f);
      int members = 0;
      for (int g = 0; g < 8; ++g) {
        const glm::ivec3 beta(g & 1, (g >> 1) & 1, (g >> 2) & 1);
        if (glm::any(glm::greaterThan(beta, span))) continue;
        ++members;
        const glm::ivec3 delta = beta - self;
        const glm::ivec3 q = p + delta;
        if (glm::any(glm::lessThan(q, glm::ivec3(0)))) continue;
        auto it = own.find(key(q));
        if (it == own.end()) continue;
        member[std::size_t(g)] = it->second[std::size_t(sampleIndex(o - 2 * delta + 1))];
        sum += member[std::size_t(g)];
      }
      const float w = 1.0f / float(members);
      glm::vec4 v = sum * w;
      for (int axis = 0; directional && axis < 3; ++axis) {
        if (span[axis] == 0) continue;
        const int bit = 1 << axis;
        float pairs = 0.0f;
        for (int g = 0; g < 8; ++g) {
          const glm::ivec3 beta(g & 1, (g >> 1) & 1, (g >> 2) & 1);
          if ((g & bit) != 0 || glm::any(glm::greaterThan(beta, span))) continue;
          pairs += shared::svoSlabOpacity(member[std::size_t(g)][axis], member[std::size_t(g | bit)][axis]);
        }
        v[axis] = pairs * 2.0f * w;
      }
      b[std::size_t(s)] = quantize(v);
    }
    out[k] = b;
  }
  return out;
}

// Lattice point a (-1..5 per axis) of cell p's children's lattice, extended by one point
// into the neighbours' children (lib/brick_lattice.glsl): from the first cell holding it, in
// (x, y, z) order, that has a brick; 0 where none does.
glm::vec4 lattice(const Map& below, glm::ivec3 p, glm::ivec3 a) {
  const glm::ivec3 lo = glm::ivec3(glm::floor(glm::vec3(a - 1) * 0.5f));
  const glm::ivec3 hi = glm::ivec3(glm::floor(glm::vec3(a) * 0.5f));
  for (int cz = lo.z; cz <= hi.z; ++cz) {
    for (int cy = lo.y; cy <= hi.y; ++cy) {
      for (int cx = lo.x; cx <= hi.x; ++cx) {
        const glm::ivec3 c(cx, cy, cz);
        const glm::ivec3 cell = 2 * p + c;
        if (glm::any(glm::lessThan(cell, glm::ivec3(0)))) continue;
        auto it = below.find(key(cell));
        if (it != below.end()) return it->second[std::size_t(sampleIndex(a - 2 * c))];
      }
    }
  }
  return glm::vec4(0.0f);
}

float weight(int d) {
  return d == 0 ? 0.5f : 0.25f;
}

// The [1 2 1]/4 Gaussian of one parent sample over its 3x3x3 lattice neighbourhood.
glm::vec4 gaussian(const Map& below, glm::ivec3 p, glm::ivec3 centre) {
  glm::vec4 sum(0.0f);
  for (int n = 0; n < 27; ++n) {
    const glm::ivec3 d = glm::ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
    sum += weight(d.x) * weight(d.y) * weight(d.z) * lattice(below, p, centre + d);
  }
  return sum;
}

// Directional opacity along `axis`: each lattice row through the sample composed from the
// children's slabs one step before and after it (shared/slab.h), then the Gaussian across.
float directional(const Map& below, glm::ivec3 p, glm::ivec3 centre, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  float sum = 0.0f;
  for (int du = -1; du <= 1; ++du) {
    for (int dv = -1; dv <= 1; ++dv) {
      glm::ivec3 base = centre;
      base[u] += du;
      base[v] += dv;
      glm::ivec3 lo = base, hi = base;
      lo[axis] -= 1;
      hi[axis] += 1;
      const float row = shared::svoSlabOpacity(lattice(below, p, lo)[axis], lattice(below, p, hi)[axis]);
      sum += weight(du) * weight(dv) * row;
    }
  }
  return sum;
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
    emission.fill(packedFloat(glm::vec4(leaf.emission * a, a)));
    opacity.fill(unorm8(glm::vec4(a)));
    own.albedo[leaf.position] = albedo;
    own.normal[leaf.position] = normal;
    own.emission[leaf.position] = emission;
    own.opacity[leaf.position] = opacity;
  }
  ReferenceBrickLevel& leaves = levels_[std::size_t(D)];
  leaves.albedo = transfer(own.albedo, unorm8, false);
  leaves.normal = transfer(own.normal, unorm8, false);
  leaves.emission = transfer(own.emission, packedFloat, false);
  leaves.opacity = transfer(own.opacity, unorm8, true);
  // Interior levels: the whole kernel from the level below, no transfer.
  for (int l = D - 1; l >= 1; --l) {
    const ReferenceBrickLevel& below = levels_[std::size_t(l) + 1];
    ReferenceBrickLevel& out = levels_[std::size_t(l)];
    for (std::uint32_t k : octree.occupied(l)) {
      const glm::ivec3 p(shared::svoUnpackPosition(k));
      ReferenceBrick albedo, normal, emission, opacity;
      for (int s = 0; s < 27; ++s) {
        const glm::ivec3 centre = 2 * glm::ivec3(s % 3, (s / 3) % 3, s / 9);
        albedo[std::size_t(s)] = unorm8(gaussian(below.albedo, p, centre));
        normal[std::size_t(s)] = unorm8(gaussian(below.normal, p, centre));
        emission[std::size_t(s)] = packedFloat(gaussian(below.emission, p, centre));
        opacity[std::size_t(s)] = unorm8(glm::vec4(
            directional(below.opacity, p, centre, 0), directional(below.opacity, p, centre, 1),
            directional(below.opacity, p, centre, 2), gaussian(below.opacity, p, centre).w));
      }
      out.albedo[k] = albedo;
      out.normal[k] = normal;
      out.emission[k] = emission;
      out.opacity[k] = opacity;
    }
  }
}

}  // namespace svo
