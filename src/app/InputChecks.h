// Checks of the command line that apply across subcommands: every floating-point option must
// be finite, and no output path may be an input of the same run (or a folder).
#pragma once

#include <vector>

#include "report/OutputFiles.h"

namespace CLI {
class App;
}

namespace svo::app {

// Adds to every option of `app` and its subcommands whose values are floating-point numbers
// a check that each value is finite: "nan", "inf" and 1e999 are errors naming the flag.
// CLI::Range and CLI::NonNegativeNumber let NaN through (every comparison with it is false).
void requireFiniteNumbers(CLI::App& app);

// Throws OutputError when an output is a folder, is one of `inputs`, or is an earlier
// output: "<flag>: <path> is also <the other>; refusing to overwrite an input".
void checkOutputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace svo::app
