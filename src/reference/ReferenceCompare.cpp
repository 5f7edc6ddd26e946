#include "reference/ReferenceCompare.h"

namespace svo {

PartComparison compareToReference(const std::map<std::string, ImageF>& parts,
                                  const ReferenceImages& ref, const ImageF& positions,
                                  float edgeJump) {
  PixelMask hit = fullMask(ref.width, ref.height);
  for (std::size_t p = 0; p < hit.in.size(); ++p) {
    hit.in[p] = ref.total.rgba[4 * p + 3] > 0.5f && positions.rgba[4 * p + 3] > 0.5f ? 1 : 0;
  }
  const PixelMask comparable = without(hit, edgeMask(ref.meshId, positions, edgeJump));
  PartComparison out;
  out.comparablePixels = comparable.count();
  for (const auto& [name, image] : parts) {
    const ImageF* reference = ref.image(name);
    if (reference == nullptr) continue;
    const PixelMask lit = litMask(*reference, comparable);
    if (lit.count() == 0) continue;
    out.parts[name] = compareImages(image, *reference, lit);
  }
  const auto indirect = parts.find("indirect-diffuse");
  if (indirect == parts.end()) return out;
  const PixelMask lit = litMask(ref.indirectDiffuse, comparable);
  out.indirectError = relativeErrorImage(indirect->second, ref.indirectDiffuse, lit);
  for (std::size_t id = 0; id < ref.meshNames.size(); ++id) {
    const PixelMask surface = both(lit, idMask(ref.meshId, int(id)));
    if (surface.count() < 16) continue;
    out.surfaces[ref.meshNames[id]] =
        compareImages(indirect->second, ref.indirectDiffuse, surface);
  }
  return out;
}

}  // namespace svo
