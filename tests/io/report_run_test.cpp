// The run report: exact JSON text (keys, order, numbers, escaping) and atomic writing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "tests/io/scratch_dir.h"
#include "io/run_report.h"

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
  r.warnings = {"12 particles had their VFT viscosity clamped"};
  r.min_temperature = 40.5;
  r.max_temperature = 1500;
  r.min_viscosity = 1;
  r.max_viscosity = 1000;
  r.kinetic_energy = 1.25e-7;
  r.pass_seconds = {{"neighbors", 0.75}, {"density", 0.5}};
  r.dump_path = "out/pull.h5";
  r.dump_frames = 16;
  r.frames_written = 30;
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
  "warnings": [
    "12 particles had their VFT viscosity clamped"
  ],
  "min_temperature_degC": 40.5,
  "max_temperature_degC": 1500,
  "min_viscosity_Pa_s": 1,
  "max_viscosity_Pa_s": 1000,
  "kinetic_energy_J": 1.25e-07,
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
    "png_frames": 30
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

}  // namespace
}  // namespace gs
