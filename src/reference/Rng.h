// Counter-based random numbers for the reference path tracer: the stream of one (pixel,
// sample) pair is a pure function of the seed, the pixel and the sample index, so an image
// does not depend on the number of threads, on which thread took which pixel, nor on how the
// samples were split into rounds.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace svo::reference {

// The SplitMix64 finalizer (Steele, Lea, Flood 2014): a bijection of 64-bit words that
// mixes every input bit into every output bit.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample)
      : key_(mix64(mix64(mix64(seed) ^ pixel) ^ (sample * 0xD1B54A32D192ED03ull))) {}

  // Uniform in [0, 1): 53 random bits of the counter's hash.
  double uniform() {
    const std::uint64_t bits = mix64(key_ ^ (++counter_ * 0xA24BAED4963EE407ull));
    return double(bits >> 11) * 0x1.0p-53;
  }
  glm::dvec2 uniform2() {
    const double a = uniform();
    return {a, uniform()};
  }
  [[nodiscard]] std::uint64_t drawn() const { return counter_; }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace svo::reference
