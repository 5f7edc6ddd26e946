// The options of a frame that `svo render`, `svo demo` and `svo study` share: the effects and
// their blend factors, the cones, the shadows and the image. One table, frameOptionTable(),
// gives each option its flag, its JSON key, its panel label, its help, its range and where it
// goes, and feeds the command line (app/FrameFlags.h), the demo's panel, the JSON stats and
// the study's sweep, so that the three cannot drift apart. docs/architecture.md, "Options".
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "gi/ConeTracePass.h"
#include "gi/ConeTracer.h"
#include "render/RenderSettings.h"

namespace svo {

struct FrameOptions {
  // Cones (docs/cone-tracing.md).
  ConeSet coneSet = ConeSet::NormalPlusSix;
  float apertureDegrees = 60.0f;  // diffuse cones' full angle
  float stepFactor = 0.5f;        // step length / cone diameter
  bool skipEmpty = true;          // empty-space skipping
  float aoFalloff = 2.0f;         // occlusion weight 1 / (1 + k d), d in grid units
  int indirectScale = 1;          // the cone targets are the image / this per axis
  int bounces = 1;                // bounces of indirect light (IndirectSettings::bounces)
  bool edgeUpsample = true;       // upsample those targets edge-aware (else bilinear)
  // Effects and their blend factors (docs/rendering.md, "Compositing").
  bool direct = true;
  bool indirect = true;  // indirect diffuse light; the diffuse cones also run for AO
  bool glossy = true;
  bool ao = true;
  bool softShadows = false;  // shadow cones instead of the shadow maps
  float shadowApertureDegrees = 6.0f;
  float weightDirect = 1.0f;
  float weightIndirect = 1.0f;
  float weightGlossy = 1.0f;
  float weightAo = 1.0f;
  // Direct light and image.
  bool shadows = true;
  int shadowResolution = 512;  // texels per side of each shadow map (per cube face)
  int pcfRadius = 1;
  bool ambient = true;
  float ambientRadiance = 0.03f;  // W/(m^2 sr), grey, from every direction
  float exposureEv = 0.0f;
  ToneMap toneMap = ToneMap::AcesFitted;
  bool fxaa = false;  // anti-alias the display image (the linear one is not changed)

  bool operator==(const FrameOptions&) const = default;
};

// The renderer's and the cone tracer's settings for the options (one mapping for every
// command): an effect that is off has blend factor 0; the diffuse cones run for indirect
// light or AO.
RenderSettings renderSettingsOf(const FrameOptions& options, int width, int height);
IndirectSettings indirectSettingsOf(const FrameOptions& options);

// One row of the table.
struct FrameOption {
  // The field it sets. A choice (an enum) is kept as its index in `choices`.
  using Field = std::variant<bool FrameOptions::*, int FrameOptions::*, float FrameOptions::*,
                             ConeSet FrameOptions::*, ToneMap FrameOptions::*>;
  const char* flag;     // CLI11 spelling: "--aperture"; a switch "--soft-shadows" or "!--no-ao"
  const char* key;      // JSON key and the study's parameter name
  const char* group;    // JSON object it goes into: "cones", "effects" or "image"
  const char* section;  // demo panel section: "Voxels and cones", "Effects" or "Image"
  const char* label;    // demo panel label
  const char* help;     // CLI help
  Field field;
  double min = 0.0, max = 0.0;  // the range (numbers), for the CLI, the panel and the study
  const char* format = nullptr;  // panel number format
  // A choice's names on the command line and in JSON, and in the panel; in enum order.
  std::vector<std::string> choices{};
  std::vector<std::string> choiceLabels{};
  // The panel shows the row only while this switch is on (nullptr: always).
  bool FrameOptions::*shownWhen = nullptr;
};

const std::vector<FrameOption>& frameOptionTable();
// The row of a flag ("--aperture") or JSON key ("aperture_degrees"); throws
// std::invalid_argument naming it when there is none.
const FrameOption& frameOption(const std::string& flagOrKey);

// A number option's value, and the check of a value against its range: throws
// std::invalid_argument naming the flag, the value and the range.
double numberValue(const FrameOption& option, const FrameOptions& options);
void checkRange(const FrameOption& option, double value);
// A choice option's index and name.
int choiceIndex(const FrameOption& option, const FrameOptions& options);
void setChoice(const FrameOption& option, FrameOptions& options, int index);
// Every option as "key = value" text, in table order (for logs and tests).
std::string describe(const FrameOptions& options);

}  // namespace svo
