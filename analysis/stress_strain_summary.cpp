#include "analysis/stress_strain_summary.h"

#include <stdexcept>

namespace fiberdem::analysis {

std::vector<double> normalized_deviatoric_stress(const std::vector<double>& stress_axial,
                                                 double p) {
  if (!(p > 0.0)) throw std::invalid_argument("normalized stress: confining pressure must be > 0");
  std::vector<double> y(stress_axial.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = (stress_axial[i] - p) / p;
  return y;
}

StressStrainSummary summarize_stress_strain(const std::vector<double>& strain,
                                            const std::vector<double>& stress_axial, double p,
                                            const std::vector<double>& solid_fraction) {
  if (strain.size() != stress_axial.size() || strain.empty())
    throw std::invalid_argument("stress-strain summary: need equal, non-empty strain and stress");
  if (!solid_fraction.empty() && solid_fraction.size() != strain.size())
    throw std::invalid_argument("stress-strain summary: solid fraction differs in length");
  const std::vector<double> y = normalized_deviatoric_stress(stress_axial, p);
  StressStrainSummary s;
  s.samples = y.size();
  std::size_t peak = 0;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i] > y[peak]) peak = i;
  s.peak_normalized_stress = y[peak];
  s.peak_strain = strain[peak];
  s.final_normalized_stress = y.back();
  s.final_strain = strain.back();
  if (!solid_fraction.empty()) {
    s.initial_solid_fraction = solid_fraction.front();
    s.final_solid_fraction = solid_fraction.back();
    s.solid_fraction_change = s.final_solid_fraction - s.initial_solid_fraction;
  }
  return s;
}

}  // namespace fiberdem::analysis
