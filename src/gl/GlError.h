// GL errors as exceptions that name the pass, and KHR_debug messages routed to the log.
#pragma once

#include <stdexcept>
#include <string>

namespace svo::gl {

class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws GlError if glGetError reports anything, or if the debug callback recorded an
// error message since the last check. `pass` names what was running.
void checkErrors(const char* pass);

// Installs the KHR_debug callback. Messages are printed to stderr when `verbose` (debug
// builds); errors are always recorded so that checkErrors can report their text.
void installDebugCallback(bool verbose);

const char* errorName(unsigned int error);

}  // namespace svo::gl
