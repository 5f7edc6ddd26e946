// The frame options (gi/FrameOptions.h) on the command line and in JSON: `render` and `demo`
// declare them all from the one table, with the same flags, help, ranges and defaults.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gi/FrameOptions.h"

namespace svo::app {

// Declares every row of frameOptionTable() on `command`, bound to `options` (whose values at
// this call are the defaults shown in --help): numbers range-checked, choices by name.
void addFrameOptions(CLI::App& command, FrameOptions& options);

// One row's check and help, for commands that take the same values in another shape (the
// study's lists, cone-check's two options): its range, or its choices by name.
CLI::Validator frameRange(const std::string& flag);
CLI::Validator frameChoices(const std::string& flag);
std::string frameHelp(const std::string& flag);

// The options as JSON, one object per group ("cones", "effects", "image"), keyed as the table.
nlohmann::json frameOptionsJson(const FrameOptions& options);

}  // namespace svo::app
