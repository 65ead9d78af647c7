// Damaged and hostile dumps given to `render` and `run --resume` (issue 17): refused with exit 2
// and a message naming the file and what is wrong, never a signal, no temporary file left behind.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

const std::string kDamagedTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// A small dump of tiny.yaml: frames at steps 0, 10, 20 (frames off, so it is quick to write).
std::string make_dump(const fs::path& dir) {
  const Result r = run_glasssim("run " + kDamagedTiny +
                                " --quiet --backend cpu --steps 20 --set outputs.frame_every=0 "
                                "--set outputs.report=false --out " +
                                dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return (dir / "tiny.h5").string();
}

// Opens the dump read-write and lets `change` edit it through the HDF5 API.
void tamper(const std::string& path, const std::function<void(hid_t)>& change) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  change(file);
  H5Fclose(file);
}

void set_attribute(hid_t object, const char* name, hid_t type, const void* value) {
  const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
  ASSERT_GE(attribute, 0) << name;
  EXPECT_GE(H5Awrite(attribute, type, value), 0);
  H5Aclose(attribute);
}

void set_string(hid_t object, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const char* text = value.c_str();
  set_attribute(object, name, type, &text);
  H5Tclose(type);
}

void on_last_frame(hid_t file, const std::function<void(hid_t)>& change) {
  const hid_t group = H5Gopen2(file, "/frames/000002", H5P_DEFAULT);
  ASSERT_GE(group, 0);
  change(group);
  H5Gclose(group);
}

Result resume(const std::string& dump, const fs::path& dir) {
  return run_glasssim("run " + kDamagedTiny + " --quiet --backend cpu --steps 30 --resume " + dump +
                      " --set outputs.frame_every=0 --out " + dir.string());
}

Result render(const std::string& dump, const fs::path& dir) {
  return run_glasssim("render " + dump + " --out " + (dir / "rendered").string());
}

struct Damage {
  const char* name;
  std::function<void(hid_t)> change;
  const char* message;
  bool render_reads_it;  // render refuses it too (it reads every frame, not only the restart ones)
};

const double kNan = std::numeric_limits<double>::quiet_NaN();

std::vector<Damage> damages() {
  return {
      {"no /frames", [](hid_t f) { H5Ldelete(f, "/frames", H5P_DEFAULT); }, "no '/frames' group",
       true},
      {"format_version 7",
       [](hid_t f) {
         const long long v = 7;
         set_attribute(f, "format_version", H5T_NATIVE_LLONG, &v);
       },
       "format_version 7 is not supported (allowed: 1)", true},
      {"negative step",
       [](hid_t f) {
         on_last_frame(f, [](hid_t g) {
           const long long v = -3;
           set_attribute(g, "step", H5T_NATIVE_LLONG, &v);
         });
       },
       "step -3 is negative", true},
      {"NaN time",
       [](hid_t f) {
         on_last_frame(f, [](hid_t g) { set_attribute(g, "time", H5T_NATIVE_DOUBLE, &kNan); });
       },
       "time nan is not a finite number", true},
      {"NaN restart field",
       [](hid_t f) {
         on_last_frame(f, [](hid_t g) {
           const hid_t d = H5Dopen2(g, "velocity", H5P_DEFAULT);
           const hid_t space = H5Dget_space(d);
           const hsize_t start[2] = {4, 1}, count[2] = {1, 1};
           H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
           const hsize_t one = 1;
           const hid_t memory = H5Screate_simple(1, &one, nullptr);
           H5Dwrite(d, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, &kNan);
           H5Sclose(memory);
           H5Sclose(space);
           H5Dclose(d);
         });
       },
       "restart field 'velocity' holds nan at particle 4", false},
      {"no positions",
       [](hid_t f) { on_last_frame(f, [](hid_t g) { H5Ldelete(g, "position", H5P_DEFAULT); }); },
       "no 'position' dataset", true},
      {"tool_state of another version",
       [](hid_t f) {
         on_last_frame(f, [](hid_t g) {
           const hid_t d = H5Dopen2(g, "tool_state", H5P_DEFAULT);
           const hid_t space = H5Dget_space(d);
           const hsize_t start = 0, count = 1;
           H5Sselect_hyperslab(space, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
           const hid_t memory = H5Screate_simple(1, &count, nullptr);
           const double version = 2;
           H5Dwrite(d, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, &version);
           H5Sclose(memory);
           H5Sclose(space);
           H5Dclose(d);
         });
       },
       "tool_state: version 2 is not supported (allowed: 1)", false},
      {"no unit attribute",
       [](hid_t f) {
         on_last_frame(f, [](hid_t g) {
           const hid_t d = H5Dopen2(g, "temperature", H5P_DEFAULT);
           H5Adelete(d, "unit");
           H5Dclose(d);
         });
       },
       "/frames/000002/temperature: attribute 'unit'", true},
      {"stored scenario not YAML", [](hid_t f) { set_string(f, "scenario", "body: [unclosed\n"); },
       "YAML syntax error", true},
      {"stored scenario with a self-referencing alias",
       [](hid_t f) { set_string(f, "scenario", "body: &s [*s]\n"); },
       "an alias refers to a node that contains it", true},
  };
}

TEST(DamagedDump, EachDamageIsRefusedWithExitTwo) {
  const fs::path dir = scratch_dir("damaged-kinds");
  const std::string sound = make_dump(dir / "sound");
  for (const Damage& damage : damages()) {
    SCOPED_TRACE(damage.name);
    const fs::path here = dir / "case";
    fs::remove_all(here);
    fs::create_directories(here);
    const std::string dump = (here / "tiny.h5").string();
    fs::copy_file(sound, dump);
    tamper(dump, damage.change);
    const Result r = resume(dump, here);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_HAS(r.output, damage.message);
    EXPECT_HAS(r.output, dump);
    if (!damage.render_reads_it) continue;
    const Result rr = render(dump, here);
    EXPECT_EQ(rr.exit_code, 2) << rr.output;
    EXPECT_HAS(rr.output, damage.message);
  }
}

// Bytes flipped all over the file: libhdf5 may crash on some; the user must still get exit 0 or 2
// (never a signal), and no half-written PNG left behind.
TEST(DamagedDump, FlippedBytesNeverCrash) {
  const fs::path dir = scratch_dir("damaged-flips");
  const std::string sound = make_dump(dir / "sound");
  const auto size = static_cast<std::streamoff>(fs::file_size(sound));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  std::ifstream(sound, std::ios::binary).read(bytes.data(), size);
  constexpr int kTrials = 10;
  for (int trial = 0; trial < kTrials; ++trial) {
    // Spread over the whole file, the superblock and object headers near the start included.
    const std::size_t at = trial == 0 ? 9 : static_cast<std::size_t>(size) * trial / kTrials + 7;
    SCOPED_TRACE("byte " + std::to_string(at));
    const fs::path here = dir / "case";
    fs::remove_all(here);
    fs::create_directories(here);
    std::string damaged = bytes;
    for (std::size_t i = at; i < std::min(bytes.size(), at + 64); ++i) damaged[i] ^= 0x5A;
    const std::string dump = (here / "tiny.h5").string();
    std::ofstream(dump, std::ios::binary) << damaged;
    const Result rr = render(dump, here);
    EXPECT_TRUE(rr.exit_code == 0 || rr.exit_code == 2) << rr.exit_code << " " << rr.output;
    if (rr.exit_code == 2) {
      EXPECT_HAS(rr.output, "cannot read dump '" + dump + "'");
    }
    const Result r = resume(dump, here);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << r.exit_code << " " << r.output;
    for (const auto& entry : fs::recursive_directory_iterator(here))
      EXPECT_NE(entry.path().extension(), ".tmp") << "left behind: " << entry.path();
  }
}

}  // namespace gs::test
