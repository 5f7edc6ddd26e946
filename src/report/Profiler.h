// Names and times every pass. Uses GL timer queries where the driver's return non-zero
// results, and CPU time between glFinish calls where they do not (Mesa llvmpipe).
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "gl/Handles.h"

namespace svo {

struct PassTiming {
  std::string name;
  double milliseconds = 0.0;  // the last measurement
  double totalMs = 0.0;       // summed over all calls
  int calls = 0;
  bool gpuTimer = false;  // measured with a GL timer query
};

class Profiler {
 public:
  // `gpuTimers`: whether timer queries work (ContextInfo::timerQueries).
  explicit Profiler(bool gpuTimers) : gpuTimers_(gpuTimers) {}

  class Scope {
   public:
    Scope(Profiler& profiler, std::string name);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Profiler& profiler_;
    std::string name_;
    gl::Query begin_;
    gl::Query end_;
    std::chrono::steady_clock::time_point start_;
  };

  // Times from construction to destruction of the returned scope. Scopes may nest.
  [[nodiscard]] Scope scope(std::string name) { return Scope(*this, std::move(name)); }

  [[nodiscard]] const std::vector<PassTiming>& passes() const { return passes_; }
  [[nodiscard]] const PassTiming* find(const std::string& name) const;
  [[nodiscard]] bool gpuTimers() const { return gpuTimers_; }
  // One line per pass: name, last ms, calls, and the clock used.
  [[nodiscard]] std::string table() const;
  void clear() { passes_.clear(); }

 private:
  void record(const std::string& name, double ms, bool gpu);
  bool gpuTimers_;
  std::vector<PassTiming> passes_;
};

}  // namespace svo
