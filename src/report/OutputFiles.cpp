#include "report/OutputFiles.h"

#include <cstdio>
#include <fstream>
#include <random>
#include <system_error>

#include <stb_image_write.h>

namespace svo {
namespace fs = std::filesystem;

void writeFileAtomic(const fs::path& path, const std::string& bytes) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw OutputError(path.string() + ": is a folder, expected a file name");
  }
  if (!fs::is_directory(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) {
      throw OutputError(path.string() + ": cannot write, the folder " + dir.string() +
                        " does not exist and cannot be made" + (ec ? ": " + ec.message() : ""));
    }
  }
  std::random_device rd;
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(path.string() + ": cannot write, the folder is not writable");
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw OutputError(path.string() + ": writing failed (disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string reason = ec.message();  // before remove() overwrites ec
    fs::remove(tmp, ec);
    throw OutputError(path.string() + ": cannot replace the file: " + reason);
  }
}

namespace {

// The same file: equivalent() when both exist, else the same absolute normal path.
bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return !ca.empty() && ca == cb;
}

}  // namespace

void checkOutputFile(const fs::path& path, const std::string& flag,
                     const std::vector<NamedPath>& inputs) {
  if (path.empty()) return;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw OutputError(flag + ": " + path.string() + " is a folder, expected a file name");
  }
  for (const NamedPath& input : inputs) {
    if (input.path.empty()) continue;
    if (sameFile(path, input.path)) {
      throw OutputError(flag + ": " + path.string() + " is also " + input.name +
                        "; refusing to overwrite an input, expected a different output path");
    }
  }
}

void writePng(const fs::path& path, int width, int height, int channels,
              const std::vector<std::uint8_t>& pixels) {
  if (width <= 0 || height <= 0 || (channels != 3 && channels != 4) ||
      pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels)) {
    throw OutputError(path.string() + ": bad image dimensions for PNG");
  }
  std::string encoded;
  auto sink = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
  };
  if (stbi_write_png_to_func(sink, &encoded, width, height, channels, pixels.data(),
                             width * channels) == 0) {
    throw OutputError(path.string() + ": PNG encoding failed");
  }
  writeFileAtomic(path, encoded);
}

void checkOutputFolder(const fs::path& dir, const std::string& flag) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError(flag + ": " + dir.string() + " is a file, expected a folder");
  }
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(flag + ": " + dir.string() +
                      ": cannot write, the folder does not exist and cannot be made");
  }
  const fs::path probe = dir / (".svo-write-probe-" + std::to_string(std::random_device{}()));
  {
    std::ofstream out(probe);
    if (!out) {
      throw OutputError(flag + ": " + dir.string() + ": cannot write, the folder is not writable");
    }
  }
  fs::remove(probe, ec);
}

}  // namespace svo
