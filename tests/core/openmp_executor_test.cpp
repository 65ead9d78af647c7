// OpenMpExecutor::parallel_reduce: the chunked order of the shared contract (chunks of 1024 indices
// in index order, then the chunk partials in chunk order), hence the same bits for any thread
// count, for lengths that are and are not multiples of a chunk, and the identity for n = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/cpu/openmp_executor.h"

namespace gs::cpu {
namespace {

// Terms spread over twelve orders of magnitude with mixed signs: any other grouping of the sum
// changes its low bits.
std::vector<double> spread_values(int n) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0), unit(-1.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = unit(rng) * std::pow(10.0, exponent(rng));
  return x;
}

// The contract's order, written out serially.
double chunked_sum(const std::vector<double>& x) {
  const int n = static_cast<int>(x.size()), chunk = OpenMpExecutor::kReduceChunk;
  double total = 0;
  for (int c = 0; c * chunk < n; ++c) {
    double part = 0;
    for (int i = c * chunk; i < n && i < (c + 1) * chunk; ++i) part += x[i];
    total += part;
  }
  return total;
}

double executor_sum(const std::vector<double>& x, int threads) {
  OpenMpExecutor exec(threads);
  const double* v = x.data();
  return exec.parallel_reduce(
      "sum", static_cast<int>(x.size()), 0.0, [=](int i) { return v[i]; },
      [](double a, double b) { return a + b; });
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(OpenMpParallelReduce, SumHasTheChunkedOrderAndTheSameBitsForOneAndTwoThreads) {
  for (const int n : {1, 7, 1023, 1024, 1025, 3000, 4096, 100003}) {
    const std::vector<double> x = spread_values(n);
    const double one = executor_sum(x, 1), two = executor_sum(x, 2), three = executor_sum(x, 3);
    EXPECT_TRUE(same_bits(one, chunked_sum(x))) << "n = " << n;
    EXPECT_TRUE(same_bits(one, two)) << "n = " << n << ": " << one << " vs " << two;
    EXPECT_TRUE(same_bits(one, three)) << "n = " << n;
  }
}

TEST(OpenMpParallelReduce, EmptyRangeGivesTheIdentity) {
  OpenMpExecutor exec(2);
  int calls = 0;
  const double r = exec.parallel_reduce(
      "empty", 0, -7.5,
      [&](int) {
        ++calls;
        return 1.0;
      },
      [](double a, double b) { return a + b; });
  EXPECT_EQ(r, -7.5);
  EXPECT_EQ(calls, 0);
}

// A non-additive combine over a struct: the largest value and its first index.
struct ArgMax {
  float value;
  int index;
};

TEST(OpenMpParallelReduce, CombinesStructsWithAnyAssociativeOperation) {
  const int n = 5001;
  std::vector<float> x(n);
  for (int i = 0; i < n; ++i) x[i] = static_cast<float>((i * 7919) % 4001);
  x[3333] = 5000.0f;
  x[4444] = 5000.0f;
  for (const int threads : {1, 2}) {
    OpenMpExecutor exec(threads);
    const float* v = x.data();
    const ArgMax r = exec.parallel_reduce(
        "argmax", n, ArgMax{-1.0f, -1},
        [=](int i) {
          return ArgMax{v[i], i};
        },
        [](ArgMax a, ArgMax b) { return b.value > a.value ? b : a; });
    EXPECT_EQ(r.value, 5000.0f);
    EXPECT_EQ(r.index, 3333) << threads << " threads";
  }
}

}  // namespace
}  // namespace gs::cpu
