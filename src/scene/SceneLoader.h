// Entry points for loading scenes. Every function throws SceneError on bad input.
#pragma once

#include <filesystem>

#include "scene/Scene.h"

namespace svo {

// Chooses the loader by extension: .obj, .gltf, .glb or .json (the scene file).
Scene loadScene(const std::filesystem::path& path);

Scene loadObj(const std::filesystem::path& path);
Scene loadGltf(const std::filesystem::path& path);
Scene loadSceneFile(const std::filesystem::path& path);
// Parses scene-file JSON text; `baseDir` resolves relative mesh and texture paths and
// `name` is used in error messages.
Scene parseSceneFile(const std::string& json, const std::filesystem::path& baseDir,
                     const std::string& name);

// The embedded default scene (scenes/cornell-box.json, compiled into the library).
Scene loadDefaultScene();

}  // namespace svo
