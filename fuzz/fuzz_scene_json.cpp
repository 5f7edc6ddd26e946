// The JSON scene file through svo::loadSceneFile (mesh files it names are looked up next to
// it; the fuzzer's inputs use inline triangles).
#include "FuzzFile.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = svo::fuzz::writeInput("fuzz.json", data, size);
  try {
    (void)svo::loadSceneFile(path);
  } catch (const svo::SceneError&) {
  }
  return 0;
}
