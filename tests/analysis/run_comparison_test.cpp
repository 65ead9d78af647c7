// `glasssim compare`'s events on constructed dumps with known answers: two 4^3 cubes that part at
// a chosen frame give that frame's time as the first split, the difference of two such runs is
// the difference of their parting times, a run that never parts has none, and --time picks each
// dump's nearest frame.
#include "analysis/run_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "io/dump_hdf5.h"

namespace gs::analysis {
namespace {

namespace fs = std::filesystem;

constexpr double kSpacing = 1e-3;    // [m]; h = 2 spacings (the scenario's default support ratio)
constexpr double kFrameTime = 0.01;  // [s] between frames

// Two 4^3 cubes at rest density, one spacing apart (linked) until `part_frame`, 10 spacings apart
// from it on (two pieces); `frames` frames, frame k at time k * kFrameTime.
std::string two_cubes_dump(const fs::path& path, int frames, int part_frame) {
  DumpWriter writer(path.string(), "name: cubes\nbody: {particles_per_side: 4, spacing: 1.0e-3}\n",
                    "test");
  for (int f = 0; f < frames; ++f) {
    Snapshot s;
    s.step = 100 * f;
    s.time = f * kFrameTime;
    s.precision = Precision::kDouble;
    s.count = 2 * 64;
    SnapshotField position{"position", "m", 3, true, {}, {}, {}};
    SnapshotField density{"density", "kg/m^3", 1, false, {}, {}, {}};
    const double gap = f >= part_frame ? 10 * kSpacing : kSpacing;
    for (int cube = 0; cube < 2; ++cube)
      for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 4; ++y)
          for (int x = 0; x < 4; ++x) {
            position.f64.insert(position.f64.end(), {(x + cube * (3 + gap / kSpacing)) * kSpacing,
                                                     y * kSpacing, 0.01 + z * kSpacing});
            density.f64.push_back(2500);
          }
    s.fields = {position, density};
    writer.write_frame(s);
  }
  writer.close();
  return path.string();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("glasssim-analysis-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(RunComparison, FirstSplitIsTheFirstFrameWithMorePiecesAndDifferencesAreSigned) {
  const fs::path dir = scratch("split");
  const std::string a = two_cubes_dump(dir / "a.h5", 6, 2);
  const std::string b = two_cubes_dump(dir / "b.h5", 6, 5);
  const Comparison c = compare_runs(a, b, FrameChoice{});
  EXPECT_EQ(c.a.first_split_frame, 2);
  EXPECT_DOUBLE_EQ(c.a.first_split_time, 2 * kFrameTime);
  EXPECT_EQ(c.b.first_split_frame, 5);
  EXPECT_DOUBLE_EQ(c.split_time_difference, 3 * kFrameTime);
  EXPECT_EQ(c.a.pieces, 2);
  // Both last frames are the same two cubes: no shape error.
  EXPECT_EQ(c.shape.hausdorff, 0.0);
  // At t = 0.031 s (nearest frame 3) A has parted, B not: B's right cube is 9 spacings from A's.
  FrameChoice at;
  at.kind = FrameChoice::Kind::kTime;
  at.time = 0.031;
  const Comparison mid = compare_runs(a, b, at);
  EXPECT_EQ(mid.a.frame, 3);
  EXPECT_EQ(mid.a.pieces, 2);
  EXPECT_EQ(mid.b.pieces, 1);
  EXPECT_NEAR(mid.shape.hausdorff, 9 * kSpacing, 1e-12);
}

TEST(RunComparison, ARunThatNeverPartsHasNoSplitAndNoSplitDifference) {
  const fs::path dir = scratch("no-split");
  const std::string a = two_cubes_dump(dir / "a.h5", 3, 2);
  const std::string b = two_cubes_dump(dir / "b.h5", 3, 99);
  const Comparison c = compare_runs(a, b, FrameChoice{});
  EXPECT_EQ(c.b.first_split_frame, -1);
  EXPECT_TRUE(std::isnan(c.b.first_split_time));
  EXPECT_TRUE(std::isnan(c.split_time_difference));
  EXPECT_NE(comparison_text(c).find("B none"), std::string::npos) << comparison_text(c);
}

}  // namespace
}  // namespace gs::analysis
