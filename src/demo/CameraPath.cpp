#include "demo/CameraPath.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace svo::demo {

CameraPath::CameraPath(std::vector<CameraKey> keys, const std::string& source)
    : keys_(std::move(keys)) {
  if (keys_.size() < 2) {
    throw CameraPathError(source + ": " + std::to_string(keys_.size()) +
                          " key frame(s), expected at least 2");
  }
  for (std::size_t i = 1; i < keys_.size(); ++i) {
    if (!(keys_[i].time > keys_[i - 1].time)) {
      throw CameraPathError(source + ": key frame " + std::to_string(i + 1) + " at time " +
                            std::to_string(keys_[i].time) +
                            " is not after the one before it; times must increase");
    }
  }
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (glm::length(keys_[i].target - keys_[i].position) <= 0.0f) {
      throw CameraPathError(source + ": key frame " + std::to_string(i + 1) +
                            ": the target equals the position");
    }
  }
}

CameraPath CameraPath::parse(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::vector<CameraKey> keys;
  int lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::vector<std::string> words;
    for (std::string w; fields >> w;) words.push_back(w);
    if (words.empty()) continue;
    const std::string where = source + ":" + std::to_string(lineNumber) + ": ";
    if (words.size() != 7) {
      throw CameraPathError(where + std::to_string(words.size()) +
                            " values, expected 7: time px py pz tx ty tz");
    }
    float v[7];
    for (int k = 0; k < 7; ++k) {
      const std::string& w = words[std::size_t(k)];
      std::size_t used = 0;
      bool ok = true;
      try {
        v[k] = std::stof(w, &used);
      } catch (const std::exception&) {
        ok = false;
      }
      if (!ok || used != w.size() || !std::isfinite(v[k])) {
        throw CameraPathError(where + "'" + w + "' is not a number");
      }
    }
    keys.push_back({v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}});
  }
  return CameraPath(std::move(keys), source);
}

CameraPath CameraPath::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw CameraPathError(file.string() + ": cannot open the camera path file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

CameraPath CameraPath::orbit(const glm::vec3& position, const glm::vec3& pivot, float seconds,
                             float turns) {
  const glm::vec3 offset = position - pivot;
  const float radius = std::sqrt(offset.x * offset.x + offset.z * offset.z);
  const float start = std::atan2(offset.z, offset.x);
  const int n = std::max(2, int(std::ceil(64.0f * std::abs(turns))) + 1);
  std::vector<CameraKey> keys;
  for (int i = 0; i < n; ++i) {
    const float f = float(i) / float(n - 1);
    const float a = start + f * turns * 2.0f * 3.14159265f;
    keys.push_back({f * std::max(seconds, 1e-3f),
                    pivot + glm::vec3(radius * std::cos(a), offset.y, radius * std::sin(a)),
                    pivot});
  }
  return CameraPath(std::move(keys), "orbit");
}

CameraKey CameraPath::at(float time) const {
  if (keys_.empty()) return {};
  if (time <= keys_.front().time) return keys_.front();
  if (time >= keys_.back().time) return keys_.back();
  std::size_t i = 1;
  while (keys_[i].time < time) ++i;
  const CameraKey& a = keys_[i - 1];
  const CameraKey& b = keys_[i];
  const float f = (time - a.time) / (b.time - a.time);
  return {time, glm::mix(a.position, b.position, f), glm::mix(a.target, b.target, f)};
}

}  // namespace svo::demo
