// Dispatching one-dimensional compute work of any size (see shaders/shared/dispatch.h).
#pragma once

#include <cstdint>

#include <glad/gl.h>

#include "shared/dispatch.h"

namespace svo::gl {

// Dispatches at least `threads` threads of the bound compute program (groups of 64, split
// over x and y); nothing when threads is 0. Shaders index with svoThreadIndex().
inline void dispatchThreads(std::uint64_t threads) {
  if (threads == 0) return;
  const glm::uvec3 g = shared::svoDispatchGroups(std::uint32_t(threads));
  glDispatchCompute(g.x, g.y, g.z);
}

}  // namespace svo::gl
