// PNG frames through libpng: 8-bit RGBA out (atomically), any common PNG in as 8-bit RGBA.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gs {

struct PngImage {
  int width = 0, height = 0;       // [px]
  std::vector<std::uint8_t> rgba;  // [-] 8-bit RGBA, rows top to bottom (height x width x 4)
};

// Writes an 8-bit RGBA image (rows top to bottom) under a temporary name and renames it to `path`
// when complete. Throws RunError naming the path and the reason.
void write_png(const std::string& path, int width, int height, const std::uint8_t* rgba);

// Reads gray, gray+alpha, RGB, RGBA or palette PNGs of any bit depth, converted to 8-bit RGBA
// (16-bit samples rounded to the nearest 8-bit value, missing alpha opaque). Throws InputError
// naming the path and the reason.
PngImage read_png(const std::string& path);

// "frame_000123.png" for the state after step 123: `run` and `render` name a frame by its step, so
// one name is one state in either; six digits at least, so names sort in step order.
std::string frame_filename(long long step);

}  // namespace gs
