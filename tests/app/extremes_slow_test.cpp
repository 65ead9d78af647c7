// The stability matrix at the extremes (tests/app/extremes_test.cpp) at 262,144 particles: the tiny
// scene's 40 steps on a 64^3 cube, about a minute on one core (label slow). 4M particles are for
// the GPU: tools/extremes-gpu.
#include <gtest/gtest.h>

#include "tests/app/extremes_case.h"

namespace gs::test {
namespace {

class ExtremesSlow : public testing::TestWithParam<ExtremeCase> {};

TEST_P(ExtremesSlow, RunsBounded) {
  expect_extreme_case(GetParam());
}

const ExtremeCase kSlowCases[] = {
    {"particles_262144", "--set body.particles_per_side=64 --set body.center=[0,0,0.04]", 0, ""},
};

INSTANTIATE_TEST_SUITE_P(Cases, ExtremesSlow, testing::ValuesIn(kSlowCases), extreme_case_name);

}  // namespace
}  // namespace gs::test
