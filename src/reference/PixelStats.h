// Per-pixel running statistics of one part (Welford's update, exact for any number of
// rounds) and the noise figures of a whole part: the relative standard error the reference
// stops at, measured over the lit pixels from the per-pixel sample variances.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "reference/PathTracer.h"
#include "reference/ReferenceRenderer.h"

namespace svo::reference {

struct PartAccumulator {
  glm::dvec3 mean{0.0};
  double greyMean = 0.0;  // of the channel average (r + g + b) / 3
  double greyM2 = 0.0;    // sum of squared deviations of the channel average

  // The n-th sample (n from 1).
  void add(const glm::dvec3& value, std::uint64_t n) {
    const double inv = 1.0 / double(n);
    mean += (value - mean) * inv;
    const double grey = (value.x + value.y + value.z) / 3.0;
    const double delta = grey - greyMean;
    greyMean += delta * inv;
    greyM2 += delta * (grey - greyMean);
  }
  // The standard error of the mean of the channel average after n samples (NaN below 2).
  [[nodiscard]] double standardError(int n) const {
    if (n < 2) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(std::max(0.0, greyM2) / (double(n) * double(n - 1)));
  }
};

// A lit pixel is a hit pixel whose channel average is above this fraction of the part's
// mean over the hit pixels.
inline constexpr double kLitFraction = 0.01;

inline ReferencePart measurePart(const std::string& name,
                                 const std::vector<PartAccumulator>& pixels,
                                 const std::vector<PrimaryHit>& primary, int spp) {
  ReferencePart part;
  part.name = name;
  part.noisy = true;
  std::size_t hits = 0;
  double greySum = 0.0;
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    if (!primary[p].hit) continue;
    ++hits;
    part.mean += pixels[p].mean;
    greySum += pixels[p].greyMean;
  }
  if (hits == 0) return part;
  part.mean /= double(hits);
  const double threshold = kLitFraction * greySum / double(hits);
  double litSum = 0.0, se2Sum = 0.0;
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    if (!primary[p].hit || !(pixels[p].greyMean > threshold)) continue;
    ++part.litPixels;
    litSum += pixels[p].greyMean;
    const double se = pixels[p].standardError(spp);
    se2Sum += se * se;
  }
  if (part.litPixels == 0 || !(litSum > 0.0)) return part;  // nothing lit: nothing to measure
  const double n = double(part.litPixels);
  const double litMean = litSum / n;
  part.rse = std::sqrt(se2Sum / n) / litMean;
  part.imageMeanRse = std::sqrt(se2Sum) / n / litMean;
  return part;
}

// Direct light and emission are computed once per pixel: no noise.
inline ReferencePart deterministicPart(const std::string& name,
                                       const std::vector<PrimaryHit>& primary, bool direct) {
  ReferencePart part;
  part.name = name;
  std::size_t hits = 0;
  double greySum = 0.0;
  for (const PrimaryHit& x : primary) {
    if (!x.hit) continue;
    ++hits;
    const glm::dvec3 v = direct ? x.direct : x.emission;
    part.mean += v;
    greySum += (v.x + v.y + v.z) / 3.0;
  }
  if (hits == 0) return part;
  part.mean /= double(hits);
  const double threshold = kLitFraction * greySum / double(hits);
  for (const PrimaryHit& x : primary) {
    const glm::dvec3 v = direct ? x.direct : x.emission;
    if (x.hit && (v.x + v.y + v.z) / 3.0 > threshold) ++part.litPixels;
  }
  return part;
}

}  // namespace svo::reference
