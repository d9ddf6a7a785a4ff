#include "soarsim/common/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace soarsim {
namespace {

TEST(Quantile, OddSizeMedianIsTheMiddleValue) {
  const std::vector<double> v = {5.0, 1.0, 3.0, 4.0, 2.0};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(median(v), 3.0);
}

TEST(Quantile, EvenSizeMedianIsTheMeanOfTheTwoMiddleValues) {
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(median(v), 2.5);
}

TEST(Quantile, InterpolatesLinearlyBetweenOrderStatistics) {
  const std::vector<double> v = {10.0, 20.0, 30.0, 40.0};  // h = 3 q
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 17.5);               // h = 0.75
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 37.0);                // h = 2.7
  EXPECT_DOUBLE_EQ(quantile(v, 1.0 / 3.0), 20.0);          // h = 1
}

TEST(Quantile, ZeroAndOneAreTheSmallestAndLargest) {
  const std::vector<double> v = {2.0, -7.0, 9.5, 0.0};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), -7.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 9.5);
}

TEST(Quantile, SingleValueIsEveryQuantile) {
  const std::vector<double> v = {4.25};
  for (const double q : {0.0, 0.1, 0.5, 0.99, 1.0}) EXPECT_DOUBLE_EQ(quantile(v, q), 4.25);
}

TEST(Quantile, DoesNotReorderItsInput) {
  const std::vector<double> v = {3.0, 1.0, 2.0};
  (void)median(v);
  EXPECT_EQ(v, (std::vector<double>{3.0, 1.0, 2.0}));
}

TEST(Quantile, EmptyInputAndQOutsideZeroOneAreErrors) {
  const std::vector<double> empty;
  EXPECT_THROW(quantile(empty, 0.5), std::invalid_argument);
  EXPECT_THROW(median(empty), std::invalid_argument);
  const std::vector<double> v = {1.0, 2.0};
  EXPECT_THROW(quantile(v, -0.01), std::invalid_argument);
  EXPECT_THROW(quantile(v, 1.01), std::invalid_argument);
  EXPECT_THROW(quantile(v, std::nan("")), std::invalid_argument);
}

TEST(Mean, IsTheArithmeticMean) {
  const std::vector<double> v = {1.0, 2.0, 6.0};
  EXPECT_DOUBLE_EQ(mean(v), 3.0);
  EXPECT_DOUBLE_EQ(mean(std::vector<double>{-2.5}), -2.5);
  EXPECT_THROW(mean(std::vector<double>{}), std::invalid_argument);
}

TEST(SampleStandardDeviation, DividesByNMinusOne) {
  // Mean 5; squared deviations 9 + 1 + 1 + 9 = 20; 20 / 3.
  const std::vector<double> v = {2.0, 4.0, 6.0, 8.0};
  EXPECT_DOUBLE_EQ(sample_standard_deviation(v), std::sqrt(20.0 / 3.0));
  EXPECT_DOUBLE_EQ(sample_standard_deviation(std::vector<double>{3.0, 3.0}), 0.0);
}

TEST(SampleStandardDeviation, NeedsTwoValues) {
  EXPECT_THROW(sample_standard_deviation(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(sample_standard_deviation(std::vector<double>{1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace soarsim
