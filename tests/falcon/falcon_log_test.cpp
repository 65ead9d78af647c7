#include "io/falcon/falcon_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace gs::falcon {
namespace {

const std::string kHead = "# glasssim-falcon-log 2\ntime,x,y,z,buttons,mode\n";

// The InputError text of parsing `text` as "s.csv"; "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_falcon_log(text, "s.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FalconLog, ReadsSamplesWithAndWithoutForce) {
  const FalconLog plain = parse_falcon_log(
      kHead + "# recorded by a test\n0,0.01,-0.02,0.03,1,pull\n0.001,0,0,0,2,heat\n", "a.csv");
  ASSERT_EQ(plain.samples.size(), 2u);
  EXPECT_FALSE(plain.has_force);
  EXPECT_DOUBLE_EQ(plain.samples[0].position.y, -0.02);
  EXPECT_EQ(plain.samples[0].buttons, 1);
  EXPECT_EQ(plain.samples[1].mode, FalconMode::kHeat);

  const FalconLog forced = parse_falcon_log(
      "# glasssim-falcon-log 2\ntime,x,y,z,buttons,mode,fx,fy,fz\n0.5,0,0,0,0,pull,1.5,-2,0.25\n",
      "b.csv");
  ASSERT_TRUE(forced.has_force);
  EXPECT_DOUBLE_EQ(forced.samples[0].force.x, 1.5);
  EXPECT_DOUBLE_EQ(forced.samples[0].force.z, 0.25);
}

TEST(FalconLog, WrongVersionLine) {
  EXPECT_EQ(error_of("# glasssim-falcon-log 3\n"),
            "s.csv:1: first line '# glasssim-falcon-log 3' is not the log version (allowed: "
            "'# glasssim-falcon-log 2')");
  EXPECT_EQ(error_of("# glasssim-falcon-log 1\ntime,x,y,z,buttons,mode\n0,0,0,0,0,pull\n"),
            "s.csv:1: a version 1 log, whose device frame had z up and its origin at 0.1125 m "
            "(allowed: '# glasssim-falcon-log 2', libnifalcon's frame: y up, z toward the user, "
            "origin 0.150 m; record or generate the session again)");
}

TEST(FalconLog, UnknownColumnHeader) {
  EXPECT_EQ(error_of("# glasssim-falcon-log 2\nt,x,y,z\n"),
            "s.csv:2: column header 't,x,y,z' is not known (allowed: 'time,x,y,z,buttons,mode' or "
            "'time,x,y,z,buttons,mode,fx,fy,fz')");
}

TEST(FalconLog, WrongFieldCount) {
  EXPECT_EQ(error_of(kHead + "0,0,0,0,0\n"),
            "s.csv:3: expected 6 comma-separated fields, found 5 (allowed: "
            "time,x,y,z,buttons,mode)");
}

TEST(FalconLog, ValueThatIsNotANumber) {
  EXPECT_EQ(error_of(kHead + "0,0,abc,0,0,pull\n"),
            "s.csv:3: y 'abc' is not a number (allowed: a finite decimal number)");
  EXPECT_EQ(error_of(kHead + "0,0,0,nan,0,pull\n"),
            "s.csv:3: z 'nan' is not a number (allowed: a finite decimal number)");
}

TEST(FalconLog, TimeThatDoesNotIncrease) {
  EXPECT_EQ(error_of(kHead + "0,0,0,0,0,pull\n0.002,0,0,0,0,pull\n0.002,0,0,0,0,pull\n"),
            "s.csv:5: time 0.002 s does not increase (allowed: > 0.002 s, the time on line 4)");
  EXPECT_EQ(error_of(kHead + "-1,0,0,0,0,pull\n"),
            "s.csv:3: time -1 is negative (allowed: >= 0 s)");
}

TEST(FalconLog, PositionOutsideTheWorkspace) {
  EXPECT_EQ(error_of(kHead + "0,0,0,0.2,0,pull\n"),
            "s.csv:3: position (0, 0, 0.2) m is outside the device workspace (allowed: x "
            "-0.05..0.05, y -0.05..0.05, z -0.09..0.03)");
}

TEST(FalconLog, ButtonsThatAreNotAMask) {
  EXPECT_EQ(error_of(kHead + "0,0,0,0,16,pull\n"),
            "s.csv:3: buttons '16' is not a button mask (allowed: integer 0..15)");
  EXPECT_EQ(error_of(kHead + "0,0,0,0,1.5,pull\n"),
            "s.csv:3: buttons '1.5' is not a button mask (allowed: integer 0..15)");
}

TEST(FalconLog, UnknownMode) {
  EXPECT_EQ(error_of(kHead + "0,0,0,0,0,push\n"),
            "s.csv:3: mode 'push' is not a mode (allowed: pull, heat)");
}

TEST(FalconLog, ForceBeyondTheDevice) {
  EXPECT_EQ(error_of("# glasssim-falcon-log 2\ntime,x,y,z,buttons,mode,fx,fy,fz\n"
                     "0,0,0,0,0,pull,0,-12,0\n"),
            "s.csv:3: fy -12 N is beyond the device's force (allowed: -9..9 N)");
}

TEST(FalconLog, EmptyLogsAndBlankLines) {
  EXPECT_EQ(error_of(""),
            "s.csv:1: the log is empty (allowed: starts with '# glasssim-falcon-log 2')");
  EXPECT_EQ(error_of(kHead), "s.csv:2: the log has no samples (allowed: at least one sample line)");
  EXPECT_EQ(error_of(kHead + "0,0,0,0,0,pull\n\n0.1,0,0,0,0,pull\n"),
            "s.csv:4: empty line (allowed: a sample line or a '#' comment)");
}

TEST(FalconLog, EveryBadLineIsReportedBeforeAnythingRuns) {
  const std::string e = error_of(kHead +
                                 "0,0,0,0,0,pull\n"
                                 "0.1,0,0,0,0,heet\n"
                                 "0.2,0.5,0,0,0,pull\n"
                                 "0.3,0,0,0,0,pull\n"
                                 "0.25,0,0,0,0,pull\n");
  EXPECT_EQ(e,
            "s.csv:4: mode 'heet' is not a mode (allowed: pull, heat)\n"
            "s.csv:5: position (0.5, 0, 0) m is outside the device workspace (allowed: x "
            "-0.05..0.05, y -0.05..0.05, z -0.09..0.03)\n"
            "s.csv:7: time 0.25 s does not increase (allowed: > 0.3 s, the time on line 6)");
}

TEST(FalconLog, MissingFileNamesThePath) {
  try {
    read_falcon_log("/nonexistent/s.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/s.csv: cannot open the Falcon log: No such file or directory");
  }
}

TEST(FalconLog, WriterFlushesEachLineAndReadsBack) {
  const std::string path = std::string(GS_TEST_TMP_DIR) + "/writer_test.csv";
  FalconSample a, b;
  a.time = 0.001;
  a.position = {0.0123456789, -0.01, 0.02};
  a.buttons = 3;
  a.force = {0.5, -0.25, 1};
  b.time = 0.002;
  b.mode = FalconMode::kHeat;
  {
    FalconLogWriter writer(path, true);
    writer.write(a);
    writer.write(b);
    // Read while the writer is still open: what an unplug or a kill would leave behind.
    const FalconLog seen = read_falcon_log(path);
    ASSERT_EQ(seen.samples.size(), 2u);
    EXPECT_NEAR(seen.samples[0].position.x, a.position.x, 1e-9);
    EXPECT_EQ(seen.samples[0].buttons, 3);
    EXPECT_DOUBLE_EQ(seen.samples[0].force.y, -0.25);
    EXPECT_EQ(seen.samples[1].mode, FalconMode::kHeat);
  }
  EXPECT_THROW(FalconLogWriter("/nonexistent/dir/x.csv", false), RunError);
}

// Issue 17: a log that is not a regular file is refused at once instead of read forever.
TEST(FalconLog, OnlyRegularFilesAreRead) {
  for (const char* path : {"/dev/zero", "/tmp"}) {
    try {
      read_falcon_log(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("(allowed: a regular file of at most 256 MiB"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace gs::falcon
