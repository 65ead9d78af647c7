// PNG files: RGBA round trip, conversion of the other colour types and depths, atomic writes and
// error messages that name the file.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <csetjmp>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "tests/io/scratch_dir.h"
#include "io/png_file.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

template <typename Error, typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error thrown)";
}

struct Source {
  int color_type;
  int bit_depth;
  std::vector<png_color> palette;
  std::vector<png_byte> trns;  // palette alpha
};

// Writes `rows` (already in the file's sample layout, 16-bit big-endian) with libpng directly, so
// the reader is tested on files it did not write itself.
bool write_raw_png(const std::string& path, const Source& source, int width,
                   std::vector<std::vector<png_byte>>& rows) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> pointers;
  for (auto& row : rows) pointers.push_back(row.data());
  volatile bool ok = false;
  if (!setjmp(png_jmpbuf(png))) {
    png_init_io(png, file);
    png_set_IHDR(png, info, width, static_cast<png_uint_32>(rows.size()), source.bit_depth,
                 source.color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (!source.palette.empty())
      png_set_PLTE(png, info, source.palette.data(), static_cast<int>(source.palette.size()));
    if (!source.trns.empty())
      png_set_tRNS(png, info, source.trns.data(), static_cast<int>(source.trns.size()), nullptr);
    png_write_info(png, info);
    png_write_image(png, pointers.data());
    png_write_end(png, nullptr);
    ok = true;
  }
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  return ok;
}

TEST(PngFile, RgbaRoundTripIsExactAndLeavesNoTemporary) {
  const Scratch dir("png-roundtrip");
  const int width = 37, height = 23;
  std::vector<std::uint8_t> rgba(width * height * 4);
  std::mt19937 rng(5);
  for (auto& v : rgba) v = static_cast<std::uint8_t>(rng());
  const std::string path = (dir / frame_filename(7)).string();
  write_png(path, width, height, rgba.data());
  const PngImage image = read_png(path);
  EXPECT_EQ(image.width, width);
  EXPECT_EQ(image.height, height);
  EXPECT_EQ(image.rgba, rgba);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(PngFile, ReadsGrayPaletteAndSixteenBitAsEightBitRgba) {
  const Scratch dir("png-convert");
  const std::string path = (dir / "in.png").string();
  std::vector<std::vector<png_byte>> gray = {{0, 128, 255}};
  ASSERT_TRUE(write_raw_png(path, {PNG_COLOR_TYPE_GRAY, 8, {}, {}}, 3, gray));
  EXPECT_EQ(read_png(path).rgba,
            (std::vector<std::uint8_t>{0, 0, 0, 255, 128, 128, 128, 255, 255, 255, 255, 255}));

  std::vector<std::vector<png_byte>> bits = {{0b10100000}};  // 1-bit gray: 1, 0, 1
  ASSERT_TRUE(write_raw_png(path, {PNG_COLOR_TYPE_GRAY, 1, {}, {}}, 3, bits));
  EXPECT_EQ(read_png(path).rgba,
            (std::vector<std::uint8_t>{255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255}));

  std::vector<std::vector<png_byte>> indices = {{1, 0}};
  ASSERT_TRUE(write_raw_png(path, {PNG_COLOR_TYPE_PALETTE, 8, {{10, 20, 30}, {200, 100, 50}}, {77}},
                            2, indices));
  EXPECT_EQ(read_png(path).rgba, (std::vector<std::uint8_t>{200, 100, 50, 255, 10, 20, 30, 77}));

  // 16-bit RGB, big-endian samples: each must become the nearest 8-bit value.
  const std::vector<int> samples = {0, 65535, 257 * 100 + 128, 257 * 100 + 129, 1000, 40000};
  std::vector<std::vector<png_byte>> wide(1);
  for (int v : samples) {
    wide[0].push_back(static_cast<png_byte>(v >> 8));
    wide[0].push_back(static_cast<png_byte>(v & 0xff));
  }
  ASSERT_TRUE(write_raw_png(path, {PNG_COLOR_TYPE_RGB, 16, {}, {}}, 2, wide));
  const PngImage image = read_png(path);
  ASSERT_EQ(image.rgba.size(), 8u);
  for (int i = 0; i < 6; ++i) {
    const int channel = image.rgba[(i / 3) * 4 + i % 3];
    EXPECT_LE(std::abs(channel - samples[i] / 257.0), 0.5) << "sample " << samples[i];
  }
  EXPECT_EQ(image.rgba[3], 255);
  EXPECT_EQ(image.rgba[7], 255);

  std::vector<std::vector<png_byte>> gray_alpha = {{0x12, 0x34, 0x81, 0x00}};
  ASSERT_TRUE(write_raw_png(path, {PNG_COLOR_TYPE_GRAY_ALPHA, 16, {}, {}}, 1, gray_alpha));
  EXPECT_EQ(read_png(path).rgba, (std::vector<std::uint8_t>{0x12, 0x12, 0x12, 0x80}));
}

TEST(PngFile, ReadErrorsNameTheFileAndReason) {
  const Scratch dir("png-errors");
  const std::string missing = (dir / "missing.png").string();
  EXPECT_EQ(error_of<InputError>([&] { read_png(missing); }),
            "cannot read PNG '" + missing + "': No such file or directory");
  const std::string text = (dir / "text.png").string();
  std::ofstream(text) << "definitely not a PNG";
  EXPECT_EQ(error_of<InputError>([&] { read_png(text); }),
            "cannot read PNG '" + text + "': not a PNG file (bad signature)");

  const std::string whole = (dir / "whole.png").string();
  std::vector<std::uint8_t> rgba(64 * 64 * 4);
  std::mt19937 rng(1);
  for (auto& v : rgba) v = static_cast<std::uint8_t>(rng());
  write_png(whole, 64, 64, rgba.data());
  const std::string truncated = (dir / "truncated.png").string();
  fs::copy_file(whole, truncated);
  fs::resize_file(truncated, fs::file_size(whole) / 2);
  const std::string message = error_of<InputError>([&] { read_png(truncated); });
  EXPECT_EQ(message.rfind("cannot read PNG '" + truncated + "': ", 0), 0u) << message;
  EXPECT_GT(message.size(), ("cannot read PNG '" + truncated + "': ").size());
}

TEST(PngFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const Scratch dir("png-failed");
  const std::string path = (dir / "frame.png").string();
  const std::vector<std::uint8_t> old = {1, 2, 3, 4};
  write_png(path, 1, 1, old.data());
  EXPECT_EQ(error_of<RunError>([&] { write_png(path, 0, 5, old.data()); }),
            "cannot write PNG '" + path + "': image is 0x5; width and height must be positive");
  EXPECT_EQ(read_png(path).rgba, old);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(PngFile, UnwritableDirectoryIsRunError) {
  const Scratch dir("png-unwritable");
  std::ofstream(dir / "file") << "a regular file\n";
  const std::string sub = (dir / "file" / "sub").string();
  const std::vector<std::uint8_t> pixel = {0, 0, 0, 255};
  EXPECT_EQ(error_of<RunError>([&] { write_png(sub + "/frame.png", 1, 1, pixel.data()); }),
            "cannot write output directory '" + sub + "': Not a directory");
}

TEST(PngFile, FrameFilenamesSortInFrameOrder) {
  EXPECT_EQ(frame_filename(0), "frame_000000.png");
  EXPECT_EQ(frame_filename(123), "frame_000123.png");
  EXPECT_EQ(frame_filename(1234567), "frame_1234567.png");
  EXPECT_EQ(error_of<RunError>([] { frame_filename(-1); }), "frame number -1 is negative");
}

}  // namespace
}  // namespace gs
