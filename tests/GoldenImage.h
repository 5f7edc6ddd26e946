// Golden-image comparison for the [image] tests: a small render against a stored PNG in
// tests/data/golden/, with a largest and a mean per-channel difference (in 8-bit steps).
// On failure the actual image and an amplified difference image are written to
// golden-failures/ under the test's working folder (ctest: build/tests). With
// SVO_UPDATE_GOLDEN=1 the golden file is (re)written from the actual image instead.
#pragma once

#include <string>

#include "render/Image.h"

namespace svo::test {

struct GoldenThresholds {
  int maxDifference = 0;        // largest |actual - golden| of any channel of any pixel
  double meanDifference = 0.0;  // mean |actual - golden| over all channels and pixels
};

struct GoldenResult {
  bool passed = false;
  bool updated = false;  // SVO_UPDATE_GOLDEN=1 rewrote the golden file
  int maxDifference = 0;
  double meanDifference = 0.0;
  std::string message;  // what was compared, the differences, where the failure images went
};

GoldenResult compareWithGolden(const std::string& name, const ImageRgb8& actual,
                               const GoldenThresholds& thresholds);

}  // namespace svo::test
