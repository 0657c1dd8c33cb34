#include "aloft/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aloft {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a();
    EXPECT_EQ(x, b());
    differs |= (x != c());
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformInUnitIntervalWithRightMean) {
  // Mean of 1e6 U(0,1) draws: sd of the mean is 1/sqrt(12e6) = 2.9e-4; 5 sd = 1.5e-3.
  Rng rng(1);
  double sum = 0.0;
  for (int i = 0; i < 1'000'000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 1e6, 0.5, 1.5e-3);
}

TEST(Rng, NormalMomentsMatch) {
  // 1e6 N(0,1) draws: sd of the mean 1e-3 (tolerance 5e-3); sd of the sample variance
  // sqrt(2/1e6) = 1.4e-3 (tolerance 7e-3).
  Rng rng(2);
  double sum = 0.0, sum_sq = 0.0;
  constexpr int n = 1'000'000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 5e-3);
  EXPECT_NEAR(sum_sq / n - mean * mean, 1.0, 7e-3);
}

TEST(Rng, BelowCoversRangeUniformly) {
  // 6e5 draws in 6 bins: each count is Binomial(6e5, 1/6), sd 289; tolerance 5 sd.
  Rng rng(3);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 600'000; ++i) ++counts[rng.below(6)];
  for (int count : counts) EXPECT_NEAR(count, 100'000, 1445);
}

TEST(Rng, SplitStreamsDiffer) {
  Rng parent(9);
  Rng a = parent.split(1);
  Rng b = parent.split(1);  // the parent advanced, so b differs from a
  EXPECT_NE(a(), b());
}

}  // namespace
}  // namespace aloft
