// The configurations `svo study` measures: a grid over voxel store (the octree and the dense
// grid, docs/dense.md), depth, diffuse cone set, aperture, step factor, empty-space skipping
// and the indirect scale (the cones traced at the image size / N, upsampled edge-aware).
// "axes" (default) varies one setting at a time around the base (7 cones, 60°, step 0.5,
// skipping, full resolution) at every depth, for every store; "full" takes every combination.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gi/ConeTracePass.h"
#include "gi/StoreKind.h"

namespace svo::app {

struct StudyGridArgs {
  std::vector<std::string> stores{"octree", "dense"};
  std::vector<int> depths{5, 6, 7, 8};
  std::vector<std::string> coneSets{"7", "6"};
  std::vector<float> apertures{45.0f, 60.0f, 75.0f};
  std::vector<float> steps{0.3f, 0.5f, 1.0f};
  bool skipOff = true;  // also measure with empty-space skipping off
  std::vector<int> indirectScales{1, 2};
  std::string grid = "axes";
  float aoFalloff = 2.0f;
};

struct StudyConfig {
  StoreKind store = StoreKind::Octree;
  int depth = 7;
  std::string coneSet = "7";
  float aperture = 60.0f;
  float step = 0.5f;
  bool skip = true;
  float aoFalloff = 2.0f;
  int indirectScale = 1;  // the cones traced at the image size / this (render's --indirect-scale)

  [[nodiscard]] std::string id() const;      // "d7-c7-a60-s0.50-skip", "dense-d7-c7-...", "...-skip-x2"
  [[nodiscard]] std::string label() const;   // "D7 7c 60° s0.5", "dense 128³ 7c 60° s0.5", "... /2"
  [[nodiscard]] std::string family() const;  // "octree D7", "dense 128³"
  // The same settings in the other store (for the ratios between the stores).
  [[nodiscard]] std::string settingsId() const;
  [[nodiscard]] nlohmann::json parameters() const;
  [[nodiscard]] IndirectSettings indirect() const;
};

// In depth order, and per depth in store order (each store is built once per depth). Throws
// std::invalid_argument naming the flag for an unknown grid or store, or an empty list.
std::vector<StudyConfig> studyConfigs(const StudyGridArgs& args);

}  // namespace svo::app
