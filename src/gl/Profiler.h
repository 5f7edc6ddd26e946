// Names and times every pass, with one of two clocks:
//   - GpuTimer: GL timestamp queries from a pool. Nothing waits in the frame: a frame's
//     queries are read back at the end of the frame two later (endFrame), when the GPU has
//     long finished them, so its times appear with two frames' latency.
//   - CpuFinish: CPU time between glFinish calls, recorded at once. For drivers whose timer
//     queries return zero (Mesa llvmpipe), and for benchmarks that ask for it; it stalls the
//     pipeline at every scope by design.
#pragma once

#include <chrono>
#include <cstdint>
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
  enum class Clock { GpuTimer, CpuFinish };
  // The frames between a frame's end and the reading of its timer queries.
  static constexpr int kLatency = 2;

  // `gpuTimers`: whether timer queries work (ContextInfo::timerQueries).
  explicit Profiler(bool gpuTimers) : Profiler(gpuTimers ? Clock::GpuTimer : Clock::CpuFinish) {}
  explicit Profiler(Clock clock) : clock_(clock) {}

  class Scope {
   public:
    Scope(Profiler& profiler, std::string name);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Profiler& profiler_;
    std::string name_;
    GLuint begin_ = 0;
    std::chrono::steady_clock::time_point start_;
  };

  // Times from construction to destruction of the returned scope. Scopes may nest.
  [[nodiscard]] Scope scope(std::string name) { return Scope(*this, std::move(name)); }

  // Ends frame frameIndex(): reads back the timer queries of the frames kLatency or more
  // before it (completedFrame() then holds the newest of them). With the CPU clock the
  // frame's own times are complete at once.
  void endFrame();
  // Reads back the oldest frame still pending, waiting for the GPU if need be; false if none.
  bool resolveFrame();
  [[nodiscard]] int frameIndex() const { return frame_; }
  // The times of the newest frame read back (each pass's totalMs summed within that frame),
  // and its index (-1 before any).
  [[nodiscard]] const std::vector<PassTiming>& completedFrame() const { return completed_; }
  [[nodiscard]] int completedFrameIndex() const { return completedIndex_; }

  // All times so far. These wait for every pending timer query first: a caller that asks
  // for the numbers now gets them (benchmarks); a frame loop reads completedFrame() instead.
  [[nodiscard]] const std::vector<PassTiming>& passes() const;
  [[nodiscard]] const PassTiming* find(const std::string& name) const;
  // One line per pass: name, last ms, calls, and the clock used.
  [[nodiscard]] std::string table() const;

  [[nodiscard]] Clock clock() const { return clock_; }
  [[nodiscard]] bool gpuTimers() const { return clock_ == Clock::GpuTimer; }
  // Scopes whose timer queries have not been read yet, and timer query results read so far.
  [[nodiscard]] std::size_t pendingScopes() const { return pending_.size(); }
  [[nodiscard]] std::uint64_t queriesRead() const { return queriesRead_; }
  [[nodiscard]] std::size_t queryPoolSize() const { return queries_.size(); }
  // Forgets the recorded times (not the pending queries, nor completedFrame()).
  void clear() { passes_.clear(); }

 private:
  struct Pending {
    std::string name;
    GLuint begin = 0, end = 0;
    int frame = 0;
  };
  GLuint acquireQuery();
  // Reads back the oldest pending frame into passes_ and completed_.
  bool resolveOldest() const;
  static void record(std::vector<PassTiming>& list, const std::string& name, double ms, bool gpu);

  Clock clock_;
  int frame_ = 0;
  std::vector<gl::Query> queries_;  // the pool: every query made
  std::vector<PassTiming> current_;  // CPU clock: the times of the frame under way
  // Mutable: reading the times reads back what is pending (logically const).
  mutable std::vector<GLuint> free_;      // ids of the pool's queries not in use
  mutable std::vector<Pending> pending_;  // in the order the scopes ended
  mutable std::vector<PassTiming> passes_;
  mutable std::vector<PassTiming> completed_;
  mutable int completedIndex_ = -1;
  mutable std::uint64_t queriesRead_ = 0;
};

}  // namespace svo
