// Elliptical Hertz factor: direct evaluation and its table.
#include "contact/laws/elliptic_hertz.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace fiberdem {
namespace {

// Complete elliptic integrals of eccentricity e = sqrt(1 - k^2), from the complementary
// modulus k = b/a in (0, 1], by the arithmetic-geometric mean (accurate for k -> 0, where
// e rounds to 1). Returns K and S with K - E = K S, so no K - E is ever formed by
// subtraction: S = sum_n 2^(n-1) c_n^2, c_0 = e.
struct EllipticIntegrals {
  double k_first;  // K(e)
  double s;        // (K - E)/K
};

EllipticIntegrals elliptic_integrals(double k) {
  double a = 1.0, b = k;
  double c = std::sqrt((1.0 - k) * (1.0 + k));
  double weight = 0.5, sum = 0.5 * c * c;
  for (int n = 1; n < 60 && c > 1e-17 * a; ++n) {
    c = 0.5 * (a - b);
    const double next = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = next;
    weight *= 2.0;
    sum += weight * c * c;
  }
  return {0.5 * std::numbers::pi / a, sum};
}

// q(k) = (E/k^2 - K)/(K - E) = (e^2 - S)/(k^2 S); decreasing in k, q(1) = 1.
double curvature_ratio_of(double k, const EllipticIntegrals& i) {
  const double e2 = (1.0 - k) * (1.0 + k);
  return (e2 - i.s) / (k * k * i.s);
}

constexpr double kTableStep = 0.125;         // in ln q
constexpr int kTableLast = 512;              // ln q = 64, the end of the interpolated range
constexpr int kTableNodes = kTableLast + 2;  // one more node for the last cubic

struct FactorTable {
  std::array<double, kTableNodes> log_factor{};
  FactorTable() {
    for (int n = 0; n < kTableNodes; ++n) {
      log_factor[n] = std::log(elliptic_hertz_factor_direct(std::exp(n * kTableStep)));
    }
  }
};

}  // namespace

double elliptic_hertz_factor_direct(double q) {
  // ln c ~ 0.021 (ln q)^2 near q = 1: below 1e-4 in ln q the factor is 1 to 2e-10.
  if (!(q > std::exp(1e-4))) return 1.0;
  // Bisection for ln k in (-90, 0): q(k) is monotone and the bracket covers q < e^160.
  double lo = -90.0, hi = 0.0;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15; ++iteration) {
    const double mid = 0.5 * (lo + hi), k = std::exp(mid);
    if (curvature_ratio_of(k, elliptic_integrals(k)) > q) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double k = std::exp(0.5 * (lo + hi));
  const EllipticIntegrals i = elliptic_integrals(k);
  const double e2 = (1.0 - k) * (1.0 + k);
  return 0.5 * std::numbers::pi * std::sqrt(2.0 * i.s / e2) * std::sqrt(std::sqrt(q)) / i.k_first;
}

double elliptic_hertz_factor(double q) {
  // q <= 1 (isotropic contacts: spheres, caps) gives exactly 1 below (x = 0, t = 0, node 0
  // is ln 1 = 0, exp(0) = 1); returned before the table's initialisation guard, the
  // Catmull-Rom sum and the exp.
  if (!(q > 1.0)) return 1.0;
  static const FactorTable table;  // immutable once built; thread-safe initialisation
  const double x = q > 1.0 ? std::log(q) / kTableStep : 0.0;
  if (x >= kTableLast) return std::exp(table.log_factor[kTableLast]);
  const int n = static_cast<int>(x);
  const double t = x - n;
  // Catmull-Rom on ln c; ln c is even in ln q, which supplies the node before 0.
  const auto node = [&](int m) {
    return table.log_factor[std::clamp(m < 0 ? -m : m, 0, kTableNodes - 1)];
  };
  const double p0 = node(n - 1), p1 = node(n), p2 = node(n + 1), p3 = node(n + 2);
  const double value =
      p1 +
      0.5 * t *
          (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
  return std::exp(value);
}

}  // namespace fiberdem
