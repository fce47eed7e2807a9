// The whole analysis of one triaxial run, from arrays (no file access): curve summary,
// power-law exponent and regime, bond-force PDF and beta_b, contact-force PDF
// (docs/analysis.md). drivers/analyze_command reads the arrays from a result file and
// writes this back as /analysis/*.
#pragma once

#include <cstddef>
#include <vector>

#include "analysis/exponential_tail.h"
#include "analysis/histogram.h"
#include "analysis/power_law_fit.h"
#include "analysis/regime.h"
#include "analysis/stress_strain_summary.h"

namespace fiberdem::analysis {

struct AnalysisOptions {
  FitWindow window;
  RegimeThresholds thresholds;
  std::size_t bond_pdf_bins = 40;     ///< linear bins over the sample's min..max (Fig 4 style)
  std::size_t contact_pdf_bins = 30;  ///< log bins of f_n/<f_n>
  std::size_t min_tail =
      5;  ///< fewest tail samples for beta (beta_stderr = beta/sqrt(n) says how good)
};

/// Forces recorded at one strain: /bond_forces/<k>/axial_normalized (f_b/(E_b A), signed,
/// tension positive) or /contact_forces/<k>/normal (N).
struct ForceSample {
  double strain = 0.0;
  std::vector<double> values;
};

struct TriaxialData {
  double confining_pressure = 0.0;  ///< p, Pa
  std::vector<double> strain, stress_axial, solid_fraction;
  std::vector<ForceSample> bond_forces;     ///< in increasing strain
  std::vector<ForceSample> contact_forces;  ///< in increasing strain
};

struct TriaxialAnalysis {
  StressStrainSummary curve;
  PowerLawFit fit;
  Regime regime = Regime::undetermined;
  double regime_margin = 0.0;  ///< see analysis::regime_margin

  // Bond forces: the PDF and beta_b at the last (largest-strain) sample, beta_b at each.
  bool has_bond_forces = false;
  double bond_force_strain = 0.0;
  Histogram bond_force_pdf;
  ExponentialTail beta_b;
  std::vector<double> beta_b_by_sample, bond_force_sample_strains;

  // Contact normal forces at the last sample: PDF of f_n/<f_n> on log bins and the rate of
  // its exponential tail above the mean (f_n/<f_n> > 1).
  bool has_contact_forces = false;
  double contact_force_strain = 0.0;
  double contact_force_mean = 0.0;  ///< N
  Histogram contact_force_pdf;
  ExponentialTail contact_beta;
};

/// Throws std::invalid_argument when the series are empty or differ in length, or p <= 0.
TriaxialAnalysis analyze_triaxial(const TriaxialData& data, const AnalysisOptions& options = {});

}  // namespace fiberdem::analysis
