#include "analysis/regime.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fiberdem::analysis {

namespace {
void check(const RegimeThresholds& t) {
  if (!(t.yield_max_c <= t.hardening_min_c))
    throw std::invalid_argument("regime thresholds: yield_max_c must not exceed hardening_min_c");
}
}  // namespace

Regime classify_regime(double c, const RegimeThresholds& t) {
  check(t);
  if (!std::isfinite(c)) return Regime::undetermined;
  if (c < t.yield_max_c) return Regime::yielding;
  if (c > t.hardening_min_c) return Regime::hardening;
  return Regime::transitional;
}

std::string regime_name(Regime r) {
  switch (r) {
    case Regime::yielding:
      return "yielding";
    case Regime::transitional:
      return "transitional";
    case Regime::hardening:
      return "hardening";
    case Regime::undetermined:
      break;
  }
  return "undetermined";
}

Regime regime_from_name(const std::string& name) {
  for (Regime r : {Regime::yielding, Regime::transitional, Regime::hardening})
    if (regime_name(r) == name) return r;
  return Regime::undetermined;
}

double regime_margin(double c, double c_stderr, const RegimeThresholds& t) {
  check(t);
  if (!std::isfinite(c) || !std::isfinite(c_stderr))
    return std::numeric_limits<double>::quiet_NaN();
  const double distance = std::min(std::abs(c - t.yield_max_c), std::abs(c - t.hardening_min_c));
  if (c_stderr <= 0.0) return std::numeric_limits<double>::infinity();
  return distance / c_stderr;
}

}  // namespace fiberdem::analysis
