#include "app/StudyReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "render/ToneMap.h"
#include "report/OutputFiles.h"

namespace svo::app {

namespace fs = std::filesystem;

namespace {

const char* kPartOrder[] = {"indirect-diffuse", "ao", "direct", "glossy", "total"};

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// 8-bit RGB of an image: tone mapped (ACES) and sRGB encoded.
ImageRgb8 displayed(const ImageF& image) {
  return toRgb8(image, [](const glm::vec3& c) {
    return glm::vec3(srgbEncode(toneMap(c.x, ToneMap::AcesFitted)),
                     srgbEncode(toneMap(c.y, ToneMap::AcesFitted)),
                     srgbEncode(toneMap(c.z, ToneMap::AcesFitted)));
  });
}

// A heat map of a relative error (grey image): black 0, red 1/3, yellow 2/3, white >= 1.
ImageRgb8 heat(const ImageF& error) {
  return toRgb8(error, [](const glm::vec3& c) {
    const float e = std::clamp(c.x, 0.0f, 1.0f);
    return glm::vec3(std::clamp(3.0f * e, 0.0f, 1.0f), std::clamp(3.0f * e - 1.0f, 0.0f, 1.0f),
                     std::clamp(3.0f * e - 2.0f, 0.0f, 1.0f));
  });
}

void png(const fs::path& path, const ImageRgb8& image) {
  writePng(path, image.width, image.height, 3, image.rgb);
}

const ErrorStats* partError(const StudyMeasurement& m, const char* part) {
  const auto it = m.errors.find(part);
  return it == m.errors.end() ? nullptr : &it->second;
}

std::string percent(const ErrorStats* s, bool signedValue = false) {
  if (s == nullptr) return "–";
  char text[32];
  std::snprintf(text, sizeof text, signedValue ? "%+.1f%%" : "%.1f%%",
                100.0 * (signedValue ? s->relativeErrorOfMean : s->meanRelativeError));
  return text;
}

}  // namespace

nlohmann::json errorJson(const ErrorStats& s) {
  return {{"pixels", s.pixels},
          {"mean_relative_error", s.meanRelativeError},
          {"relative_error_of_mean", s.relativeErrorOfMean},
          {"bias", {s.bias.x, s.bias.y, s.bias.z}},
          {"rmse", s.rmse},
          {"relative_rmse", s.relativeRmse},
          {"ssim", s.ssim},
          {"leak", s.leak},
          {"mean", {s.meanActual.x, s.meanActual.y, s.meanActual.z}},
          {"reference_mean", {s.meanReference.x, s.meanReference.y, s.meanReference.z}}};
}

void writeStudyData(const fs::path& dir, const StudyResults& results) {
  nlohmann::json configs = nlohmann::json::array();
  std::ostringstream csv;
  csv << "id,family,label,parameters,frame_ms,cones_ms,cone_samples,part,pixels,"
         "mean_relative_error,relative_error_of_mean,relative_rmse,ssim,leak,error\n";
  for (const StudyMeasurement& m : results.measurements) {
    nlohmann::json errors = nlohmann::json::object();
    for (const auto& [part, s] : m.errors) errors[part] = errorJson(s);
    nlohmann::json surfaces = nlohmann::json::object();
    for (const auto& [name, s] : m.surfaces) surfaces[name] = errorJson(s);
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [name, ms] : m.passesMs) passes[name] = ms;
    nlohmann::json c = {{"id", m.id},
                        {"label", m.label},
                        {"family", m.family},
                        {"parameters", m.parameters},
                        {"frame_ms", m.frameMs},
                        {"passes_ms", passes},
                        {"cone_samples", m.coneSamples},
                        {"errors", errors},
                        {"surfaces", surfaces}};
    if (!m.error.empty()) c["error"] = m.error;
    configs.push_back(c);
    const double cones = m.passesMs.count("cones") ? m.passesMs.at("cones") : 0.0;
    const std::string head = csvField(m.id) + "," + csvField(m.family) + "," + csvField(m.label) +
                             "," + csvField(m.parameters.dump()) + "," + std::to_string(m.frameMs) +
                             "," + std::to_string(cones) + "," + std::to_string(m.coneSamples) +
                             ",";
    if (!m.error.empty()) {
      csv << head << ",,,,,,," << csvField(m.error) << "\n";
      continue;
    }
    for (const auto& [part, s] : m.errors) {
      csv << head << part << "," << s.pixels << "," << s.meanRelativeError << ","
          << s.relativeErrorOfMean << "," << s.relativeRmse << "," << s.ssim << "," << s.leak
          << ",\n";
    }
  }
  const nlohmann::json doc = {{"scene", results.scene},
                              {"renderer", results.renderer},
                              {"reference", results.reference},
                              {"configurations", configs},
                              {"store_ratios", results.storeRatios}};
  writeFileAtomic(dir / "study.json",
                  doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  writeFileAtomic(dir / "study.csv", csv.str());
}

StudyReportFiles writeStudyReport(const fs::path& dir, const StudyResults& results,
                                  const fs::path& plotScript) {
  StudyReportFiles files;
  files.written = {(dir / "study.json").string(), (dir / "study.csv").string()};
  const fs::path images = dir / "images";
  if (results.referenceTotal.width > 0)
    png(images / "reference.png", displayed(results.referenceTotal));
  for (const StudyMeasurement& m : results.measurements) {
    if (!m.error.empty()) continue;
    if (m.total.width > 0) png(images / (m.id + ".png"), displayed(m.total));
    if (m.indirectError.width > 0) png(images / (m.id + "-error.png"), heat(m.indirectError));
  }
  // The charts: matplotlib through the project's script.
  const char* python = std::getenv("SVO_PYTHON");
  const std::string interpreter = python != nullptr ? python : "/usr/bin/python3";
  const std::string command = "'" + interpreter + "' '" + plotScript.string() + "' '" +
                              (dir / "study.json").string() + "' '" + dir.string() + "' > '" +
                              (dir / "charts.log").string() + "' 2>&1";
  std::vector<std::string> charts;
  if (std::system(command.c_str()) == 0) {
    for (const char* part : kPartOrder) {
      const fs::path chart = dir / ("chart-" + std::string(part) + ".png");
      if (fs::exists(chart)) charts.push_back(chart.filename().string());
    }
  } else {
    files.chartWarning = "no charts: " + interpreter + " " + plotScript.string() +
                         " failed (python3-matplotlib missing?), see " +
                         (dir / "charts.log").string();
  }

  std::vector<const StudyMeasurement*> order;
  for (const StudyMeasurement& m : results.measurements) {
    if (m.error.empty()) order.push_back(&m);
  }
  std::sort(order.begin(), order.end(), [](const StudyMeasurement* a, const StudyMeasurement* b) {
    const ErrorStats* ea = partError(*a, "indirect-diffuse");
    const ErrorStats* eb = partError(*b, "indirect-diffuse");
    const double va = ea ? ea->meanRelativeError : 1e30, vb = eb ? eb->meanRelativeError : 1e30;
    return va < vb;
  });
  std::ostringstream md;
  md << "# Study: " << results.scene << "\n\n";
  md << "Renderer: " << results.renderer << ". Reference: " << results.reference.dump()
     << ".\n\nErrors are against the reference path tracer over lit pixels, geometric edges "
        "masked (definitions: docs/accuracy.md). MRE: mean relative error; rel. mean: relative "
        "error of the mean (negative: too dark).\n\n";
  for (const std::string& chart : charts) md << "![" << chart << "](" << chart << ")\n\n";
  if (!files.chartWarning.empty()) md << "(" << files.chartWarning << ")\n\n";
  md << "| configuration | frame ms | cones ms | indirect MRE | indirect rel. mean | AO MRE | "
        "direct MRE | total MRE | image | indirect error |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  if (results.referenceTotal.width > 0) {
    md << "| reference | | | | | | | | ![](images/reference.png) | |\n";
  }
  for (const StudyMeasurement* m : order) {
    char ms[64];
    std::snprintf(ms, sizeof ms, "%.1f | %.1f", m->frameMs,
                  m->passesMs.count("cones") ? m->passesMs.at("cones") : 0.0);
    md << "| " << m->label << " | " << ms << " | " << percent(partError(*m, "indirect-diffuse"))
       << " | " << percent(partError(*m, "indirect-diffuse"), true) << " | "
       << percent(partError(*m, "ao")) << " | " << percent(partError(*m, "direct")) << " | "
       << percent(partError(*m, "total")) << " | ![](images/" << m->id << ".png) | ![](images/"
       << m->id << "-error.png) |\n";
  }
  if (!order.empty() && !order.front()->surfaces.empty()) {
    md << "\nIndirect diffuse per surface, best configuration (" << order.front()->label
       << "):\n\n| surface | pixels | rel. mean | MRE |\n|---|---|---|---|\n";
    for (const auto& [name, s] : order.front()->surfaces) {
      md << "| " << name << " | " << s.pixels << " | " << percent(&s, true) << " | " << percent(&s)
         << " |\n";
    }
  }
  bool anyFailed = false;
  for (const StudyMeasurement& m : results.measurements) {
    if (m.error.empty()) continue;
    if (!anyFailed) md << "\nFailed configurations:\n\n";
    anyFailed = true;
    md << "- " << m.label << ": " << m.error << "\n";
  }
  writeFileAtomic(dir / "study.md", md.str());
  files.written.push_back((dir / "study.md").string());
  for (const std::string& chart : charts) files.written.push_back((dir / chart).string());
  return files;
}

}  // namespace svo::app
