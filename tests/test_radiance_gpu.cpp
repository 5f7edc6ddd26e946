// The radiance pool: leaf radiance from emission, the in-place border transfer, and the
// directional mipmap, each against a CPU computation from the GPU's own inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>

#include "GlTestContext.h"
#include "OctreeTestUtil.h"
#include "gi/RadiancePool.h"
#include "octree/OctreePipeline.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "shared/brick.h"
#include "shared/slab.h"

#include <glm/gtc/packing.hpp>

using namespace svo;

namespace {

struct Volume {
  glm::uvec3 size;
  std::vector<float> rgba;
  [[nodiscard]] glm::vec4 at(glm::ivec3 t) const {
    const std::size_t i = 4 * (std::size_t(t.x) + size.x * (std::size_t(t.y) + size.y * std::size_t(t.z)));
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

Volume download(const gl::Texture& t, glm::uvec3 size) {
  Volume v{size, std::vector<float>(std::size_t(size.x) * size.y * size.z * 4)};
  glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(v.rgba.size() * sizeof(float)),
                    v.rgba.data());
  return v;
}

glm::ivec3 origin(const shared::OctreeNode& n) {
  return glm::ivec3(shared::svoUnpackBrick(n.brick)) * 3;
}

bool content(const shared::OctreeNode& n) {
  return (n.child & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) != 0u;
}

// The GPU pools, by level and position: what the CPU computations below read.
struct Pools {
  std::array<Volume, 6> dir;  // the subdivided nodes' six directions (the pool's first layers)
  Volume leafColour;          // the leaves' colour (radiance per opacity) times the isotropic opacity
  int leafTexel0 = 0;         // the pool's z texel where leafColour starts
  int leafLevel = 0;
  Volume opacity;
  std::vector<shared::OctreeNode> nodes;
  std::vector<std::map<std::uint32_t, std::uint32_t>> at;  // per level: packed position -> node
  std::vector<std::uint32_t> leafValues;                   // SVO_LEAF_VALUE_WORDS per voxel slot
  std::vector<glm::uvec2> voxelMap;                        // per brick (shared/brick.h)
  glm::uvec3 brickGrid{0};

  // Texel origin of the brick of the node at cell q of `level`; x < 0 without one.
  [[nodiscard]] glm::ivec3 brick(int level, glm::ivec3 q) const {
    if (glm::any(glm::lessThan(q, glm::ivec3(0)))) return glm::ivec3(-1);
    auto it = at[std::size_t(level)].find(shared::svoPackPosition(glm::uvec3(q)));
    return it == at[std::size_t(level)].end() ? glm::ivec3(-1) : origin(nodes[it->second]);
  }
  // Radiance of direction d at texel t of a node of `level`: a leaf's colour times its
  // opacity along d's axis, a subdivided node's direction texture.
  [[nodiscard]] glm::vec3 radiance(int level, int d, glm::ivec3 t) const {
    if (level == leafLevel) {
      const glm::vec4 a = opacity.at(t);
      return a.w > 0.0f ? glm::vec3(leafColour.at(t - glm::ivec3(0, 0, leafTexel0))) * (a[d / 2] / a.w)
                        : glm::vec3(0.0f);
    }
    return glm::vec3(dir[std::size_t(d)].at(t));
  }
  // Radiance of direction d and directional opacity of the point `a` (in halves of a node of
  // `level`, from the grid's origin), from the first node holding it that has a brick, in
  // (x, y, z) order, as the lattice lookup does; 0 where none does.
  [[nodiscard]] std::pair<glm::vec3, glm::vec3> point(int level, int d, glm::ivec3 a) const {
    const glm::ivec3 lo = glm::ivec3(glm::floor(glm::vec3(a - 1) * 0.5f));
    const glm::ivec3 hi = glm::ivec3(glm::floor(glm::vec3(a) * 0.5f));
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          const glm::ivec3 b = brick(level, glm::ivec3(x, y, z));
          if (b.x < 0) continue;
          const glm::ivec3 t = b + a - 2 * glm::ivec3(x, y, z);
          return {radiance(level, d, t), glm::vec3(opacity.at(t))};
        }
    return {glm::vec3(0.0f), glm::vec3(0.0f)};
  }
};

float latticeWeight(int d) { return d == 0 ? 0.5f : 0.25f; }

// The own radiance (its emission: no light is injected here) and opacity of voxel v, from the
// GPU's leaf values (shared/brick.h); 0 where its leaf has no brick.
std::pair<glm::vec3, float> voxelOwn(const Pools& g, int leafLevel, glm::ivec3 v) {
  if (glm::any(glm::lessThan(v, glm::ivec3(0)))) return {glm::vec3(0.0f), 0.0f};
  const glm::ivec3 b = g.brick(leafLevel, v >> 1);
  if (b.x < 0) return {glm::vec3(0.0f), 0.0f};
  const std::uint32_t voxel = shared::svoVoxelIndex(
      g.voxelMap.at(shared::svoBrickIndex(glm::uvec3(b / 3), g.brickGrid)), shared::svoVoxelSlot(glm::uvec3(v)));
  if (voxel == SVO_NO_VOXEL) return {glm::vec3(0.0f), 0.0f};  // an empty voxel has no slot
  const std::uint32_t* w = &g.leafValues[std::size_t(voxel) * SVO_LEAF_VALUE_WORDS];
  const glm::vec3 e = shared::svoUnpackR11G11B10F(w[2]);
  return {e, glm::unpackUnorm4x8(w[0]).w};
}

// The colour of leaf sample s of the leaf at cell p (radiance_leaves.comp): the point 2p + s
// (in voxels) is a corner of 2x2x2 voxels; in each direction each of the four columns of two
// voxels along its axis composes front to back (its opacity the slab's, shared/slab.h), and the
// colour is the sum over the six directions and four columns of the radiance over that of the
// opacity; the texture holds it times the sample's isotropic opacity (the 8 voxels' mean).
glm::vec3 leafColour(const Pools& g, int leafLevel, glm::ivec3 p, int s) {
  const glm::ivec3 corner = 2 * p + glm::ivec3(s % 3, (s / 3) % 3, s / 9);
  glm::vec3 radiance(0.0f);
  float opacity = 0.0f;
  for (int d = 0; d < 6; ++d) {
    const int axis = d / 2, bit = 1 << axis;
    for (int m = 0; m < 8; ++m) {
      if ((m & bit) != 0) continue;
      const int h = m | bit;
      const auto lo = voxelOwn(g, leafLevel, corner - 1 + glm::ivec3(m & 1, (m >> 1) & 1, (m >> 2) & 1));
      const auto hi = voxelOwn(g, leafLevel, corner - 1 + glm::ivec3(h & 1, (h >> 1) & 1, (h >> 2) & 1));
      radiance += (d & 1) != 0 ? shared::svoSlabRadiance(hi.first, hi.second, lo.first, lo.second)
                               : shared::svoSlabRadiance(lo.first, lo.second, hi.first, hi.second);
      opacity += shared::svoSlabOpacity(lo.second, hi.second);
    }
  }
  float iso = 0.0f;
  for (int m = 0; m < 8; ++m) iso += voxelOwn(g, leafLevel, corner - 1 + glm::ivec3(m & 1, (m >> 1) & 1, (m >> 2) & 1)).second;
  return opacity > 0.0f ? radiance / opacity * (iso * 0.125f) : glm::vec3(0.0f);
}

// Sample s of the interior node at cell p of `level`, direction d: radiance_mipmap.comp from
// the GPU's own level below, over the whole lattice.
glm::vec3 interiorSample(const Pools& g, int level, glm::ivec3 p, int s, int d) {
  const glm::ivec3 centre = 4 * p + 2 * glm::ivec3(s % 3, (s / 3) % 3, s / 9);
  const int axis = d / 2, u = (axis + 1) % 3, v = (axis + 2) % 3;
  glm::ivec3 step(0);
  step[axis] = (d & 1) != 0 ? -1 : 1;
  glm::vec3 sum(0.0f);
  for (int du = -1; du <= 1; ++du) {
    for (int dv = -1; dv <= 1; ++dv) {
      glm::ivec3 base = centre;
      base[u] += du;
      base[v] += dv;
      const auto front = g.point(level + 1, d, base - step), back = g.point(level + 1, d, base + step);
      sum += latticeWeight(du) * latticeWeight(dv) *
             shared::svoSlabRadiance(front.first, front.second[axis], back.first, back.second[axis]);
    }
  }
  return sum;
}

// R11F_G11F_B10F keeps 6 (red, green) and 5 (blue) mantissa bits: relative error 2^-6, 2^-5.
bool close(glm::vec3 gpu, glm::vec3 cpu, float* worst) {
  const glm::vec3 tol = glm::max(glm::abs(cpu) * glm::vec3(1.0f / 48, 1.0f / 48, 1.0f / 24), glm::vec3(1e-4f));
  const glm::vec3 err = glm::abs(gpu - cpu) / tol;
  *worst = std::max(*worst, std::max(err.x, std::max(err.y, err.z)));
  return glm::all(glm::lessThanEqual(glm::abs(gpu - cpu), tol));
}

}  // namespace

TEST_CASE("radiance leaves, border transfer and directional mipmap equal their CPU computation",
          "[gl][radiance]") {
  static RadianceBuilder builder(test::shaderLibrary());
  const Scene scene = loadDefaultScene();
  const int depth = 5;  // the voxels'; the leaves are at level 4 (2x2x2 voxels each)
  const TriangleSoup soup = flatten(scene);
  Profiler profiler(false);
  SparseVoxels v = test::buildPipeline(scene, soup, makeGrid(scene, depth));
  // The frame's passes need no attribute bricks.
  CHECK_FALSE(v.octree.bricks().textures.hasAttributes());
  RadiancePool radiance;
  RadianceBuilder::prepare(v.octree, radiance);
  builder.run(v.octree, radiance, profiler);

  const glm::uvec3 size = radiance.texels();
  Pools g;
  for (std::size_t d = 0; d < 6; ++d) g.dir[d] = download(radiance.directions[d], radiance.directionTexels());
  g.leafColour = download(radiance.leafColour, radiance.leafTexels());
  g.leafTexel0 = int(radiance.leafLayer0 * 3);
  g.leafLevel = v.octree.depth();
  g.opacity = download(v.octree.bricks().textures.opacity, size);
  // The subdivided nodes' bricks fill the first layers, the leaves' the last: the direction
  // textures and the colour texture each hold only theirs (here a layer or so in common).
  CHECK(radiance.directionTexels().z < size.z);
  CHECK(radiance.leafTexels().z < size.z);
  CHECK(radiance.directionTexels().z + radiance.leafTexels().z <= size.z + 3);
  g.brickGrid = v.octree.bricks().grid;
  g.leafValues = v.octree.bricks().leafValues.read<std::uint32_t>(
      v.octree.bricks().leafValues.size() / sizeof(std::uint32_t));
  g.voxelMap = readVoxelMap(v.octree.bricks());
  g.nodes = v.octree.downloadNodes();
  const int L = v.octree.depth();
  REQUIRE(L == depth - 1);
  const std::vector<shared::OctreeNode>& nodes = g.nodes;
  const std::vector<test::Location> where = test::locateNodes(nodes);
  g.at.resize(std::size_t(L) + 1);
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (where[n].level > 0 && content(nodes[n])) {
      g.at[std::size_t(where[n].level)][shared::svoPackPosition(glm::uvec3(where[n].position))] =
          std::uint32_t(n);
    }
  }

  std::size_t leaves = 0, interior = 0, bad = 0, anisotropic = 0;
  float worst = 0.0f;
  double emitted = 0.0;
  const auto check = [&](glm::vec3 gpu, glm::vec3 cpu, const char* what, int level, std::size_t n,
                         int s, int d) {
    const bool ok = close(gpu, cpu, &worst);
    if (!ok && bad < 5) {
      std::printf("  %s level %d node %zu sample %d direction %d: gpu %g %g %g, cpu %g %g %g\n", what,
                  level, n, s, d, double(gpu.x), double(gpu.y), double(gpu.z), double(cpu.x),
                  double(cpu.y), double(cpu.z));
    }
    bad += ok ? 0 : 1;
  };
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const int level = where[n].level;
    if (level <= 0 || !content(nodes[n])) continue;
    const glm::ivec3 o = origin(nodes[n]), p = where[n].position;
    if (level == L) {
      // Leaf: every sample the composition of the 2x2x2 voxels around its point (no light
      // injected here: the voxels' radiance is their emission).
      for (int k = 0; k < 8; ++k) emitted += voxelOwn(g, L, 2 * p + glm::ivec3(k & 1, (k >> 1) & 1, k >> 2)).first.x;
      for (int s = 0; s < 27; ++s) {
        const glm::ivec3 t = o + glm::ivec3(s % 3, (s / 3) % 3, s / 9) - glm::ivec3(0, 0, g.leafTexel0);
        check(glm::vec3(g.leafColour.at(t)), leafColour(g, L, p, s), "leaf", level, n, s, 0);
      }
      ++leaves;
      continue;
    }
    for (int d = 0; d < 6; ++d) {
      for (int s = 0; s < 27; ++s) {
        const glm::ivec3 t = o + glm::ivec3(s % 3, (s / 3) % 3, s / 9);
        check(glm::vec3(g.dir[std::size_t(d)].at(t)), interiorSample(g, level, p, s, d), "interior", level, n, s, d);
      }
    }
    const glm::vec3 xp(g.dir[0].at(o + 1)), xn(g.dir[1].at(o + 1));
    if (glm::length(xp - xn) > 0.05f * glm::length(xp + xn) + 1e-3f) ++anisotropic;
    ++interior;
  }
  std::printf("[radiance] %zu leaves (27 colours each), %zu interior nodes (27 samples x 6 "
              "directions each); worst error %.2f of its tolerance; %zu interior nodes with X+ and "
              "X- differing by over 5%%\n",
              leaves, interior, double(worst), anisotropic);
  CHECK(leaves == v.octree.occupied()[std::size_t(L)]);
  CHECK(interior > 0);
  CHECK(emitted > 0.0);  // the light's voxels emit
  CHECK(bad == 0);
  CHECK(anisotropic > 0);  // front-to-back integration makes the directions differ

  // Duplicated border samples are equal across neighbouring nodes, in all six directions: at
  // the leaves through the in-place transfer, above because each node computes its shared
  // samples from the same lattice points in the same order.
  std::size_t pairs = 0, unequal = 0;
  for (int level = 1; level <= L; ++level) for (const auto& [k, n] : g.at[std::size_t(level)]) {
    const glm::ivec3 p(shared::svoUnpackPosition(k));
    const glm::ivec3 next = g.brick(level, p + glm::ivec3(1, 0, 0));
    if (next.x < 0) continue;
    for (int j = 0; j < 3; ++j) {
      for (int l = 0; l < 3; ++l) {
        ++pairs;
        for (int d = 0; d < 6; ++d) {
          const glm::vec3 a = g.radiance(level, d, origin(nodes[n]) + glm::ivec3(2, j, l));
          const glm::vec3 b = g.radiance(level, d, next + glm::ivec3(0, j, l));
          unequal += a == b ? 0 : 1;
        }
      }
    }
  }
  std::printf("[radiance] %zu duplicated face samples between x neighbours (all levels), %zu unequal\n", pairs, unequal);
  CHECK(pairs > 0);
  CHECK(unequal == 0);
}
