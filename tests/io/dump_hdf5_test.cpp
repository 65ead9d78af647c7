// HDF5 dumps: bit-exact round trips in both precisions, appending, crash safety and error messages.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "core/error.h"
#include "io/dump_hdf5.h"
#include "tests/io/scratch_dir.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

template <typename T>
std::vector<T> values(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<T> v(n);
  for (T& x : v) x = static_cast<T>(uniform(rng));
  // Values a text or rounding round trip would lose: bits must survive exactly.
  if (n >= 4) {
    v[0] = -T(0);
    v[1] = std::numeric_limits<T>::denorm_min();
    v[2] = std::numeric_limits<T>::quiet_NaN();
    v[3] = std::nextafter(T(1), T(2));
  }
  return v;
}

SnapshotField real_field(const std::string& name, const std::string& unit, int components,
                         bool restart, Precision precision, int n, unsigned seed) {
  SnapshotField f{name, unit, components, restart, {}, {}, {}};
  if (precision == Precision::kFloat)
    f.f32 = values<float>(n * components, seed);
  else
    f.f64 = values<double>(n * components, seed);
  return f;
}

Snapshot make_snapshot(Precision precision, int n, long long step) {
  Snapshot s;
  s.step = step;
  s.time = 2.0e-5 * static_cast<double>(step);
  s.precision = precision;
  s.count = n;
  const unsigned seed = static_cast<unsigned>(step);
  s.fields.push_back(real_field("position", "m", 3, true, precision, n, seed + 1));
  s.fields.push_back(real_field("velocity", "m/s", 3, true, precision, n, seed + 2));
  s.fields.push_back(real_field("temperature", "degC", 1, true, precision, n, seed + 3));
  s.fields.push_back(real_field("density", "kg/m^3", 1, false, precision, n, seed + 4));
  s.fields.push_back(real_field("pressure", "Pa", 1, false, precision, n, seed + 5));
  s.fields.push_back(real_field("viscosity", "Pa s", 1, false, precision, n, seed + 6));
  SnapshotField flags{"flags", "1", 1, true, {}, {}, std::vector<std::uint32_t>(n)};
  SnapshotField id{"id", "1", 1, true, {}, {}, std::vector<std::uint32_t>(n)};
  for (int i = 0; i < n; ++i) {
    flags.u32[i] = (static_cast<std::uint32_t>(i) * 2654435761u) >> 28;
    id.u32[i] = 0xffffffffu - static_cast<std::uint32_t>(i);
  }
  s.fields.push_back(flags);
  s.fields.push_back(id);
  s.fields.push_back(real_field("energy_accumulator", "J", 1, true, Precision::kDouble, n, 7));
  s.tool_state = {0.25, -1.0e-3, 1.0, std::numeric_limits<double>::denorm_min()};
  return s;
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  // memcmp of an empty vector's null data() is undefined (UBSan), even for 0 bytes.
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_identical(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(std::memcmp(&a.time, &b.time, sizeof(double)), 0);
  EXPECT_EQ(a.precision, b.precision);
  EXPECT_EQ(a.count, b.count);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t i = 0; i < a.fields.size(); ++i) {
    const SnapshotField& fa = a.fields[i];
    const SnapshotField& fb = b.fields[i];
    EXPECT_EQ(fa.name, fb.name);
    EXPECT_EQ(fa.unit, fb.unit) << fa.name;
    EXPECT_EQ(fa.components, fb.components) << fa.name;
    EXPECT_EQ(fa.restart, fb.restart) << fa.name;
    EXPECT_TRUE(same_bits(fa.f32, fb.f32)) << fa.name;
    EXPECT_TRUE(same_bits(fa.f64, fb.f64)) << fa.name;
    EXPECT_TRUE(same_bits(fa.u32, fb.u32)) << fa.name;
  }
  EXPECT_TRUE(same_bits(a.tool_state, b.tool_state));
}

template <typename Error, typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error thrown)";
}

TEST(DumpHdf5, RoundTripIsBitExactInFloatAndDouble) {
  const Scratch dir("dump-roundtrip");
  for (const Precision precision : {Precision::kFloat, Precision::kDouble}) {
    const std::string path = (dir / (precision == Precision::kFloat ? "f.h5" : "d.h5")).string();
    const std::vector<Snapshot> written = {make_snapshot(precision, 97, 0),
                                           make_snapshot(precision, 97, 100)};
    {
      DumpWriter writer(path, "name: drop\nbody: {particles_per_side: 8}\n", "0.1.0");
      for (const Snapshot& s : written) writer.write_frame(s);
      EXPECT_EQ(writer.frames(), 2);
      writer.close();
    }
    const DumpContents info = read_dump_info(path);
    EXPECT_EQ(info.scenario_yaml, "name: drop\nbody: {particles_per_side: 8}\n");
    EXPECT_EQ(info.version, "0.1.0");
    EXPECT_EQ(info.frames, 2);
    expect_identical(read_dump_frame(path, 0), written[0]);
    expect_identical(read_dump_frame(path, 1), written[1]);
    expect_identical(read_dump_frame(path, -1), written[1]);
  }
}

TEST(DumpHdf5, EmptySnapshotRoundTrips) {
  const Scratch dir("dump-empty");
  const std::string path = (dir / "e.h5").string();
  Snapshot s = make_snapshot(Precision::kFloat, 0, 3);
  s.tool_state.clear();
  DumpWriter(path, "", "0.1.0").write_frame(s);
  expect_identical(read_dump_frame(path, 0), s);
}

TEST(DumpHdf5, AppendContinuesFrameNumbering) {
  const Scratch dir("dump-append");
  const std::string path = (dir / "run.h5").string();
  {
    DumpWriter writer(path, "name: a\n", "0.1.0");
    writer.write_frame(make_snapshot(Precision::kDouble, 10, 0));
    writer.write_frame(make_snapshot(Precision::kDouble, 10, 10));
  }
  const Snapshot third = make_snapshot(Precision::kDouble, 10, 20);
  {
    DumpWriter writer = DumpWriter::append(path);
    EXPECT_EQ(writer.frames(), 2);
    writer.write_frame(third);
  }
  EXPECT_EQ(read_dump_info(path).frames, 3);
  EXPECT_EQ(read_dump_info(path).scenario_yaml, "name: a\n");
  expect_identical(read_dump_frame(path, 2), third);
  expect_identical(read_dump_frame(path, 1), make_snapshot(Precision::kDouble, 10, 10));

  // Resuming from frame 0: frames 1 and 2 go, and the next frame is numbered 1.
  const Snapshot replacement = make_snapshot(Precision::kDouble, 10, 5);
  DumpWriter::append(path, 1).write_frame(replacement);
  EXPECT_EQ(read_dump_info(path).frames, 2);
  expect_identical(read_dump_frame(path, -1), replacement);

  EXPECT_EQ(
      error_of<InputError>([&] { DumpWriter::append(path, 3); }),
      "cannot resume dump '" + path + "': it has 2 complete frames, fewer than the 3 to keep");
}

TEST(DumpHdf5, NewDumpReplacesAnOlderOneAndLeavesNoTemporary) {
  const Scratch dir("dump-replace");
  const std::string path = (dir / "run.h5").string();
  DumpWriter(path, "name: old\n", "0.0.9").write_frame(make_snapshot(Precision::kFloat, 5, 0));
  DumpWriter writer(path, "name: new\n", "0.1.0");
  const DumpContents info = read_dump_info(path);
  EXPECT_EQ(info.scenario_yaml, "name: new\n");
  EXPECT_EQ(info.version, "0.1.0");
  EXPECT_EQ(info.frames, 0);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(static_cast<const fs::path&>(dir)))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"run.h5", "run.xdmf"}));
}

// A child process writes frames and dies without closing the file, as a killed run would.
template <typename F>
void run_killed_child(F&& body) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      body();
    } catch (...) {
      _exit(1);
    }
    _exit(9);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 9);
}

TEST(DumpHdf5, KilledRunKeepsEveryCompletedFrame) {
  const Scratch dir("dump-killed");
  const std::string path = (dir / "run.h5").string();
  run_killed_child([&] {
    DumpWriter* writer = new DumpWriter(path, "name: k\n", "0.1.0");  // never destroyed: no close
    writer->write_frame(make_snapshot(Precision::kFloat, 50, 0));
    writer->write_frame(make_snapshot(Precision::kFloat, 50, 10));
  });
  EXPECT_EQ(read_dump_info(path).frames, 2);
  expect_identical(read_dump_frame(path, -1), make_snapshot(Precision::kFloat, 50, 10));

  DumpWriter resumed = DumpWriter::append(path);
  resumed.write_frame(make_snapshot(Precision::kFloat, 50, 20));
  resumed.close();
  EXPECT_EQ(read_dump_info(path).frames, 3);
  expect_identical(read_dump_frame(path, 2), make_snapshot(Precision::kFloat, 50, 20));
}

TEST(DumpHdf5, FrameCutOffMidWriteIsNotCounted) {
  const Scratch dir("dump-partial");
  const std::string path = (dir / "run.h5").string();
  run_killed_child([&] {
    DumpWriter writer(path, "name: p\n", "0.1.0");
    writer.write_frame(make_snapshot(Precision::kFloat, 20, 0));
    writer.close();
    // What a kill during frame 1 can leave on disk: the group and a dataset, no completion mark.
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t group = H5Gcreate2(file, "/frames/000001", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t dims[1] = {20};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t dataset = H5Dcreate2(group, "temperature", H5T_IEEE_F32LE, space, H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(dataset);
    H5Sclose(space);
    H5Gclose(group);
    H5Fflush(file, H5F_SCOPE_GLOBAL);
  });
  EXPECT_EQ(read_dump_info(path).frames, 1);
  EXPECT_EQ(read_dump_frame(path, -1).step, 0);
  EXPECT_EQ(error_of<InputError>([&] { read_dump_frame(path, 1); }),
            "cannot read dump '" + path +
                "': frame 1 does not exist; the dump has 1 complete frames (0..0, or -1 for the "
                "last)");
  DumpWriter resumed = DumpWriter::append(path);
  resumed.write_frame(make_snapshot(Precision::kFloat, 20, 10));
  resumed.close();
  EXPECT_EQ(read_dump_info(path).frames, 2);
  expect_identical(read_dump_frame(path, 1), make_snapshot(Precision::kFloat, 20, 10));
}

TEST(DumpHdf5, FrameTornByAKillDuringItsFlushIsRewrittenAwayOnResume) {
  // torn/frame-9-torn.h5: a run killed by SIGKILL while frame 9 was being flushed (the kill/resume
  // test caught it): frame 9's link reached the disk, the file's new end of allocation did not, so
  // HDF5 can neither open nor unlink that group. Resuming copies frames 0-8 into a new dump.
  const Scratch dir("dump-torn");
  const std::string path = (dir / "tiny.h5").string();
  std::filesystem::copy_file(std::string(GS_TEST_DATA_DIR) + "/torn/frame-9-torn.h5", path);
  EXPECT_EQ(read_dump_info(path).frames, 9);
  const Snapshot first = read_dump_frame(path, 0), last = read_dump_frame(path, 8);
  DumpWriter resumed = DumpWriter::append(path);
  EXPECT_EQ(resumed.frames(), 9);
  resumed.write_frame(last);
  resumed.close();
  EXPECT_EQ(read_dump_info(path).frames, 10);
  expect_identical(read_dump_frame(path, 0), first);
  expect_identical(read_dump_frame(path, 9), last);
  for (const auto& entry : std::filesystem::directory_iterator(dir / ""))
    EXPECT_NE(entry.path().filename().string()[0], '.') << "left behind: " << entry.path();
}

TEST(DumpHdf5, CopyTakenBetweenFramesIsAValidDump) {
  const Scratch dir("dump-copy");
  const std::string path = (dir / "run.h5").string();
  const std::string copy = (dir / "copy.h5").string();
  DumpWriter writer(path, "name: c\n", "0.1.0");
  writer.write_frame(make_snapshot(Precision::kDouble, 30, 0));
  writer.write_frame(make_snapshot(Precision::kDouble, 30, 10));
  fs::copy_file(path, copy);
  writer.write_frame(make_snapshot(Precision::kDouble, 30, 20));
  EXPECT_EQ(read_dump_info(copy).frames, 2);
  expect_identical(read_dump_frame(copy, 1), make_snapshot(Precision::kDouble, 30, 10));
}

TEST(DumpHdf5, FilesThatAreNotDumpsAreInputErrorsNamingTheFile) {
  const Scratch dir("dump-bad");
  const std::string missing = (dir / "missing.h5").string();
  EXPECT_EQ(error_of<InputError>([&] { read_dump_info(missing); }),
            "cannot read dump '" + missing + "': No such file or directory");

  const std::string text = (dir / "text.h5").string();
  std::ofstream(text) << "not hdf5 at all\n";
  EXPECT_EQ(error_of<InputError>([&] { read_dump_info(text); }),
            "cannot read dump '" + text + "': not an HDF5 file");
  EXPECT_EQ(error_of<InputError>([&] { DumpWriter::append(text); }),
            "cannot read dump '" + text + "': not an HDF5 file");

  const std::string foreign = (dir / "foreign.h5").string();
  H5Fclose(H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  EXPECT_EQ(error_of<InputError>([&] { read_dump_frame(foreign, -1); }),
            "cannot read dump '" + foreign +
                "': not a glasssim dump (no 'format' attribute 'glasssim-dump')");

  const std::string whole = (dir / "whole.h5").string();
  DumpWriter(whole, "name: t\n", "0.1.0").write_frame(make_snapshot(Precision::kFloat, 400, 0));
  const std::string truncated = (dir / "truncated.h5").string();
  fs::copy_file(whole, truncated);
  fs::resize_file(truncated, fs::file_size(whole) / 2);
  const std::string message = error_of<InputError>([&] { read_dump_frame(truncated, -1); });
  EXPECT_EQ(message.rfind("cannot read dump '" + truncated + "': ", 0), 0u) << message;
}

TEST(DumpHdf5, UnwritableDirectoryIsRunError) {
  const Scratch dir("dump-unwritable");
  std::ofstream(dir / "file") << "a regular file\n";
  const std::string sub = (dir / "file" / "sub").string();
  EXPECT_EQ(error_of<RunError>([&] { DumpWriter(sub + "/run.h5", "", "0.1.0"); }),
            "cannot write output directory '" + sub + "': Not a directory");
}

TEST(DumpHdf5, InconsistentSnapshotIsRunErrorAndFrameIsNotCounted) {
  const Scratch dir("dump-inconsistent");
  const std::string path = (dir / "run.h5").string();
  DumpWriter writer(path, "", "0.1.0");
  Snapshot s = make_snapshot(Precision::kFloat, 10, 0);
  s.fields[2].f32.pop_back();
  EXPECT_EQ(error_of<RunError>([&] { writer.write_frame(s); }),
            "cannot write dump '" + path +
                "' frame 0: field 'temperature' holds 9 values in 1 arrays, expected 10 in one");
  s.fields.erase(s.fields.begin());
  EXPECT_EQ(error_of<RunError>([&] { writer.write_frame(s); }),
            "cannot write dump '" + path + "' frame 0: no 3-component 'position' field");
  EXPECT_EQ(writer.frames(), 0);
  writer.close();
  EXPECT_EQ(read_dump_info(path).frames, 0);
}

}  // namespace
}  // namespace gs
