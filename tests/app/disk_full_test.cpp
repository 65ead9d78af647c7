// A full disk at any point of a run (issue 17): exit 1 with the first error printed first, never a
// signal, every dump frame written before the failure readable, every PNG under its final name
// complete, no temporary left behind. Two ways to fill the disk: a file-size limit (RLIMIT_FSIZE
// with SIGXFSZ ignored: writes past it fail with EFBIG; works anywhere) and, where this test may
// mount one (root), a small tmpfs (ENOSPC for real).
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>

#include "io/dump_hdf5.h"
#include "io/png_file.h"
#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

const std::string kFullTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

// Runs tiny.yaml for 200 steps into `out`, with each file limited to `limit_kib` KiB when > 0.
Result run_limited(const fs::path& out, int limit_kib, bool frames) {
  const std::string args = " run " + kFullTiny +
                           " --quiet --backend cpu --steps 200 --set outputs.dump_every=20 "
                           "--set outputs.frame_every=" +
                           (frames ? "20" : "0") + " --out " + out.string();
  const std::string limit =
      limit_kib > 0 ? std::string("ulimit -f ") + std::to_string(limit_kib) + "; trap '' XFSZ; " : "";
  const std::string command = "bash -c \"" + limit + "exec " + GS_GLASSSIM_EXE + args + "\" 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t got;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, got);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// What must hold after a run that may have hit a full disk; returns the dump's frame count.
int expect_nothing_lost(const fs::path& out, const Result& r) {
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << "exit " << r.exit_code << ": " << r.output;
  if (r.exit_code == 1) {
    EXPECT_EQ(r.output.rfind("glasssim: error: ", 0), 0u) << "first line is the first error:\n"
                                                          << r.output;
    EXPECT_EQ(r.output.find("glasssim: error:", 1), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("error: failed:"), std::string::npos) << r.output;
  }
  int frames = 0;
  const fs::path dump = out / "tiny.h5";
  if (fs::exists(dump)) {
    const DumpContents info = read_dump_info(dump.string());
    for (int f = 0; f < info.frames; ++f) EXPECT_EQ(read_dump_frame(dump.string(), f).step, 20 * f);
    frames = info.frames;
  }
  if (fs::exists(out))
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
      EXPECT_NE(entry.path().extension(), ".tmp") << "left behind: " << entry.path();
      if (entry.path().extension() == ".png") {
        EXPECT_NO_THROW(read_png(entry.path().string()));
      }
    }
  return frames;
}

void sweep(const fs::path& dir, const std::function<Result(const fs::path&, int, bool)>& run) {
  for (const bool frames : {false, true}) {
    int previous = 0;
    for (int kib : {8, 24, 40, 56, 72, 100, 140, 200}) {
      SCOPED_TRACE(std::string(frames ? "frames on, " : "frames off, ") + std::to_string(kib) +
                   " KiB");
      const fs::path out = dir / (frames ? "frames" : "no-frames") / std::to_string(kib);
      const Result r = run(out, kib, frames);
      const int got = expect_nothing_lost(out, r);
      EXPECT_GE(got, previous) << "more room must not keep fewer frames";
      previous = got;
    }
    EXPECT_GT(previous, 1) << "the sweep must reach past the first frame";
  }
}

TEST(DiskFull, FileSizeLimitAtManyLevels) {
  const fs::path dir = scratch_dir("disk-full-rlimit");
  sweep(dir,
        [](const fs::path& out, int kib, bool frames) { return run_limited(out, kib, frames); });
}

TEST(DiskFull, SmallTmpfsAtManyLevels) {
  const fs::path dir = scratch_dir("disk-full-tmpfs");
  const fs::path mount_point = dir / "mnt";
  fs::create_directories(mount_point);
  const std::string probe = "size=8k";
  if (::geteuid() != 0 || ::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, probe.c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  ::umount(mount_point.c_str());
  sweep(dir, [&](const fs::path& out, int kib, bool frames) {
    const fs::path disk = out.string() + "-disk";
    fs::create_directories(disk);
    const std::string size = std::string("size=") + std::to_string(kib) + "k";
    EXPECT_EQ(::mount("tmpfs", disk.c_str(), "tmpfs", 0, size.c_str()), 0);
    Result r = run_limited(disk / "out", 0, frames);
    // Copied out before unmounting, so that the checks read what the run left.
    if (fs::exists(disk / "out")) fs::copy(disk / "out", out, fs::copy_options::recursive);
    ::umount(disk.c_str());
    return r;
  });
}

}  // namespace gs::test
