// `svo demo` as a process under Xvfb (ctest runs it through xvfb-run, tag [demo-window]):
// a scripted camera path and a frame limit, then the frames, the dynamic object's movement,
// the screenshot (read back with stb: not blank, not uniform) and the exit code; and every
// view in turn without a GL error (the demo exits non-zero on one).
#include <catch2/catch.hpp>

#include "TempDir.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <stb_image.h>

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = -1;
  std::string output;
};

Run run(const std::string& arguments) {
  Run r;
  const std::string command = std::string(SVO_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) r.output += buffer;
  const int s = pclose(pipe);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

}  // namespace

TEST_CASE("demo window: a scripted run moves the object and writes a real screenshot",
          "[demo-window]") {
  if (std::getenv("DISPLAY") == nullptr) FAIL("DISPLAY is not set: run under xvfb-run");
  const svo::test::TempDir out("svo-demo-window");
  const fs::path png = out.path / "demo.png";
  const Run r =
      run("demo --width 160 --height 120 -d 5 --shadow-res 64 --frames 6 "
          "--camera-path orbit --time-step 0.25 --screenshot " +
          png.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("demo: 6 frames rendered") != std::string::npos);
  // The dynamic object's offset and voxel bounds at the first and the last frame differ.
  const std::regex line(
      "demo: frame (\\d+): dynamic offset ([^,]+), (\\d+) fragments, bounds ([^\\n]+)");
  std::vector<std::smatch> lines;
  for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), line);
       it != std::sregex_iterator(); ++it) {
    lines.push_back(*it);
  }
  REQUIRE(lines.size() == 2);
  CHECK(lines[0][1] == "0");
  CHECK(lines[1][1] == "5");
  CHECK(lines[0][2] != lines[1][2]);
  CHECK(lines[0][4] != lines[1][4]);
  CHECK(std::stoi(lines[1][3]) > 0);
  // The screenshot: the window's size, neither blank nor uniform.
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load(png.string().c_str(), &w, &h, &n, 3);
  REQUIRE(pixels != nullptr);
  CHECK(w == 160);
  CHECK(h == 120);
  std::set<int> colours;
  long sum = 0;
  for (int i = 0; i < w * h; ++i) {
    colours.insert(pixels[3 * i] | pixels[3 * i + 1] << 8 | pixels[3 * i + 2] << 16);
    sum += pixels[3 * i] + pixels[3 * i + 1] + pixels[3 * i + 2];
  }
  stbi_image_free(pixels);
  CHECK(colours.size() > 50);
  CHECK(sum > 0);
}

TEST_CASE("demo window: every view in turn, without the panel, exits 0", "[demo-window]") {
  if (std::getenv("DISPLAY") == nullptr) FAIL("DISPLAY is not set: run under xvfb-run");
  const Run r =
      run("demo --width 96 --height 64 -d 5 --shadow-res 64 --frames 10 --cycle-views "
          "--no-ui --time-step 0.1");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("demo: 10 frames rendered") != std::string::npos);
}
