// The mipmap and the border transfer of every level against the CPU reference bricks
// (ReferenceBricks): leaf means, border averages over the nodes sharing a sample, the
// [1 2 1]/4 Gaussian over the children's 5x5x5 lattice, directional opacity composed front
// to back. Every attribute, every sample of every brick.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "GlTestContext.h"
#include "OctreeTestUtil.h"
#include "octree/ReferenceBricks.h"
#include "octree/ReferenceOctree.h"
#include "scene/SceneLoader.h"
#include "shared/brick.h"

using namespace svo;

namespace {

std::vector<float> readTexture(const gl::Texture& t, glm::uvec3 size) {
  std::vector<float> out(std::size_t(size.x) * size.y * size.z * 4);
  glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
  return out;
}

void checkMipmap(const Scene& scene, int depth, const char* name) {
  test::Built b = test::buildOnGpu(scene, depth);
  test::buildBricksOnGpu(b);
  const ReferenceOctree ref(b.fragments, depth);
  const ReferenceBricks cpu(ref);

  const BrickPool& pool = b.octree.bricks;
  const glm::uvec3 size = pool.texels();
  const std::vector<float> gpu[4] = {
      readTexture(pool.textures.albedo, size), readTexture(pool.textures.normal, size),
      readTexture(pool.textures.emission, size), readTexture(pool.textures.opacity, size)};
  const char* names[4] = {"albedo", "normal", "emission", "opacity"};
  const auto nodes = b.octree.downloadNodes();
  const auto where = test::locateNodes(nodes);
  double maxErr[4] = {0, 0, 0, 0};
  std::size_t compared = 0, missing = 0, differing = 0, anisotropic = 0;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const int l = where[n].level;
    if (l < 1 || (nodes[n].child & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) == 0) continue;
    const ReferenceBrickLevel& level = cpu.level(l);
    const std::uint32_t k = shared::svoPackPosition(glm::uvec3(where[n].position));
    const ReferenceBrick* expected[4] = {nullptr, nullptr, nullptr, nullptr};
    const std::unordered_map<std::uint32_t, ReferenceBrick>* maps[4] = {
        &level.albedo, &level.normal, &level.emission, &level.opacity};
    bool found = true;
    for (int a = 0; a < 4; ++a) {
      auto it = maps[a]->find(k);
      found = found && it != maps[a]->end();
      if (it != maps[a]->end()) expected[a] = &it->second;
    }
    if (!found) {
      ++missing;
      continue;
    }
    const glm::uvec3 origin = shared::svoUnpackBrick(nodes[n].brick) * 3u;
    for (int t = 0; t < 27; ++t) {
      const glm::uvec3 at = origin + glm::uvec3(t % 3, (t / 3) % 3, t / 9);
      const std::size_t i = ((std::size_t(at.z) * size.y + at.y) * size.x + at.x) * 4;
      for (int a = 0; a < 4; ++a) {
        for (int c = 0; c < 4; ++c) {
          const double e = (*expected[a])[std::size_t(t)][c];
          // RGBA8 values differ by whole units; emission (half float) relative to its size.
          const double err = a == 2 ? std::abs(gpu[a][i + c] - e) / std::max(1.0, std::abs(e))
                                    : std::abs(gpu[a][i + c] - e);
          maxErr[a] = std::max(maxErr[a], err);
          differing += err > (a == 2 ? 1e-3 : 0.5 / 255.0);
        }
      }
      if (l < depth && std::abs(gpu[3][i] - gpu[3][i + 1]) > 8.0 / 255.0) ++anisotropic;
      ++compared;
    }
  }
  std::printf("[mipmap %s %d^3] %zu samples x 4 attributes compared over %d levels; max error:",
              name, 1 << depth, compared, depth);
  for (int a = 0; a < 4; ++a) std::printf(" %s %.5f", names[a], maxErr[a]);
  std::printf(
      "; %zu of %zu values differ; %zu interior samples with direction-dependent "
      "opacity\n",
      differing, compared * 16, anisotropic);
  CHECK(missing == 0);
  CHECK(compared > 1000);
  // Both sides round to the pool's formats after every step; a sum that lands on a rounding
  // tie may round one unit differently (and, at most, carry into the next level).
  CHECK(maxErr[0] <= 1.0 / 255.0 + 1e-6);
  CHECK(maxErr[1] <= 1.0 / 255.0 + 1e-6);
  CHECK(maxErr[2] <= 4e-3);  // a few half-float steps (2^-11 each), compounded over levels
  CHECK(maxErr[3] <= 1.0 / 255.0 + 1e-6);
  CHECK(double(differing) <= 1e-3 * double(compared * 16));
  CHECK(anisotropic > 0);  // walls block more light across than along them
}

}  // namespace

TEST_CASE("mipmapped bricks equal the CPU reference on every level: Cornell box 32^3",
          "[gl][mipmap]") {
  checkMipmap(loadDefaultScene(), 5, "cornell-box (default)");
}

TEST_CASE("mipmapped bricks equal the CPU reference on every level: bunny 64^3", "[gl][mipmap]") {
  checkMipmap(
      loadScene(std::filesystem::path(SVO_SHARED_SCENES_DIR) / "bunny" / "stanford-bunny.obj"), 6,
      "bunny");
}
