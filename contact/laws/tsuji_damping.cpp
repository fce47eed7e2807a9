// The restitution of the damped Hertz impact and the calibration of beta against it.
#include "contact/laws/tsuji_damping.h"

#include <cmath>
#include <numbers>

namespace fiberdem {
namespace {

// Step of the universal impact ODE, in units of the impact's own time scale (the impact
// lasts ~3.2 of them). The X^(1/4) factor is not smooth at X = 0, which limits RK4 to
// about first order there: 5e-4 gives e to ~3e-6 (checked against 1e-4 in the tests).
constexpr double kImpactStep = 5e-4;

}  // namespace

double tsuji_beta_closed_form(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double hertz_restitution(double beta, bool clip_attraction) {
  // Overlap X and its rate V in units of x0 = (m v0^2/k)^(2/5) and t0 = x0/v0, with
  // F_el = k X^(3/2): X'' = -(X^(3/2) + gamma X^(1/4) X'), gamma = 2 sqrt(5/6) |beta| sqrt(3/2).
  const double gamma = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(1.5);
  const auto accel = [&](double x, double v) {
    if (x <= 0.0) return 0.0;
    const double root = std::sqrt(x);
    double f = x * root + gamma * std::sqrt(root) * v;
    if (clip_attraction && f < 0.0) f = 0.0;
    return -f;
  };
  double x = 0.0, v = 1.0;
  const double h = kImpactStep;
  // The contact ends when X returns to 0; 200 time units is far beyond any impact that
  // comes out (a fully damped one ends near 20).
  for (int step = 0; step < static_cast<int>(200.0 / h); ++step) {
    const double a1 = accel(x, v);
    const double x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1, a2 = accel(x2, v2);
    const double x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2, a3 = accel(x3, v3);
    const double x4 = x + h * v3, v4 = v + h * a3, a4 = accel(x4, v4);
    const double xn = x + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
    const double vn = v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    if (xn <= 0.0 && vn < 0.0) return -vn;  // separated: free flight from here on
    x = xn;
    v = vn;
  }
  return 0.0;  // never separated: fully damped
}

double tsuji_beta_calibrated(double restitution) {
  if (restitution >= 1.0) return 0.0;
  // e(|beta|) decreases monotonically and smoothly. Bracket the root, then iterate the
  // secant through the last two points, falling back to bisection whenever it would
  // leave the bracket.
  const auto miss = [&](double b) { return hertz_restitution(-b, true) - restitution; };
  double lo = 0.0, hi = -tsuji_beta_closed_form(restitution);
  double f_hi = miss(hi);
  while (f_hi > 0.0 && hi < 1e3) {  // the clipped model needs more damping than the closed form
    lo = hi;
    hi *= 1.5;
    f_hi = miss(hi);
  }
  double b_prev = lo, f_prev = lo == 0.0 ? 1.0 - restitution : miss(lo);
  double b = hi, f = f_hi;
  for (int iteration = 0; iteration < 60 && std::abs(f) > 1e-9; ++iteration) {
    double next = f != f_prev ? b - f * (b - b_prev) / (f - f_prev) : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    b_prev = b;
    f_prev = f;
    b = next;
    f = miss(b);
    if (f > 0.0) {
      lo = b;
    } else {
      hi = b;
    }
  }
  return -b;
}

}  // namespace fiberdem
