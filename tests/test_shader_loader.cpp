// The shader loader: #include, defines, #version, and errors as file:line with the source.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "GlTestContext.h"
#include "gl/ShaderLoader.h"

using namespace svo;
namespace fs = std::filesystem;

namespace {

struct TempShaderDir {
  fs::path root;
  TempShaderDir() {
    root = fs::temp_directory_path() / ("svo-shaders-" + std::to_string(::getpid()));
    fs::create_directories(root / "lib");
  }
  ~TempShaderDir() { fs::remove_all(root); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(root / name) << text;
  }
};

}  // namespace

TEST_CASE("includes resolve once, defines and #version are prepended", "[gl][shaders]") {
  test::glContext();
  TempShaderDir dir;
  dir.write("lib/a.glsl", "#include \"b.glsl\"\nfloat a() { return b() + VALUE; }\n");
  dir.write("lib/b.glsl", "float b() { return 1.0; }\n");
  dir.write("main.comp",
            "#include \"lib/a.glsl\"\n#include \"lib/b.glsl\"\nlayout(local_size_x = 1) in;\n"
            "layout(std430, binding = 0) buffer Out { float v; };\nvoid main() { v = a(); }\n");
  gl::ShaderLibrary lib(dir.root);
  const gl::ResolvedSource src = lib.resolve("main.comp", {{"VALUE", "2.0"}});
  CHECK(src.text.rfind("#version 450", 0) == 0);
  CHECK_THAT(src.text, Catch::Contains("#define VALUE 2.0"));
  CHECK(src.files.size() == 3);
  // b.glsl is included twice but appears once.
  const auto first = src.text.find("float b()");
  CHECK(first != std::string::npos);
  CHECK(src.text.find("float b()", first + 1) == std::string::npos);

  gl::Program p = lib.build("test.include", {"main.comp"}, {{"VALUE", "2.0"}});
  gl::Buffer out("test.out", 4);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, out.id());
  p.use();
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  CHECK(out.read<float>(1)[0] == 3.0f);
}

TEST_CASE("compile errors are reported as file:line with the source line", "[gl][shaders]") {
  test::glContext();
  TempShaderDir dir;
  dir.write("lib/bad.glsl",
            "float ok() { return 1.0; }\nfloat broken() { return undefined_name; }\n");
  dir.write("bad.comp",
            "layout(local_size_x = 1) in;\n#include \"lib/bad.glsl\"\nvoid main() {}\n");
  gl::ShaderLibrary lib(dir.root);
  try {
    (void)lib.build("test.bad", {"bad.comp"});
    FAIL("no exception");
  } catch (const gl::ShaderError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("bad.glsl:2:"));
    CHECK_THAT(what, Catch::Contains("undefined_name"));
    CHECK_THAT(what, Catch::Contains("2 | float broken()"));
  }
}

TEST_CASE("missing includes, missing files and #version are errors", "[gl][shaders]") {
  test::glContext();
  TempShaderDir dir;
  dir.write("inc.comp",
            "layout(local_size_x = 1) in;\n\n#include \"lib/nope.glsl\"\nvoid main() {}\n");
  dir.write("ver.comp", "#version 430\nvoid main() {}\n");
  dir.write("lib/cycle.glsl", "#include \"cycle2.glsl\"\n");
  dir.write("lib/cycle2.glsl", "#include \"cycle.glsl\"\n");
  dir.write("cyc.comp", "#include \"lib/cycle.glsl\"\n");
  gl::ShaderLibrary lib(dir.root);
  CHECK_THROWS_WITH(lib.resolve("inc.comp", {}),
                    Catch::Contains("inc.comp:3") && Catch::Contains("nope.glsl"));
  CHECK_THROWS_WITH(lib.resolve("missing.comp", {}), Catch::Contains("missing.comp"));
  CHECK_THROWS_WITH(lib.resolve("ver.comp", {}), Catch::Contains("ver.comp:1"));
  CHECK_THROWS_WITH(lib.resolve("cyc.comp", {}), Catch::Contains("cycle"));
  CHECK_THROWS_AS(gl::stageFromExtension("x.txt"), gl::ShaderError);
  CHECK_THROWS_AS(gl::ShaderLibrary(dir.root / "absent"), gl::ShaderError);
}

TEST_CASE("every pass shader in shaders/ compiles", "[gl][shaders]") {
  const gl::ShaderLibrary& lib = test::shaderLibrary();
  CHECK_NOTHROW(lib.build("voxelize", {"voxelize.vert", "voxelize.geom", "voxelize.frag"}));
}
