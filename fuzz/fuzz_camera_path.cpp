// The demo's camera path file through svo::demo::CameraPath::parse, then sampled.
#include <cmath>
#include <cstdlib>
#include <string>

#include "demo/CameraPath.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const svo::demo::CameraPath path = svo::demo::CameraPath::parse(text, "fuzz");
    for (float t : {-1.0f, 0.0f, 0.5f, 1.0f, 1e6f}) {
      const svo::demo::CameraKey k = path.at(path.keys().front().time + t * path.duration());
      if (!std::isfinite(k.position.x) || !std::isfinite(k.target.x)) std::abort();
    }
  } catch (const svo::demo::CameraPathError&) {
  }
  return 0;
}
