// OBJ and MTL through svo::loadObj. The input is the OBJ text, optionally followed by a line
// "#MTL" and the text of the material library it names as "mtllib fuzz.mtl".
#include <string>

#include "FuzzFile.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t split = text.find("\n#MTL\n");
  const std::string obj = text.substr(0, split);
  const std::string mtl = split == std::string::npos ? std::string() : text.substr(split + 6);
  svo::fuzz::writeInput("fuzz.mtl", reinterpret_cast<const std::uint8_t*>(mtl.data()), mtl.size());
  const auto path =
      svo::fuzz::writeInput("fuzz.obj", reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size());
  try {
    (void)svo::loadObj(path);
  } catch (const svo::SceneError&) {
  }
  return 0;
}
