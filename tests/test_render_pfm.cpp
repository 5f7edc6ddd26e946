// The PFM writer and reader: a round trip is exact, the file is what the format says
// (header, little-endian floats, rows bottom to top), and bad files are errors naming them.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "render/Image.h"
#include "report/OutputFiles.h"

using namespace svo;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("svo-pfm-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("render: PFM round trip is exact and rows go bottom to top in the file",
          "[cpu][render]") {
  ImageF image{5, 3, {}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> value(-10.0f, 1000.0f);
  for (int i = 0; i < 5 * 3; ++i) {
    for (int k = 0; k < 3; ++k) image.rgba.push_back(value(rng));
    image.rgba.push_back(1.0f);
  }
  const fs::path path = tempDir() / "round.pfm";
  writePfm(path, image);
  const ImageF back = readPfm(path);
  REQUIRE(back.width == 5);
  REQUIRE(back.height == 3);
  CHECK(back.rgba == image.rgba);

  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const std::string header = "PF\n5 3\n-1.0\n";
  REQUIRE(bytes.size() == header.size() + 5 * 3 * 12);
  CHECK(bytes.substr(0, header.size()) == header);
  // The first pixel in the file is the bottom-left one (row 2 of the top-down image).
  float first[3];
  std::memcpy(first, bytes.data() + header.size(), sizeof first);
  CHECK(first[0] == image.at(0, 2).x);
  CHECK(first[2] == image.at(0, 2).z);
  fs::remove_all(path.parent_path());
}

TEST_CASE("render: bad PFM files and paths are errors that name them", "[cpu][render]") {
  const fs::path dir = tempDir();
  const fs::path notPfm = dir / "not.pfm";
  writeFileAtomic(notPfm, "P6\n1 1\n255\nabc");
  CHECK_THROWS_WITH(readPfm(notPfm), Catch::Contains("not.pfm: not a PFM file"));
  const fs::path truncated = dir / "short.pfm";
  writeFileAtomic(truncated, "PF\n4 4\n-1.0\n0123");
  CHECK_THROWS_WITH(readPfm(truncated), Catch::Contains("short.pfm: the PFM file is truncated"));
  CHECK_THROWS_WITH(readPfm(dir / "missing.pfm"), Catch::Contains("missing.pfm: cannot open"));
  const ImageF one{1, 1, {1.0f, 2.0f, 3.0f, 1.0f}};
  CHECK_THROWS_WITH(writePfm("/proc/svo-cannot-write/x.pfm", one),
                    Catch::Contains("/proc/svo-cannot-write/x.pfm: cannot write"));
  CHECK_FALSE(fs::exists("/proc/svo-cannot-write/x.pfm"));
  fs::remove_all(dir);
}
