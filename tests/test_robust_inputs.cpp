// Inputs that must give a clear error, never a crash or a silent wrong answer (issue 17): the
// findings of the mutation runs, each as a regression test, and the fuzzers' saved inputs.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "SceneTestUtil.h"
#include "TempDir.h"
#include "report/OutputFiles.h"
#include "scene/SceneDefaults.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "voxelize/Grid.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using svo::test::errorOf;

namespace {

const fs::path kRobust = fs::path(SVO_TEST_DATA_DIR) / "robust";

std::string outputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const svo::OutputError& e) {
    return e.what();
  }
  FAIL("no OutputError thrown");
  return {};
}

}  // namespace

TEST_CASE("robust: an OBJ face index of 10^20 is refused, not wrapped", "[cpu][scene][robust]") {
  // tinyobjloader alone reads it as vertex 4.
  const std::string message = errorOf([] { svo::loadObj(kRobust / "huge_index.obj"); });
  CHECK_THAT(message, Contains("huge_index.obj: line 5"));
  CHECK_THAT(message, Contains("100000000000000000000"));
  CHECK_THAT(message, Contains("out of range"));
}

TEST_CASE("robust: Kd NaN in an MTL file is refused, not read as 0", "[cpu][scene][robust]") {
  const std::string message = errorOf([] { svo::loadObj(kRobust / "nan_kd.obj"); });
  CHECK_THAT(message, Contains("nan_kd.mtl: line 2"));
  CHECK_THAT(message, Contains("Kd value \"NaN\" is not a finite number"));
}

TEST_CASE("robust: OBJ index and MTL checks accept what OBJ files write", "[cpu][scene][robust]") {
  const svo::test::TempDir tmp("svo-robust-obj");
  {
    std::ofstream(tmp.path / "ok.mtl")
        << "newmtl a\nKa 0 0 0\nKd 0.5 0.25 1 # comment\nKs 0.1\nNs 10\nd -halo 0.5\nillum 2\n"
           "Tf xyz 1 1 1\nmap_Kd -s 1 1 1 missing.png\n";
    std::ofstream(tmp.path / "ok.obj")
        << "mtllib ok.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nusemtl a\n"
           "f 1/1/1 2/1/1 3/1/1\r\nf -3 -2 -1\nl 1 2\n";
  }
  const svo::Scene scene = svo::loadObj(tmp.path / "ok.obj");
  CHECK(scene.triangleCount() == 2);
  {
    std::ofstream(tmp.path / "zero.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n";
    std::ofstream(tmp.path / "word.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n";
  }
  CHECK_THAT(errorOf([&] { svo::loadObj(tmp.path / "zero.obj"); }),
             Contains("zero.obj: line 4") && Contains("expected a valid OBJ file"));
  CHECK_THAT(errorOf([&] { svo::loadObj(tmp.path / "word.obj"); }),
             Contains("word.obj: line 4: index \"x\" in \"x\" is not an integer"));
}

TEST_CASE("robust: scene-file bounds of +-3.4e38 are refused", "[cpu][scene][robust]") {
  // Each corner is a float; the extent is infinite and used to become a 1 mm grid.
  const std::string message = errorOf([] { svo::loadScene(kRobust / "huge_bounds.json"); });
  CHECK_THAT(message, Contains("huge_bounds.json"));
  CHECK_THAT(message, Contains("voxels.bounds.min"));
  CHECK_THAT(message, Contains("too large"));
}

TEST_CASE("robust: a grid over bounds without a finite size is refused", "[cpu][scene][robust]") {
  svo::Bounds b;
  b.min = glm::vec3(-3.4e38f);
  b.max = glm::vec3(3.4e38f);
  CHECK_THROWS_WITH(svo::fitGrid(b, 5, 0.0f), Contains("have no finite size"));
  b.min = glm::vec3(-1.0f);
  b.max = glm::vec3(1.0f, 1.0f, std::numeric_limits<float>::infinity());
  CHECK_THROWS_AS(svo::fitGrid(b, 5, 0.0f), svo::SceneError);
  b.max = glm::vec3(1.0f);
  CHECK(svo::fitGrid(b, 5, 0.0f).extent == Approx(2.0f));
}

TEST_CASE("robust: a camera up parallel to the view gets another up", "[cpu][scene][robust]") {
  svo::Camera down;
  down.position = {0.0f, 3.0f, 0.0f};
  down.target = {0.0f, 0.0f, 0.0f};
  const auto note = svo::fixCameraUp(down);
  REQUIRE(note);
  CHECK_THAT(*note, Contains("parallel to its view direction"));
  CHECK(down.up == glm::vec3(0.0f, 0.0f, -1.0f));
  svo::Camera up = down;
  up.position = {0.0f, -3.0f, 0.0f};
  up.up = {0.0f, -2.0f, 0.0f};
  REQUIRE(svo::fixCameraUp(up));
  CHECK(up.up == glm::vec3(0.0f, 0.0f, 1.0f));
  svo::Camera side;  // the default camera: +y up, looking along -z
  CHECK_FALSE(svo::fixCameraUp(side));
  CHECK(side.up == glm::vec3(0.0f, 1.0f, 0.0f));
  svo::Camera alongX;
  alongX.position = {5.0f, 0.0f, 0.0f};
  alongX.up = {1.0f, 0.0f, 0.0f};
  REQUIRE(svo::fixCameraUp(alongX));
  CHECK(alongX.up == glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST_CASE("robust: an output that is a folder or an input is refused", "[cpu][robust]") {
  const svo::test::TempDir tmp("svo-robust-out");
  const fs::path scene = tmp.path / "scene.obj";
  std::ofstream(scene) << "v 0 0 0\n";
  const std::vector<svo::NamedPath> inputs{{"the scene", scene}};
  CHECK_THAT(outputErrorOf([&] { svo::checkOutputFile(scene, "-o", inputs); }),
             Contains("-o: " + scene.string() + " is also the scene; refusing to overwrite"));
  // The same file by another spelling (a relative path, "..") and through a hard link.
  const fs::path spelled = tmp.path / "sub" / ".." / "scene.obj";
  fs::create_directories(tmp.path / "sub");
  CHECK_THROWS_AS(svo::checkOutputFile(spelled, "-o", inputs), svo::OutputError);
  fs::create_hard_link(scene, tmp.path / "link.obj");
  CHECK_THROWS_AS(svo::checkOutputFile(tmp.path / "link.obj", "--json", inputs), svo::OutputError);
  CHECK_NOTHROW(svo::checkOutputFile(tmp.path / "new.png", "-o", inputs));
  CHECK_NOTHROW(svo::checkOutputFile("", "-o", inputs));

  CHECK_THAT(outputErrorOf([&] { svo::checkOutputFile(tmp.path, "-o", inputs); }),
             Contains(" is a folder, expected a file name"));
  // writeFileAtomic onto a folder used to say "cannot replace the file: Success".
  const std::string message = outputErrorOf([&] { svo::writeFileAtomic(tmp.path / "sub", "x"); });
  CHECK_THAT(message, Contains("is a folder, expected a file name"));
  CHECK_THAT(std::string(std::begin(message), std::end(message)),
             !Contains("Success"));
  CHECK(std::ifstream(scene).good());
}
