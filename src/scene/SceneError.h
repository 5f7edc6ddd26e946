#pragma once

#include <stdexcept>
#include <string>

namespace svo {

// Thrown for any input a loader rejects. what() names the file and, where it applies,
// the line or object, and says what was expected.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace svo
