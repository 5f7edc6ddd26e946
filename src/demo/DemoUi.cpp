#include "demo/DemoUi.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <imgui.h>

namespace svo::demo {
namespace {

bool combo(const char* label, int& value, const char* const* names, int count) {
  return ImGui::Combo(label, &value, names, count);
}

template <class Enum>
void enumCombo(const char* label, Enum& value, const char* const* names, int count) {
  int v = int(value);
  if (combo(label, v, names, count)) value = Enum(v);
}

}  // namespace

void drawFrameOptions(FrameOptions& options, const char* section) {
  for (const FrameOption& o : frameOptionTable()) {
    if (o.section == nullptr || std::strcmp(o.section, section) != 0) continue;
    if (o.shownWhen != nullptr && !(options.*o.shownWhen)) continue;
    ImGui::PushID(o.key);
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(options.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            ImGui::Checkbox(o.label, &(options.*member));
          } else if constexpr (std::is_enum_v<T>) {
            std::vector<const char*> names;
            for (const std::string& n : o.choiceLabels) names.push_back(n.c_str());
            int v = choiceIndex(o, options);
            if (combo(o.label, v, names.data(), int(names.size()))) setChoice(o, options, v);
          } else if constexpr (std::is_same_v<T, int>) {
            ImGui::SliderInt(o.label, &(options.*member), int(o.min), int(o.max));
          } else {
            // A range much wider than its start (blend factors, falloff, sky) on a log scale.
            const bool wide = o.min >= 0.0 && o.max >= 50.0;
            ImGui::SliderFloat(o.label, &(options.*member), float(o.min), float(o.max),
                               o.format != nullptr ? o.format : "%.3f",
                               wide ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
          }
        },
        o.field);
    ImGui::PopID();
  }
}

void drawControlsWindow(DemoControls& c, UiStatus& status) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 560), ImGuiCond_FirstUseEver);
  ImGui::Begin("svo demo");
  ImGui::TextWrapped("%s", status.scene.c_str());
  ImGui::Text("frame %d, camera %s%s", status.frame,
              status.cameraMode == CameraMode::Fly ? "fly" : "orbit",
              status.scripted ? " (scripted path)" : "");
  if (ImGui::Button(status.cameraMode == CameraMode::Fly ? "orbit camera (Tab)"
                                                         : "fly camera (Tab)"))
    status.toggleCamera = true;
  ImGui::SameLine();
  if (ImGui::Button("reload shaders (F5)")) status.reload = true;
  ImGui::SameLine();
  if (ImGui::Button("PNG (F12)")) status.screenshot = true;
  if (!status.shaderError.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
    ImGui::TextWrapped("shader reload failed, the old programs stay:\n%s",
                       status.shaderError.c_str());
    ImGui::PopStyleColor();
  }
  if (!status.message.empty()) ImGui::TextWrapped("%s", status.message.c_str());

  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
    static const char* views[kViewCount];
    for (int i = 0; i < kViewCount; ++i) views[i] = viewName(View(i));
    enumCombo("view", c.view, views, kViewCount);
    if (c.view == View::Voxels || c.view == View::NodeBoxes) {
      ImGui::SliderInt("level", &c.voxelLevel, 1, c.depth - 1);  // the leaves are level depth - 1
    }
    if (c.view == View::BrickSlice) {
      static const char* textures[kBrickTextureCount];
      for (int i = 0; i < kBrickTextureCount; ++i) textures[i] = brickTextureName(BrickTexture(i));
      enumCombo("texture", c.brickTexture, textures, kBrickTextureCount);
      ImGui::SliderInt("z slice", &c.brickSlice, 0, std::max(0, status.brickSlices - 1));
    }
    ImGui::SliderInt("render scale 1/N", &c.renderScale, 1, 4);
  }
  if (ImGui::CollapsingHeader("Voxels and cones", ImGuiTreeNodeFlags_DefaultOpen)) {
    int store = int(c.store);
    ImGui::RadioButton("sparse octree", &store, int(VoxelStore::SparseOctree));
    ImGui::SameLine();
    ImGui::RadioButton("dense grid (seed thesis)", &store, int(VoxelStore::DenseGrid));
    c.store = VoxelStore(store);
    ImGui::SliderInt("depth (rebuilds)", &c.depth, 4, status.maxDepth);
    drawFrameOptions(c.frame, "Voxels and cones");
  }
  if (ImGui::CollapsingHeader("Effects", ImGuiTreeNodeFlags_DefaultOpen)) {
    drawFrameOptions(c.frame, "Effects");
  }
  if (ImGui::CollapsingHeader("Direct light and image", ImGuiTreeNodeFlags_DefaultOpen)) {
    drawFrameOptions(c.frame, "Direct light and image");
  }
  if (ImGui::CollapsingHeader("Light and animation", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::DragFloat3("position", &c.light.position.x, 0.005f);
    ImGui::DragFloat3("direction", &c.light.direction.x, 0.01f, -1.0f, 1.0f);
    ImGui::ColorEdit3("colour", &c.light.color.x);
    ImGui::DragFloat("intensity", &c.light.intensity, 0.01f, 0.0f, 1e4f, "%.3f");
    ImGui::Checkbox("animate dynamic object (Space)", &c.animate);
    ImGui::SliderFloat("speed", &c.animationSpeed, 0.0f, 4.0f, "%.2f");
    ImGui::Text("offset %.3f %.3f %.3f, %u fragments", double(status.dynamicOffset.x),
                double(status.dynamicOffset.y), double(status.dynamicOffset.z),
                status.dynamicFragments);
  }
  ImGui::TextDisabled(
      "WASD/QE move, right drag look, Tab orbit (left drag, wheel), "
      "arrows move the light, F5 reload, F12 PNG, Esc quit");
  ImGui::End();
}

void drawProfilerWindow(const TimingHistory& history) {
  const float right = ImGui::GetIO().DisplaySize.x - 348.0f;
  ImGui::SetNextWindowPos(ImVec2(std::max(346.0f, right), 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(340, 300), ImGuiCond_FirstUseEver);
  ImGui::Begin("Profiler");
  static bool levels = false;
  ImGui::Checkbox("per-level passes", &levels);
  if (const TimingHistory::Series* frame = history.find("frame")) {
    ImGui::Text("frame %.1f ms (EMA), %.1f fps", frame->smoothed,
                frame->smoothed > 0.0 ? 1000.0 / frame->smoothed : 0.0);
    std::vector<float> values(frame->history.begin(), frame->history.end());
    ImGui::PlotLines("##frame", values.data(), int(values.size()), 0, "frame ms", 0.0f, FLT_MAX,
                     ImVec2(-1, 50));
  }
  if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("pass");
    ImGui::TableSetupColumn("ms (EMA)");
    ImGui::TableSetupColumn("history");
    ImGui::TableHeadersRow();
    for (const std::string& name : history.names()) {
      const TimingHistory::Series* s = history.find(name);
      if (name == "frame" || s == nullptr) continue;
      if (!levels && name.find(".level") != std::string::npos) continue;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%7.2f", s->smoothed);
      ImGui::TableNextColumn();
      std::vector<float> values(s->history.begin(), s->history.end());
      ImGui::PushID(name.c_str());
      ImGui::PlotLines("##h", values.data(), int(values.size()), 0, nullptr, 0.0f, FLT_MAX,
                       ImVec2(-1, 14));
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void drawMemoryWindow(const std::vector<MemoryLine>& lines) {
  const float right = ImGui::GetIO().DisplaySize.x - 348.0f;
  ImGui::SetNextWindowPos(ImVec2(std::max(346.0f, right), 316), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(340, 260), ImGuiCond_FirstUseEver);
  ImGui::Begin("Memory");
  std::uint64_t total = 0, used = 0;
  if (ImGui::BeginTable("memory", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("pool");
    ImGui::TableSetupColumn("MiB");
    ImGui::TableSetupColumn("used");
    ImGui::TableSetupColumn("use");
    ImGui::TableHeadersRow();
    for (const MemoryLine& l : lines) {
      total += l.allocatedBytes;
      used += l.usedBytes;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(l.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", double(l.allocatedBytes) / 1048576.0);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", double(l.usedBytes) / 1048576.0);
      ImGui::TableNextColumn();
      if (l.allocatedBytes > 0) {
        ImGui::Text("%3.0f%%", 100.0 * double(l.usedBytes) / double(l.allocatedBytes));
      }
    }
    ImGui::EndTable();
  }
  ImGui::Text("total %.2f MiB allocated, %.2f MiB used", double(total) / 1048576.0,
              double(used) / 1048576.0);
  ImGui::End();
}

}  // namespace svo::demo
