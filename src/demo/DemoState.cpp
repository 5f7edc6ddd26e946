#include "demo/DemoState.h"

#include <algorithm>
#include <cmath>

namespace svo::demo {

const char* viewName(View view) {
  switch (view) {
    case View::Final:
      return "final image";
    case View::Direct:
      return "direct light";
    case View::IndirectDiffuse:
      return "indirect diffuse";
    case View::Glossy:
      return "glossy";
    case View::Ao:
      return "ambient occlusion";
    case View::Normal:
      return "normals";
    case View::Albedo:
      return "albedo";
    case View::Voxels:
      return "voxels of a level";
    case View::NodeBoxes:
      return "octree node boxes";
    case View::BrickSlice:
      return "brick-pool slice";
  }
  return "?";
}

const char* brickTextureName(BrickTexture t) {
  switch (t) {
    case BrickTexture::Albedo:
      return "albedo";
    case BrickTexture::Normal:
      return "normal";
    case BrickTexture::Emission:
      return "emission";
    case BrickTexture::Opacity:
      return "opacity";
    case BrickTexture::RadianceXp:
      return "radiance +X";
  }
  return "?";
}

FrameOptions demoFrameDefaults() {
  FrameOptions f;
  f.shadowResolution = 256;
  return f;
}

IndirectSettings indirectSettings(const DemoControls& c) { return indirectSettingsOf(c.frame); }

RenderSettings renderSettings(const DemoControls& c, int width, int height) {
  return renderSettingsOf(c.frame, width, height);
}

glm::ivec2 frameSize(const DemoControls& c, int fbWidth, int fbHeight) {
  if (fbWidth <= 0 || fbHeight <= 0) return {0, 0};
  const int s = std::max(1, c.renderScale);
  return {std::max(1, fbWidth / s), std::max(1, fbHeight / s)};
}

LightControls lightControlsOf(const Light& light) {
  return {light.position, light.direction, light.color, light.intensity};
}

void applyLight(const LightControls& c, Light& light) {
  light.position = c.position;
  const float length = glm::length(c.direction);
  if (length > 1e-6f) light.direction = c.direction / length;
  light.color = glm::clamp(c.color, glm::vec3(0.0f), glm::vec3(1.0f));
  light.intensity = std::max(0.0f, c.intensity);
}

namespace {

bool sameLight(const LightControls& a, const LightControls& b) {
  return a.position == b.position && a.direction == b.direction && a.color == b.color &&
         a.intensity == b.intensity;
}

}  // namespace

ControlChanges compare(const DemoControls& a, const DemoControls& b) {
  ControlChanges c;
  c.rebuildOctree = a.depth != b.depth || a.store != b.store;
  c.light = !sameLight(a.light, b.light);
  // Every frame option (the shared table's fields) and the frame size.
  c.settings = a.frame != b.frame || a.renderScale != b.renderScale;
  return c;
}

glm::vec3 animationOffset(float t, float speed, float amplitude, const glm::vec3& towards) {
  glm::vec3 dir(towards.x, 0.0f, towards.z);
  dir = glm::length(dir) > 1e-6f ? glm::normalize(dir) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 side(-dir.z, 0.0f, dir.x);
  const float w = 2.0f * 3.14159265f * speed / 4.0f;
  const float a = w * t;
  return amplitude * (dir * 0.5f * (1.0f - std::cos(a)) + side * 0.5f * std::sin(a) +
                      glm::vec3(0.0f, 0.15f * (1.0f - std::cos(2.0f * a)), 0.0f));
}

void TimingHistory::add(const std::vector<PassTiming>& passes) {
  for (const PassTiming& p : passes) add(p.name, p.totalMs);
}

void TimingHistory::add(const std::string& name, double milliseconds) {
  for (auto& [n, ms] : pending_) {
    if (n == name) {
      ms += milliseconds;
      return;
    }
  }
  pending_.emplace_back(name, milliseconds);
}

void TimingHistory::endFrame() {
  for (const auto& [name, ms] : pending_) {
    auto [it, inserted] = series_.try_emplace(name);
    Series& s = it->second;
    if (inserted) {
      s.order = series_.size() - 1;
      s.smoothed = ms;
    } else {
      s.smoothed += smoothing_ * (ms - s.smoothed);
    }
    s.last = ms;
    s.history.push_back(float(ms));
    while (s.history.size() > length_) s.history.pop_front();
  }
  pending_.clear();
  ++frames_;
}

const TimingHistory::Series* TimingHistory::find(const std::string& name) const {
  auto it = series_.find(name);
  return it == series_.end() ? nullptr : &it->second;
}

std::vector<std::string> TimingHistory::names() const {
  std::vector<std::pair<std::size_t, std::string>> order;
  for (const auto& [name, s] : series_) order.emplace_back(s.order, name);
  std::sort(order.begin(), order.end());
  std::vector<std::string> out;
  for (auto& [o, n] : order) out.push_back(n);
  return out;
}

void TimingHistory::clear() {
  series_.clear();
  pending_.clear();
  frames_ = 0;
}

}  // namespace svo::demo
