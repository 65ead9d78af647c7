// The case runner of the stability matrix at the extremes (issue 13, item 4; tests/app/extremes*
// and docs/physics.md, "Stability at the extremes"): the tiny scene with the implicit viscosity
// solver and --set overrides either runs to the end with a finite kinetic energy below the bound,
// or is refused with the expected exit code and message.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

#include "tests/app/run_glasssim.h"

namespace gs::test {

inline const std::string kTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

struct ExtremeCase {
  const char* name;
  const char* sets;         // --set overrides on top of the implicit solver
  int exit_code;            // 0: runs bounded; 2: refused by validate
  const char* message;      // exit 2: part of the refusal, with the largest workable value
  double tool_speed = 0.1;  // [m/s] the tweezers' speed (tiny.yaml: 1 mm in 0.01 s)
};

// gtest shows a case by its name.
inline void PrintTo(const ExtremeCase& c, std::ostream* os) {
  *os << c.name;
}

// The number after `"key": ` in the run report.
inline double report_number(const std::filesystem::path& report, const std::string& key) {
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t at = s.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::stod(s.substr(at + key.size() + 3));
}

// [J] Past this weakly compressible SPH means nothing: every particle (of 2230 kg/m^3 x (1 mm)^3)
// moving at the speed of sound c = 3 m/s relative to the fastest tool, which drags its gripped
// particles at its own speed.
inline double kinetic_energy_bound(double particles, double tool_speed) {
  const double c_sound = 3, mass = particles * 2230 * 1e-9;
  return 0.5 * mass * (c_sound + tool_speed) * (c_sound + tool_speed);
}

inline void expect_extreme_case(const ExtremeCase& c) {
  const std::filesystem::path dir = scratch_dir(std::string("extremes-") + c.name);
  const Result r = run_glasssim("run " + kTiny +
                                " --quiet --backend cpu --set outputs.frame_every=0 --set "
                                "outputs.dump_every=0 --set physics.viscosity.solver=implicit " +
                                c.sets + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, c.exit_code) << r.output;
  if (c.exit_code != 0) {
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    return;
  }
  const double energy = report_number(dir / "report.json", "kinetic_energy_J");
  const double particles = report_number(dir / "report.json", "particles");
  EXPECT_TRUE(std::isfinite(energy)) << r.output;
  EXPECT_LT(energy, kinetic_energy_bound(particles, c.tool_speed)) << r.output;
}

// The test name of a case: '-' is not allowed there.
inline std::string extreme_case_name(const testing::TestParamInfo<ExtremeCase>& info) {
  std::string name = info.param.name;
  for (char& ch : name)
    if (ch == '-') ch = 'm';
  return name;
}

}  // namespace gs::test
