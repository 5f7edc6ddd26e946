#include "gi/FrameOptions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

namespace svo {

RenderSettings renderSettingsOf(const FrameOptions& o, int width, int height) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.ambient = o.ambient;
  s.ambientRadiance = glm::vec3(o.ambientRadiance);
  s.shadows.enabled = o.shadows;
  s.shadows.resolution = o.shadowResolution;
  s.shadows.pcfRadius = o.pcfRadius;
  s.composite.direct = o.direct ? o.weightDirect : 0.0f;
  s.composite.indirectDiffuse = o.indirect ? o.weightIndirect : 0.0f;
  s.composite.glossy = o.glossy ? o.weightGlossy : 0.0f;
  s.composite.ao = o.ao ? o.weightAo : 0.0f;
  s.composite.exposureEv = o.exposureEv;
  s.composite.toneMap = o.toneMap;
  s.composite.edgeAwareUpsample = o.edgeUpsample;
  s.composite.fxaa = o.fxaa;
  return s;
}

IndirectSettings indirectSettingsOf(const FrameOptions& o) {
  IndirectSettings s;
  s.cones.set = o.coneSet;
  s.cones.apertureDegrees = o.apertureDegrees;
  s.cones.stepFactor = o.stepFactor;
  s.cones.skipEmpty = o.skipEmpty;
  s.cones.aoFalloff = o.aoFalloff;
  s.diffuse = o.indirect || o.ao;  // the diffuse cones give AO too
  s.glossy = o.glossy;
  s.softShadows = o.softShadows;
  s.shadowApertureDegrees = o.shadowApertureDegrees;
  s.scale = std::max(1, o.indirectScale);
  s.bounces = std::max(1, o.bounces);
  return s;
}

namespace {

using O = FrameOptions;
constexpr const char* kCones = "Voxels and cones";
constexpr const char* kEffects = "Effects";
constexpr const char* kImage = "Direct light and image";

std::vector<FrameOption> makeTable() {
  std::vector<FrameOption> t;
  auto add = [&t](FrameOption o) { t.push_back(std::move(o)); };
  // Cones.
  add({"--cones", "set", "cones", kCones, "cone set",
       "Diffuse cone set: 7 (normal plus six), 6 (icosahedron) or 19 (for apertures near 37)",
       &O::coneSet, 0, 0, nullptr, {"7", "6", "19"},
       {"normal + 6 (7 cones)", "icosahedron (6 cones)", "19 cones (aperture ~37)"}});
  add({"--aperture", "aperture_degrees", "cones", kCones, "aperture (deg)",
       "Diffuse cones' full angle, degrees", &O::apertureDegrees, 5.0, 120.0, "%.0f"});
  add({"--step", "step", "cones", kCones, "step factor", "Cone step length / cone diameter",
       &O::stepFactor, 0.1, 2.0, "%.2f"});
  add({"!--no-skip", "skip_empty", "cones", kCones, "empty-space skipping",
       "Switch empty-space skipping off", &O::skipEmpty});
  add({"--ao-falloff", "ao_falloff", "cones", kCones, "AO falloff",
       "AO distance falloff k: weight 1/(1+k d), d in grid units", &O::aoFalloff, 0.0, 100.0,
       "%.1f"});
  add({"--indirect-scale", "indirect_scale", "cones", kCones, "cone targets 1/N",
       "Trace the cones at the image size / this", &O::indirectScale, 1, 8});
  add({"--bounces", "bounces", "cones", kCones, "bounces",
       "Bounces of indirect light: 1 gathers the lights' reflected light and the emission; N "
       "gathers N - 1 bounces into the radiance pool first (octree store only; the dense store "
       "has one)",
       &O::bounces, 1, 8});
  add({"!--no-edge-upsample", "edge_upsample", "cones", kCones, "edge-aware upsampling",
       "Upsample cones traced at --indirect-scale N > 1 bilinearly only, not weighted by how "
       "well each texel's surface matches the pixel's",
       &O::edgeUpsample});
  // Effects and their blend factors.
  add({"!--no-direct", "direct", "effects", kEffects, "direct", "No direct light in the composite",
       &O::direct});
  add({"--w-direct", "weight_direct", "effects", kEffects, "direct x",
       "Blend factor of the direct light", &O::weightDirect, 0.0, 100.0, "%.2f", {}, {},
       &O::direct});
  add({"!--no-indirect", "indirect", "effects", kEffects, "indirect",
       "No indirect diffuse light (the diffuse cones still give AO unless --no-ao)",
       &O::indirect});
  add({"--w-indirect", "weight_indirect", "effects", kEffects, "indirect x",
       "Blend factor of the indirect diffuse light", &O::weightIndirect, 0.0, 100.0, "%.2f", {},
       {}, &O::indirect});
  add({"!--no-glossy", "glossy", "effects", kEffects, "glossy", "No glossy cone", &O::glossy});
  add({"--w-glossy", "weight_glossy", "effects", kEffects, "glossy x",
       "Blend factor of the glossy light", &O::weightGlossy, 0.0, 100.0, "%.2f", {}, {},
       &O::glossy});
  add({"!--no-ao", "ao", "effects", kEffects, "AO", "No ambient occlusion in the composite",
       &O::ao});
  add({"--w-ao", "weight_ao", "effects", kEffects, "AO x",
       "Blend factor of the ambient occlusion", &O::weightAo, 0.0, 1.0, "%.2f", {}, {}, &O::ao});
  add({"--soft-shadows", "soft_shadows", "effects", kEffects, "soft shadows (cones)",
       "Shadow cones instead of the shadow maps", &O::softShadows});
  add({"--shadow-aperture", "shadow_aperture_degrees", "effects", kEffects, "shadow aperture",
       "Shadow cones' full angle, degrees", &O::shadowApertureDegrees, 0.5, 60.0, "%.1f", {}, {},
       &O::softShadows});
  // Direct light and image.
  add({"!--no-shadows", "shadows", "image", kImage, "shadow maps", "Switch the shadow maps off",
       &O::shadows});
  add({"--shadow-res", "shadow_resolution", "image", nullptr, "shadow map size",
       "Shadow map texels per side (per cube face)", &O::shadowResolution, 16, 8192});
  add({"--pcf", "pcf_radius", "image", kImage, "PCF radius", "PCF radius r: (2r+1)^2 taps",
       &O::pcfRadius, 0, 8, nullptr, {}, {}, &O::shadows});
  add({"!--no-ambient", "ambient", "image", kImage, "ambient", "Switch the constant sky term off",
       &O::ambient});
  add({"--ambient", "ambient_radiance", "image", kImage, "sky radiance",
       "Sky radiance, W/(m^2 sr)", &O::ambientRadiance, 0.0, 100.0, "%.3f", {}, {},
       &O::ambient});
  add({"--exposure", "exposure_ev", "image", kImage, "exposure (EV)",
       "Exposure in stops: radiance x 2^EV", &O::exposureEv, -20.0, 20.0, "%+.2f"});
  add({"--tonemap", "tone_map", "image", kImage, "tone map",
       "Tone map: aces (Narkowicz fit), reinhard or clamp", &O::toneMap, 0, 0, nullptr,
       {"aces", "reinhard", "clamp"}, {"ACES (fitted)", "Reinhard", "clamp"}});
  add({"--fxaa", "fxaa", "image", kImage, "anti-aliasing (FXAA-style)",
       "Anti-alias the display image (PNG, window) with an FXAA-style edge blend; the linear "
       "PFM is not changed",
       &O::fxaa});
  return t;
}

std::string plainFlag(const char* flag) { return flag[0] == '!' ? flag + 1 : flag; }

}  // namespace

const std::vector<FrameOption>& frameOptionTable() {
  static const std::vector<FrameOption> table = makeTable();
  return table;
}

const FrameOption& frameOption(const std::string& name) {
  for (const FrameOption& o : frameOptionTable()) {
    if (plainFlag(o.flag) == name || o.key == name) return o;
  }
  throw std::invalid_argument("no frame option named '" + name + "'");
}

double numberValue(const FrameOption& option, const FrameOptions& options) {
  return std::visit(
      [&](auto member) -> double {
        using T = std::remove_cvref_t<decltype(options.*member)>;
        if constexpr (std::is_same_v<T, int> || std::is_same_v<T, float>) {
          return double(options.*member);
        } else {
          throw std::invalid_argument(plainFlag(option.flag) + " is not a number option");
        }
      },
      option.field);
}

void checkRange(const FrameOption& option, double value) {
  if (!std::isfinite(value) || value < option.min || value > option.max) {
    char text[160];
    std::snprintf(text, sizeof text, "%s: %g is outside [%g, %g]", plainFlag(option.flag).c_str(),
                  value, option.min, option.max);
    throw std::invalid_argument(text);
  }
}

int choiceIndex(const FrameOption& option, const FrameOptions& options) {
  return std::visit(
      [&](auto member) -> int {
        using T = std::remove_cvref_t<decltype(options.*member)>;
        if constexpr (std::is_enum_v<T>) {
          return int(options.*member);
        } else {
          throw std::invalid_argument(plainFlag(option.flag) + " is not a choice");
        }
      },
      option.field);
}

void setChoice(const FrameOption& option, FrameOptions& options, int index) {
  if (index < 0 || index >= int(option.choices.size())) {
    throw std::invalid_argument(plainFlag(option.flag) + ": no choice " + std::to_string(index));
  }
  std::visit(
      [&](auto member) {
        using T = std::remove_cvref_t<decltype(options.*member)>;
        if constexpr (std::is_enum_v<T>) {
          options.*member = T(index);
        } else {
          throw std::invalid_argument(plainFlag(option.flag) + " is not a choice");
        }
      },
      option.field);
}

std::string describe(const FrameOptions& options) {
  std::string out;
  for (const FrameOption& o : frameOptionTable()) {
    std::string value;
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(options.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            value = options.*member ? "on" : "off";
          } else if constexpr (std::is_enum_v<T>) {
            value = o.choices.at(std::size_t(options.*member));
          } else {
            char text[32];
            std::snprintf(text, sizeof text, "%g", double(options.*member));
            value = text;
          }
        },
        o.field);
    if (!out.empty()) out += ", ";
    out += std::string(o.key) + " " + value;
  }
  return out;
}

}  // namespace svo
