#include "analysis/image_error.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace gs::analysis {

std::string ImageDiff::describe() const {
  char text[256];
  std::snprintf(text, sizeof text,
                "%.3f%% of pixels differ by more than %d/255 (allowed %.3f%%), mean error %.3f/255 "
                "(allowed %.3f), max %d/255",
                100 * failing_fraction, kPixelThreshold, 100 * kMaxFailingFraction, mean_error,
                kMaxMeanError, max_error);
  return text;
}

ImageDiff compare_images(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  ImageDiff d;
  const std::size_t pixels = a.size() / 4;
  if (pixels == 0) return d;
  std::size_t failing = 0;
  double sum = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int e = std::abs(int(a[4 * p + c]) - int(b[4 * p + c]));
      worst = std::max(worst, e);
      sum += e;
    }
    failing += worst > kPixelThreshold;
    d.max_error = std::max(d.max_error, worst);
  }
  d.failing_fraction = double(failing) / double(pixels);
  d.mean_error = sum / double(4 * pixels);
  return d;
}

}  // namespace gs::analysis
