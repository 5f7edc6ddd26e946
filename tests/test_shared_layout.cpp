// The headers in shaders/shared compile as C++ and as GLSL; these tests check that both
// sides agree on layouts (offsets and strides read back from the linked programs) and on the
// results of the shared functions.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <random>

#include "GlTestContext.h"
#include "TestMeshes.h"
#include "gl/GlError.h"
#include "shared/bindings.h"
#include "shared/tri_box_overlap.h"
#include "shared/voxel_fragment.h"
#include "shared/voxelize_params.h"
#include "voxelize/Grid.h"

using namespace svo;

namespace {

GLint resourceValue(GLuint program, GLenum interface, const char* name, GLenum property) {
  const GLuint index = glGetProgramResourceIndex(program, interface, name);
  REQUIRE(index != GL_INVALID_INDEX);
  GLint value = -1;
  glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &value);
  return value;
}

}  // namespace

TEST_CASE("VoxelFragment has the same std430 layout in C++ and GLSL", "[gl][layout]") {
  gl::Program p =
      test::shaderLibrary().build("voxelize", {"voxelize.vert", "voxelize.geom", "voxelize.frag"});
  using shared::VoxelFragment;
  CHECK(resourceValue(p.id(), GL_BUFFER_VARIABLE, "fragments[0].position", GL_OFFSET) ==
        offsetof(VoxelFragment, position));
  CHECK(resourceValue(p.id(), GL_BUFFER_VARIABLE, "fragments[0].albedo", GL_OFFSET) ==
        offsetof(VoxelFragment, albedo));
  CHECK(resourceValue(p.id(), GL_BUFFER_VARIABLE, "fragments[0].normal", GL_OFFSET) ==
        offsetof(VoxelFragment, normal));
  CHECK(resourceValue(p.id(), GL_BUFFER_VARIABLE, "fragments[0].emission", GL_OFFSET) ==
        offsetof(VoxelFragment, emission));
  CHECK(resourceValue(p.id(), GL_BUFFER_VARIABLE, "fragments[0].position",
                      GL_TOP_LEVEL_ARRAY_STRIDE) == sizeof(VoxelFragment));
}

TEST_CASE("VoxelizeParams has the same std140 layout in C++ and GLSL", "[gl][layout]") {
  gl::Program p =
      test::shaderLibrary().build("voxelize", {"voxelize.vert", "voxelize.geom", "voxelize.frag"});
  using shared::VoxelizeParams;
  CHECK(resourceValue(p.id(), GL_UNIFORM_BLOCK, "VoxelizeParamsBlock", GL_BUFFER_DATA_SIZE) ==
        sizeof(VoxelizeParams));
  const struct {
    const char* name;
    std::size_t offset;
  } members[] = {
      {"params.gridOriginScale", offsetof(VoxelizeParams, gridOriginScale)},
      {"params.albedo", offsetof(VoxelizeParams, albedo)},
      {"params.emission", offsetof(VoxelizeParams, emission)},
      {"params.resolution", offsetof(VoxelizeParams, resolution)},
      {"params.mode", offsetof(VoxelizeParams, mode)},
      {"params.capacity", offsetof(VoxelizeParams, capacity)},
      {"params.writeFragments", offsetof(VoxelizeParams, writeFragments)},
      {"params.firstTriangle", offsetof(VoxelizeParams, firstTriangle)},
  };
  for (const auto& m : members) {
    INFO(m.name);
    CHECK(resourceValue(p.id(), GL_UNIFORM, m.name, GL_OFFSET) == GLint(m.offset));
  }
}

TEST_CASE("shared functions give the same results in C++ and GLSL", "[gl][layout]") {
  gl::Program p = test::shaderLibrary().build("test.shared_layout", {"test/shared_layout.comp"});
  struct Case {
    glm::vec4 a, b, c, voxel;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(0.0f, 8.0f);
  std::uniform_real_distribution<float> jitter(-1.5f, 1.5f);
  std::vector<Case> cases;
  for (int i = 0; i < 4096; ++i) {
    glm::vec3 base(coord(rng), coord(rng), coord(rng));
    const float mode = float(i % 2);
    Case c{glm::vec4(base, mode),
           glm::vec4(base + glm::vec3(jitter(rng), jitter(rng), jitter(rng)), 0),
           glm::vec4(base + glm::vec3(jitter(rng), jitter(rng), jitter(rng)), 0),
           glm::vec4(glm::floor(base + glm::vec3(jitter(rng), jitter(rng), jitter(rng))), 0)};
    cases.push_back(c);
  }
  // Ties: an icosphere around the origin in its fitted 256^3 grid, whose vertices on the
  // planes x, y, z = 0 lie on the grid's centre planes (a vertex on a voxel face or edge; the
  // rounding of the exact test decides). The 27 voxels around each vertex, both modes. Mesa
  // reassociated the edge tests of the header before it was `precise` and flipped 3 of these.
  const auto sphere = test::icosphere(3, glm::vec3(0.0f), 1.0f);
  const Grid grid = makeGrid(test::sceneFromTriangles(sphere), 8);
  const std::vector<glm::vec3> g = toGridSpace(sphere, grid);
  const std::size_t random = cases.size();
  for (std::size_t t = 0; t < g.size(); t += 3) {
    for (std::size_t k = 0; k < 3; ++k) {
      const glm::ivec3 v(glm::floor(g[t + k]));
      for (int z = v.z - 1; z <= v.z + 1; ++z)
        for (int y = v.y - 1; y <= v.y + 1; ++y)
          for (int x = v.x - 1; x <= v.x + 1; ++x)
            for (float mode : {0.0f, 1.0f}) {
              cases.push_back({glm::vec4(g[t], mode), glm::vec4(g[t + 1], 0),
                               glm::vec4(g[t + 2], 0), glm::vec4(float(x), float(y), float(z), 0)});
            }
    }
  }
  while (cases.size() % 64 != 0) cases.push_back(cases.front());
  std::vector<glm::vec4> colours;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 1024; ++i) colours.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));

  gl::Buffer in("test.cases", cases.size() * sizeof(Case), cases.data());
  gl::Buffer out("test.results", cases.size() * 4);
  gl::Buffer col("test.colours", colours.size() * sizeof(glm::vec4), colours.data());
  gl::Buffer packed("test.packed", colours.size() * sizeof(shared::VoxelFragment));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TEST_INPUTS, in.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TEST_RESULTS, out.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TEST_COLOURS, col.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_TEST_PACKED, packed.id());
  p.use();
  glUniform1ui(p.uniform("caseCount"), GLuint(cases.size()));
  glUniform1ui(p.uniform("colourCount"), GLuint(colours.size()));
  glDispatchCompute(GLuint(cases.size() / 64), 1, 1);  // cases.size() % 64 == 0
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::checkErrors("test.shared_layout");

  const auto gpu = out.read<std::uint32_t>(cases.size());
  // The same decision, case for case: the header is `precise` and spells out its dot
  // products, so the GLSL build rounds every step as the C++ build does.
  std::size_t mismatches = 0, overlaps = 0, tieOverlaps = 0, ties = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const glm::vec3 a(c.a), b(c.b), cc(c.c);
    const VoxelMode mode = VoxelMode(std::uint32_t(c.a.w));
    const auto s = shared::svoTriBoxSetup(a, b, cc, 0.0f, 1.0f, std::uint32_t(mode));
    const std::uint32_t cpu = shared::svoTriBoxOverlap(s, glm::vec3(c.voxel));
    (i < random ? overlaps : tieOverlaps) += cpu;
    if (i >= random && cpu != 0 &&
        !triangleTouchesVoxel(a, b, cc, glm::ivec3(c.voxel), mode, -1e-5f)) {
      ++ties;
    }
    if (cpu != gpu[i]) {
      if (mismatches < 5) {
        UNSCOPED_INFO("case " << i << ": C++ " << cpu << ", GLSL " << gpu[i]);
      }
      ++mismatches;
    }
  }
  std::printf("[shared overlap] %zu cases (%zu around a centred sphere, %zu of them overlaps, "
              "%zu ties), %zu C++/GLSL mismatches\n",
              cases.size(), cases.size() - random, tieOverlaps, ties, mismatches);
  CHECK(overlaps > 500);  // the random cases exercise both outcomes
  CHECK(overlaps < random - 500);
  CHECK(ties > 100);  // and the sphere's cases do contain ties
  CHECK(mismatches == 0);

  const auto frags = packed.read<shared::VoxelFragment>(colours.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const glm::vec4 c = colours[i];
    const std::uint32_t u = std::uint32_t(i);
    INFO(i);
    CHECK(frags[i].position ==
          shared::svoPackPosition(glm::uvec3(u % 1024u, (u * 7u) % 1024u, (u * 13u) % 1024u)));
    CHECK(frags[i].albedo == shared::packUnorm4x8(c));
    // Packing may differ by one unit of rounding between drivers and glm.
    const glm::vec4 nGpu = shared::unpackSnorm4x8(frags[i].normal);
    const glm::vec3 nRef = glm::normalize(glm::vec3(c) - 0.5f);
    CHECK(glm::length(glm::vec3(nGpu) - nRef) < 0.02f);
    const glm::vec3 eGpu = shared::svoUnpackRgb9e5(frags[i].emission);
    const glm::vec3 eCpu = shared::svoUnpackRgb9e5(shared::svoPackRgb9e5(glm::vec3(c) * 100.0f));
    const float maxC = std::max(c.x, std::max(c.y, c.z)) * 100.0f;
    CHECK(glm::length(eGpu - eCpu) <= maxC / 256.0f);
    CHECK(glm::length(eCpu - glm::vec3(c) * 100.0f) <= maxC / 256.0f);
  }
}
