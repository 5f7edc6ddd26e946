#include "scene/SceneLoader.h"

#include <algorithm>
#include <cctype>

#include "scene/Validate.h"

namespace svo {

Scene loadScene(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return loadObj(path);
  if (ext == ".gltf" || ext == ".glb") return loadGltf(path);
  if (ext == ".json") return loadSceneFile(path);
  detail::requireFile(path);
  detail::throwError(path.string(), "", "unknown file type \"" + ext + "\"",
                     "an .obj, .gltf, .glb or .json file");
}

}  // namespace svo
