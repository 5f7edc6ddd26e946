// How far a rendered part is from its reference, over a mask of pixels: the numbers the
// tests, the study and the demo report (definitions in docs/accuracy.md). Works on linear
// RGB images of equal size; nothing here touches OpenGL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/Image.h"

namespace svo {

// Which pixels count: 1 = in, 0 = out. Same size as the images.
struct PixelMask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> in;

  [[nodiscard]] std::size_t count() const;
  [[nodiscard]] bool at(int x, int y) const {
    return in[std::size_t(y) * std::size_t(width) + std::size_t(x)] != 0;
  }
};

// Every pixel.
PixelMask fullMask(int width, int height);
// Pixels whose reference luminance is above `fraction` of the reference's mean luminance over
// `within` (default: all pixels): the "lit" pixels of a part.
PixelMask litMask(const ImageF& reference, float fraction = 0.01f);
PixelMask litMask(const ImageF& reference, const PixelMask& within, float fraction = 0.01f);
// Pixels whose id equals `id` (an id image holds one integer id per pixel as its red channel,
// e.g. the mesh index of the primary hit; negative: background).
PixelMask idMask(const ImageF& ids, int id);
// Pixels at a geometric edge: the id differs from a 4-neighbour's, or the position (rgb of a
// position image) jumps by more than `jump` world units; these are removed from comparisons,
// because rasterization and ray casting may disagree there by a pixel.
PixelMask edgeMask(const ImageF& ids, const ImageF& positions, float jump);
// a and not b.
PixelMask without(const PixelMask& a, const PixelMask& b);
PixelMask both(const PixelMask& a, const PixelMask& b);

// Rec. 709 luminance of linear RGB.
double luminance(const glm::dvec3& c);

struct ErrorStats {
  std::size_t pixels = 0;      // in the mask
  glm::dvec3 meanActual{0.0};  // per channel, over the mask
  glm::dvec3 meanReference{0.0};
  double relativeErrorOfMean = 0.0;  // luminance: (mean actual - mean reference) / mean ref.
  glm::dvec3 bias{0.0};              // the same per channel: < 0 too dark, > 0 too bright
  double meanRelativeError = 0.0;    // mean over pixels of |a - r| / (r + floor), luminance
  double rmse = 0.0;                 // sqrt of the mean squared difference over the channels
  double relativeRmse = 0.0;         // rmse / mean reference luminance
  double ssim = 1.0;                 // mean SSIM of luminance (11x11 Gaussian, sigma 1.5)
  double leak = 0.0;                 // actual energy where the reference is dark (below
                                     // `darkFraction` of its mean) / reference energy, luminance
  std::size_t darkPixels = 0;        // pixels of the mask where the reference is dark
};

struct ErrorOptions {
  // Relative errors divide by r + floor, floor = this fraction of the mean reference
  // luminance over the mask: keeps nearly black pixels from dominating the mean.
  double floorFraction = 0.01;
  // Reference pixels below this fraction of the mean count as dark (leaking).
  double darkFraction = 0.01;
};

// `actual` against `reference` over `mask` (sizes must match; throws std::invalid_argument
// naming the sizes otherwise).
ErrorStats compareImages(const ImageF& actual, const ImageF& reference, const PixelMask& mask,
                         const ErrorOptions& options = {});

// One line for logs: "rel. mean -12.3%, MRE 15.1%, RMSE 0.012 (8.1%), SSIM 0.93, leak 0.4%,
// bias r -10% g -12% b -15%, 3842 px".
std::string describe(const ErrorStats& s);

// |actual - reference| / (reference + floor) per pixel as a grey image (luminance), for heat
// maps; pixels outside the mask are 0.
ImageF relativeErrorImage(const ImageF& actual, const ImageF& reference, const PixelMask& mask,
                          const ErrorOptions& options = {});

}  // namespace svo
