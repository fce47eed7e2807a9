#include "analysis/exponential_tail.h"

#include <algorithm>
#include <cmath>

namespace fiberdem::analysis {

ExponentialTail fit_exponential_tail(const std::vector<double>& samples, double threshold,
                                     std::size_t min_tail) {
  ExponentialTail t;
  t.threshold = threshold;
  double excess = 0.0;
  for (double x : samples) {
    if (!std::isfinite(x)) continue;
    if (x > 0.0) ++t.positive;
    if (x > threshold) {
      ++t.tail;
      excess += x - threshold;
    }
  }
  if (!std::isfinite(threshold)) {
    t.reason = "no threshold (no positive samples)";
    return t;
  }
  if (t.tail < std::max<std::size_t>(2, min_tail)) {
    t.reason = "too few samples above the threshold";
    return t;
  }
  if (!(excess > 0.0)) {
    t.reason = "samples above the threshold have no spread";
    return t;
  }
  const double n = static_cast<double>(t.tail);
  t.beta = n / excess;
  t.beta_stderr = t.beta / std::sqrt(n);
  t.valid = true;
  return t;
}

ExponentialTail fit_tail_above_positive_mean(const std::vector<double>& samples,
                                             std::size_t min_tail) {
  double sum = 0.0;
  std::size_t n = 0;
  for (double x : samples)
    if (x > 0.0 && std::isfinite(x)) {
      sum += x;
      ++n;
    }
  const double mean = n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
  return fit_exponential_tail(samples, mean, min_tail);
}

}  // namespace fiberdem::analysis
