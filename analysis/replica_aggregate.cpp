#include "analysis/replica_aggregate.h"

#include <algorithm>
#include <cmath>

namespace fiberdem::analysis {

namespace {

struct Moments {
  std::size_t n = 0;
  double mean = PhasePoint::nan, std = PhasePoint::nan, min = PhasePoint::nan,
         max = PhasePoint::nan;
};

Moments moments(const std::vector<double>& v) {
  Moments m;
  m.n = v.size();
  if (v.empty()) return m;
  double sum = 0.0;
  for (double x : v)
    sum += x;
  m.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v)
    ss += (x - m.mean) * (x - m.mean);
  m.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  m.min = *lo;
  m.max = *hi;
  return m;
}

}  // namespace

PhasePoint aggregate_replicas(const std::vector<ReplicaOutcome>& replicas,
                              const RegimeThresholds& thresholds) {
  PhasePoint p;
  p.replicas = replicas.size();
  std::vector<double> cs, betas;
  for (const ReplicaOutcome& r : replicas) {
    if (!r.analyzed) continue;
    ++p.analyzed;
    if (r.regime != Regime::undetermined) ++p.votes[static_cast<std::size_t>(r.regime)];
    if (std::isfinite(r.c)) cs.push_back(r.c);
    if (std::isfinite(r.beta_b)) betas.push_back(r.beta_b);
  }
  const Moments c = moments(cs), b = moments(betas);
  p.c_count = c.n;
  p.c_mean = c.mean;
  p.c_std = c.std;
  p.c_min = c.min;
  p.c_max = c.max;
  p.beta_b_count = b.n;
  p.beta_b_mean = b.mean;
  p.beta_b_std = b.std;

  const auto most = std::max_element(p.votes.begin(), p.votes.end());
  const auto winners = std::count(p.votes.begin(), p.votes.end(), *most);
  if (*most > 0 && winners == 1)
    p.regime = static_cast<Regime>(most - p.votes.begin());
  else
    p.regime = classify_regime(p.c_mean, thresholds);  // tie or no votes; NaN -> undetermined
  return p;
}

}  // namespace fiberdem::analysis
