// The shader loader: #include, defines, #version, and errors as file:line with the source.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include "GlTestContext.h"
#include "gl/ShaderLoader.h"
#include "shared/dispatch.h"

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

// Every program the passes build, with the defines they build it with (the same lists as the
// passes' constructors), and every stage file under shaders/ in at least one of them: a new
// shader without an entry here fails the second check.
TEST_CASE("every pass shader in shaders/ compiles", "[gl][shaders]") {
  struct Program {
    std::vector<std::string> files;
    std::vector<gl::ShaderDefine> defines;
  };
  const std::vector<gl::ShaderDefine> dense{{"SVO_DENSE_STORE", "1"}}, list{{"SVO_NODE_LIST", "1"}};
  std::vector<Program> programs{
      {{"voxelize.vert", "voxelize.geom", "voxelize.frag"}, {}},
      {{"octree_count.comp"}, {}},
      {{"octree_flag.comp"}, {}},
      {{"octree_allocate.comp"}, {}},
      {{"octree_init.comp"}, {}},
      {{"octree_prepare.comp"}, {}},
      {{"octree_neighbours.comp"}, {}},
      {{"octree_restore.comp"}, {}},
      {{"brick_allocate.comp"}, {}},
      {{"brick_writer_accumulate.comp"}, {}},
      {{"brick_writer_resolve.comp"}, {}},
      {{"brick_writer_resolve.comp"}, list},
      {{"border_transfer.comp"}, {}},
      {{"border_transfer.comp"}, list},
      {{"mipmap.comp"}, {}},
      {{"mipmap.comp"}, list},
      {{"work_list.comp"}, {}},
      {{"dynamic_neighbours.comp"}, {}},
      {{"light_injection.comp"}, {}},
      {{"light_injection.comp"}, {{"SVO_CUBE", "1"}}},
      {{"light_injection.comp"}, dense},
      {{"light_injection.comp"}, {{"SVO_DENSE_STORE", "1"}, {"SVO_CUBE", "1"}}},
      {{"radiance_leaves.comp"}, {}},
      {{"radiance_mipmap.comp"}, {}},
      {{"cone_trace.comp"}, {}},
      {{"cone_trace.comp"}, dense},
      {{"cone_probe.comp"}, {}},
      {{"cone_probe.comp"}, dense},
      {{"dense_mark.comp"}, {}},
      {{"dense_slot.comp"}, {}},
      {{"dense_accumulate.comp"}, {}},
      {{"dense_resolve.comp"}, {}},
      {{"dense_occupancy.comp"}, {}},
      {{"dense_radiance.comp"}, {}},
      {{"dense_mipmap.comp"}, {}},
      {{"render/scene.vert", "render/shadow_map.frag"}, {}},
      {{"render/scene.vert", "render/gbuffer.frag"}, {}},
      {{"render/direct_light_init.comp"}, {}},
      {{"render/composite.comp"}, {}},
      {{"demo/view.vert", "demo/view.frag"}, {}},
      {{"demo/voxels.comp"}, {}},
      {{"demo/boxes.vert", "demo/boxes.frag"}, {}},
      {{"test/dispatch.comp"}, {}},
      {{"test/shared_layout.comp"}, {}},
  };
  for (const char* type : {"0", "1", "2"}) {
    programs.push_back({{"light_injection_resolve.comp"}, {{"SVO_LIGHT_TYPE", type}}});
    programs.push_back({{"light_injection_resolve.comp"}, {{"SVO_DENSE_STORE", "1"}, {"SVO_LIGHT_TYPE", type}}});
    programs.push_back({{"render/direct_light.comp"}, {{"SVO_LIGHT_TYPE", type}}});
  }
  const gl::ShaderLibrary& lib = test::shaderLibrary();
  std::set<std::string> built;
  for (const Program& p : programs) {
    std::string name;
    for (const std::string& f : p.files) name += f + " ";
    for (const gl::ShaderDefine& d : p.defines) name += d.name + "=" + d.value + " ";
    INFO(name);
    CHECK_NOTHROW(lib.build(name, p.files, p.defines));
    built.insert(p.files.begin(), p.files.end());
  }
  // Every stage file in the tree (lib/ and shared/ hold includes only).
  namespace fs = std::filesystem;
  const fs::path root(SVO_SHADER_DIR);
  int stages = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".comp" && ext != ".vert" && ext != ".geom" && ext != ".frag") continue;
    const std::string rel = fs::relative(e.path(), root).generic_string();
    ++stages;
    INFO(rel << " is a stage file that no program above builds");
    CHECK(built.count(rel) == 1);
  }
  CHECK(stages >= 40);
}

// The C++/GLSL contract on group sizes: every compute shader's local size is one of the names
// in shared/dispatch.h (or 1, for a single thread), the same names the host dispatches with,
// so that a group size is changed in one place.
TEST_CASE("compute shaders take their group sizes from shared/dispatch.h", "[cpu][shaders]") {
  namespace fs = std::filesystem;
  const std::regex literal(R"(local_size_[xyz]\s*=\s*([0-9]+))");
  int computeShaders = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(fs::path(SVO_SHADER_DIR))) {
    if (e.path().extension() != ".comp") continue;
    ++computeShaders;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), literal);
         it != std::sregex_iterator(); ++it) {
      INFO(e.path().string() << ": " << it->str());
      CHECK((*it)[1].str() == "1");
    }
    if (text.find("local_size_x = SVO_") != std::string::npos) {
      INFO(e.path().string());
      CHECK(text.find("#include \"shared/dispatch.h\"") != std::string::npos);
    }
  }
  CHECK(computeShaders >= 30);
  CHECK(SVO_GROUP_SIZE == 64u);
  CHECK(shared::svoTiles(17u, SVO_IMAGE_TILE) == 3u);
  CHECK(shared::svoTiles(16u, SVO_VOLUME_TILE) == 4u);
}
