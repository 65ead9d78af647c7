// Hostile and careless use of the executable (issue 17): bad input exits 2 with a message naming
// what and where, nothing is written outside --out, never a signal or a hang.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

const std::string kHostileTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(HostileCli, DirectoryIsNotAScenario) {
  const fs::path dir = scratch_dir("hostile-dir");
  for (const std::string& command :
       {std::string("validate "), "run --out " + (dir / "out").string() + " "}) {
    Result r = run_glasssim(command + dir.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_HAS(r.output, "it is a directory");
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(HostileCli, NamesNeverWriteOutsideOut) {
  const fs::path dir = scratch_dir("hostile-names");
  const fs::path out = dir / "a" / "b" / "out";
  for (const std::string& name : {std::string("../../escaped"), (dir / "absolute").string(),
                                  std::string(), std::string(".hidden")}) {
    Result r = run_glasssim("run " + kHostileTiny + " --quiet --steps 1 --set 'name=\"" + name +
                            "\"' --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_HAS(r.output, "name: ");
  }
  EXPECT_FALSE(fs::exists(dir / "a" / "escaped.h5"));
  EXPECT_FALSE(fs::exists(dir / "absolute.h5"));
  EXPECT_FALSE(fs::exists(out)) << "a refused scenario writes nothing";
}

TEST(HostileCli, HugeStepCountIsOutOfRangeNotGarbled) {
  Result r = run_glasssim("run " + kHostileTiny + " --steps 99999999999999999999");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_HAS(r.output, "--steps");
  EXPECT_EQ(r.output.find("9223372036854775807"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("not an integer"), std::string::npos) << r.output;
  EXPECT_HAS(r.output, "is not a whole number in 0..1000000000000");
}

TEST(HostileCli, NegativeStepsMessageIsShort) {
  Result r = run_glasssim("run " + kHostileTiny + " --steps -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_HAS(r.output, "--steps");
  EXPECT_EQ(r.output.find("1.79769"), std::string::npos) << "DBL_MAX printed: " << r.output;
}

TEST(HostileCli, UnknownOptionIsNamed) {
  Result r = run_glasssim("--bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_HAS(r.output, "--bogus");
  EXPECT_EQ(r.output.find("A subcommand is required"), std::string::npos) << r.output;
}

TEST(HostileCli, SelfReferencingAliasExitsTwo) {
  const fs::path dir = scratch_dir("hostile-alias");
  const std::string scene = write_file(dir / "s.yaml", "body: &s [*s]\n");
  Result r = run_glasssim("validate " + scene);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_HAS(r.output, "an alias refers to a node that contains it");
  r = run_glasssim("validate " + kHostileTiny + " --set 'body=&a [*a]'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace gs::test
