// glTF (text) and GLB (binary, magic "glTF") through svo::loadGltf.
#include <cstring>

#include "FuzzFile.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const auto path = svo::fuzz::writeInput(glb ? "fuzz.glb" : "fuzz.gltf", data, size);
  try {
    (void)svo::loadGltf(path);
  } catch (const svo::SceneError&) {
  }
  return 0;
}
