#include "analysis/triaxial_analysis.h"

#include <cmath>

namespace fiberdem::analysis {

TriaxialAnalysis analyze_triaxial(const TriaxialData& d, const AnalysisOptions& o) {
  TriaxialAnalysis a;
  a.curve =
      summarize_stress_strain(d.strain, d.stress_axial, d.confining_pressure, d.solid_fraction);
  a.fit = fit_power_law(
      d.strain, normalized_deviatoric_stress(d.stress_axial, d.confining_pressure), o.window);
  a.regime = a.fit.valid ? classify_regime(a.fit.c, o.thresholds) : Regime::undetermined;
  a.regime_margin = regime_margin(a.fit.c, a.fit.c_stderr, o.thresholds);

  if (!d.bond_forces.empty()) {
    a.has_bond_forces = true;
    for (const ForceSample& s : d.bond_forces) {
      a.bond_force_sample_strains.push_back(s.strain);
      a.beta_b_by_sample.push_back(fit_tail_above_positive_mean(s.values, o.min_tail).beta);
    }
    const ForceSample& last = d.bond_forces.back();
    a.bond_force_strain = last.strain;
    a.bond_force_pdf = linear_histogram(last.values, o.bond_pdf_bins);
    a.beta_b = fit_tail_above_positive_mean(last.values, o.min_tail);
  }

  if (!d.contact_forces.empty()) {
    const ForceSample& last = d.contact_forces.back();
    a.has_contact_forces = true;
    a.contact_force_strain = last.strain;
    double sum = 0.0;
    std::size_t n = 0;
    for (double f : last.values)
      if (f > 0.0 && std::isfinite(f)) {
        sum += f;
        ++n;
      }
    a.contact_force_mean = n ? sum / static_cast<double>(n) : 0.0;
    std::vector<double> normalized;
    normalized.reserve(last.values.size());
    for (double f : last.values)
      normalized.push_back(a.contact_force_mean > 0.0 ? f / a.contact_force_mean : 0.0);
    a.contact_force_pdf = log_histogram(normalized, o.contact_pdf_bins);
    a.contact_beta = fit_exponential_tail(normalized, 1.0, o.min_tail);
  }
  return a;
}

}  // namespace fiberdem::analysis
