// kill -9 at random times, then --resume (issue 17): the dump frames and the PNG frames end exactly
// as those of an uninterrupted run, the frame of the resumed step and frames still queued for the
// encoder at the kill included.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "io/dump_hdf5.h"
#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

const std::string kKillTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";
// Dumps every 15 steps, frames every 10: frames fall between dump frames and queue up.
const std::string kKillArgs =
    " --quiet --backend cpu --steps 150 --set outputs.dump_every=15 --set outputs.frame_every=10";

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Starts `run` into `out` and kills it with SIGKILL after `delay`.
void run_and_kill(const fs::path& out, std::chrono::milliseconds delay) {
  const std::string out_arg = out.string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string args = "run " + kKillTiny + kKillArgs + " --out " + out_arg;
    ::execl("/bin/sh", "sh", "-c", ("exec " + std::string(GS_GLASSSIM_EXE) + " " + args).c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
}

TEST(KillResume, RandomKillsEndAsTheUninterruptedRun) {
  const fs::path dir = scratch_dir("kill-resume");
  const fs::path whole = dir / "whole";
  const auto start = std::chrono::steady_clock::now();
  const Result reference =
      run_glasssim("run " + kKillTiny + kKillArgs + " --out " + whole.string());
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  const auto run_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                          std::chrono::steady_clock::now() - start)
                          .count();
  const DumpContents whole_info = read_dump_info((whole / "tiny.h5").string());

  std::mt19937 random(17);
  constexpr int kTrials = 8;
  for (int trial = 0; trial < kTrials; ++trial) {
    const auto delay = std::chrono::milliseconds(
        std::uniform_int_distribution<long long>(0, std::max<long long>(1, run_ms))(random));
    SCOPED_TRACE("kill after " + std::to_string(delay.count()) + " ms of a " +
                 std::to_string(run_ms) + " ms run");
    const fs::path out = dir / ("trial" + std::to_string(trial));
    run_and_kill(out, delay);
    const fs::path dump = out / "tiny.h5";
    bool resumable = fs::exists(dump);
    if (resumable) resumable = read_dump_info(dump.string()).frames > 0;
    // Killed before its first frame was flushed: what a user does then is run it again.
    const Result again =
        run_glasssim("run " + kKillTiny + kKillArgs +
                     (resumable ? " --resume " + dump.string() : "") + " --out " + out.string());
    ASSERT_EQ(again.exit_code, 0) << again.output;

    ASSERT_EQ(read_dump_info(dump.string()).frames, whole_info.frames);
    for (int f = 0; f < whole_info.frames; ++f) {
      const Snapshot a = read_dump_frame((whole / "tiny.h5").string(), f);
      const Snapshot b = read_dump_frame(dump.string(), f);
      ASSERT_EQ(a.step, b.step) << "frame " << f;
      for (const SnapshotField& fa : a.fields) {
        const SnapshotField* fb = b.find(fa.name);
        ASSERT_NE(fb, nullptr) << fa.name;
        EXPECT_TRUE(fa.f32 == fb->f32 && fa.f64 == fb->f64 && fa.u32 == fb->u32)
            << "frame " << f << " field " << fa.name;
      }
    }
    for (const auto& entry : fs::directory_iterator(whole / "frames")) {
      const fs::path mine = out / "frames" / entry.path().filename();
      ASSERT_TRUE(fs::exists(mine)) << "lost: " << mine;
      EXPECT_EQ(bytes_of(mine), bytes_of(entry.path())) << mine;
    }
    for (const auto& entry : fs::recursive_directory_iterator(out))
      EXPECT_NE(entry.path().extension(), ".tmp")
          << "left behind after the resume: " << entry.path();
  }
}

}  // namespace gs::test
