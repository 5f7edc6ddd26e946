#include "reference/ErrorMetrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace svo {

namespace {

glm::dvec3 rgbAt(const ImageF& image, std::size_t p) {
  return {image.rgba[4 * p], image.rgba[4 * p + 1], image.rgba[4 * p + 2]};
}

void requireSize(const ImageF& image, int width, int height, const char* what) {
  if (image.width != width || image.height != height ||
      image.rgba.size() != std::size_t(width) * std::size_t(height) * 4) {
    throw std::invalid_argument(std::string(what) + " is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ", expected " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
}

PixelMask emptyMask(int width, int height) {
  PixelMask m;
  m.width = width;
  m.height = height;
  m.in.assign(std::size_t(width) * std::size_t(height), 0);
  return m;
}

// Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) of two luminance images over the mask:
// 11x11 Gaussian window, sigma 1.5, K1 = 0.01, K2 = 0.03, dynamic range `range`.
double ssim(const std::vector<double>& a, const std::vector<double>& b, const PixelMask& mask,
            double range) {
  const int w = mask.width, h = mask.height;
  constexpr int r = 5;
  double kernel[2 * r + 1];
  double sum = 0.0;
  for (int i = -r; i <= r; ++i) sum += kernel[i + r] = std::exp(-double(i * i) / (2.0 * 1.5 * 1.5));
  for (double& k : kernel) k /= sum;
  const double c1 = (0.01 * range) * (0.01 * range), c2 = (0.03 * range) * (0.03 * range);
  // Separable weighted moments, clamped at the image border.
  const auto blur = [&](const std::vector<double>& in) {
    std::vector<double> tmp(in.size()), out(in.size());
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double s = 0.0;
        for (int i = -r; i <= r; ++i)
          s += kernel[i + r] * in[std::size_t(y * w + std::clamp(x + i, 0, w - 1))];
        tmp[std::size_t(y * w + x)] = s;
      }
    }
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double s = 0.0;
        for (int i = -r; i <= r; ++i)
          s += kernel[i + r] * tmp[std::size_t(std::clamp(y + i, 0, h - 1) * w + x)];
        out[std::size_t(y * w + x)] = s;
      }
    }
    return out;
  };
  std::vector<double> aa(a.size()), bb(a.size()), ab(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    aa[i] = a[i] * a[i];
    bb[i] = b[i] * b[i];
    ab[i] = a[i] * b[i];
  }
  const std::vector<double> ma = blur(a), mb = blur(b), maa = blur(aa), mbb = blur(bb),
                            mab = blur(ab);
  double total = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!mask.in[i]) continue;
    const double va = std::max(0.0, maa[i] - ma[i] * ma[i]);
    const double vb = std::max(0.0, mbb[i] - mb[i] * mb[i]);
    const double cov = mab[i] - ma[i] * mb[i];
    total += ((2.0 * ma[i] * mb[i] + c1) * (2.0 * cov + c2)) /
             ((ma[i] * ma[i] + mb[i] * mb[i] + c1) * (va + vb + c2));
    ++n;
  }
  return n > 0 ? total / double(n) : 1.0;
}

}  // namespace

std::size_t PixelMask::count() const {
  return std::size_t(std::count(in.begin(), in.end(), std::uint8_t(1)));
}

double luminance(const glm::dvec3& c) {
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

PixelMask fullMask(int width, int height) {
  PixelMask m = emptyMask(width, height);
  std::fill(m.in.begin(), m.in.end(), std::uint8_t(1));
  return m;
}

PixelMask litMask(const ImageF& reference, float fraction) {
  return litMask(reference, fullMask(reference.width, reference.height), fraction);
}

PixelMask litMask(const ImageF& reference, const PixelMask& within, float fraction) {
  requireSize(reference, within.width, within.height, "the reference");
  double mean = 0.0;
  std::size_t n = 0;
  for (std::size_t p = 0; p < within.in.size(); ++p) {
    if (!within.in[p]) continue;
    mean += luminance(rgbAt(reference, p));
    ++n;
  }
  mean = n > 0 ? mean / double(n) : 0.0;
  PixelMask m = emptyMask(within.width, within.height);
  for (std::size_t p = 0; p < m.in.size(); ++p) {
    m.in[p] = within.in[p] && luminance(rgbAt(reference, p)) > double(fraction) * mean ? 1 : 0;
  }
  return m;
}

PixelMask idMask(const ImageF& ids, int id) {
  PixelMask m = emptyMask(ids.width, ids.height);
  for (std::size_t p = 0; p < m.in.size(); ++p) {
    m.in[p] = int(std::lround(ids.rgba[4 * p])) == id ? 1 : 0;
  }
  return m;
}

PixelMask edgeMask(const ImageF& ids, const ImageF& positions, float jump) {
  requireSize(positions, ids.width, ids.height, "the position image");
  PixelMask m = emptyMask(ids.width, ids.height);
  const int w = ids.width, h = ids.height;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t p = std::size_t(y * w + x);
      const int id = int(std::lround(ids.rgba[4 * p]));
      const glm::dvec3 pos = rgbAt(positions, p);
      bool edge = false;
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4 && !edge; ++k) {
        const int nx = x + dx[k], ny = y + dy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t q = std::size_t(ny * w + nx);
        edge = int(std::lround(ids.rgba[4 * q])) != id ||
               glm::length(rgbAt(positions, q) - pos) > double(jump);
      }
      m.in[p] = edge ? 1 : 0;
    }
  }
  return m;
}

PixelMask without(const PixelMask& a, const PixelMask& b) {
  PixelMask m = a;
  for (std::size_t p = 0; p < m.in.size(); ++p) m.in[p] = a.in[p] && !b.in[p] ? 1 : 0;
  return m;
}

PixelMask both(const PixelMask& a, const PixelMask& b) {
  PixelMask m = a;
  for (std::size_t p = 0; p < m.in.size(); ++p) m.in[p] = a.in[p] && b.in[p] ? 1 : 0;
  return m;
}

ErrorStats compareImages(const ImageF& actual, const ImageF& reference, const PixelMask& mask,
                         const ErrorOptions& options) {
  requireSize(actual, mask.width, mask.height, "the image");
  requireSize(reference, mask.width, mask.height, "the reference");
  ErrorStats s;
  for (std::size_t p = 0; p < mask.in.size(); ++p) {
    if (!mask.in[p]) continue;
    s.meanActual += rgbAt(actual, p);
    s.meanReference += rgbAt(reference, p);
    ++s.pixels;
  }
  if (s.pixels == 0) return s;
  const double n = double(s.pixels);
  s.meanActual /= n;
  s.meanReference /= n;
  const double meanRef = luminance(s.meanReference);
  const double floor = std::max(options.floorFraction * meanRef, 1e-12);
  if (meanRef > 0.0) s.relativeErrorOfMean = (luminance(s.meanActual) - meanRef) / meanRef;
  for (int c = 0; c < 3; ++c) {
    if (s.meanReference[c] > 0.0)
      s.bias[c] = (s.meanActual[c] - s.meanReference[c]) / s.meanReference[c];
  }
  double relative = 0.0, squared = 0.0, dark = 0.0;
  std::vector<double> la(mask.in.size()), lr(mask.in.size());
  for (std::size_t p = 0; p < mask.in.size(); ++p) {
    const glm::dvec3 a = rgbAt(actual, p), r = rgbAt(reference, p);
    la[p] = luminance(a);
    lr[p] = luminance(r);
    if (!mask.in[p]) continue;
    relative += std::abs(la[p] - lr[p]) / (lr[p] + floor);
    const glm::dvec3 d = a - r;
    squared += glm::dot(d, d) / 3.0;
    if (lr[p] < options.darkFraction * meanRef) {
      dark += std::max(la[p], 0.0);
      ++s.darkPixels;
    }
  }
  s.meanRelativeError = relative / n;
  s.rmse = std::sqrt(squared / n);
  s.relativeRmse = meanRef > 0.0 ? s.rmse / meanRef : 0.0;
  s.leak = meanRef > 0.0 ? dark / (meanRef * n) : 0.0;
  // SSIM's dynamic range: the 99th percentile of the reference's luminance over the mask.
  std::vector<double> inMask;
  for (std::size_t p = 0; p < mask.in.size(); ++p) {
    if (mask.in[p]) inMask.push_back(lr[p]);
  }
  std::sort(inMask.begin(), inMask.end());
  const double range =
      std::max(inMask[std::min(inMask.size() - 1, inMask.size() * 99 / 100)], 1e-12);
  s.ssim = ssim(la, lr, mask, range);
  return s;
}

std::string describe(const ErrorStats& s) {
  char text[320];
  std::snprintf(text, sizeof text,
                "rel. mean %+.1f%%, MRE %.1f%%, RMSE %.4g (%.1f%%), SSIM %.3f, leak %.2f%%, "
                "bias r %+.1f%% g %+.1f%% b %+.1f%%, %zu px",
                100.0 * s.relativeErrorOfMean, 100.0 * s.meanRelativeError, s.rmse,
                100.0 * s.relativeRmse, s.ssim, 100.0 * s.leak, 100.0 * s.bias.x, 100.0 * s.bias.y,
                100.0 * s.bias.z, s.pixels);
  return text;
}

ImageF relativeErrorImage(const ImageF& actual, const ImageF& reference, const PixelMask& mask,
                          const ErrorOptions& options) {
  const ErrorStats s = compareImages(actual, reference, mask, options);
  const double floor = std::max(options.floorFraction * luminance(s.meanReference), 1e-12);
  ImageF out{mask.width, mask.height, std::vector<float>(mask.in.size() * 4, 0.0f)};
  for (std::size_t p = 0; p < mask.in.size(); ++p) {
    out.rgba[4 * p + 3] = 1.0f;
    if (!mask.in[p]) continue;
    const double la = luminance(rgbAt(actual, p)), lr = luminance(rgbAt(reference, p));
    const auto e = float(std::abs(la - lr) / (lr + floor));
    out.rgba[4 * p] = out.rgba[4 * p + 1] = out.rgba[4 * p + 2] = e;
  }
  return out;
}

}  // namespace svo
