// A rendered frame's parts against the reference's, the way the study, the tests and the
// demo compare them: over the pixels where both hit a surface, geometric edges removed, and
// per part over its lit pixels (docs/accuracy.md).
#pragma once

#include <map>
#include <string>

#include "reference/ErrorMetrics.h"
#include "reference/ReferenceRenderer.h"

namespace svo {

struct PartComparison {
  std::map<std::string, ErrorStats> parts;     // direct, indirect-diffuse, glossy, ao, total
  std::map<std::string, ErrorStats> surfaces;  // indirect-diffuse per mesh (named surfaces)
  ImageF indirectError;                        // |relative error| of indirect-diffuse
  std::size_t comparablePixels = 0;
};

// `parts`: the renderer's parts by name, each the reference's size; `positions`: the
// G-buffer's world positions (a = 1 where a surface was hit). A geometric edge is a change of
// mesh in the reference or a jump of more than `edgeJump` world units between neighbouring
// G-buffer positions. Parts whose reference has no lit pixel (glossy on a Lambertian scene)
// are left out; surfaces with fewer than 16 lit pixels too.
PartComparison compareToReference(const std::map<std::string, ImageF>& parts,
                                  const ReferenceImages& reference, const ImageF& positions,
                                  float edgeJump);

}  // namespace svo
