// The one table of frame options (gi/FrameOptions.h) that render, demo and study share: every
// row is well formed, the command line takes every row with its range and its choices, the
// JSON holds every row, and the mapping gives the renderer and the cone tracer the options.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "app/FrameFlags.h"
#include "gi/FrameOptions.h"

using namespace svo;

namespace {

std::string plain(const char* flag) { return flag[0] == '!' ? flag + 1 : flag; }

// A command line that sets every row to a value other than its default: a switch given, a
// number at the end of its range away from the default, a choice's last (or first) name.
std::vector<std::string> everyRowChanged(const FrameOptions& defaults) {
  std::vector<std::string> args;
  for (const FrameOption& o : frameOptionTable()) {
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(defaults.*member)>;
          args.push_back(plain(o.flag));
          if constexpr (std::is_same_v<T, bool>) {
            return;
          } else if constexpr (std::is_enum_v<T>) {
            const int now = choiceIndex(o, defaults);
            const int other = now == int(o.choices.size()) - 1 ? 0 : int(o.choices.size()) - 1;
            args.push_back(o.choices[std::size_t(other)]);
          } else {
            const double v = double(defaults.*member) == o.max ? o.min : o.max;
            args.push_back(std::is_same_v<T, int> ? std::to_string(int(v)) : std::to_string(v));
          }
        },
        o.field);
  }
  return args;
}

void parse(CLI::App& app, std::vector<std::string> args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  app.parse(reversed);  // CLI11 takes the arguments in reverse order
}

}  // namespace

TEST_CASE("the frame option table names every option once, with a sound range", "[cpu][options]") {
  const FrameOptions defaults;
  std::set<std::string> flags, keys;
  std::set<const void*> fields;
  for (const FrameOption& o : frameOptionTable()) {
    INFO(o.flag);
    CHECK(flags.insert(plain(o.flag)).second);
    CHECK(keys.insert(o.key).second);
    CHECK(std::string(o.help).size() > 10);
    CHECK(std::string(o.label).size() > 1);
    const std::string group = o.group;
    CHECK((group == "cones" || group == "effects" || group == "image"));
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(defaults.*member)>;
          fields.insert(&(defaults.*member));
          if constexpr (std::is_same_v<T, int> || std::is_same_v<T, float>) {
            CHECK(o.min < o.max);
            CHECK(double(defaults.*member) >= o.min);
            CHECK(double(defaults.*member) <= o.max);
          } else if constexpr (std::is_enum_v<T>) {
            CHECK(o.choices.size() >= 2);
            CHECK(o.choiceLabels.size() == o.choices.size());
            CHECK(choiceIndex(o, defaults) < int(o.choices.size()));
          } else {
            // A switch that is on by default is spelled as its off switch, and the reverse.
            CHECK((o.flag[0] == '!') == (defaults.*member));
          }
        },
        o.field);
    if (o.shownWhen != nullptr) {
      bool found = false;
      for (const FrameOption& p : frameOptionTable()) {
        if (const auto* b = std::get_if<bool FrameOptions::*>(&p.field)) found |= *b == o.shownWhen;
      }
      CHECK(found);
    }
  }
  // Every row sets a field of its own, and every field has a row: the structured binding
  // compiles only while FrameOptions has exactly 26 fields, so a new field stops this test's
  // build until the count (and a row for it) is added.
  [[maybe_unused]] const auto& [f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12, f13, f14, f15,
                                f16, f17, f18, f19, f20, f21, f22, f23, f24, f25, f26] = defaults;
  CHECK(fields.size() == frameOptionTable().size());
  CHECK(frameOptionTable().size() == 26);
  CHECK_THROWS_WITH(frameOption("--no-such-option"), Catch::Contains("--no-such-option"));
  CHECK(std::string(frameOption("aperture_degrees").flag) == "--aperture");
}

TEST_CASE("the command line takes every frame option from the table", "[cpu][options]") {
  const FrameOptions defaults;
  CLI::App app;
  FrameOptions parsed;
  app::addFrameOptions(app, parsed);
  parse(app, everyRowChanged(defaults));
  // Every row's field moved away from its default.
  for (const FrameOption& o : frameOptionTable()) {
    INFO(o.flag);
    FrameOptions one = defaults;
    std::visit([&](auto member) { one.*member = parsed.*member; }, o.field);
    CHECK(one != defaults);
  }
  // The JSON holds every row under its group, with the parsed value.
  const nlohmann::json json = app::frameOptionsJson(parsed);
  for (const FrameOption& o : frameOptionTable()) {
    INFO(o.key);
    REQUIRE(json.contains(o.group));
    REQUIRE(json[o.group].contains(o.key));
  }
  CHECK(json["cones"]["aperture_degrees"].get<double>() == Approx(frameOption("--aperture").max));
  CHECK(json["cones"]["set"] == "19");
  CHECK(json["effects"]["soft_shadows"] == true);
  CHECK(json["image"]["tone_map"] == "clamp");
}

TEST_CASE("a frame option outside its range or choices is refused, naming the flag",
          "[cpu][options]") {
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--aperture", "200"}, {"--step", "0.01"}, {"--w-ao", "2"},
        {"--pcf", "9"}, {"--cones", "5"}, {"--tonemap", "filmic"}}) {
    INFO(bad[0] + " " + bad[1]);
    CLI::App app;
    FrameOptions parsed;
    app::addFrameOptions(app, parsed);
    try {
      parse(app, bad);
      FAIL("accepted");
    } catch (const CLI::ParseError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains(bad[0]));
    }
  }
  CHECK_THROWS_WITH(checkRange(frameOption("--aperture"), 1.0),
                    Catch::Contains("--aperture") && Catch::Contains("[5, 120]"));
}

TEST_CASE("the frame options reach the renderer and the cone tracer as every command maps them",
          "[cpu][options]") {
  FrameOptions o;
  o.direct = false;
  o.weightIndirect = 2.0f;
  o.indirect = false;  // AO stays on: the diffuse cones still run
  o.glossy = false;
  o.coneSet = ConeSet::Nineteen;
  o.apertureDegrees = 37.0f;
  o.indirectScale = 0;  // kept at least 1
  o.shadowResolution = 128;
  o.toneMap = ToneMap::Clamp;
  o.fxaa = true;
  const RenderSettings r = renderSettingsOf(o, 320, 200);
  CHECK(r.composite.fxaa);
  CHECK(r.width == 320);
  CHECK(r.height == 200);
  CHECK(r.composite.direct == 0.0f);
  CHECK(r.composite.indirectDiffuse == 0.0f);
  CHECK(r.composite.glossy == 0.0f);
  CHECK(r.composite.ao == 1.0f);
  CHECK(r.shadows.resolution == 128);
  CHECK(r.composite.toneMap == ToneMap::Clamp);
  const IndirectSettings i = indirectSettingsOf(o);
  CHECK(i.diffuse);
  CHECK_FALSE(i.glossy);
  CHECK(i.cones.set == ConeSet::Nineteen);
  CHECK(i.cones.apertureDegrees == 37.0f);
  CHECK(i.scale == 1);
  o.ao = false;
  CHECK_FALSE(indirectSettingsOf(o).diffuse);
}
