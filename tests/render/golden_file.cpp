#include "golden_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "frame_compare.h"
#include "io/png_file.h"

namespace gs::render::testing {

namespace fs = std::filesystem;

fs::path golden_dir() {
  return GLASSSIM_GOLDEN_DIR;
}

bool updating_goldens() {
  const char* v = std::getenv("GLASSSIM_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

void write_failure(const std::string& out_name, const Image& image,
                   const std::vector<std::uint8_t>& ref) {
  fs::create_directories("golden-out");
  const std::string frame = "golden-out/" + out_name + ".png";
  const std::string diff = "golden-out/" + out_name + ".diff.png";
  write_png(frame, image.width, image.height, image.rgba.data());
  write_png(diff, image.width, image.height, amplified_difference(image.rgba, ref).data());
  ADD_FAILURE() << out_name << ": wrote " << fs::absolute(frame) << " and " << fs::absolute(diff);
}

void check_golden(const std::string& name, const std::string& out_name, const Image& image,
                  const FrameRenderer& renderer) {
  const fs::path golden = golden_dir() / (name + ".png");
  if (updating_goldens()) {
    write_png(golden.string(), image.width, image.height, image.rgba.data());
    std::ofstream(golden_dir() / "RENDERER.txt")
        << renderer.gl_renderer() << " (" << renderer.gl_provider() << ")\n";
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run tools/update-goldens";
  const PngImage ref = read_png(golden.string());
  ASSERT_EQ(ref.width, image.width) << name;
  ASSERT_EQ(ref.height, image.height) << name;
  const FrameDiff d = compare_frames(image.rgba, ref.rgba);
  std::ifstream recorded_file(golden_dir() / "RENDERER.txt");
  std::string recorded;
  std::getline(recorded_file, recorded);
  ::testing::Test::RecordProperty("gl_renderer", renderer.gl_renderer());
  if (!d.matches()) {
    ADD_FAILURE() << name << ": " << d.describe() << "; goldens from " << recorded << ", this run "
                  << renderer.gl_renderer() << " (" << renderer.gl_provider() << ")";
    write_failure(out_name, image, ref.rgba);
  }
}

}  // namespace gs::render::testing
