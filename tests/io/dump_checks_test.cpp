// outside_domain_problem (io/dump_checks.h): a resumed state's particles must lie in
// physics.domain, compared in the state's own precision, as the walls (core/domain_box.h) put them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/dump_checks.h"

namespace gs {
namespace {

const Vec3d kLo{-0.05, -0.05, 0}, kHi{0.05, 0.05, 0.1};

Snapshot with_positions(std::vector<float> x) {
  Snapshot s;
  s.count = static_cast<int>(x.size() / 3);
  SnapshotField f;
  f.name = "position";
  f.components = 3;
  f.f32 = std::move(x);
  s.fields.push_back(std::move(f));
  return s;
}

TEST(DumpChecks, AParticleAWallHoldsIsInsideInItsOwnPrecision) {
  // float(-0.05) lies below -0.05: where the wall puts a particle, which must resume.
  const float wall = static_cast<float>(kLo.x);
  ASSERT_LT(double(wall), kLo.x);
  EXPECT_EQ(outside_domain_problem(with_positions({wall, 0, 0, 0, 0, 0.1f}), kLo, kHi), "");
}

TEST(DumpChecks, TheFirstParticleBeyondAWallIsNamedWithTheBoundThatWorks) {
  const float above = std::nextafter(static_cast<float>(kHi.z), 1.f);
  const std::string problem =
      outside_domain_problem(with_positions({0, 0, 0.05f, 0, 0, above, -1.f, 0, 0.05f}), kLo, kHi);
  EXPECT_EQ(problem.rfind("particle 1: position z = 0.100000009 m is outside physics.domain "
                          "(z = 0..0.1 m; the largest z that works is 0.1 m); 2 particle(s) "
                          "outside in all",
                          0),
            0u)
      << problem;
}

TEST(DumpChecks, DoublePositionsAreCheckedToo) {
  Snapshot s;
  SnapshotField f;
  f.name = "position";
  f.components = 3;
  f.f64 = {0, -0.0500001, 0.05};
  s.fields.push_back(f);
  const std::string problem = outside_domain_problem(s, kLo, kHi);
  EXPECT_NE(problem.find("particle 0: position y = -0.0500001 m"), std::string::npos) << problem;
  EXPECT_NE(problem.find("the smallest y that works is -0.05 m"), std::string::npos) << problem;
}

}  // namespace
}  // namespace gs
