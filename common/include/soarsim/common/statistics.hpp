#pragma once
/// @file
/// Summary statistics of a sample, one definition each for the whole project
/// (benchmarks, experiments, run summaries): no other file computes a quantile.
///
/// Every function takes the sample in any order and does not modify it. An empty
/// sample has no statistics: every function throws std::invalid_argument for one,
/// rather than returning a sentinel.

#include <span>

namespace soarsim {

/// The q-quantile of values by linear interpolation between order statistics
/// (Hyndman and Fan 1996, definition 7; R's and NumPy's default): with x(0) <=
/// ... <= x(n-1) the sorted values and h = q (n - 1),
///   Q(q) = x(floor h) + (h - floor h) (x(floor h + 1) - x(floor h)).
/// So Q(0) is the smallest value, Q(1) the largest, Q(0.5) the middle value of
/// an odd-sized sample and the mean of the two middle values of an even-sized one.
/// @throws std::invalid_argument if values is empty or q is outside [0, 1] (or NaN).
double quantile(std::span<const double> values, double q);

/// quantile(values, 0.5).
double median(std::span<const double> values);

/// The arithmetic mean. @throws std::invalid_argument if values is empty.
double mean(std::span<const double> values);

/// The sample standard deviation, sqrt(sum (x - mean)^2 / (n - 1)) (Bessel's
/// correction: an estimate of the spread of the population the sample is drawn from).
/// @throws std::invalid_argument if values has fewer than two elements.
double sample_standard_deviation(std::span<const double> values);

}  // namespace soarsim
