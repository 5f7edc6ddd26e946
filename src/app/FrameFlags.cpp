#include "app/FrameFlags.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <type_traits>

namespace svo::app {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

void addFrameOptions(CLI::App& command, FrameOptions& options) {
  for (const FrameOption& o : frameOptionTable()) {
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(options.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            command.add_flag(o.flag, options.*member, o.help);
          } else if constexpr (std::is_enum_v<T>) {
            const FrameOption* row = &o;
            command
                .add_option_function<std::string>(
                    o.flag,
                    [&options, row](const std::string& name) {
                      const auto it = std::find(row->choices.begin(), row->choices.end(), lower(name));
                      setChoice(*row, options, int(it - row->choices.begin()));
                    },
                    o.help)
                ->check(CLI::IsMember(o.choices, CLI::ignore_case))
                ->default_str(o.choices.at(std::size_t(choiceIndex(o, options))));
          } else {
            command.add_option(o.flag, options.*member, o.help)
                ->check(CLI::Range(T(o.min), T(o.max)))
                ->capture_default_str();
          }
        },
        o.field);
  }
}

CLI::Validator frameRange(const std::string& flag) {
  const FrameOption& o = frameOption(flag);
  return CLI::Range(o.min, o.max);
}

CLI::Validator frameChoices(const std::string& flag) {
  return CLI::IsMember(frameOption(flag).choices, CLI::ignore_case);
}

std::string frameHelp(const std::string& flag) { return frameOption(flag).help; }

nlohmann::json frameOptionsJson(const FrameOptions& options) {
  nlohmann::json out = nlohmann::json::object();
  for (const FrameOption& o : frameOptionTable()) {
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(options.*member)>;
          if constexpr (std::is_enum_v<T>) {
            out[o.group][o.key] = o.choices.at(std::size_t(options.*member));
          } else {
            out[o.group][o.key] = options.*member;
          }
        },
        o.field);
  }
  return out;
}

}  // namespace svo::app
