#include "app/SharedScenes.h"

#include <cstdio>
#include <cstdlib>

namespace svo::app {

std::filesystem::path sharedScenesDir() {
  const char* env = std::getenv("SVO_SCENES_DIR");
  if (env != nullptr && *env != '\0') return std::filesystem::path(env);
  return std::filesystem::path("..") / "shared" / "scenes";
}

std::filesystem::path sharedBunny() {
  const std::filesystem::path bunny = sharedScenesDir() / "bunny" / "stanford-bunny.obj";
  std::error_code ec;
  return std::filesystem::is_regular_file(bunny, ec) ? bunny : std::filesystem::path();
}

std::vector<std::string> defaultScenes(const char* command) {
  std::vector<std::string> scenes{""};  // the embedded Cornell box
  const std::filesystem::path bunny = sharedBunny();
  if (!bunny.empty()) {
    scenes.push_back(bunny.string());
  } else {
    std::fprintf(stderr,
                 "%s: %s not found (set SVO_SCENES_DIR to the shared scenes folder), measuring "
                 "the default scene only\n",
                 command, (sharedScenesDir() / "bunny" / "stanford-bunny.obj").string().c_str());
  }
  return scenes;
}

}  // namespace svo::app
