// Phase-diagram points from replicas: majority regime, ties, mean and spread of c.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/replica_aggregate.h"
#include "analysis/stress_strain_summary.h"
#include "analysis/triaxial_analysis.h"

using namespace fiberdem::analysis;

namespace {
ReplicaOutcome outcome(double c, double beta = 100.0) {
  return {true, c, classify_regime(c), beta};
}
}  // namespace

TEST_CASE("replicas: majority regime, mean and spread of c", "[analysis][phase]") {
  const PhasePoint p =
      aggregate_replicas({outcome(1.4, 100), outcome(1.6, 200), outcome(1.0, 300)});
  CHECK(p.regime == Regime::hardening);  // two of three
  CHECK(p.votes == std::array<std::size_t, 3>{0, 1, 2});
  CHECK(p.c_mean == Approx(4.0 / 3.0));
  // Sample standard deviation of 1.4, 1.6, 1.0: sqrt(((0.0667)^2 + (0.2667)^2 + (0.3333)^2)/2).
  CHECK(p.c_std == Approx(std::sqrt((0.04 / 9 + 0.64 / 9 + 1.0 / 9) / 2.0)));
  CHECK(p.c_min == 1.0);
  CHECK(p.c_max == 1.6);
  CHECK(p.beta_b_mean == Approx(200.0));
  CHECK(p.analyzed == 3);

  // A tie (one yielding, one hardening, one failed case) goes to the mean c: 0.9 -> transitional.
  const PhasePoint tie = aggregate_replicas({outcome(0.1), outcome(1.7), ReplicaOutcome{}});
  CHECK(tie.replicas == 3);
  CHECK(tie.analyzed == 2);
  CHECK(tie.regime == Regime::transitional);
  // Nothing analysed: undetermined, NaN statistics.
  const PhasePoint none = aggregate_replicas({ReplicaOutcome{}, ReplicaOutcome{}});
  CHECK(none.regime == Regime::undetermined);
  CHECK(std::isnan(none.c_mean));
  CHECK(aggregate_replicas({outcome(0.5)}).c_std == 0.0);
}

TEST_CASE("stress-strain summary and the combined triaxial analysis", "[analysis]") {
  TriaxialData d;
  d.confining_pressure = 1.0e4;
  for (int i = 0; i <= 150; ++i) {
    const double e = 0.002 * i;
    d.strain.push_back(e);
    // Hardening: (sigma - p)/p = 20 eps^2 (c = 2), solid fraction rising 0.30 -> 0.33.
    d.stress_axial.push_back(1.0e4 * (1.0 + 20.0 * e * e));
    d.solid_fraction.push_back(0.30 + 0.1 * e);
  }
  d.bond_forces = {{0.1, {-1e-3, 1e-3, 2e-3}}, {0.3, {}}};
  for (int i = 0; i < 200; ++i)
    d.bond_forces.back().values.push_back(1e-4 * (i % 40) - 1e-3);
  d.contact_forces = {{0.3, {}}};
  for (int i = 1; i <= 300; ++i)
    d.contact_forces.back().values.push_back(1e-3 * i);

  const TriaxialAnalysis a = analyze_triaxial(d);
  CHECK(a.curve.peak_normalized_stress == Approx(20.0 * 0.09));  // at the last sample
  CHECK(a.curve.peak_strain == Approx(0.3));
  CHECK(a.curve.final_normalized_stress == Approx(1.8));
  CHECK(a.curve.solid_fraction_change == Approx(0.03));
  CHECK(a.fit.c == Approx(2.0));
  CHECK(a.regime == Regime::hardening);
  REQUIRE(a.has_bond_forces);
  CHECK(a.bond_force_strain == 0.3);
  CHECK(a.beta_b_by_sample.size() == 2);
  CHECK(std::isnan(a.beta_b_by_sample[0]));  // 2 tensile values: too few for a tail
  CHECK(a.bond_force_pdf.samples == 200);
  CHECK(a.bond_force_pdf.outside == 0);
  REQUIRE(a.has_contact_forces);
  CHECK(a.contact_force_mean == Approx(0.1505));
  CHECK(a.contact_force_pdf.outside == 0);
  CHECK(a.contact_beta.valid);

  // Yielding: a peak then a plateau below it, solid fraction falling.
  TriaxialData y = d;
  for (std::size_t i = 0; i < y.strain.size(); ++i) {
    const double e = y.strain[i];
    y.stress_axial[i] = 1.0e4 * (1.0 + 2.0 * e / 0.02 * std::exp(1.0 - e / 0.02) * 0.5 +
                                 0.8 * (1 - std::exp(-e / 0.01)));
    y.solid_fraction[i] = 0.30 - 0.05 * (1 - std::exp(-e / 0.05));
  }
  const TriaxialAnalysis b = analyze_triaxial(y);
  CHECK(b.curve.peak_strain < 0.05);
  CHECK(b.curve.final_normalized_stress < b.curve.peak_normalized_stress);
  CHECK(b.regime == Regime::yielding);  // c < 0 past the peak
  CHECK(b.curve.solid_fraction_change < 0);
}
