// Stability at the extremes (issue 13, item 4), on the tiny scene (a hot 6^3 cube on a rod, heated,
// gripped and pulled; 40 steps) with the implicit viscosity solver: each case either runs to the
// end with a finite, bounded kinetic energy, or is refused by validate with exit 2 and a message
// that gives the largest value that works. The bound is M c^2 / 2, every particle moving at the
// speed of sound, past which weakly compressible SPH means nothing; where the tweezers grip a body
// viscous enough to follow them (>= 1e6 Pa s), the tighter physical bound M v_tool^2 / 2 (no
// particle faster than the tool that drags it: Stokes flow between a held rod and the tool). The
// table of these cases and of the ones that still fail is in docs/physics.md ("Stability at the
// extremes").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace {

const std::string kTiny = std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml";

struct ExtremeCase {
  const char* name;
  const char* sets;           // --set overrides on top of the implicit solver
  int exit_code;              // 0: runs bounded; 2: refused by validate
  const char* message;        // exit 2: part of the refusal, with the largest workable value
  bool follows_tool = false;  // exit 0: bounded by the tool's speed, not the speed of sound
};

// The number after `"key": ` in the run report.
double report_number(const std::filesystem::path& report, const std::string& key) {
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t at = s.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::stod(s.substr(at + key.size() + 3));
}

class Extremes : public testing::TestWithParam<ExtremeCase> {};

TEST_P(Extremes, RunsBoundedOrIsRefusedWithTheLargestWorkableValue) {
  const ExtremeCase& c = GetParam();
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
  // 216 particles of 2230 kg/m^3 x (1 mm)^3, c = 3 m/s; the tweezers move 1 mm in 0.01 s.
  const double mass = 216 * 2230 * 1e-9, c_sound = 3, v_tool = 0.1;
  const double speed = c.follows_tool ? v_tool : c_sound;
  const double energy = report_number(dir / "report.json", "kinetic_energy_J");
  EXPECT_TRUE(std::isfinite(energy)) << r.output;
  EXPECT_LT(energy, 0.5 * mass * speed * speed) << r.output;
}

const ExtremeCase kCases[] = {
    {"viscosity_1e-2", "--set physics.viscosity.constant=1e-2", 0, ""},
    {"viscosity_1", "--set physics.viscosity.constant=1", 0, ""},
    {"viscosity_1e4", "--set physics.viscosity.constant=1e4", 0, ""},
    {"viscosity_1e6", "--set physics.viscosity.constant=1e6", 0, "", true},
    {"viscosity_1e8", "--set physics.viscosity.constant=1e8", 0, "", true},
    {"viscosity_1e10", "--set physics.viscosity.constant=1e10", 0, "", true},
    {"viscosity_1e12", "--set physics.viscosity.constant=1e12", 0, "", true},
    {"viscosity_1e8_double", "--set physics.viscosity.constant=1e8 --set solver.precision=double",
     0, "", true},
    {"viscosity_1e10_double", "--set physics.viscosity.constant=1e10 --set solver.precision=double",
     0, "", true},
    {"viscosity_1e10_dt_auto", "--set physics.viscosity.constant=1e10 --set solver.dt=auto", 0, "",
     true},
    {"viscosity_1e12_no_tools", "--set physics.viscosity.constant=1e12 --set tools=[]", 0, ""},
    {"explicit_viscosity_1e4",
     "--set physics.viscosity.constant=1e4 --set physics.viscosity.solver=explicit", 2,
     "exceeds the viscous limit 6e-08 s (rho0 h^2 / (15 mu) at mu = physics.viscosity.constant = "
     "1e+04 Pa s); the largest stable dt is 6e-08 s"},
    {"dt_1e-9", "--set solver.dt=1e-9", 0, ""},
    {"dt_1e-7", "--set solver.dt=1e-7", 0, ""},
    {"dt_1e-5", "--set solver.dt=1e-5", 0, ""},
    {"dt_1e-3", "--set solver.dt=1e-3", 2,
     "solver.dt = 0.001 s exceeds the sound (CFL) limit 0.000267 s (0.4 h / (c + v_max) with h = "
     "0.002 m, c = 3 m/s, v_max = 0 m/s); the largest stable dt is 0.000267 s"},
    {"dt_1e-1", "--set solver.dt=1e-1", 2, "the largest stable dt is 0.000267 s"},
    {"dt_auto", "--set solver.dt=auto", 0, ""},
    {"dt_auto_min_too_high", "--set solver.dt=auto --set solver.dt_min=1e-3", 2,
     "solver.dt_min = 0.001 s is above what the sound (CFL) limit allows at rest"},
    {"temperature_20", "--set body.temperature=20 --set solver.dt=auto", 0, ""},
    {"temperature_91", "--set body.temperature=91 --set solver.dt=auto", 0, ""},
    {"temperature_92", "--set body.temperature=92 --set solver.dt=auto", 0, ""},
    {"temperature_3000", "--set body.temperature=3000 --set solver.dt=auto", 0, ""},
    {"gravity_0", "--set solver.dt=auto --set physics.gravity.vector=[0,0,0]", 0, ""},
    {"gravity_1000", "--set solver.dt=auto --set physics.gravity.vector=[0,0,-1000]", 0, ""},
    {"gravity_1000_fixed_dt", "--set physics.gravity.vector=[0,0,-1000]", 0, ""},
};

INSTANTIATE_TEST_SUITE_P(Cases, Extremes, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<ExtremeCase>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (ch == '-') ch = 'm';
                           return name;
                         });

}  // namespace
}  // namespace gs::test
