// Scripted camera paths for tests and benchmarks: key frames of (time, position, target),
// interpolated linearly, read from a text file or made by orbit() around a point.
//
// File format: one key frame per line, "time px py pz tx ty tz" (seconds, world units),
// times strictly increasing, at least two key frames; '#' starts a comment; blank lines are
// skipped. Before the first time the first key holds, after the last the last.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace svo::demo {

class CameraPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraKey {
  float time = 0.0f;
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f};
};

class CameraPath {
 public:
  CameraPath() = default;
  // Throws CameraPathError naming `source` and the line when the keys are not as above.
  explicit CameraPath(std::vector<CameraKey> keys, const std::string& source = "camera path");

  // Parses the text of a path file; errors read "SOURCE:LINE: what was wrong".
  static CameraPath parse(const std::string& text, const std::string& source);
  // Reads and parses a file; a missing or unreadable file is an error naming it.
  static CameraPath load(const std::filesystem::path& file);
  // `turns` full turns about `pivot` in `seconds`, starting at `position`, at constant height
  // and radius: 64 key frames per turn.
  static CameraPath orbit(const glm::vec3& position, const glm::vec3& pivot, float seconds,
                          float turns = 1.0f);

  [[nodiscard]] CameraKey at(float time) const;
  [[nodiscard]] const std::vector<CameraKey>& keys() const { return keys_; }
  [[nodiscard]] float duration() const {
    return keys_.empty() ? 0.0f : keys_.back().time - keys_.front().time;
  }
  [[nodiscard]] bool empty() const { return keys_.empty(); }

 private:
  std::vector<CameraKey> keys_;
};

}  // namespace svo::demo
