// Builds GL programs from the files in shaders/: resolves #include "file", prepends
// #version 450 and the defines, and reports compile and link errors as file:line with the
// offending source line.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gl/Handles.h"

namespace svo::gl {

class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ShaderDefine {
  std::string name;
  std::string value;
};

// The source of one stage after #include resolution, with a table from GLSL source-string
// numbers (used in #line directives) to the files they came from.
struct ResolvedSource {
  std::string text;
  std::vector<std::filesystem::path> files;
};

class ShaderLibrary {
 public:
  // `root` defaults to $SVO_SHADER_DIR, else the source tree's shaders/ folder.
  explicit ShaderLibrary(std::filesystem::path root = {});

  [[nodiscard]] const std::filesystem::path& root() const { return root_; }

  // Resolves `file` (relative to the root) with its includes; throws ShaderError naming the
  // including file and line for a missing include, and for an include cycle.
  [[nodiscard]] ResolvedSource resolve(const std::string& file,
                                       const std::vector<ShaderDefine>& defines) const;

  // Compiles each stage file (the stage comes from the extension: .vert .geom .frag .comp)
  // and links them into a program labelled `label`.
  [[nodiscard]] Program build(const std::string& label, const std::vector<std::string>& stages,
                              const std::vector<ShaderDefine>& defines = {}) const;

  // Rewrites a driver log ("0:12(3): error ..." or "0(12) : error ...") to
  // "file:12: error ..." followed by the source line. Exposed for tests.
  [[nodiscard]] static std::string explainLog(const std::string& log, const ResolvedSource& source);

 private:
  std::filesystem::path root_;
};

GLenum stageFromExtension(const std::filesystem::path& file);

}  // namespace svo::gl
