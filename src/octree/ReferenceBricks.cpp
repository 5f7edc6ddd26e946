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

// The leaves' bricks (border_transfer.comp): sample p of the leaf at cell c (2c in voxels) is
// the point 2c + p, a corner of the 2x2x2 voxels 2c + p - 1 + (0..1)^3 (empty ones 0), and
// holds their mean, summed in the GPU's order (x | y << 1 | z << 2); for the directional
// opacity along an axis, each of the four columns of two voxels along it composes
// (shared/slab.h) and the sample is the columns' mean.
Map leafBricks(const std::vector<std::uint32_t>& leaves, const Map& voxels,
               glm::vec4 (*quantize)(glm::vec4), bool directional) {
  Map out;
  for (std::uint32_t k : leaves) {
    const glm::ivec3 first = 2 * glm::ivec3(shared::svoUnpackPosition(k));
    ReferenceBrick b{};
    for (int s = 0; s < 27; ++s) {
      const glm::ivec3 p(s % 3, (s / 3) % 3, s / 9);
      std::array<glm::vec4, 8> member{};  // by side bits, 0 for empty voxels
      glm::vec4 sum(0.0f);
      for (int g = 0; g < 8; ++g) {
        const glm::ivec3 q = first + p - 1 + glm::ivec3(g & 1, (g >> 1) & 1, (g >> 2) & 1);
        if (glm::any(glm::lessThan(q, glm::ivec3(0)))) continue;
        auto it = voxels.find(key(q));
        if (it == voxels.end()) continue;
        member[std::size_t(g)] = it->second[0];
        sum += member[std::size_t(g)];
      }
      glm::vec4 v = sum * (1.0f / 8.0f);
      for (int axis = 0; directional && axis < 3; ++axis) {
        const int bit = 1 << axis;
        float columns = 0.0f;
        for (int g = 0; g < 8; ++g) {
          if ((g & bit) != 0) continue;
          columns += shared::svoSlabOpacity(member[std::size_t(g)][axis], member[std::size_t(g | bit)][axis]);
        }
        v[axis] = columns * 0.25f;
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
  const int D = octree.depth();  // the leaf level L
  levels_.resize(std::size_t(D) + 1);
  // Each voxel's own values as the leaf values hold them (one sample; the maps' bricks are
  // reused to hold them).
  ReferenceBrickLevel own;
  for (const auto& voxel : octree.voxels()) {
    const float a = voxel.opacity;
    ReferenceBrick albedo{}, normal{}, emission{}, opacity{};
    albedo[0] = unorm8(glm::vec4(voxel.albedo * a, a));
    normal[0] = unorm8(glm::vec4((voxel.normal * 0.5f + 0.5f) * a, a));
    // The leaf values hold the emission as R11G11B10F rounds it, its alpha 0 (the opacity is
    // albedo's): the sum of the leaf samples' emission alpha is not a texel the pool keeps.
    emission[0] = glm::vec4(shared::svoQuantizeR11G11B10F(voxel.emission * a), 0.0f);
    opacity[0] = unorm8(glm::vec4(a));
    own.albedo[voxel.position] = albedo;
    own.normal[voxel.position] = normal;
    own.emission[voxel.position] = emission;
    own.opacity[voxel.position] = opacity;
  }
  const std::vector<std::uint32_t>& leafCells = octree.occupied(D);
  ReferenceBrickLevel& leaves = levels_[std::size_t(D)];
  leaves.albedo = leafBricks(leafCells, own.albedo, unorm8, false);
  leaves.normal = leafBricks(leafCells, own.normal, unorm8, false);
  leaves.emission = leafBricks(leafCells, own.emission, packedFloat, false);
  leaves.opacity = leafBricks(leafCells, own.opacity, unorm8, true);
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
