// The files of `svo study`: study.json and study.csv (one row per configuration and part),
// a Markdown report with thumbnails and error heat maps, and the time-against-error charts
// (drawn by tools/plot_study.py with matplotlib). Nothing here renders or measures.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/ErrorMetrics.h"
#include "render/Image.h"

namespace svo::app {

struct StudyMeasurement {
  std::string id;      // unique, file-name safe: "d7-c7-a60-s0.50-skip"
  std::string label;   // for charts: "D7 7 cones 60° step 0.5"
  std::string family;  // one colour per family on the charts: "octree D7"
  nlohmann::json parameters = nlohmann::json::object();  // the settings that vary
  std::string error;                                     // why it failed; empty when measured
  double frameMs = 0.0;
  std::map<std::string, double> passesMs;
  std::uint64_t coneSamples = 0;
  std::map<std::string, ErrorStats> errors;    // per part: direct, indirect-diffuse, ...
  std::map<std::string, ErrorStats> surfaces;  // indirect-diffuse per named surface
  ImageF total;                                // the rendered image (thumbnail)
  ImageF indirectError;                        // |relative error| of indirect-diffuse (heat map)
};

struct StudyResults {
  std::string scene;
  std::string renderer;
  nlohmann::json reference = nlohmann::json::object();  // key, spp, noise per part, seconds
  ImageF referenceTotal;                                // thumbnail of the ground truth
  std::vector<StudyMeasurement> measurements;
  // Per pass, octree / dense time of configurations with the same settings (printStoreRatios).
  nlohmann::json storeRatios = nlohmann::json::array();
};

// The error numbers of one part as JSON (the keys tools/plot_study.py reads).
nlohmann::json errorJson(const ErrorStats& s);

// study.json and study.csv in `dir` (made if missing); atomic writes.
void writeStudyData(const std::filesystem::path& dir, const StudyResults& results);

struct StudyReportFiles {
  std::vector<std::string> written;
  std::string chartWarning;  // why no charts were drawn (no python3-matplotlib), or empty
};

// study.md with thumbnails and heat maps (PNG, in dir/images) and the charts
// (dir/chart-<part>.png, tools/plot_study.py run with /usr/bin/python3 by default).
StudyReportFiles writeStudyReport(const std::filesystem::path& dir, const StudyResults& results,
                                  const std::filesystem::path& plotScript);

}  // namespace svo::app
