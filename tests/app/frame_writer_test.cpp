// The PNG writer pool of app/frame_writer.h: every queued frame reaches disk intact whatever the
// number of encoders, and a failed write is reported by finish().
#include "app/frame_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "io/png_file.h"

namespace gs::app {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("glasssim_frame_writer_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Frame f: a 7 x 5 image whose every byte depends on the frame and the pixel.
std::vector<std::uint8_t> frame_pixels(int f) {
  std::vector<std::uint8_t> rgba(7 * 5 * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(i * 7 + f * 13);
  return rgba;
}

TEST(FrameWriter, EveryFrameArrivesIntactWithSeveralEncoders) {
  const fs::path dir = scratch("pool");
  FrameWriter writer(3);
  EXPECT_EQ(writer.workers(), 3);
  for (int f = 0; f < 40; ++f)
    writer.write((dir / frame_filename(f)).string(), 7, 5, frame_pixels(f));
  writer.finish();
  EXPECT_EQ(writer.written(), 40);
  for (int f = 0; f < 40; ++f) {
    const PngImage image = read_png((dir / frame_filename(f)).string());
    ASSERT_EQ(image.width, 7);
    ASSERT_EQ(image.height, 5);
    EXPECT_EQ(image.rgba, frame_pixels(f)) << "frame " << f;
  }
}

TEST(FrameWriter, FinishReportsAFailedWrite) {
  const fs::path dir = scratch("failure");
  // A directory where the frame should go: the rename onto it fails.
  const fs::path taken = dir / "taken.png";
  fs::create_directories(taken / "inside");
  FrameWriter writer(2);
  writer.write(taken.string(), 7, 5, frame_pixels(0));
  writer.write((dir / frame_filename(1)).string(), 7, 5, frame_pixels(1));
  try {
    writer.finish();
    FAIL() << "no error for a frame whose path is a directory";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(taken.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(writer.written(), 1);
}

TEST(FrameWriter, WaitDoneWaitsForTheFramesQueuedBeforeAndReportsTheirFailure) {
  const fs::path dir = scratch("wait-done");
  FrameWriter writer(3);
  for (int f = 0; f < 12; ++f)
    writer.write((dir / frame_filename(f)).string(), 7, 5, frame_pixels(f));
  const long long before = writer.queued();
  EXPECT_EQ(before, 12);
  // Frames queued from another thread meanwhile are not waited for (a dump frame's thread waits
  // while the simulation goes on drawing).
  std::thread more([&] {
    for (int f = 12; f < 40; ++f)
      writer.write((dir / frame_filename(f)).string(), 7, 5, frame_pixels(f));
  });
  writer.wait_done(before);
  for (int f = 0; f < 12; ++f) {
    ASSERT_TRUE(fs::exists(dir / frame_filename(f))) << "frame " << f;
    EXPECT_EQ(read_png((dir / frame_filename(f)).string()).rgba, frame_pixels(f)) << "frame " << f;
  }
  more.join();
  writer.finish();
  EXPECT_EQ(writer.written(), 40);

  const fs::path taken = dir / "taken.png";
  fs::create_directories(taken / "inside");
  writer.write(taken.string(), 7, 5, frame_pixels(0));
  EXPECT_THROW(writer.wait_done(writer.queued()), RunError);
}

}  // namespace
}  // namespace gs::app
