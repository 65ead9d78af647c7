#include "frame_compare.h"

#include <algorithm>
#include <cstdlib>

namespace gs::render::testing {

std::vector<std::uint8_t> amplified_difference(const std::vector<std::uint8_t>& a,
                                               const std::vector<std::uint8_t>& b, int gain) {
  std::vector<std::uint8_t> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    out[i] = i % 4 == 3 ? 255 : std::uint8_t(std::min(255, gain * std::abs(int(a[i]) - int(b[i]))));
  return out;
}

}  // namespace gs::render::testing
