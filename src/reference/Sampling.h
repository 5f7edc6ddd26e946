// Small sampling routines of the reference path tracer: orthonormal frames, the cosine-
// weighted hemisphere, uniform directions on the sphere and in a cone, the power heuristic,
// and a discrete distribution (emitter triangles and lights by power).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/glm.hpp>

namespace svo::reference {

inline constexpr double kPi = std::numbers::pi;

// An orthonormal frame with z = n (Duff et al. 2017, "Building an orthonormal basis,
// revisited").
struct Frame {
  glm::dvec3 x, y, z;
  explicit Frame(const glm::dvec3& n) : z(n) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    x = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    y = glm::dvec3(b, sign + n.y * n.y * a, -n.y);
  }
  [[nodiscard]] glm::dvec3 toWorld(const glm::dvec3& l) const {
    return l.x * x + l.y * y + l.z * z;
  }
  [[nodiscard]] glm::dvec3 toLocal(const glm::dvec3& w) const {
    return {glm::dot(w, x), glm::dot(w, y), glm::dot(w, z)};
  }
};

// Cosine-weighted direction about +z (Malley's method: a uniform disk point lifted up);
// pdf cos(theta) / pi.
inline glm::dvec3 cosineHemisphere(const glm::dvec2& u) {
  const double r = std::sqrt(u.x);
  const double phi = 2.0 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u.x))};
}

// Uniform on the unit sphere; pdf 1 / (4 pi).
inline glm::dvec3 uniformSphere(const glm::dvec2& u) {
  const double z = 1.0 - 2.0 * u.x;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Uniform in the cone of directions within acos(cosMax) of +z; pdf 1 / (2 pi (1 - cosMax)).
inline glm::dvec3 uniformCone(const glm::dvec2& u, double cosMax) {
  const double z = 1.0 - u.x * (1.0 - cosMax);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Veach's power heuristic (beta = 2) for one sample of each of two strategies: the weight of
// the strategy whose density is `a`.
inline double powerHeuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

// Picks index i with probability weights[i] / sum (weights >= 0).
class Distribution {
 public:
  Distribution() = default;
  explicit Distribution(const std::vector<double>& weights) {
    cdf_.reserve(weights.size());
    double sum = 0.0;
    for (double w : weights) {
      sum += std::max(w, 0.0);
      cdf_.push_back(sum);
    }
    total_ = sum;
    probability_.reserve(weights.size());
    for (double w : weights) probability_.push_back(sum > 0.0 ? std::max(w, 0.0) / sum : 0.0);
  }
  [[nodiscard]] bool empty() const { return !(total_ > 0.0); }
  [[nodiscard]] double total() const { return total_; }
  [[nodiscard]] double probability(std::size_t i) const {
    return i < probability_.size() ? probability_[i] : 0.0;
  }
  // The index whose cdf interval holds u * total; never one of probability 0.
  [[nodiscard]] std::size_t sample(double u) const {
    const double target = u * total_;
    auto it = std::upper_bound(cdf_.begin(), cdf_.end(), target);
    std::size_t i =
        std::size_t(std::min<std::ptrdiff_t>(it - cdf_.begin(), std::ptrdiff_t(cdf_.size()) - 1));
    while (i > 0 && probability_[i] == 0.0) --i;
    while (i + 1 < probability_.size() && probability_[i] == 0.0) ++i;
    return i;
  }

 private:
  std::vector<double> cdf_;
  std::vector<double> probability_;
  double total_ = 0.0;
};

}  // namespace svo::reference
