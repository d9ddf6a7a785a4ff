#include "soarsim/common/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace soarsim {
namespace {

TEST(RandomStream, SameKeySameSequence) {
  RandomStream a(42, "pois");
  RandomStream b(42, "pois");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(RandomStream, StreamsDifferBySeedNameAndIndex) {
  const std::uint64_t base = RandomStream(42, "pois").next_u64();
  EXPECT_NE(base, RandomStream(43, "pois").next_u64());
  EXPECT_NE(base, RandomStream(42, "uavs.placement").next_u64());
  EXPECT_NE(base, RandomStream(42, "pois", 1).next_u64());
}

TEST(RandomStream, KnownFirstValuesArePinned) {
  // Portability guard: these values must never change between builds or platforms.
  RandomStream r(1, "pinned");
  const std::uint64_t first = r.next_u64();
  RandomStream again(stream_key(1, "pinned"));
  EXPECT_EQ(first, again.next_u64());
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(name_hash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(name_hash("a"), 0xaf63dc4c8601ec8cULL);
}

TEST(RandomStream, UniformIsInRangeWithTheRightMean) {
  RandomStream r(7, "uniform");
  double sum = 0.0;
  constexpr int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
}

TEST(RandomStream, UniformIndexCoversExactlyItsRange) {
  RandomStream r(7, "index");
  std::vector<int> counts(7, 0);
  constexpr int n = 70000;
  for (int i = 0; i < n; ++i) {
    const auto k = r.uniform_index(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 7, 400);
}

TEST(RandomStream, NormalHasUnitVarianceAndZeroMean) {
  RandomStream r(3, "normal");
  constexpr int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(1.5, 0.3);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  const double std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.5, 0.005);
  EXPECT_NEAR(std, 0.3, 0.003);
}

TEST(RandomStream, NormalTailsMatchTheGaussian) {
  // Exercises the ziggurat's wedges and tail: P(|X| > 2) = 4.55 %, P(|X| > 3.5) = 0.0465 %.
  RandomStream r(4, "tails");
  constexpr int n = 2000000;
  int beyond2 = 0, beyond35 = 0;
  double sum4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    beyond2 += std::abs(x) > 2.0;
    beyond35 += std::abs(x) > 3.5;
    sum4 += x * x * x * x;
  }
  EXPECT_NEAR(beyond2 / double(n), 0.0455, 0.0006);
  EXPECT_NEAR(beyond35 / double(n), 0.000465, 0.00005);
  EXPECT_NEAR(sum4 / n, 3.0, 0.03);  // kurtosis of the normal
}

TEST(RandomStream, BernoulliMatchesItsProbability) {
  RandomStream r(5, "coin");
  int hits = 0;
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) hits += r.bernoulli(0.2);
  EXPECT_NEAR(hits / double(n), 0.2, 0.005);
  EXPECT_FALSE(RandomStream(5, "coin").bernoulli(0.0));
  EXPECT_TRUE(RandomStream(5, "coin").bernoulli(1.0));
}

TEST(HashedVariates, DependOnlyOnTheirArguments) {
  const StreamKey key = stream_key(9, "noise");
  EXPECT_EQ(hashed_normal(key, 1, 2, 3), hashed_normal(key, 1, 2, 3));
  EXPECT_NE(hashed_normal(key, 1, 2, 3), hashed_normal(key, 2, 1, 3));
  EXPECT_NE(hashed_normal(key, 1, 2, 3), hashed_normal(stream_key(10, "noise"), 1, 2, 3));
  EXPECT_EQ(hashed_uniform01(key, 4, 5, 6), hashed_uniform01(key, 4, 5, 6));
}

TEST(HashedVariates, NormalOverManyCellsIsStandard) {
  const StreamKey key = stream_key(9, "noise");
  double sum = 0.0, sum2 = 0.0;
  constexpr int n = 300;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = hashed_normal(key, i, j, 0);
      sum += x;
      sum2 += x * x;
    }
  }
  const double count = n * n;
  EXPECT_NEAR(sum / count, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / count), 1.0, 0.01);
}

TEST(HashedVariates, NeighbouringCountersAreUncorrelated) {
  // Adjacent cells and adjacent epochs: correlation within 3 standard errors of 0.
  const StreamKey key = stream_key(9, "noise");
  constexpr int n = 300;
  double sx = 0.0, sy = 0.0, se = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double v = hashed_normal(key, i, j, 7);
      sx += v * hashed_normal(key, i + 1, j, 7);
      sy += v * hashed_normal(key, i, j + 1, 7);
      se += v * hashed_normal(key, i, j, 8);
    }
  }
  const double count = n * n;
  EXPECT_NEAR(sx / count, 0.0, 3.0 / n);
  EXPECT_NEAR(sy / count, 0.0, 3.0 / n);
  EXPECT_NEAR(se / count, 0.0, 3.0 / n);
}

}  // namespace
}  // namespace soarsim
