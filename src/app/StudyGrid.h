// The configurations `svo study` measures: a grid over octree depth, diffuse cone set,
// aperture, step factor and empty-space skipping. "axes" (default) varies one setting at a
// time around the base (7 cones, 60°, step 0.5, skipping) at every depth; "full" takes every
// combination.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gi/ConeTracePass.h"

namespace svo::app {

struct StudyGridArgs {
  std::vector<int> depths{5, 6, 7, 8};
  std::vector<std::string> coneSets{"7", "6"};
  std::vector<float> apertures{45.0f, 60.0f, 75.0f};
  std::vector<float> steps{0.3f, 0.5f, 1.0f};
  bool skipOff = true;  // also measure with empty-space skipping off
  std::string grid = "axes";
  float aoFalloff = 2.0f;
};

struct StudyConfig {
  int depth = 7;
  std::string coneSet = "7";
  float aperture = 60.0f;
  float step = 0.5f;
  bool skip = true;
  float aoFalloff = 2.0f;

  [[nodiscard]] std::string id() const;      // "d7-c7-a60-s0.50-skip"
  [[nodiscard]] std::string label() const;   // "D7 7c 60° s0.5"
  [[nodiscard]] std::string family() const;  // "octree D7"
  [[nodiscard]] nlohmann::json parameters() const;
  [[nodiscard]] IndirectSettings indirect() const;
};

// In depth order (the octree is built once per depth). Throws std::invalid_argument naming
// the flag for an unknown grid or an empty list.
std::vector<StudyConfig> studyConfigs(const StudyGridArgs& args);

}  // namespace svo::app
