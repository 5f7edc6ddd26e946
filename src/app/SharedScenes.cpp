#include "app/SharedScenes.h"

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

}  // namespace svo::app
