// Scalar summaries of one triaxial stress-strain curve (docs/analysis.md, "Curve
// summary"): peak and final normalised deviatoric stress (sigma_y - p)/p and the change of
// the solid fraction over the compression (the paper's Fig 1e: it falls for yielding
// packings and rises for hardening ones).
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace fiberdem::analysis {

/// (sigma_y - p)/p of every sample; throws std::invalid_argument when p <= 0.
std::vector<double> normalized_deviatoric_stress(const std::vector<double>& stress_axial, double p);

struct StressStrainSummary {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double peak_normalized_stress = nan;   ///< max of (sigma_y - p)/p
  double peak_strain = nan;              ///< strain at that maximum (first one)
  double final_normalized_stress = nan;  ///< at the last sample
  double final_strain = nan;
  double initial_solid_fraction = nan;  ///< first sample (start of compression)
  double final_solid_fraction = nan;    ///< last sample
  double solid_fraction_change = nan;   ///< final - initial
  std::size_t samples = 0;
};

/// Summary of the curve (equal lengths, at least one sample; throws std::invalid_argument
/// otherwise). `solid_fraction` may be empty (its fields stay NaN).
StressStrainSummary summarize_stress_strain(const std::vector<double>& strain,
                                            const std::vector<double>& stress_axial, double p,
                                            const std::vector<double>& solid_fraction);

}  // namespace fiberdem::analysis
