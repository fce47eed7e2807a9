// The rate of an exponential tail, P(x) ~ exp(-beta x) for x above a threshold: the
// paper's Eq. (2) with x = f_b/(E_b A) and the threshold the mean tensile bond force
// (docs/analysis.md, "beta_b").
//
// Estimator: the excesses x - x0 of the samples above the threshold x0 are taken as
// exponential with rate beta; the maximum-likelihood estimate is beta = n / sum(x_i - x0),
// with standard error beta / sqrt(n) (inverse Fisher information). Its bias, beta/(n - 1),
// is below the standard error for every n > 2. Unlike a straight line through the log of
// a histogram, it needs no bins and weighs every sample once.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace fiberdem::analysis {

struct ExponentialTail {
  bool valid = false;
  std::string reason;                                             ///< why invalid; "" when valid
  double beta = std::numeric_limits<double>::quiet_NaN();         ///< 1/(unit of x)
  double beta_stderr = std::numeric_limits<double>::quiet_NaN();  ///< beta / sqrt(n)
  double threshold = std::numeric_limits<double>::quiet_NaN();    ///< x0
  std::size_t tail = 0;                                           ///< n, samples above x0
  std::size_t positive = 0;  ///< samples > 0 (the tensile ones)
};

/// Tail above a given threshold x0; valid when at least min_tail samples lie above it.
ExponentialTail fit_exponential_tail(const std::vector<double>& samples, double threshold,
                                     std::size_t min_tail = 10);

/// The paper's recipe: threshold = mean of the positive (tensile) samples; the tail is the
/// positive samples above it. Negative (compressive) samples play no part.
ExponentialTail fit_tail_above_positive_mean(const std::vector<double>& samples,
                                             std::size_t min_tail = 10);

}  // namespace fiberdem::analysis
