// Memory and frame time over many frames (render --frames N): the process's resident memory
// after each frame and the frame's wall time, with the least-squares slope of memory per frame
// over the frames after warm-up. A leak shows as a steady positive slope.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace svo {

struct SoakSummary {
  std::size_t frames = 0;
  std::size_t firstFitted = 0;  // frames [firstFitted, frames) are in the slope
  double rssFirstMiB = 0.0, rssLastMiB = 0.0, rssMaxMiB = 0.0;
  double slopeKiBPerFrame = 0.0;  // of the resident memory, least squares
  double frameMsMedian = 0.0, frameMsP95 = 0.0, frameMsMax = 0.0;
  [[nodiscard]] std::string text() const;  // one line
};

// The resident set size of this process in bytes (/proc/self/statm), 0 where unknown.
std::uint64_t residentBytes();

class FrameSoak {
 public:
  void sample(double frameMs);  // after each frame, with the frame's wall time
  [[nodiscard]] SoakSummary summary() const;

 private:
  std::vector<double> rss_;  // bytes
  std::vector<double> ms_;
};

}  // namespace svo
