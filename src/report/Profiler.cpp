#include "report/Profiler.h"

#include <cstdio>

namespace svo {

Profiler::Scope::Scope(Profiler& profiler, std::string name)
    : profiler_(profiler), name_(std::move(name)) {
  if (profiler_.gpuTimers_) {
    // Timestamps rather than GL_TIME_ELAPSED, so that scopes may nest.
    begin_ = gl::Query(name_ + ".begin", GL_TIMESTAMP);
    end_ = gl::Query(name_ + ".end", GL_TIMESTAMP);
    glQueryCounter(begin_.id(), GL_TIMESTAMP);
  } else {
    glFinish();
  }
  start_ = std::chrono::steady_clock::now();
}

Profiler::Scope::~Scope() {
  if (profiler_.gpuTimers_) {
    glQueryCounter(end_.id(), GL_TIMESTAMP);
    GLuint64 t0 = 0, t1 = 0;
    glGetQueryObjectui64v(begin_.id(), GL_QUERY_RESULT, &t0);
    glGetQueryObjectui64v(end_.id(), GL_QUERY_RESULT, &t1);
    profiler_.record(name_, double(t1 - t0) * 1e-6, true);
  } else {
    glFinish();
    const auto end = std::chrono::steady_clock::now();
    profiler_.record(name_, std::chrono::duration<double, std::milli>(end - start_).count(), false);
  }
}

void Profiler::record(const std::string& name, double ms, bool gpu) {
  for (PassTiming& p : passes_) {
    if (p.name == name) {
      p.milliseconds = ms;
      p.totalMs += ms;
      ++p.calls;
      p.gpuTimer = gpu;
      return;
    }
  }
  passes_.push_back(PassTiming{name, ms, ms, 1, gpu});
}

const PassTiming* Profiler::find(const std::string& name) const {
  for (const PassTiming& p : passes_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string Profiler::table() const {
  std::string out;
  char line[256];
  for (const PassTiming& p : passes_) {
    std::snprintf(line, sizeof line, "  %-28s %10.3f ms  (%d call%s, %s)\n", p.name.c_str(),
                  p.milliseconds, p.calls, p.calls == 1 ? "" : "s",
                  p.gpuTimer ? "GPU timer" : "CPU+glFinish");
    out += line;
  }
  return out;
}

}  // namespace svo
