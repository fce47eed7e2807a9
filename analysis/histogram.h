// Probability density estimates from samples on linear or logarithmic bins
// (docs/analysis.md, "PDFs"). density[i] = count[i] / (N * width[i]) with N the number of
// samples given (including any outside the range or, for log bins, non-positive), so
// sum(density * width) is the fraction of samples inside the range, 1 when all fit.
#pragma once

#include <cstddef>
#include <vector>

namespace fiberdem::analysis {

struct Histogram {
  std::vector<double> edges;    ///< bins + 1 increasing edges
  std::vector<double> counts;   ///< per bin
  std::vector<double> density;  ///< per bin, 1/(unit of the samples)
  std::size_t samples = 0;      ///< N, all samples given
  std::size_t outside = 0;  ///< samples outside [edges.front(), edges.back()] (or <= 0 on log bins)

  /// Bin centres: arithmetic on linear bins, geometric on log bins.
  std::vector<double> centres(bool geometric = false) const;
};

/// `bins` equal bins over [lo, hi]; lo == hi == 0 means the samples' min..max. The last bin
/// includes hi. Throws std::invalid_argument for bins == 0 or hi < lo.
Histogram linear_histogram(const std::vector<double>& samples, std::size_t bins, double lo = 0.0,
                           double hi = 0.0);

/// `bins` bins of equal width in ln x over [lo, hi] (0 < lo < hi); lo == hi == 0 means the
/// positive samples' min..max. Non-positive samples count as outside. Throws
/// std::invalid_argument for bins == 0 or an invalid range.
Histogram log_histogram(const std::vector<double>& samples, std::size_t bins, double lo = 0.0,
                        double hi = 0.0);

}  // namespace fiberdem::analysis
