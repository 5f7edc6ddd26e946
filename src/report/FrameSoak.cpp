#include "report/FrameSoak.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace svo {

std::uint64_t residentBytes() {
  long size = 0, resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  if (n != 2 || resident < 0) return 0;
  return std::uint64_t(resident) * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

void FrameSoak::sample(double frameMs) {
  rss_.push_back(double(residentBytes()));
  ms_.push_back(frameMs);
}

SoakSummary FrameSoak::summary() const {
  SoakSummary s;
  s.frames = rss_.size();
  if (s.frames == 0) return s;
  constexpr double kMiB = 1024.0 * 1024.0;
  s.rssFirstMiB = rss_.front() / kMiB;
  s.rssLastMiB = rss_.back() / kMiB;
  s.rssMaxMiB = *std::max_element(rss_.begin(), rss_.end()) / kMiB;
  // Warm-up: the first frames allocate shadow maps, driver caches and pools; skip a tenth
  // (at least one frame) when there are enough frames to fit a line to.
  s.firstFitted = s.frames >= 4 ? std::max<std::size_t>(1, s.frames / 10) : 0;
  const std::size_t n = s.frames - s.firstFitted;
  if (n >= 2) {
    double mx = 0.0, my = 0.0;
    for (std::size_t i = s.firstFitted; i < s.frames; ++i) {
      mx += double(i);
      my += rss_[i];
    }
    mx /= double(n);
    my /= double(n);
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = s.firstFitted; i < s.frames; ++i) {
      sxy += (double(i) - mx) * (rss_[i] - my);
      sxx += (double(i) - mx) * (double(i) - mx);
    }
    s.slopeKiBPerFrame = sxx > 0.0 ? sxy / sxx / 1024.0 : 0.0;
  }
  std::vector<double> ms = ms_;
  std::sort(ms.begin(), ms.end());
  s.frameMsMedian = ms[ms.size() / 2];
  s.frameMsP95 = ms[std::min(ms.size() - 1, (ms.size() * 95) / 100)];
  s.frameMsMax = ms.back();
  return s;
}

std::string SoakSummary::text() const {
  char line[320];
  std::snprintf(line, sizeof line,
                "soak: %zu frames, resident memory %.1f -> %.1f MiB (max %.1f), slope %.2f "
                "KiB/frame over frames %zu..%zu; frame time median %.2f ms, p95 %.2f ms, max "
                "%.2f ms",
                frames, rssFirstMiB, rssLastMiB, rssMaxMiB, slopeKiBPerFrame, firstFitted + 1,
                frames, frameMsMedian, frameMsP95, frameMsMax);
  return line;
}

}  // namespace svo
