// A scene near the particle cap is validated by counting its bodies row by row
// (core/body_rows.cpp), never by visiting every lattice candidate of their boxes: CI's fuzzer
// found a 277-million-particle rod whose validation took 73 s under ASan that way (15 s natively
// for this one). The io checks and check_setup_located, as `glasssim validate` runs them, of a
// 281-million-particle rod with a gather on its end; tests/io/CMakeLists.txt gives this test
// 20 s, where visiting the points would not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/body_shapes.h"
#include "core/error.h"
#include "core/initial_state.h"
#include "io/scenario_checks.h"
#include "io/scenario_yaml.h"

namespace gs {
namespace {

constexpr double kSpacing = 0.0079, kRadius = 2.1;  // [m]
constexpr int kLayers = 1266;                       // round(10 m / spacing)

// A rod 10 m long along z (its layers at z = 5.1 +- 632.5 spacings) and a sphere of 10 spacings
// whose lowest particle is `gap` spacings above the rod's top layer.
std::string rod_and_gather(double gap) {
  const double top = 5.1 + 632.5 * kSpacing, gather = top + (gap + 10) * kSpacing;
  return "bodies:\n"
         "  - {shape: rod, radius: 2.1, length: 10, axis: [0, 0, 1], spacing: 0.0079,\n"
         "     center: [0, 0, 5.1], holder: {kind: none}}\n"
         "  - {shape: sphere, radius: 0.079, center: [0, 0, " +
         std::to_string(gather) +
         "], holder: {kind: none}}\n"
         "physics:\n"
         "  domain: {min: [-3, -3, 0], max: [3, 3, 11]}\n";
}

// The lattice points (i, j) within r spacings of the centre, column by column (Gauss's circle
// count).
long long disc_points(double r) {
  const int m = static_cast<int>(r);
  long long n = 0;
  for (int i = -m; i <= m; ++i) {
    int j = static_cast<int>(std::sqrt(r * r - double(i) * i));
    while (double(i) * i + double(j + 1) * (j + 1) <= r * r) ++j;
    while (double(i) * i + double(j) * j > r * r) --j;
    n += 2 * j + 1;
  }
  return n;
}

TEST(HugeBodies, ARodOfTwoHundredEightyMillionParticlesValidatesByCounting) {
  const Scenario s = load_scenario_text(rod_and_gather(1), "huge.yaml");
  check_setup_located(s);
  // The rod's radius with the inside test's slack: no lattice point is within 0.003 spacings of
  // it, so rounding decides none.
  const long long rod = kLayers * disc_points(kRadius / kSpacing * (1 + kBodySlack));
  EXPECT_EQ(body_particle_count(s.body), rod);
  EXPECT_GT(rod, 280'000'000);
  EXPECT_EQ(particle_count(s), rod + body_particle_count(s.more_bodies.at(0).body));
  // A gather half a spacing into the rod is found among the rod's particles near it.
  try {
    load_scenario_text(rod_and_gather(0.5), "huge.yaml");
    ADD_FAILURE() << "an overlapping gather was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies 0 and 1 overlap"), std::string::npos) << e.what();
  }
}

// A disc one layer thick across x (a rod of radius 10 m and one spacing long): 300 million
// particles in 390 million candidates, whose rows along x hold one point each. It is counted
// along y, 19,545 rows.
TEST(HugeBodies, ADiscOfThreeHundredMillionParticlesIsCountedAcrossItsWidth) {
  const Scenario s = load_scenario_text(
      "body: {shape: rod, radius: 10, length: 1.0233e-3, axis: [1, 0, 0], spacing: 1.0233e-3,\n"
      "       center: [0, 0, 10.5], holder: {kind: none}}\n"
      "physics:\n"
      "  domain: {min: [-1, -11, 0], max: [1, 11, 21]}\n",
      "disc.yaml");
  check_setup_located(s);
  const BodyLattice l = body_lattice(s.body);
  ASSERT_EQ(l.count[0], 1);
  const double r = 10 / 1.0233e-3 * (1 + kBodySlack);
  EXPECT_EQ(body_particle_count(s.body), disc_points(r));
  EXPECT_GT(disc_points(r), 300'000'000);
}

}  // namespace
}  // namespace gs
