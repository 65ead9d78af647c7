// The golden-frame metric (docs/rendering.md), used by the render tests against their goldens and
// by `glasssim compare` between two runs' frames: a pixel fails when any channel differs by more
// than kPixelThreshold; frames match when at most kMaxFailingFraction of the pixels fail and the
// mean absolute channel error is at most kMaxMeanError.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gs::analysis {

inline constexpr int kPixelThreshold = 8;             // [1/255] per channel
inline constexpr double kMaxFailingFraction = 0.005;  // [-] of all pixels
inline constexpr double kMaxMeanError = 0.5;          // [1/255] per channel, over all pixels

struct ImageDiff {
  double failing_fraction = 0;  // [-]
  double mean_error = 0;        // [1/255]
  int max_error = 0;            // [1/255]
  bool matches() const {
    return failing_fraction <= kMaxFailingFraction && mean_error <= kMaxMeanError;
  }
  std::string describe() const;
};

// Both RGBA8, same size (the caller checks sizes); alpha is compared like a colour.
ImageDiff compare_images(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

}  // namespace gs::analysis
