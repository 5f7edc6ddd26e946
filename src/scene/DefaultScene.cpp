// The embedded default scene: scenes/cornell-box.json, compiled into the library by CMake
// (cmake/Embed.cmake) so that the program needs no source tree to show it.
#include "scene/SceneLoader.h"

extern const char* const svo_default_scene_json;

namespace svo {

Scene loadDefaultScene() {
  Scene scene = parseSceneFile(svo_default_scene_json, std::filesystem::path(), "<default>");
  scene.source = "<default>";
  return scene;
}

}  // namespace svo
