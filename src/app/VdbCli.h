// The OpenVDB commands (export-vdb, compare-vdb): declared once, for the svo program and for
// the OpenVDB tool (tools/vdb, svo-vdb), which share their options, checks and code.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/Commands.h"

namespace svo::app {

struct VdbCommands {
  ExportVdbArgs exportVdb;
  CompareVdbArgs compareVdb;
  CLI::App* exportCmd = nullptr;
  CLI::App* compareCmd = nullptr;
};

// Adds export-vdb and compare-vdb to `cli`. The export's provenance string is `program`, the
// version and the command line (argv).
void addVdbCommands(CLI::App& cli, VdbCommands& commands, const std::string& program, int argc,
                    char** argv);

// After parsing: if export-vdb or compare-vdb was chosen, refuses an output that is also an
// input, runs it and returns its exit status; otherwise returns nothing.
std::optional<int> runVdbCommands(const VdbCommands& commands);

}  // namespace svo::app
