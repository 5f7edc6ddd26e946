// The mipmap and the border transfer of every level against a CPU computation of the same
// definition: leaf means, border averages over the nodes sharing a sample, the [1 2 1]/4
// Gaussian over the children's 5x5x5 lattice, and directional opacity composed front to back.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unordered_map>

#include "GlTestContext.h"
#include "OctreeTestUtil.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "shared/brick.h"

using namespace svo;

namespace {

using Brick = std::array<glm::vec4, 27>;
using Level = std::unordered_map<std::uint32_t, Brick>;  // packed cell position -> samples

struct Samples {
  Level albedo;
  Level opacity;
};

glm::vec4 q8(glm::vec4 v) {
  return glm::round(glm::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
}
int index(glm::ivec3 s) {
  return s.x + 3 * s.y + 9 * s.z;
}
std::uint32_t key(glm::ivec3 p) {
  return shared::svoPackPosition(glm::uvec3(p));
}

// The border transfer of one level: every sample becomes the mean over the nodes sharing it.
Samples transfer(const Samples& own) {
  Samples out;
  for (const Level* src : {&own.albedo, &own.opacity}) {
    Level& dst = src == &own.albedo ? out.albedo : out.opacity;
    for (const auto& [k, brick] : *src) {
      const glm::ivec3 p(shared::svoUnpackPosition(k));
      Brick b{};
      for (int s = 0; s < 27; ++s) {
        const glm::ivec3 o = glm::ivec3(s % 3, (s / 3) % 3, s / 9) - 1;
        const glm::ivec3 own3 = glm::ivec3(glm::lessThan(o, glm::ivec3(0)));
        glm::vec4 sum(0.0f);
        int members = 0;
        for (int g = 0; g < 8; ++g) {
          const glm::ivec3 beta(g & 1, (g >> 1) & 1, (g >> 2) & 1);
          if (glm::any(glm::greaterThan(beta, glm::abs(o)))) continue;
          ++members;
          const glm::ivec3 delta = beta - own3;
          const glm::ivec3 q = p + delta;
          if (glm::any(glm::lessThan(q, glm::ivec3(0)))) continue;
          auto it = src->find(key(q));
          if (it == src->end()) continue;
          sum += it->second[std::size_t(index(o - 2 * delta + 1))];
        }
        b[std::size_t(s)] = q8(sum / float(members));
      }
      dst[k] = b;
    }
  }
  return out;
}

// The mipmap of one level from the final values of the level below.
Samples mipmap(const Samples& below, const std::vector<std::uint32_t>& cells) {
  auto lattice = [&](const Level& level, glm::ivec3 p, glm::ivec3 a) {
    const glm::ivec3 lo(glm::greaterThanEqual(a, glm::ivec3(3)));
    const glm::ivec3 hi(glm::greaterThanEqual(a, glm::ivec3(2)));
    for (int cz = lo.z; cz <= hi.z; ++cz)
      for (int cy = lo.y; cy <= hi.y; ++cy)
        for (int cx = lo.x; cx <= hi.x; ++cx) {
          const glm::ivec3 c(cx, cy, cz);
          auto it = level.find(key(2 * p + c));
          if (it != level.end()) return it->second[std::size_t(index(a - 2 * c))];
        }
    return glm::vec4(0.0f);
  };
  auto w = [](int d) { return d == 0 ? 0.5f : 0.25f; };
  Samples out;
  for (std::uint32_t k : cells) {
    const glm::ivec3 p(shared::svoUnpackPosition(k));
    Brick albedo{}, opacity{};
    for (int s = 0; s < 27; ++s) {
      const glm::ivec3 centre = 2 * glm::ivec3(s % 3, (s / 3) % 3, s / 9);
      glm::vec4 a(0.0f);
      float o = 0.0f, total = 0.0f;
      for (int n = 0; n < 27; ++n) {
        const glm::ivec3 d = glm::ivec3(n % 3, (n / 3) % 3, n / 9) - 1;
        const glm::ivec3 at = centre + d;
        if (glm::any(glm::lessThan(at, glm::ivec3(0))) ||
            glm::any(glm::greaterThan(at, glm::ivec3(4))))
          continue;
        const float wt = w(d.x) * w(d.y) * w(d.z);
        a += wt * lattice(below.albedo, p, at);
        o += wt * lattice(below.opacity, p, at).w;
        total += wt;
      }
      glm::vec3 dir(0.0f), dirTotal(0.0f);
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (int du = -1; du <= 1; ++du)
          for (int dv = -1; dv <= 1; ++dv) {
            glm::ivec3 base = centre;
            base[u] += du;
            base[v] += dv;
            if (glm::any(glm::lessThan(base, glm::ivec3(0))) ||
                glm::any(glm::greaterThan(base, glm::ivec3(4))))
              continue;
            const float r0 = lattice(below.opacity, p, base)[axis];
            glm::ivec3 lo = base, hi = base;
            lo[axis] -= 1;
            hi[axis] += 1;
            const float rm = lo[axis] >= 0 ? lattice(below.opacity, p, lo)[axis] : r0;
            const float rp = hi[axis] <= 4 ? lattice(below.opacity, p, hi)[axis] : r0;
            const float a1 = 0.5f * (rm + r0), a2 = 0.5f * (r0 + rp);
            dir[axis] += w(du) * w(dv) * (a1 + (1.0f - a1) * a2);
            dirTotal[axis] += w(du) * w(dv);
          }
      }
      albedo[std::size_t(s)] = q8(a / total);
      opacity[std::size_t(s)] = q8(glm::vec4(dir / dirTotal, o / total));
    }
    out.albedo[k] = albedo;
    out.opacity[k] = opacity;
  }
  return out;
}

void checkMipmap(const Scene& scene, int depth, const char* name) {
  test::Built b = test::buildOnGpu(scene, depth);
  test::buildBricksOnGpu(b);
  const ReferenceOctree ref(b.fragments, depth);

  // CPU: leaves, then every level up.
  std::vector<Samples> cpu(std::size_t(depth) + 1);
  Samples own;
  for (const auto& leaf : ref.leaves()) {
    Brick a{}, o{};
    const glm::vec4 value = q8(glm::vec4(leaf.albedo * leaf.opacity, leaf.opacity));
    a.fill(value);
    o.fill(q8(glm::vec4(leaf.opacity)));
    own.albedo[leaf.position] = a;
    own.opacity[leaf.position] = o;
  }
  cpu[std::size_t(depth)] = transfer(own);
  for (int l = depth - 1; l >= 1; --l) {
    cpu[std::size_t(l)] = transfer(mipmap(cpu[std::size_t(l) + 1], ref.occupied(l)));
  }

  // GPU: read the pool and compare every brick of every level.
  const BrickPool& pool = b.octree.bricks;
  const glm::uvec3 size = pool.texels();
  const std::size_t texels = std::size_t(size.x) * size.y * size.z;
  std::vector<std::uint8_t> albedo(texels * 4), opacity(texels * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(pool.textures.albedo.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(albedo.size()),
                    albedo.data());
  glGetTextureImage(pool.textures.opacity.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    GLsizei(opacity.size()), opacity.data());
  const auto nodes = b.octree.downloadNodes();
  const auto where = test::locateNodes(nodes);
  std::vector<double> maxErr(std::size_t(depth) + 1, 0.0);
  std::size_t compared = 0, missing = 0, anisotropic = 0, differing = 0;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const int l = where[n].level;
    if (l < 1 || (nodes[n].child & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) == 0) continue;
    const Samples& s = cpu[std::size_t(l)];
    auto ia = s.albedo.find(key(where[n].position));
    auto io = s.opacity.find(key(where[n].position));
    if (ia == s.albedo.end() || io == s.opacity.end()) {
      ++missing;
      continue;
    }
    const glm::uvec3 origin = shared::svoUnpackBrick(nodes[n].brick) * 3u;
    for (int t = 0; t < 27; ++t) {
      const glm::uvec3 at = origin + glm::uvec3(t % 3, (t / 3) % 3, t / 9);
      const std::size_t i = ((std::size_t(at.z) * size.y + at.y) * size.x + at.x) * 4;
      for (int k = 0; k < 4; ++k) {
        differing += std::abs(albedo[i + k] / 255.0 - ia->second[std::size_t(t)][k]) > 0.5 / 255.0;
        differing += std::abs(opacity[i + k] / 255.0 - io->second[std::size_t(t)][k]) > 0.5 / 255.0;
        maxErr[std::size_t(l)] =
            std::max(maxErr[std::size_t(l)],
                     std::abs(albedo[i + k] / 255.0 - ia->second[std::size_t(t)][k]));
        maxErr[std::size_t(l)] =
            std::max(maxErr[std::size_t(l)],
                     std::abs(opacity[i + k] / 255.0 - io->second[std::size_t(t)][k]));
      }
      if (l < depth && std::abs(int(opacity[i]) - int(opacity[i + 1])) > 8) ++anisotropic;
      ++compared;
    }
  }
  std::printf("[mipmap %s %d^3] %zu samples compared over %d levels, max |gpu - cpu| per level:",
              name, 1 << depth, compared, depth);
  for (int l = 1; l <= depth; ++l) std::printf(" L%d %.4f", l, maxErr[std::size_t(l)]);
  std::printf(
      "; %zu of %zu values differ by a unit or more; %zu interior samples with "
      "direction-dependent opacity\n",
      differing, compared * 8, anisotropic);
  CHECK(double(differing) <= 1e-3 * double(compared * 8));  // rounding ties only
  CHECK(missing == 0);
  CHECK(compared > 1000);
  for (int l = 1; l <= depth; ++l) {
    INFO("level " << l);
    // Both sides round to RGBA8 after each step; a sum that lands on a rounding tie may
    // round one unit differently.
    CHECK(maxErr[std::size_t(l)] <= 1.0 / 255.0 + 1e-6);
  }
  CHECK(anisotropic > 0);  // walls along an axis block more light across than along them
}

}  // namespace

TEST_CASE("mipmapped bricks equal the CPU filter on every level: Cornell box 32^3",
          "[gl][mipmap]") {
  checkMipmap(loadDefaultScene(), 5, "cornell-box (default)");
}

TEST_CASE("mipmapped bricks equal the CPU filter on every level: bunny 64^3", "[gl][mipmap]") {
  checkMipmap(
      loadScene(std::filesystem::path(SVO_SHARED_SCENES_DIR) / "bunny" / "stanford-bunny.obj"), 6,
      "bunny");
}
