// `glasssim tradeoff`: the Pareto front of constructed points, and a dt sweep of tiny.yaml to a
// common end time measured against its smallest step: the error column is the sweep's metric, the
// front holds exactly the cases no other case beats in both wall time and error, the error falls
// with the step, and tools/plot-tradeoff draws the table.
#include "sweep/tradeoff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sweep/sweep_cases.h"
#include "tests/app/csv_rows.h"
#include "tests/app/run_glasssim.h"

namespace gs::test {
namespace fs = std::filesystem;

TEST(Tradeoff, TheFrontHoldsThePointsNoOtherBeatsInBoth) {
  const std::vector<sweep::TradeoffPoint> points = {{1, 5}, {2, 3},   {3, 4}, {4, 1},
                                                    {2, 3}, {5, NAN}, {6, 1}, {0.5, INFINITY}};
  // (3, 4) is beaten by (2, 3); (6, 1) costs more than (4, 1) for the same error; the equal
  // (2, 3) pair are both on it; points without a finite error are never on it.
  const std::vector<bool> expected = {true, true, false, true, true, false, false, false};
  EXPECT_EQ(sweep::pareto_front(points), expected);
}

TEST(Tradeoff, ADtSweepGivesErrorAgainstWallTimeAndItsFront) {
  const fs::path dir = scratch_dir("tradeoff");
  const std::string file =
      write_file(dir / "dt.yaml", "base: " + std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml\n" +
                                      "out: " + (dir / "out").string() + "\n" +
                                      "set: {outputs.frame_every: 0, solver.backend: cpu}\n"
                                      "zip:\n"
                                      "  solver.dt: [2.0e-5, 1.0e-5, 5.0e-6, 2.5e-6]\n"
                                      "  solver.steps: [20, 40, 80, 160]\n"
                                      "reference: {solver.dt: 2.5e-6}\n");
  const Result r = run_glasssim("tradeoff " + file + " --error volume_fraction_l2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Row> sweep_rows = read_csv(dir / "out" / "sweep.csv");
  const std::vector<Row> rows = read_csv(dir / "out" / "tradeoff.csv");
  ASSERT_EQ(rows.size(), 4u);
  ASSERT_EQ(sweep_rows.size(), 4u);
  EXPECT_EQ(rows[3].at("front"), "reference");
  EXPECT_EQ(std::stod(rows[3].at("volume_fraction_l2")), 0.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].at("status"), "completed");
    EXPECT_EQ(rows[i].at("wall_time_s"), sweep_rows[i].at("wall_time_s"));
    EXPECT_EQ(rows[i].at("volume_fraction_l2"), sweep_rows[i].at("volume_fraction_l2"));
  }
  for (int i = 0; i < 3; ++i) {
    const double ti = std::stod(rows[i].at("wall_time_s"));
    const double ei = std::stod(rows[i].at("volume_fraction_l2"));
    bool beaten = false;
    for (int j = 0; j < 3; ++j) {
      const double tj = std::stod(rows[j].at("wall_time_s"));
      const double ej = std::stod(rows[j].at("volume_fraction_l2"));
      beaten |= j != i && tj <= ti && ej <= ei && (tj < ti || ej < ei);
    }
    EXPECT_EQ(rows[i].at("front"), beaten ? "" : "front") << "case " << i;
    // The body's shape at the common end time nears the reference's as the step falls.
    if (i > 0) {
      EXPECT_LT(ei, std::stod(rows[i - 1].at("volume_fraction_l2"))) << "case " << i;
    }
  }
  EXPECT_EQ(rows[2].at("front"), "front");  // the most accurate case is on the front

  const fs::path png = dir / "plot.png";
  const std::string plot = std::string(GS_SOURCE_DIR) + "/tools/plot-tradeoff " +
                           (dir / "out" / "tradeoff.csv").string() + " -o " + png.string();
  ASSERT_EQ(std::system(plot.c_str()), 0) << plot;
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "\x89PNG");
}

TEST(Tradeoff, ASweepWithoutAReferenceIsBadInput) {
  const fs::path dir = scratch_dir("tradeoff-no-reference");
  const std::string file = write_file(
      dir / "plain.yaml", "base: " + std::string(GS_SOURCE_DIR) + "/tests/app/tiny.yaml\n");
  const Result r = run_glasssim("tradeoff " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file + ": tradeoff needs a reference case"), std::string::npos)
      << r.output;
  const Result bad = run_glasssim("tradeoff " + file + " --error speed");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("hausdorff_m"), std::string::npos) << bad.output;
}

// The shipped trade-off sweep plans: every case validates (the explicit rows within the viscous
// limit), and its reference is the double run at the smallest step.
TEST(Tradeoff, TheShippedCoolingCubeSweepPlansItsCasesAndReference) {
  const sweep::SweepPlan plan = sweep::plan_sweep(sweep::load_sweep(
      std::string(GS_SOURCE_DIR) + "/scenarios/sweeps/cooling-cube-tradeoff.yaml"));
  ASSERT_EQ(plan.cases.size(), 8u);
  ASSERT_GE(plan.reference, 0);
  const sweep::SweepCase& ref = plan.cases[plan.reference];
  EXPECT_EQ(ref.scenario.solver.precision, Precision::kDouble);
  EXPECT_EQ(ref.scenario.solver.dt, 2.5e-6);
  for (const sweep::SweepCase& c : plan.cases)
    EXPECT_EQ(c.scenario.solver.steps, std::llround(0.15 / c.scenario.solver.dt)) << c.id;
}

}  // namespace gs::test
