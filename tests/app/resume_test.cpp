// `run --resume DUMP` ends in the state of the uninterrupted run, bit for bit, on the CPU backend.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/dump_hdf5.h"
#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

const std::string kTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

void expect_bit_identical(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.step, b.step);
  ASSERT_EQ(a.time, b.time);
  ASSERT_EQ(a.count, b.count);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (const SnapshotField& fa : a.fields) {
    const SnapshotField* fb = b.find(fa.name);
    ASSERT_NE(fb, nullptr) << fa.name;
    EXPECT_EQ(fa.f32, fb->f32) << fa.name;
    EXPECT_EQ(fa.f64, fb->f64) << fa.name;
    EXPECT_EQ(fa.u32, fb->u32) << fa.name;
  }
  EXPECT_EQ(a.tool_state, b.tool_state);
}

TEST(Resume, EqualsUninterruptedRunBitForBit) {
  for (const char* precision : {"float", "double"}) {
    const fs::path dir = scratch_dir(std::string("resume-") + precision);
    const std::string common =
        " --quiet --backend cpu --set outputs.frame_every=0 --set "
        "solver.precision=" +
        std::string(precision);
    ASSERT_EQ(
        run_glasssim("run " + kTiny + common + " --out " + (dir / "whole").string()).exit_code, 0);
    ASSERT_EQ(run_glasssim("run " + kTiny + common + " --steps 25 --out " + (dir / "part").string())
                  .exit_code,
              0);
    const std::string part = (dir / "part" / "tiny.h5").string();
    ASSERT_EQ(read_dump_frame(part, -1).step, 25);
    Result resumed = run_glasssim("run " + kTiny + common + " --steps 40 --resume " + part +
                                  " --out " + (dir / "part").string());
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    expect_bit_identical(read_dump_frame((dir / "whole" / "tiny.h5").string(), -1),
                         read_dump_frame(part, -1));
  }
}

// solver.dt: auto with outputs in simulated seconds: the dumps land at t = k x 1 ms exactly, the
// run ends at solver.end_time exactly, and a run resumed from a frame between two output times (the
// end of a 25-step run) ends in the same state, bit for bit, as the run that went straight through.
TEST(Resume, AdaptiveDtWithTimedOutputsEqualsUninterruptedRunBitForBit) {
  const fs::path dir = scratch_dir("resume-dt-auto");
  const std::string common =
      " --quiet --backend cpu --set outputs.frame_every=0 --set solver.dt=auto --set "
      "outputs.dump_interval=0.001";
  const std::string to_end = " --set solver.end_time=0.004";
  Result whole =
      run_glasssim("run " + kTiny + common + to_end + " --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const std::string whole_dump = (dir / "whole" / "tiny.h5").string();
  ASSERT_EQ(read_dump_info(whole_dump).frames, 5);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(read_dump_frame(whole_dump, k).time, k * 0.001) << k;
  const Snapshot end = read_dump_frame(whole_dump, -1);
  EXPECT_GT(end.step, 40);  // steps of about 1e-5 s, not solver.steps = 40

  ASSERT_EQ(run_glasssim("run " + kTiny + common + " --steps 25 --out " + (dir / "part").string())
                .exit_code,
            0);
  const std::string part = (dir / "part" / "tiny.h5").string();
  const Snapshot middle = read_dump_frame(part, -1);
  ASSERT_EQ(middle.step, 25);
  ASSERT_GT(middle.time, 0.0);
  ASSERT_LT(middle.time, 0.001);
  Result resumed = run_glasssim("run " + kTiny + common + to_end + " --resume " + part + " --out " +
                                (dir / "part").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expect_bit_identical(end, read_dump_frame(part, -1));
}

TEST(Resume, RejectsDumpOfAnotherScene) {
  const fs::path dir = scratch_dir("resume-other");
  ASSERT_EQ(run_glasssim("run " + kTiny + " --quiet --steps 10 --out " + dir.string()).exit_code,
            0);
  Result r = run_glasssim("run " + kTiny + " --quiet --set body.temperature=1200 --resume " +
                          (dir / "tiny.h5").string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("body"), std::string::npos) << r.output;
}

}  // namespace gs::test
