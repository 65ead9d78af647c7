// The executable's contract: exit codes 0 / 1 / 2, error messages that say what and where, outputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/version.h"
#include "io/dump_hdf5.h"
#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

const std::string kTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

TEST(Cli, VersionAndHelpExitZero) {
  Result v = run_glasssim("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("glasssim 0."), std::string::npos) << v.output;
  for (const char* sub : {"", "run ", "validate ", "render ", "bench ", "info "}) {
    Result h = run_glasssim(std::string(sub) + "--help");
    EXPECT_EQ(h.exit_code, 0) << sub;
  }
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_glasssim("").exit_code, 2);
  EXPECT_EQ(run_glasssim("frobnicate").exit_code, 2);
  EXPECT_EQ(run_glasssim("run").exit_code, 2);
  EXPECT_EQ(run_glasssim("run " + kTiny + " --backend gpu").exit_code, 2);
  EXPECT_EQ(run_glasssim("run " + kTiny + " --steps -3").exit_code, 2);
}

TEST(Cli, MistypedSubcommandGetsASuggestion) {
  Result r = run_glasssim("rn " + kTiny);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown subcommand 'rn'; did you mean 'run'?"), std::string::npos)
      << r.output;
  r = run_glasssim("renderr out.h5");
  EXPECT_NE(r.output.find("did you mean 'render'?"), std::string::npos) << r.output;
  r = run_glasssim("frobnicate");
  EXPECT_EQ(r.output.find("did you mean"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(subcommands: run, validate, replay, live, render, sweep, tradeoff, "
                          "compare, bench, info)"),
            std::string::npos)
      << r.output;
}

TEST(Cli, HelpShowsDefaultsAndTheEnvironment) {
  const Result live = run_glasssim("live --help");
  EXPECT_NE(live.output.find("GLASSSIM_GL"), std::string::npos) << live.output;
  EXPECT_NE(live.output.find("}=usb"), std::string::npos) << live.output;
  EXPECT_NE(run_glasssim("bench --help").output.find("]=2\n"), std::string::npos);
  for (const char* sub : {"run", "replay", "live"}) {
    const Result h = run_glasssim(std::string(sub) + " --help");
    for (const char* option : {"--backend", "--gl", "--steps"})
      EXPECT_NE(h.output.find(option), std::string::npos) << sub << " " << option;
  }
}

TEST(Cli, ReplayTakesBackendAndSteps) {
  const fs::path dir = scratch_dir("cli-replay");
  const std::string falcon = std::string(GS_SOURCE_DIR) + "/scenarios/falcon/";
  const Result r = run_glasssim("replay " + falcon + "pull-spike-session.csv --scenario " + falcon +
                                "pull-spike-falcon.yaml --backend cpu --gl osmesa --steps 3 "
                                "--set outputs.frame_every=0 --quiet --out " +
                                dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "report.json");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("\"total_steps\": 3,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"backend\": \"cpu"), std::string::npos) << report;
}

TEST(Cli, BenchJsonCarriesTheVersion) {
  const Result r = run_glasssim("bench --backend cpu --particles 8 --seconds 0.05 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::string("{\"glasssim_version\": \"") + app::kVersion + "\""),
            std::string::npos)
      << r.output;
}

// Scenes that will do nothing say so, on stderr and in the report; the tiny scene says nothing.
TEST(Cli, ScenesThatDoNothingAreWarned) {
  const fs::path dir = scratch_dir("cli-warn");
  const std::string run =
      "run " + kTiny + " --backend cpu --set outputs.frame_every=0 --out " + dir.string() + " ";
  Result r = run_glasssim(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  r = run_glasssim(run + "--set body.temperature=500 --set physics.heat.enabled=false");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: body.temperature = 500 degC is not above "
                          "physics.tweezers.grip_temperature = 900 degC and nothing heats"),
            std::string::npos)
      << r.output;
  r = run_glasssim(run + "--set tools.1.keyframes.0.position=[0.03,0,0.012]");
  EXPECT_NE(r.output.find("warning: burner 'burner' never comes within its radius 4 mm of the "
                          "glass (nearest 27.5 mm"),
            std::string::npos)
      << r.output;
  r = run_glasssim(run + "--set tools.0.keyframes.0.position=[0.03,0,0.0125] " +
                   "--set tools.0.keyframes.1.position=[0.03,0,0.0135]");
  EXPECT_NE(r.output.find("warning: tweezers closed at t = 2e-05 s and gripped no glass"),
            std::string::npos)
      << r.output;
  std::ifstream in(dir / "report.json");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("tweezers closed at t = 2e-05 s and gripped no glass"), std::string::npos)
      << report;
}

TEST(Cli, MissingScenarioNamesTheFile) {
  Result r = run_glasssim("validate /nonexistent/scene.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/scene.yaml"), std::string::npos) << r.output;
}

TEST(Cli, BadScenarioNamesLineAndColumn) {
  const fs::path dir = scratch_dir("cli-bad");
  const std::string bad =
      write_file(dir / "bad.yaml", "body:\n  particles_per_side: 6\n  colour: red\n");
  Result r = run_glasssim("run " + bad + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(bad + ":3:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("colour"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "a rejected scenario must write nothing";
}

TEST(Cli, BadOverrideIsNamed) {
  Result r = run_glasssim("validate " + kTiny + " --set solver.dt=abc");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("solver.dt"), std::string::npos) << r.output;
}

TEST(Cli, ValidateWritesNothing) {
  const fs::path dir = scratch_dir("cli-validate");
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  Result r = run_glasssim("validate " + kTiny);
  fs::current_path(before);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Cli, UnstableTimeStepIsRejectedByValidate) {
  Result r = run_glasssim("validate " + kTiny + " --set solver.dt=0.01");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // Located like every other problem: at the override, or at the file's line.
  EXPECT_NE(r.output.find("error: --set solver.dt=0.01: solver.dt = 0.01 s exceeds the"),
            std::string::npos)
      << r.output;
  const fs::path dir = scratch_dir("cli-unstable");
  const std::string scene =
      write_file(dir / "unstable.yaml", "base: " + kTiny + "\nsolver:\n  steps: 4\n  dt: 1.0e-3\n");
  r = run_glasssim("run " + scene + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(scene + ":4:7: solver.dt = 0.001 s exceeds the"), std::string::npos)
      << r.output;
}

TEST(Cli, UnwritableOutputDirectoryExitsOne) {
  const fs::path dir = scratch_dir("cli-unwritable");
  const std::string file = write_file(dir / "plain-file", "x");
  Result r = run_glasssim("run " + kTiny + " --quiet --out " + file + "/sub");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write output directory"), std::string::npos) << r.output;
}

TEST(Cli, CudaWithoutGpuFailsClearly) {
  if (run_glasssim("info").output.find("cuda  usable") == std::string::npos) {
    Result r = run_glasssim("run " + kTiny + " --quiet --backend cuda --out " +
                            scratch_dir("cli-cuda").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("CUDA"), std::string::npos) << r.output;
  } else {
    GTEST_SKIP() << "a CUDA device is usable here";
  }
}

TEST(Cli, RunWritesDumpXdmfFramesAndReport) {
  const fs::path dir = scratch_dir("cli-run");
  Result r = run_glasssim("run " + kTiny + " --quiet --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "tiny.h5"));
  EXPECT_TRUE(fs::exists(dir / "tiny.xdmf"));
  EXPECT_TRUE(fs::exists(dir / "report.json"));
  std::ifstream in(dir / "report.json");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find(std::string("\"glasssim_version\": \"") + app::kVersion + "\""),
            std::string::npos)
      << report;
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000040.png"));  // named by step
  const DumpContents info = read_dump_info((dir / "tiny.h5").string());
  EXPECT_EQ(info.frames, 5);  // steps 0, 10, 20, 30, 40
  EXPECT_EQ(read_dump_frame((dir / "tiny.h5").string(), -1).step, 40);
}

TEST(Cli, InfoListsBackends) {
  Result r = run_glasssim("info");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("cpu   usable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cuda"), std::string::npos) << r.output;
}

}  // namespace gs::test
