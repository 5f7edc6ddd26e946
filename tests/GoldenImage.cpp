#include "GoldenImage.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "report/OutputFiles.h"

namespace svo::test {
namespace fs = std::filesystem;

GoldenResult compareWithGolden(const std::string& name, const ImageRgb8& actual,
                               const GoldenThresholds& t) {
  const fs::path golden = fs::path(SVO_TEST_DATA_DIR) / "golden" / (name + ".png");
  GoldenResult r;
  const char* update = std::getenv("SVO_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    writePng(golden, actual.width, actual.height, 3, actual.rgb);
    r.passed = true;
    r.updated = true;
    r.message = "SVO_UPDATE_GOLDEN=1: wrote " + golden.string();
    return r;
  }
  if (!fs::exists(golden)) {
    r.message =
        golden.string() + " does not exist; run the test with SVO_UPDATE_GOLDEN=1 to make it";
    return r;
  }
  const ImageRgb8 expected = readPng(golden);
  if (expected.width != actual.width || expected.height != actual.height) {
    r.message = golden.string() + " is " + std::to_string(expected.width) + "x" +
                std::to_string(expected.height) + ", the render " + std::to_string(actual.width) +
                "x" + std::to_string(actual.height);
    return r;
  }
  ImageRgb8 diff{actual.width, actual.height, std::vector<std::uint8_t>(actual.rgb.size())};
  double sum = 0.0;
  for (std::size_t i = 0; i < actual.rgb.size(); ++i) {
    const int d = std::abs(int(actual.rgb[i]) - int(expected.rgb[i]));
    r.maxDifference = std::max(r.maxDifference, d);
    sum += d;
    diff.rgb[i] = std::uint8_t(std::min(255, d * 8));  // amplified, so small errors show
  }
  r.meanDifference = actual.rgb.empty() ? 0.0 : sum / double(actual.rgb.size());
  r.passed = r.maxDifference <= t.maxDifference && r.meanDifference <= t.meanDifference;
  r.message = name + ": max difference " + std::to_string(r.maxDifference) + " (allowed " +
              std::to_string(t.maxDifference) + "), mean " + std::to_string(r.meanDifference) +
              " (allowed " + std::to_string(t.meanDifference) + ")";
  if (!r.passed) {
    const fs::path dir = fs::current_path() / "golden-failures";
    writePng(dir / (name + ".actual.png"), actual.width, actual.height, 3, actual.rgb);
    writePng(dir / (name + ".diff.png"), diff.width, diff.height, 3, diff.rgb);
    r.message += "; wrote " + (dir / (name + ".actual.png")).string() + " and " +
                 (dir / (name + ".diff.png")).string() +
                 "; if the change is intended, rerun with SVO_UPDATE_GOLDEN=1";
  }
  return r;
}

}  // namespace svo::test
