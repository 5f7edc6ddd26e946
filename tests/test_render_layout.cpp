// LightParams (shaders/shared/light_params.h) has the same std140 layout in C++ and in the
// direct-lighting shader: offsets read back from the linked program.
#include <catch2/catch.hpp>

#include <cstddef>

#include "GlTestContext.h"
#include "shared/light_params.h"

using namespace svo;

TEST_CASE("render: LightParams has the same std140 layout in C++ and GLSL",
          "[gl][render][layout]") {
  using shared::LightParams;
  for (const char* type : {"0", "1", "2"}) {
    gl::Program p = test::shaderLibrary().build("direct_light", {"render/direct_light.comp"},
                                                {{"SVO_LIGHT_TYPE", type}});
    const GLuint block = glGetProgramResourceIndex(p.id(), GL_UNIFORM_BLOCK, "LightBlock");
    REQUIRE(block != GL_INVALID_INDEX);
    const GLenum sizeProperty = GL_BUFFER_DATA_SIZE;
    GLint size = 0;
    glGetProgramResourceiv(p.id(), GL_UNIFORM_BLOCK, block, 1, &sizeProperty, 1, nullptr, &size);
    CHECK(size == GLint(sizeof(LightParams)));
    const struct {
      const char* name;
      std::size_t offset;
    } members[] = {
        {"light.viewProjection", offsetof(LightParams, viewProjection)},
        {"light.position", offsetof(LightParams, position)},
        {"light.direction", offsetof(LightParams, direction)},
        {"light.radiantColor", offsetof(LightParams, radiantColor)},
        {"light.spotCos", offsetof(LightParams, spotCos)},
        {"light.depthRange", offsetof(LightParams, depthRange)},
        {"light.shadowParams", offsetof(LightParams, shadowParams)},
        {"light.type", offsetof(LightParams, type)},
        {"light.shadows", offsetof(LightParams, shadows)},
    };
    for (const auto& m : members) {
      INFO("SVO_LIGHT_TYPE " << type << ": " << m.name);
      const GLuint index = glGetProgramResourceIndex(p.id(), GL_UNIFORM, m.name);
      // A member the shader does not use may be dropped; every one here is used.
      REQUIRE(index != GL_INVALID_INDEX);
      const GLenum offsetProperty = GL_OFFSET;
      GLint offset = -1;
      glGetProgramResourceiv(p.id(), GL_UNIFORM, index, 1, &offsetProperty, 1, nullptr, &offset);
      CHECK(offset == GLint(m.offset));
    }
  }
}
