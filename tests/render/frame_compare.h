// The golden-frame metric is analysis/image_error.h (the one `glasssim compare` reports); the
// tests name it as before, and add the picture written next to a failing frame.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/image_error.h"

namespace gs::render::testing {

using analysis::kMaxFailingFraction;
using analysis::kMaxMeanError;
using analysis::kPixelThreshold;
using FrameDiff = analysis::ImageDiff;

inline FrameDiff compare_frames(const std::vector<std::uint8_t>& a,
                                const std::vector<std::uint8_t>& b) {
  return analysis::compare_images(a, b);
}

// |a - b| * gain per colour channel, opaque: the picture written next to a failing frame.
std::vector<std::uint8_t> amplified_difference(const std::vector<std::uint8_t>& a,
                                               const std::vector<std::uint8_t>& b, int gain = 16);

}  // namespace gs::render::testing
