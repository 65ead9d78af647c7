// The golden-frame metric (docs/rendering.md): a pixel fails when any channel differs by more than
// kPixelThreshold; a frame matches when at most kMaxFailingFraction of its pixels fail and the mean
// absolute channel error is at most kMaxMeanError.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gs::render::testing {

inline constexpr int kPixelThreshold = 8;             // [1/255] per channel
inline constexpr double kMaxFailingFraction = 0.005;  // [-] of all pixels
inline constexpr double kMaxMeanError = 0.5;          // [1/255] per channel, over all pixels

struct FrameDiff {
  double failing_fraction = 0;  // [-]
  double mean_error = 0;        // [1/255]
  int max_error = 0;            // [1/255]
  bool matches() const {
    return failing_fraction <= kMaxFailingFraction && mean_error <= kMaxMeanError;
  }
  std::string describe() const;
};

// Both RGBA8, same size (the caller checks sizes); alpha is compared like a colour.
FrameDiff compare_frames(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

// |a - b| * gain per colour channel, opaque: the picture written next to a failing frame.
std::vector<std::uint8_t> amplified_difference(const std::vector<std::uint8_t>& a,
                                               const std::vector<std::uint8_t>& b, int gain = 16);

}  // namespace gs::render::testing
