// One point of a phase diagram from its replicas (same parameters, different seeds):
// regime by majority vote, mean and spread of c, mean beta_b (docs/analysis.md, "Phase
// diagram"). Ties between regimes, and points where no replica has a regime, are settled
// by classifying the mean c of the replicas that have one.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "analysis/regime.h"

namespace fiberdem::analysis {

struct ReplicaOutcome {
  bool analyzed = false;  ///< false: the case failed or is missing (counts in `replicas` only)
  double c = std::numeric_limits<double>::quiet_NaN();
  Regime regime = Regime::undetermined;
  double beta_b = std::numeric_limits<double>::quiet_NaN();
};

struct PhasePoint {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Regime regime = Regime::undetermined;
  std::size_t replicas = 0;            ///< outcomes given
  std::size_t analyzed = 0;            ///< with analyzed = true
  std::array<std::size_t, 3> votes{};  ///< yielding, transitional, hardening
  std::size_t c_count = 0;             ///< finite c values
  double c_mean = nan, c_std = nan, c_min = nan,
         c_max = nan;  ///< c_std: sample (n - 1), 0 for n = 1
  std::size_t beta_b_count = 0;
  double beta_b_mean = nan, beta_b_std = nan;
};

PhasePoint aggregate_replicas(const std::vector<ReplicaOutcome>& replicas,
                              const RegimeThresholds& thresholds = {});

}  // namespace fiberdem::analysis
