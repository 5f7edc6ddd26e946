#include "app/InputChecks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

namespace svo::app {

namespace {

// Empty when `text` is not a number at all (CLI11's own conversion reports that) or a finite
// one; else the error.
std::string finiteCheck(std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return {};
  if (std::isfinite(value) && std::isfinite(static_cast<float>(value))) return {};
  return "'" + text + "' is not a finite number";
}

void addFiniteChecks(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name().rfind("FLOAT", 0) == 0) {
      option->check(CLI::Validator(finiteCheck, ""));
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) addFiniteChecks(*sub);
}

}  // namespace

void requireFiniteNumbers(CLI::App& app) {
  addFiniteChecks(app);
}

void checkOutputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  std::vector<NamedPath> earlier;
  for (const NamedPath& out : outputs) {
    if (out.path.empty()) continue;
    checkOutputFile(out.path, out.name, inputs);
    try {
      checkOutputFile(out.path, out.name, earlier);
    } catch (const OutputError&) {
      for (const NamedPath& e : earlier) {
        try {
          checkOutputFile(out.path, out.name, {e});
        } catch (const OutputError&) {
          throw OutputError(out.name + ": " + out.path.string() + " is also " + e.name +
                            ", expected a different file for each output");
        }
      }
      throw;
    }
    earlier.push_back(out);
  }
}

}  // namespace svo::app
