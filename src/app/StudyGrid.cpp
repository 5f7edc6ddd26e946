#include "app/StudyGrid.h"

#include <cstdio>
#include <stdexcept>

#include "gi/ConeTracer.h"
#include "gi/FrameOptions.h"

namespace svo::app {

std::string StudyConfig::settingsId() const {
  char text[96];
  std::snprintf(text, sizeof text, "d%d-c%s-a%.0f-s%.2f-%s", depth, coneSet.c_str(),
                double(aperture), double(step), skip ? "skip" : "noskip");
  // Full resolution keeps the ids it always had (cached images and reports name them).
  return indirectScale > 1 ? std::string(text) + "-x" + std::to_string(indirectScale) : std::string(text);
}

std::string StudyConfig::id() const {
  return store == StoreKind::Dense ? "dense-" + settingsId() : settingsId();
}

std::string StudyConfig::label() const {
  char text[96];
  std::snprintf(text, sizeof text, "%sc %.0f\u00b0 s%.2g%s%s", coneSet.c_str(), double(aperture),
                double(step), skip ? "" : " no-skip",
                indirectScale > 1 ? (" /" + std::to_string(indirectScale)).c_str() : "");
  return (store == StoreKind::Dense ? storeFamily(store, depth) + " "
                                    : "D" + std::to_string(depth) + " ") +
         text;
}

std::string StudyConfig::family() const {
  return storeFamily(store, depth);
}

nlohmann::json StudyConfig::parameters() const {
  return {{"store", storeName(store)}, {"depth", depth}, {"cones", coneSet},
          {"aperture", aperture},      {"step", step},   {"skip", skip},
          {"ao_falloff", aoFalloff},   {"indirect_scale", indirectScale}};
}

IndirectSettings StudyConfig::indirect() const {
  // Through the frame options, as render and demo map them (gi/FrameOptions.h).
  FrameOptions f;
  f.coneSet = parseConeSet(coneSet);
  f.apertureDegrees = aperture;
  f.stepFactor = step;
  f.skipEmpty = skip;
  f.aoFalloff = aoFalloff;
  f.indirectScale = indirectScale;
  return indirectSettingsOf(f);
}

std::vector<StudyConfig> studyConfigs(const StudyGridArgs& args) {
  if (args.depths.empty()) throw std::invalid_argument("--depths: expected at least one depth");
  if (args.coneSets.empty() || args.apertures.empty() || args.steps.empty()) {
    throw std::invalid_argument("--cones, --apertures, --steps: expected at least one value each");
  }
  for (const std::string& c : args.coneSets) (void)parseConeSet(c);  // throws naming it
  if (args.indirectScales.empty()) {
    throw std::invalid_argument("--indirect-scales: expected at least one scale");
  }
  for (int s : args.indirectScales) {
    if (s < 1 || s > 8) {
      throw std::invalid_argument("--indirect-scales: " + std::to_string(s) + ", expected 1 to 8");
    }
  }
  if (args.stores.empty()) throw std::invalid_argument("--store: expected octree, dense or both");
  std::vector<StoreKind> stores;
  for (const std::string& s : args.stores) stores.push_back(parseStoreKind(s));
  std::vector<StudyConfig> out;
  const auto add = [&](StudyConfig c) {
    for (const StudyConfig& o : out) {
      if (o.id() == c.id()) return;
    }
    out.push_back(c);
  };
  for (int depth : args.depths) {
    for (StoreKind store : stores) {
      StudyConfig base;
      base.store = store;
      base.depth = depth;
      base.aoFalloff = args.aoFalloff;
      if (args.grid == "axes") {
        add(base);
        for (const std::string& c : args.coneSets) {
          StudyConfig v = base;
          v.coneSet = c;
          add(v);
        }
        for (float a : args.apertures) {
          StudyConfig v = base;
          v.aperture = a;
          add(v);
        }
        for (float s : args.steps) {
          StudyConfig v = base;
          v.step = s;
          add(v);
        }
        if (args.skipOff) {
          StudyConfig v = base;
          v.skip = false;
          add(v);
        }
        for (int s : args.indirectScales) {
          StudyConfig v = base;
          v.indirectScale = s;
          add(v);
        }
      } else if (args.grid == "full") {
        for (const std::string& c : args.coneSets) {
          for (float a : args.apertures) {
            for (float s : args.steps) {
              for (int k = 0; k < (args.skipOff ? 2 : 1); ++k) {
                for (int n : args.indirectScales) {
                  StudyConfig v = base;
                  v.coneSet = c;
                  v.aperture = a;
                  v.step = s;
                  v.skip = k == 0;
                  v.indirectScale = n;
                  add(v);
                }
              }
            }
          }
        }
      } else {
        throw std::invalid_argument("--grid: \"" + args.grid + "\", expected axes or full");
      }
    }
  }
  return out;
}

}  // namespace svo::app
