// Whether the renderer validates its GL work: gl::checkErrors after each pass (glGetError
// and the KHR_debug messages) and glObjectLabel on every object it makes, for debuggers.
// On in debug builds; off in release builds (NDEBUG) unless asked for, with setChecks(true)
// or SVO_GL_CHECKS=1 in the environment (SVO_GL_CHECKS=0 switches them off in any build).
#pragma once

namespace svo::gl {

[[nodiscard]] bool checksEnabled();
void setChecks(bool on);

}  // namespace svo::gl
