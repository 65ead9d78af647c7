// The run report: assembled from a simulation and the run loop's record, exact JSON text (keys,
// order, numbers, escaping) and atomic writing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "core/cpu/simulation_cpu.h"
#include "core/error.h"
#include "io/run_report.h"
#include "tests/io/scratch_dir.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

RunReport sample_report() {
  RunReport r;
  r.scenario = "pull";
  r.glasssim_version = "0.1.0";
  r.build = "Release build, GNU 12.2.0, no CUDA";
  r.backend = "cpu (2 threads)";
  r.command_line = "glasssim run scenarios/pull.yaml";
  r.particles = 4096;
  r.steps = 1000;
  r.total_steps = 1500;
  r.simulated_time_s = 0.03;
  r.wall_time_s = 2.5;
  r.steps_per_s = 400;
  r.particle_steps_per_s = 1638400;
  r.time_scale = 0.125;
  r.realtime_ratio = 0.12;
  r.pace_lag_max_s = 0.0075;
  r.pace_lag_max_at_s = 0.5;
  r.warnings = {"12 particles had their VFT viscosity clamped"};
  r.min_temperature = 40.5;
  r.max_temperature = 1500;
  r.min_viscosity = 1;
  r.max_viscosity = 1000;
  r.kinetic_energy = 1.25e-7;
  r.rigid_fraction = 0.25;
  r.rigid_pieces = 2;
  r.rigid_particle_steps_fraction = 0.125;
  r.pass_seconds = {{"neighbors", 0.75}, {"density", 0.5}};
  r.dump_path = "out/pull.h5";
  r.dump_frames = 16;
  r.frames_written = 30;
  r.dump_time.add(0.25);
  r.dump_time.add(0.5);
  r.frame_time.add(0.125);
  return r;
}

TEST(ReportRun, JsonHoldsEveryFieldInOrder) {
  EXPECT_EQ(run_report_json(sample_report()), R"report({
  "scenario": "pull",
  "glasssim_version": "0.1.0",
  "build": "Release build, GNU 12.2.0, no CUDA",
  "backend": "cpu (2 threads)",
  "command_line": "glasssim run scenarios/pull.yaml",
  "status": "completed",
  "particles": 4096,
  "steps": 1000,
  "total_steps": 1500,
  "simulated_time_s": 0.03,
  "wall_time_s": 2.5,
  "steps_per_s": 400,
  "particle_steps_per_s": 1638400,
  "time_scale": 0.125,
  "realtime_ratio": 0.12,
  "pace_lag_max_s": 0.0075,
  "pace_lag_max_at_s": 0.5,
  "warnings": [
    "12 particles had their VFT viscosity clamped"
  ],
  "min_temperature_degC": 40.5,
  "max_temperature_degC": 1500,
  "min_viscosity_Pa_s": 1,
  "max_viscosity_Pa_s": 1000,
  "kinetic_energy_J": 1.25e-07,
  "rigid_fraction": 0.25,
  "rigid_pieces": 2,
  "rigid_particle_steps_fraction": 0.125,
  "pass_seconds": [
    {
      "name": "neighbors",
      "seconds": 0.75
    },
    {
      "name": "density",
      "seconds": 0.5
    }
  ],
  "outputs": {
    "dump_path": "out/pull.h5",
    "dump_frames": 16,
    "png_frames": 30,
    "dump_wait_s": 0.75,
    "dump_wait_longest_s": 0.5,
    "frame_wait_s": 0.125,
    "frame_wait_longest_s": 0.125
  }
}
)report");
}

TEST(ReportRun, StringsAreEscapedAndNonFiniteNumbersAreNull) {
  RunReport r;
  r.scenario =
      "a \"quoted\" \\ path\nnext\tline\x01 at 1500 \xc2\xb0"
      "C";
  r.kinetic_energy = std::numeric_limits<double>::quiet_NaN();
  r.max_viscosity = std::numeric_limits<double>::infinity();
  r.status = "failed: step 12: NaN";
  const std::string json = run_report_json(r);
  EXPECT_NE(json.find(R"("scenario": "a \"quoted\" \\ path\nnext\tline\u0001 at 1500 )"
                      "\xc2\xb0"
                      R"(C",)"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("kinetic_energy_J": null,)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("max_viscosity_Pa_s": null,)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("warnings": [],)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("pass_seconds": [],)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("status": "failed: step 12: NaN",)"), std::string::npos) << json;
  EXPECT_EQ(json.find("pace_lag"), std::string::npos) << "an unpaced run has no pace: " << json;
}

TEST(ReportRun, NumbersRoundTripExactly) {
  RunReport r;
  r.wall_time_s = 0.1 + 0.2;
  const std::string json = run_report_json(r);
  const std::string key = "\"wall_time_s\": ";
  const std::size_t at = json.find(key) + key.size();
  EXPECT_EQ(std::stod(json.substr(at, json.find(',', at) - at)), 0.1 + 0.2);
}

TEST(ReportRun, WritesAtomicallyOverAnOlderReport) {
  const Scratch dir("report-write");
  const std::string path = (dir / "report.json").string();
  std::ofstream(path) << "old";
  write_run_report(path, sample_report());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), run_report_json(sample_report()));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(ReportRun, UnwritableDirectoryIsRunError) {
  const Scratch dir("report-unwritable");
  std::ofstream(dir / "file") << "a regular file\n";
  const std::string sub = (dir / "file" / "sub").string();
  try {
    write_run_report(sub + "/report.json", sample_report());
    ADD_FAILURE() << "no error thrown";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(),
                 ("cannot write output directory '" + sub + "': Not a directory").c_str());
  }
}

// A small CPU simulation after 5 steps, as a run that resumed at step 2 ends.
std::unique_ptr<Simulation> stepped_simulation() {
  SimulationSetup setup;
  setup.body.particles_per_side = 4;
  setup.solver.threads = 1;
  std::unique_ptr<Simulation> sim = cpu::make_simulation(setup);
  for (int i = 0; i < 5; ++i) sim->step(ToolCommands{});
  return sim;
}

RunRecord sample_record() {
  RunRecord record;
  record.scenario = "tiny";
  record.command_line = "glasssim run tiny.yaml --resume out/tiny.h5";
  record.dump_path = "out/tiny.h5";
  record.first_step = 2;
  record.wall_time_s = 0.5;
  record.dump_frames = 3;
  record.frames_written = 4;
  record.time_scale = 1;
  record.pace_lag_max_s = 0.004;
  record.pace_lag_max_at_s = 0.25;
  record.dump_time.add(0.001);
  record.frame_time.add(0.002);
  record.frame_time.add(0.003);
  record.warnings = {"run ended early by its driver at step 5"};
  return record;
}

TEST(ReportRun, AssemblesTheReportFromTheSimulationAndTheRecord) {
  const std::unique_ptr<Simulation> sim = stepped_simulation();
  const StepStats stats = sim->stats();
  // 1500 degC glass is more viscous than the default clamp allows: particles are clamped.
  ASSERT_GT(stats.clamped, 0);
  const RunReport r = report_run(*sim, sample_record());
  EXPECT_EQ(r.scenario, "tiny");
  EXPECT_EQ(r.backend, sim->backend_name());
  EXPECT_EQ(r.command_line, "glasssim run tiny.yaml --resume out/tiny.h5");
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(r.particles, 64);
  EXPECT_EQ(r.steps, 3);  // this invocation's, from step 2 to 5
  EXPECT_EQ(r.total_steps, 5);
  EXPECT_EQ(r.simulated_time_s, sim->time());
  EXPECT_EQ(r.wall_time_s, 0.5);
  EXPECT_EQ(r.steps_per_s, 6.0);
  EXPECT_EQ(r.particle_steps_per_s, 384.0);
  EXPECT_EQ(r.min_temperature, stats.min_temperature);
  EXPECT_EQ(r.max_temperature, stats.max_temperature);
  EXPECT_EQ(r.min_viscosity, stats.min_viscosity);
  EXPECT_EQ(r.max_viscosity, stats.max_viscosity);
  EXPECT_EQ(r.kinetic_energy, stats.kinetic_energy);
  ASSERT_EQ(r.pass_seconds.size(), sim->pass_times().size());
  for (std::size_t i = 0; i < r.pass_seconds.size(); ++i)
    EXPECT_EQ(r.pass_seconds[i].first, sim->pass_times()[i].first);
  EXPECT_EQ(r.dump_path, "out/tiny.h5");
  EXPECT_EQ(r.dump_frames, 3);
  EXPECT_EQ(r.frames_written, 4);
  EXPECT_EQ(r.pace_lag_max_s, 0.004);
  EXPECT_EQ(r.pace_lag_max_at_s, 0.25);
  EXPECT_EQ(r.dump_time.count, 1);
  EXPECT_EQ(r.frame_time.count, 2);
  EXPECT_DOUBLE_EQ(r.frame_time.total_s, 0.005);
  EXPECT_EQ(r.frame_time.longest_s, 0.003);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0], "run ended early by its driver at step 5");
  EXPECT_EQ(r.warnings[1], std::to_string(stats.clamped) +
                               " particles had their VFT viscosity clamped to the explicit step's "
                               "working range [physics.viscosity.min, max]");
}

TEST(ReportRun, AFailureIsTheStatusAndFollowsTheLoopsWarnings) {
  const std::unique_ptr<Simulation> sim = stepped_simulation();
  RunRecord record = sample_record();
  record.failure = "disk full";
  record.wall_time_s = 0;
  const RunReport r = report_run(*sim, record);
  EXPECT_EQ(r.status, "failed: disk full");
  EXPECT_EQ(r.steps_per_s, 0.0);  // no wall time measured: no rate
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_EQ(r.warnings[0], "run ended early by its driver at step 5");
  EXPECT_EQ(r.warnings[1], "disk full");
  EXPECT_EQ(r.warnings[2].rfind(std::to_string(sim->stats().clamped) + " particles had", 0), 0u);
}

}  // namespace
}  // namespace gs
