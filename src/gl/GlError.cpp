#include "gl/GlError.h"

#include "gl/Checks.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include <glad/gl.h>

namespace svo::gl {
namespace {

// The last error-type debug message of the current thread's context, consumed by
// checkErrors. Thread-local rather than global so two contexts on two threads don't mix.
thread_local std::string lastDebugError;
thread_local bool verboseDebug = false;

void GLAD_API_PTR onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                 GLsizei length, const GLchar* message, const void*) {
  (void)id;
  std::string text(message, length > 0 ? static_cast<size_t>(length) : std::string(message).size());
  // Compile and link failures are reported by the shader loader with file and line.
  if (type == GL_DEBUG_TYPE_ERROR && source != GL_DEBUG_SOURCE_SHADER_COMPILER)
    lastDebugError = text;
  if (verboseDebug && severity != GL_DEBUG_SEVERITY_NOTIFICATION &&
      source != GL_DEBUG_SOURCE_SHADER_COMPILER) {
    std::fprintf(stderr, "[gl debug] %s\n", text.c_str());
  }
}

bool defaultChecks() {
  const char* env = std::getenv("SVO_GL_CHECKS");
  if (env != nullptr && *env != '\0') return std::string(env) != "0";
#ifdef NDEBUG
  return false;
#else
  return true;
#endif
}

bool& checksFlag() {
  static bool on = defaultChecks();
  return on;
}

}  // namespace

bool checksEnabled() { return checksFlag(); }
void setChecks(bool on) { checksFlag() = on; }

const char* errorName(unsigned int error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    default:
      return "unknown GL error";
  }
}

void checkErrors(const char* pass) {
  if (!checksEnabled()) return;
  std::string errors;
  for (int i = 0; i < 16; ++i) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    if (!errors.empty()) errors += ", ";
    errors += errorName(e);
  }
  if (errors.empty() && lastDebugError.empty()) return;
  std::string message = std::string("OpenGL error in pass '") + pass + "': ";
  message += errors.empty() ? "debug message" : errors;
  if (!lastDebugError.empty()) message += " (" + lastDebugError + ")";
  lastDebugError.clear();
  throw GlError(message);
}

void installDebugCallback(bool verbose) {
  verboseDebug = verbose;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onDebugMessage, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

}  // namespace svo::gl
