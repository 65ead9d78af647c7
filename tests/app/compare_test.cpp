// `glasssim compare`: the metrics of two runs of tiny.yaml whose initial states differ by a known
// shift and a known temperature offset, read back from --json.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

const std::string kTinyScene = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

std::string tiny_run(const fs::path& dir, const std::string& sets) {
  const Result r = run_glasssim("run " + kTinyScene + " --quiet --backend cpu --steps 20 " + sets +
                                " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return (dir / "tiny.h5").string();
}

TEST(Compare, ShiftedAndWarmerInitialStateShowsTheShiftAndTheOffset) {
  const fs::path dir = scratch_dir("compare");
  const std::string a = tiny_run(dir / "a", "");
  const std::string b =
      tiny_run(dir / "b", "--set body.center=[0.002,0,0.01] --set body.temperature=1307");
  const Result r = run_glasssim("compare " + a + " " + b + " --frame 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const YAML::Node j = YAML::Load(r.output);
  EXPECT_NEAR(j["shape"]["hausdorff_m"].as<double>(), 0.002, 1e-7);
  EXPECT_EQ(j["a"]["particles"].as<int>(), 216);
  EXPECT_EQ(j["a"]["step"].as<int>(), 0);
  // The bodies overlap by a third of their width: the points they share are 7 degC apart.
  EXPECT_GT(j["temperature"]["points_compared"].as<int>(), 0);
  EXPECT_NEAR(j["temperature"]["l2_degC"].as<double>(), 7.0, 1e-3);
  EXPECT_TRUE(j["image"]["compared"].as<bool>());
  EXPECT_FALSE(j["image"]["matches"].as<bool>());  // the body moved across the frame
}

TEST(Compare, ARunAgainstItselfIsZeroAndTextNamesEachMetric) {
  const fs::path dir = scratch_dir("compare-self");
  const std::string a = tiny_run(dir, "");
  const Result r = run_glasssim("compare " + a + " " + a);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* text : {"Hausdorff distance      0 mm", "L2                      0 degC",
                           "first split   A none", "image: 0.000% of pixels"})
    EXPECT_NE(r.output.find(text), std::string::npos) << text << " in\n" << r.output;
}

TEST(Compare, AFrameBeyondTheDumpIsBadInput) {
  const fs::path dir = scratch_dir("compare-frame");
  const std::string a = tiny_run(dir, "");
  const Result r = run_glasssim("compare " + a + " " + a + " --frame 7");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no frame 7 (the dump has 3, 0 to 2)"), std::string::npos) << r.output;
  EXPECT_EQ(run_glasssim("compare " + a + " " + a + " --frame 1 --time 0").exit_code, 2);
}

}  // namespace gs::test
