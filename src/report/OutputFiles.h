// Writing output files atomically: to a temporary file next to the target, then a rename,
// so that a failed write never leaves a partial file behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace svo {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws OutputError naming the path when the folder is missing or not writable.
void writeFileAtomic(const std::filesystem::path& path, const std::string& bytes);

// A path with what it is on the command line, e.g. {"the scene", "box.obj"} or
// {"--json", "out.json"}.
struct NamedPath {
  std::string name;
  std::filesystem::path path;
};

// Checks, before any work, that the output `path` given by `flag` is not a folder and is not
// one of `inputs` (the same file by inode, or the same absolute path when one does not exist
// yet): throws OutputError naming both. An empty path or input is skipped.
void checkOutputFile(const std::filesystem::path& path, const std::string& flag,
                     const std::vector<NamedPath>& inputs);

// Checks, before any work, that files can be made in `dir` (made if missing): throws
// OutputError naming `flag` and the folder when it is a file, cannot be made or is not
// writable (a probe file is created and removed).
void checkOutputFolder(const std::filesystem::path& dir, const std::string& flag);

// 8-bit RGB or RGBA PNG, rows top to bottom.
void writePng(const std::filesystem::path& path, int width, int height, int channels,
              const std::vector<std::uint8_t>& pixels);

}  // namespace svo
