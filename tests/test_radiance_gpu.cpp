// The radiance pool: leaf radiance from emission, the in-place border transfer, and the
// directional mipmap, each against a CPU computation from the GPU's own inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "GlTestContext.h"
#include "gi/RadiancePool.h"
#include "octree/OctreePipeline.h"
#include "scene/SceneLoader.h"
#include "scene/TriangleSoup.h"
#include "shared/brick.h"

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

// The shader's lattice lookup (lib/brick_lattice.glsl), on the CPU.
glm::ivec3 latticeTexel(const std::array<glm::ivec3, 8>& child, glm::ivec3 a) {
  const glm::ivec3 lo = glm::ivec3(glm::greaterThanEqual(a, glm::ivec3(3)));
  const glm::ivec3 hi = glm::ivec3(glm::greaterThanEqual(a, glm::ivec3(2)));
  for (int cz = lo.z; cz <= hi.z; ++cz)
    for (int cy = lo.y; cy <= hi.y; ++cy)
      for (int cx = lo.x; cx <= hi.x; ++cx) {
        const glm::ivec3 o = child[std::size_t(cx | (cy << 1) | (cz << 2))];
        if (o.x >= 0) return o + a - 2 * glm::ivec3(cx, cy, cz);
      }
  return glm::ivec3(-1);
}

bool inside(glm::ivec3 a) { return glm::all(glm::greaterThanEqual(a, glm::ivec3(0))) && glm::all(glm::lessThanEqual(a, glm::ivec3(4))); }

float latticeWeight(int d) { return d == 0 ? 0.5f : 0.25f; }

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
  static OctreePipeline pipeline(test::shaderLibrary());
  static RadianceBuilder builder(test::shaderLibrary());
  const Scene scene = loadDefaultScene();
  const int depth = 5;
  const TriangleSoup soup = flatten(scene);
  const GpuGeometry geometry(scene, soup);
  Profiler profiler(false);
  SparseVoxels v = pipeline.build(geometry, makeGrid(scene, depth), VoxelMode::Conservative, profiler);
  RadiancePool radiance;
  RadianceBuilder::prepare(v.octree, radiance);
  builder.run(v.octree, radiance, profiler);

  const glm::uvec3 size = radiance.texels();
  std::array<Volume, 6> dir;
  for (std::size_t d = 0; d < 6; ++d) dir[d] = download(radiance.directions[d], size);
  const Volume emission = download(v.octree.bricks.textures.emission, size);
  const Volume opacity = download(v.octree.bricks.textures.opacity, size);
  const std::vector<shared::OctreeNode> nodes = v.octree.downloadNodes();

  {
    // Leaves are isotropic: all six directions equal at every sample, borders included.
    std::size_t differ = 0, total = 0;
    for (const Octree::TileRange& r : v.octree.levelRanges[std::size_t(depth)]) {
      for (std::uint32_t n = r.start * 8; n < (r.start + r.count) * 8; ++n) {
        if (!content(nodes[n])) continue;
        for (int s = 0; s < 27; ++s) {
          const glm::ivec3 t = origin(nodes[n]) + glm::ivec3(s % 3, (s / 3) % 3, s / 9);
          ++total;
          for (std::size_t d = 1; d < 6; ++d) {
            if (dir[d].at(t) != dir[0].at(t)) {
              ++differ;
              break;
            }
          }
        }
      }
    }
    std::printf("[radiance] %zu of %zu leaf samples differ across the six directions\n", differ,
                total);
    CHECK(total > 0);
    CHECK(differ == 0);
  }
  std::size_t leaves = 0, interior = 0, bad = 0, anisotropic = 0;
  float worst = 0.0f;
  double emitted = 0.0;
  for (int level = 1; level <= depth; ++level) {
    for (const Octree::TileRange& r : v.octree.levelRanges[std::size_t(level)]) {
      for (std::uint32_t n = r.start * 8; n < (r.start + r.count) * 8; ++n) {
        const shared::OctreeNode& node = nodes[n];
        if (!content(node)) continue;
        const glm::ivec3 o = origin(node);
        if (level == depth) {
          // Leaf: the centre sample is the leaf's own emission (no light injected here).
          const glm::vec3 e(emission.at(o + 1));
          emitted += e.x;
          for (std::size_t d = 0; d < 6; ++d) {
            const bool ok = close(glm::vec3(dir[d].at(o + 1)), e, &worst);
            if (!ok && bad < 5) {
              const glm::vec3 g(dir[d].at(o + 1));
              std::printf("  leaf %u direction %zu: gpu %g %g %g, cpu %g %g %g\n", n, d, double(g.x),
                          double(g.y), double(g.z), double(e.x), double(e.y), double(e.z));
            }
            bad += ok ? 0 : 1;
          }
          ++leaves;
          continue;
        }
        std::array<glm::ivec3, 8> child;
        const std::uint32_t tile = node.child & SVO_NODE_CHILD_MASK;
        for (std::uint32_t c = 0; c < 8; ++c) {
          child[c] = content(nodes[tile * 8 + c]) ? origin(nodes[tile * 8 + c]) : glm::ivec3(-1);
        }
        // The centre sample (lattice point 2, 2, 2), which the border transfer leaves alone.
        const glm::ivec3 centre(2);
        for (int d = 0; d < 6; ++d) {
          const int axis = d / 2, u = (axis + 1) % 3, w = (axis + 2) % 3;
          const bool negative = (d & 1) != 0;
          glm::vec3 sum(0.0f);
          float total = 0.0f;
          for (int du = -1; du <= 1; ++du) {
            for (int dv = -1; dv <= 1; ++dv) {
              glm::ivec3 base = centre;
              base[u] += du;
              base[w] += dv;
              glm::ivec3 below = base, above = base;
              below[axis] -= 1;
              above[axis] += 1;
              const auto value = [&](glm::ivec3 a) {
                const glm::ivec3 t = latticeTexel(child, a);
                return t.x < 0 ? glm::vec4(0.0f)
                               : glm::vec4(glm::vec3(dir[std::size_t(d)].at(t)), opacity.at(t)[axis]);
              };
              const glm::vec4 r0 = value(base);
              const glm::vec4 rm = inside(below) ? value(below) : r0;
              const glm::vec4 rp = inside(above) ? value(above) : r0;
              const glm::vec4 h1 = 0.5f * (rm + r0), h2 = 0.5f * (r0 + rp);
              const glm::vec3 composed = negative ? glm::vec3(h2) + (1.0f - h2.w) * glm::vec3(h1)
                                                  : glm::vec3(h1) + (1.0f - h1.w) * glm::vec3(h2);
              sum += latticeWeight(du) * latticeWeight(dv) * composed;
              total += latticeWeight(du) * latticeWeight(dv);
            }
          }
          const bool ok = close(glm::vec3(dir[std::size_t(d)].at(o + 1)), sum / total, &worst);
          if (!ok && bad < 5) {
            const glm::vec3 g(dir[std::size_t(d)].at(o + 1)), c = sum / total;
            std::printf("  level %d node %u direction %d: gpu %g %g %g, cpu %g %g %g\n", level, n, d,
                        double(g.x), double(g.y), double(g.z), double(c.x), double(c.y), double(c.z));
          }
          bad += ok ? 0 : 1;
        }
        const glm::vec3 xp(dir[0].at(o + 1)), xn(dir[1].at(o + 1));
        if (glm::length(xp - xn) > 0.05f * glm::length(xp + xn) + 1e-3f) ++anisotropic;
        ++interior;
      }
    }
  }
  std::printf("[radiance] %zu leaves, %zu interior nodes x 6 directions; worst error %.2f of "
              "its tolerance; %zu interior nodes with X+ and X- differing by over 5%%\n",
              leaves, interior, double(worst), anisotropic);
  CHECK(leaves == v.octree.occupied[std::size_t(depth)]);
  CHECK(interior > 0);
  CHECK(emitted > 0.0);  // the light's voxels emit
  CHECK(bad == 0);
  CHECK(anisotropic > 0);  // front-to-back integration makes the directions differ

  // Duplicated border samples are equal across neighbouring leaves (in-place transfer).
  std::size_t pairs = 0, unequal = 0;
  std::vector<int> leafAt(std::size_t(1) << (3 * depth), -1);
  // Locate leaves by walking down from the root tile.
  std::vector<std::pair<std::uint32_t, glm::ivec3>> frontier;
  for (std::uint32_t c = 0; c < 8; ++c) frontier.push_back({c, glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1)});
  for (int level = 1; level < depth; ++level) {
    std::vector<std::pair<std::uint32_t, glm::ivec3>> next;
    for (auto [n, p] : frontier) {
      if ((nodes[n].child & SVO_NODE_SUBDIVIDE) == 0u) continue;
      const std::uint32_t tile = nodes[n].child & SVO_NODE_CHILD_MASK;
      for (std::uint32_t c = 0; c < 8; ++c) next.push_back({tile * 8 + c, 2 * p + glm::ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1)});
    }
    frontier = std::move(next);
  }
  const int R = 1 << depth;
  for (auto [n, p] : frontier) {
    if ((nodes[n].child & SVO_NODE_LEAF) != 0u) leafAt[std::size_t(p.x + R * (p.y + R * p.z))] = int(n);
  }
  for (auto [n, p] : frontier) {
    if ((nodes[n].child & SVO_NODE_LEAF) == 0u || p.x + 1 >= R) continue;
    const int m = leafAt[std::size_t(p.x + 1 + R * (p.y + R * p.z))];
    if (m < 0) continue;
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        ++pairs;
        const glm::vec4 a = dir[0].at(origin(nodes[n]) + glm::ivec3(2, j, k));
        const glm::vec4 b = dir[0].at(origin(nodes[std::size_t(m)]) + glm::ivec3(0, j, k));
        unequal += a == b ? 0 : 1;
      }
    }
  }
  std::printf("[radiance] %zu duplicated face samples between x neighbours, %zu unequal\n", pairs, unequal);
  CHECK(pairs > 0);
  CHECK(unequal == 0);
}
