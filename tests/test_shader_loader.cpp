// The shader loader: #include, defines, #version, and errors as file:line with the source.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "GlTestContext.h"
#include "gl/ShaderLoader.h"
#include "shared/bindings.h"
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

namespace {

// Every program the passes build, with the defines they build it with (the same lists as the
// passes' constructors).
struct PassProgram {
  std::vector<std::string> files;
  std::vector<gl::ShaderDefine> defines;
};

std::vector<PassProgram> passPrograms() {
  const std::vector<gl::ShaderDefine> dense{{"SVO_DENSE_STORE", "1"}}, list{{"SVO_NODE_LIST", "1"}};
  const std::vector<gl::ShaderDefine> centres{{"SVO_BORDER_CENTRES", "1"}},
      centresList{{"SVO_BORDER_CENTRES", "1"}, {"SVO_NODE_LIST", "1"}},
      attributes{{"SVO_BRICK_ATTRIBUTES", "1"}};
  std::vector<PassProgram> programs{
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
      {{"voxel_map.comp"}, {}},
      {{"border_transfer.comp"}, {}},
      {{"border_transfer.comp"}, list},
      {{"border_transfer.comp"}, centres},
      {{"border_transfer.comp"}, centresList},
      {{"border_transfer.comp"}, attributes},
      {{"mipmap.comp"}, {}},
      {{"mipmap.comp"}, list},
      {{"mipmap.comp"}, attributes},
      {{"work_list.comp"}, {}},
      {{"dynamic_neighbours.comp"}, {}},
      {{"light_injection.comp"}, {}},
      {{"light_injection.comp"}, {{"SVO_CUBE", "1"}}},
      {{"light_injection.comp"}, dense},
      {{"light_injection.comp"}, {{"SVO_DENSE_STORE", "1"}, {"SVO_CUBE", "1"}}},
      {{"radiance_leaves.comp"}, {}},
      {{"radiance_mipmap.comp"}, {}},
      {{"radiance_mipmap.comp"}, {{"SVO_CHILDREN_ARE_LEAVES", "1"}}},
      {{"radiance_bounce.comp"}, {}},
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
      {{"render/fxaa.comp"}, {}},
      {{"demo/view.vert", "demo/view.frag"}, {}},
      {{"demo/voxels.comp"}, {}},
      {{"demo/boxes.vert", "demo/boxes.frag"}, {}},
      {{"test/dispatch.comp"}, {}},
      {{"test/shared_layout.comp"}, {}},
      {{"test/packed_float.comp"}, {}},
  };
  for (const char* type : {"0", "1", "2"}) {
    programs.push_back({{"light_injection_resolve.comp"}, {{"SVO_LIGHT_TYPE", type}}});
    programs.push_back({{"light_injection_resolve.comp"}, {{"SVO_DENSE_STORE", "1"}, {"SVO_LIGHT_TYPE", type}}});
    programs.push_back({{"render/direct_light.comp"}, {{"SVO_LIGHT_TYPE", type}}});
  }
  return programs;
}

}  // namespace

// Every program of passPrograms() compiles, and every stage file under shaders/ is in at least
// one of them: a new shader without an entry there fails the second check.
TEST_CASE("every pass shader in shaders/ compiles", "[gl][shaders]") {
  const std::vector<PassProgram> programs = passPrograms();
  const gl::ShaderLibrary& lib = test::shaderLibrary();
  std::set<std::string> built;
  for (const PassProgram& p : programs) {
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
    INFO(rel << " is a stage file that no program of passPrograms() builds");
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

namespace {

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int lineOf(const std::string& text, std::ptrdiff_t offset) {
  return 1 + int(std::count(text.begin(), text.begin() + offset, '\n'));
}

// The binding names of shared/bindings.h and their numbers.
std::map<std::string, int> bindingNames() {
  const std::string text = readText(fs::path(SVO_SHADER_DIR) / "shared" / "bindings.h");
  const std::regex define(R"(#define\s+(SVO_(BIND|TEX|IMG)_\w+)\s+([0-9]+)\b)");
  std::map<std::string, int> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), define);
       it != std::sregex_iterator(); ++it) {
    names[(*it)[1].str()] = std::stoi((*it)[3].str());
  }
  return names;
}

// The lines of a resolved stage that its defines keep: enough of the preprocessor for the
// conditionals in shaders/ (#ifdef, #ifndef, #if NAME == N, #else, #endif; any other #if
// counts as true), with #define NAME VALUE tracked.
std::string activeText(const std::string& text) {
  const std::regex defineRe(R"(^\s*#\s*define\s+(\w+)\s*(\S*))");
  const std::regex ifdefRe(R"(^\s*#\s*(ifdef|ifndef)\s+(\w+))");
  const std::regex ifEqualRe(R"(^\s*#\s*if\s+(\w+)\s*==\s*(\w+)\s*$)");
  const std::regex ifRe(R"(^\s*#\s*if\b)"), elseRe(R"(^\s*#\s*else\b)");
  const std::regex endifRe(R"(^\s*#\s*endif\b)");
  std::map<std::string, std::string> defined;
  std::vector<std::pair<bool, bool>> stack;  // (this branch taken, enclosing active)
  const auto active = [&] { return stack.empty() || (stack.back().first && stack.back().second); };
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (line.find('#') == std::string::npos) {
      if (active()) out += line + "\n";
    } else if (std::regex_search(line, m, ifdefRe)) {
      const bool isDefined = defined.count(m[2].str()) == 1;
      stack.emplace_back(m[1].str() == "ifdef" ? isDefined : !isDefined, active());
    } else if (std::regex_search(line, m, ifEqualRe)) {
      const auto d = defined.find(m[1].str());
      stack.emplace_back(d != defined.end() && d->second == m[2].str(), active());
    } else if (std::regex_search(line, ifRe)) {
      stack.emplace_back(true, active());
    } else if (std::regex_search(line, elseRe) && !stack.empty()) {
      stack.back().first = !stack.back().first;
    } else if (std::regex_search(line, endifRe) && !stack.empty()) {
      stack.pop_back();
    } else if (active()) {
      if (std::regex_search(line, m, defineRe)) defined[m[1].str()] = m[2].str();
      out += line + "\n";
    }
  }
  return out;
}

}  // namespace

// The C++/GLSL contract on binding points: every buffer, image and texture binding is a name
// from shared/bindings.h on both sides, so that the shader and the host cannot drift apart.
// Fails, naming file and line, on a `binding = <digits>` in any shader file and on a binding
// call in src/ whose binding point or unit is an integer literal.
TEST_CASE("binding points are names from shared/bindings.h, in shaders and in src/",
          "[cpu][shaders]") {
  const std::regex shaderLiteral(R"(binding\s*=\s*[0-9])");
  int shaderFiles = 0, namedBindings = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(fs::path(SVO_SHADER_DIR))) {
    const std::string ext = e.path().extension().string();
    if (ext != ".comp" && ext != ".vert" && ext != ".geom" && ext != ".frag" && ext != ".glsl" &&
        ext != ".h") {
      continue;
    }
    ++shaderFiles;
    const std::string text = readText(e.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), shaderLiteral);
         it != std::sregex_iterator(); ++it) {
      FAIL_CHECK(e.path().string() << ":" << lineOf(text, it->position())
                                   << ": a binding number, not a name from shared/bindings.h");
    }
    const std::string named = "binding = SVO_";
    for (std::size_t at = text.find(named); at != std::string::npos;
         at = text.find(named, at + 1)) {
      ++namedBindings;
    }
  }
  CHECK(shaderFiles >= 50);
  CHECK(namedBindings >= 170);  // 173 today: the scan must find them, not an exact count

  // The binding point or unit argument of the GL calls and of the pools' bind helpers.
  const std::regex hostLiteral(
      R"(\b(glBindBufferBase|glBindBufferRange)\s*\(\s*\w+\s*,\s*[0-9])"
      R"(|\b(glBindImageTexture|glBindTextureUnit|glBindSampler)\s*\(\s*[0-9])"
      R"(|\.(bindSamplers|bindImages)\s*\(\s*[0-9])");
  int sourceFiles = 0;
  for (const fs::directory_entry& e :
       fs::recursive_directory_iterator(fs::path(SVO_SOURCE_DIR) / "src")) {
    const std::string ext = e.path().extension().string();
    if (ext != ".cpp" && ext != ".h") continue;
    ++sourceFiles;
    const std::string text = readText(e.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), hostLiteral);
         it != std::sregex_iterator(); ++it) {
      FAIL_CHECK(e.path().string() << ":" << lineOf(text, it->position()) << ": " << it->str()
                                   << ": a binding number, not a name from shared/bindings.h");
    }
  }
  CHECK(sourceFiles >= 100);
  CHECK(SVO_BIND_NODE_POOL == 1);
  CHECK(bindingNames().size() >= 90);
}

// Within one program (its stages with their includes, as its defines select them), no two
// names of one kind of binding point share a number (one name may serve two declarations: the
// same block in several stages, or lib/dense_sample.glsl's samplers on the units of the
// octree's, which a dense-store program leaves unused); each name is one of
// shared/bindings.h, with the prefix of its kind: SVO_BIND_ buffers, SVO_TEX_ texture units,
// SVO_IMG_ image units.
TEST_CASE("no two binding names of one kind share a number in one program", "[cpu][shaders]") {
  const std::map<std::string, int> names = bindingNames();
  const gl::ShaderLibrary lib;
  // layout(... binding = NAME ...) and what follows up to the block's brace or the semicolon.
  const std::regex declaration(R"(layout\s*\(([^)]*)\)([^;{]*))");
  const std::regex bindingName(R"(binding\s*=\s*(\w+))");
  // The declared name (a block's or a variable's) and the word before it: the type (uniform
  // for a uniform block).
  const std::regex storage(R"(\bbuffer\b)"), typeRe(R"((\w+)\s+(\w+)\s*(\[[^\]]*\])?\s*$)");
  const std::regex image(R"([iu]?image\w+)"), sampler(R"([iu]?sampler\w+)");
  int programs = 0, declarations = 0;
  for (const PassProgram& p : passPrograms()) {
    ++programs;
    std::string program;
    for (const std::string& f : p.files) program += f + " ";
    for (const gl::ShaderDefine& d : p.defines) program += d.name + "=" + d.value + " ";
    // kind, number, name: the declared names
    std::map<std::string, std::map<int, std::map<std::string, std::set<std::string>>>> used;
    for (const std::string& file : p.files) {
      const std::string text = activeText(lib.resolve(file, p.defines).text);
      for (auto it = std::sregex_iterator(text.begin(), text.end(), declaration);
           it != std::sregex_iterator(); ++it) {
        const std::string qualifiers = (*it)[1].str(), rest = (*it)[2].str();
        std::smatch b, u;
        if (!std::regex_search(qualifiers, b, bindingName)) continue;
        ++declarations;
        const std::string name = b[1].str();
        const bool typed = std::regex_search(rest, u, typeRe);
        const std::string type = typed ? u[1].str() : "", declared = typed ? u[2].str() : "";
        std::string kind = "uniform block", prefix = "SVO_BIND_";
        if (std::regex_search(rest, storage)) {
          kind = "storage buffer";
        } else if (type == "atomic_uint") {
          kind = "atomic counter buffer";
        } else if (std::regex_match(type, image)) {
          kind = "image unit", prefix = "SVO_IMG_";
        } else if (std::regex_match(type, sampler)) {
          kind = "texture unit", prefix = "SVO_TEX_";
        }
        INFO(program << "| " << file << ": " << it->str());
        CHECK(names.count(name) == 1);
        CHECK(name.rfind(prefix, 0) == 0);
        if (names.count(name) == 1) used[kind][names.at(name)][name].insert(declared);
      }
    }
    for (const auto& [kind, numbers] : used) {
      for (const auto& [number, users] : numbers) {
        std::string list;
        for (const auto& [n, declared] : users) {
          list += n + " (";
          for (const std::string& d : declared) list += " " + d;
          list += " ) ";
        }
        INFO(program << "| " << kind << " " << number << ": " << list);
        CHECK(users.size() == 1);
      }
    }
  }
  CHECK(programs >= 40);
  CHECK(declarations >= 200);
}
