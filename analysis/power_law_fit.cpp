#include "analysis/power_law_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fiberdem::analysis {

PowerLawFit fit_power_law(const std::vector<double>& strain, const std::vector<double>& y,
                          const FitWindow& window) {
  if (strain.size() != y.size())
    throw std::invalid_argument("fit_power_law: strain and value series differ in length");
  PowerLawFit fit;
  std::vector<double> lx, ly;
  std::size_t in_window = 0;
  for (std::size_t i = 0; i < strain.size(); ++i) {
    const double e = strain[i];
    if (!(e >= window.strain_min && e <= window.strain_max)) continue;
    ++in_window;
    if (!(e > 0.0) || !(y[i] > 0.0) || !std::isfinite(y[i])) {
      ++fit.excluded;
      continue;
    }
    lx.push_back(std::log(e));
    ly.push_back(std::log(y[i]));
    // std::fmin/fmax ignore the NaN the range starts from.
    fit.strain_first = std::fmin(fit.strain_first, e);
    fit.strain_last = std::fmax(fit.strain_last, e);
  }
  fit.points = lx.size();
  if (in_window == 0) {
    fit.reason = "no samples in the strain window";
    return fit;
  }
  if (static_cast<double>(fit.excluded) >
      window.max_excluded_fraction * static_cast<double>(in_window)) {
    fit.reason = "too many non-positive values of (sigma_y - p)/p in the window";
    return fit;
  }
  if (fit.points < std::max<std::size_t>(3, window.min_points)) {
    fit.reason = "too few samples in the strain window";
    return fit;
  }
  const double n = static_cast<double>(fit.points);
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    mx += lx[i];
    my += ly[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
    syy += (ly[i] - my) * (ly[i] - my);
  }
  if (!(sxx > 0.0)) {
    fit.reason = "the window holds a single strain value";
    return fit;
  }
  fit.c = sxy / sxx;
  const double intercept = my - fit.c * mx;
  fit.prefactor = std::exp(intercept);
  const double sse = std::max(0.0, syy - fit.c * sxy);
  fit.c_stderr = std::sqrt(sse / (n - 2.0) / sxx);
  // A flat, noise-free series has syy = 0 up to the round-off of the mean (~1e-16 |mean|
  // per point): it is fitted exactly, and R^2 (0/0) is taken as 1.
  const double round_off = 1e-24 * n * (1.0 + my * my);
  fit.r2 = syy > round_off ? 1.0 - sse / syy : 1.0;
  fit.valid = true;
  return fit;
}

}  // namespace fiberdem::analysis
