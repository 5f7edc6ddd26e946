#include "gl/Profiler.h"

#include <cstdio>

namespace svo {

Profiler::Scope::Scope(Profiler& profiler, std::string name)
    : profiler_(profiler), name_(std::move(name)) {
  if (profiler_.gpuTimers()) {
    // Timestamps rather than GL_TIME_ELAPSED, so that scopes may nest.
    begin_ = profiler_.acquireQuery();
    glQueryCounter(begin_, GL_TIMESTAMP);
  } else {
    glFinish();
  }
  start_ = std::chrono::steady_clock::now();
}

Profiler::Scope::~Scope() {
  if (profiler_.gpuTimers()) {
    const GLuint end = profiler_.acquireQuery();
    glQueryCounter(end, GL_TIMESTAMP);
    profiler_.pending_.push_back(Pending{name_, begin_, end, profiler_.frame_});
  } else {
    glFinish();
    const auto end = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(end - start_).count();
    record(profiler_.passes_, name_, ms, false);
    record(profiler_.current_, name_, ms, false);
  }
}

GLuint Profiler::acquireQuery() {
  if (free_.empty()) {
    queries_.emplace_back("profiler.timestamp", GL_TIMESTAMP);
    return queries_.back().id();
  }
  const GLuint id = free_.back();
  free_.pop_back();
  return id;
}

void Profiler::endFrame() {
  const int ended = frame_++;
  if (!gpuTimers()) {
    completed_ = std::move(current_);
    current_.clear();
    completedIndex_ = ended;
    return;
  }
  while (!pending_.empty() && pending_.front().frame <= ended - kLatency) resolveOldest();
}

bool Profiler::resolveFrame() { return resolveOldest(); }

bool Profiler::resolveOldest() const {
  if (pending_.empty()) return false;
  const int frame = pending_.front().frame;
  completed_.clear();
  std::size_t n = 0;
  for (; n < pending_.size() && pending_[n].frame == frame; ++n) {
    const Pending& p = pending_[n];
    GLuint64 t0 = 0, t1 = 0;
    glGetQueryObjectui64v(p.begin, GL_QUERY_RESULT, &t0);
    glGetQueryObjectui64v(p.end, GL_QUERY_RESULT, &t1);
    queriesRead_ += 2;
    const double ms = double(t1 - t0) * 1e-6;
    record(passes_, p.name, ms, true);
    record(completed_, p.name, ms, true);
    free_.push_back(p.begin);
    free_.push_back(p.end);
  }
  pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(n));
  completedIndex_ = frame;
  return true;
}

void Profiler::record(std::vector<PassTiming>& list, const std::string& name, double ms, bool gpu) {
  for (PassTiming& p : list) {
    if (p.name == name) {
      p.milliseconds = ms;
      p.totalMs += ms;
      ++p.calls;
      p.gpuTimer = gpu;
      return;
    }
  }
  list.push_back(PassTiming{name, ms, ms, 1, gpu});
}

const std::vector<PassTiming>& Profiler::passes() const {
  while (resolveOldest()) {
  }
  return passes_;
}

const PassTiming* Profiler::find(const std::string& name) const {
  for (const PassTiming& p : passes()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string Profiler::table() const {
  std::string out;
  char line[256];
  for (const PassTiming& p : passes()) {
    std::snprintf(line, sizeof line, "  %-28s %10.3f ms  (%d call%s, %s)\n", p.name.c_str(),
                  p.milliseconds, p.calls, p.calls == 1 ? "" : "s",
                  p.gpuTimer ? "GPU timer" : "CPU+glFinish");
    out += line;
  }
  return out;
}

}  // namespace svo
