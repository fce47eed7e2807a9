// Cantilever under a tip load, static, through a scene as a user runs it, against
// Euler-Bernoulli delta = F a^3/(3 EI), with convergence in N; and the scaling of the
// deflection with F, 1/E and 1/d^4.
//
// Where the clamp sits: element 0 is fixed, and the first bending spring stands for the beam
// between the centres of elements 0 and 1, so the effective clamp is the centre of element 0;
// the load acts at the centre of the last element: a = (N-1) h between the two centres. The
// springs sample the moment at the joints (midpoint rule for the integral of (a-s)^2) and
// each joint adds the shear compliance 1/k_t, so (validation_support.h)
//   delta/delta_EB - 1 = -h^2/(4 a^2) + 3 EI/(G A a^2)
// and relative to Timoshenko with kappa = 1 (F a^3/(3EI) + F a/(GA)) the error is the
// midpoint-rule term alone, which falls as 1/N^2.
//
// Set-up: d = 1 mm, L = 41 mm (a slender beam, L/d = 41, so the shear term is ~4e-4), the
// paper's silicone (E = 6.35 MPa, nu = 0.45, rho = 1261), tip load F = 3 EI 1e-4 / a^2
// (delta/a = 1e-4: geometric non-linearity ~1e-8), global damping gamma = 2 omega_1 (critical
// for the first mode; with mass-proportional damping every mode decays at least as
// e^{-omega_1 t}), run for omega_1 t = 18: the residual motion is (1 + 18) e^{-18} = 3e-7
// of delta. time_step_safety 0.5 (the stability margin of Verlet is still 2.8x) to keep the
// run short: the static answer does not depend on the time step.
#include <catch2/catch.hpp>
#include <cmath>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

struct StaticResult {
  double deflection;  ///< z of the last element centre relative to element 0, m
  double time_step;
};

DiscreteCantilever beam(int elements, double diameter = 1e-3, double youngs = 6.35e6,
                        double length = 0.041) {
  return {elements, length, diameter, youngs, 0.45, 1261.0};
}

StaticResult static_deflection(const DiscreteCantilever& c, double force) {
  SceneMaterial m;
  m.youngs_modulus = c.youngs_modulus;
  m.time_step_safety = 0.5;
  const double w1 = c.omega1();
  const double duration = 18.0 / w1;
  const std::string text =
      scene_header(m, duration, 2.0 * w1) + cantilever_fiber(c, Vec3(0.0, 0.0, force));
  Simulation sim(parse_experiment(text, "cantilever.yaml"));
  sim.advance(duration);
  const ElementStore& s = sim.elements();
  return {s.position[c.elements - 1].z() - s.position[0].z(), sim.time_step()};
}

double load_for(const DiscreteCantilever& c, double relative_deflection) {
  return 3.0 * c.ei() * relative_deflection / (c.a() * c.a());
}

}  // namespace

TEST_CASE("cantilever tip deflection converges to Euler-Bernoulli as N grows",
          "[validation][cantilever]") {
  SingleThread one_thread;
  double previous_midpoint_error = 0.0;
  for (const int n : {10, 20, 40}) {
    const DiscreteCantilever c = beam(n);
    const double f = load_for(c, 1e-4);
    const StaticResult r = static_deflection(c, f);
    const double eb = c.euler_bernoulli_deflection(f);
    const double timoshenko = eb + f * c.a() / (c.shear_modulus() * c.area());
    const double error_eb = r.deflection / eb - 1.0;
    const double predicted_eb = -c.h() * c.h() / (4.0 * c.a() * c.a()) +
                                3.0 * c.ei() / (c.shear_modulus() * c.area() * c.a() * c.a());
    const double error_midpoint = r.deflection / timoshenko - 1.0;
    const double predicted_midpoint = -c.a() * c.h() * c.h() / 12.0 * f / c.ei() / timoshenko;
    const std::string tag = "cantilever N=" + std::to_string(n);
    report(tag + ": delta/delta_EB - 1", error_eb);
    report(tag + ": predicted delta/delta_EB - 1", predicted_eb);
    report(tag + ": delta/delta_Timoshenko - 1 (midpoint-rule error)", error_midpoint);
    report(tag + ": predicted midpoint-rule error", predicted_midpoint);
    report(tag + ": delta / chain closed form - 1", r.deflection / c.chain_deflection(f) - 1.0);
    INFO("N = " << n << ", a = " << c.a() << " m, delta = " << r.deflection << " m, error vs EB "
                << error_eb << " (predicted " << predicted_eb << ")");
    // The chain's closed form holds to the residual motion (3e-7), the geometric
    // non-linearity ((delta/a)^2 = 1e-8) and round-off: 3e-6 is ten times that and far
    // below the smallest discretisation term compared (1.6e-4 at N = 40).
    CHECK(r.deflection == Approx(c.chain_deflection(f)).epsilon(3e-6));
    CHECK(std::abs(error_eb - predicted_eb) < 3e-6);
    CHECK(std::abs(error_midpoint - predicted_midpoint) < 3e-6);
    // Against Euler-Bernoulli itself: within the predicted discretisation plus shear error.
    CHECK(std::abs(error_eb) < std::abs(predicted_eb) + 3e-6);
    if (previous_midpoint_error != 0.0) {
      // Doubling N at fixed L divides (h/a)^2 = 1/(N-1)^2 by ((2N-1)/(N-1))^2: 4.46 (N = 10
      // -> 20), 4.21 (20 -> 40). The bound 4 leaves room for the 3e-6 residual.
      const double ratio = previous_midpoint_error / error_midpoint;
      report(tag + ": midpoint-error reduction from N/2", ratio);
      CHECK(ratio > 4.0);
    }
    previous_midpoint_error = error_midpoint;
  }
}

TEST_CASE("cantilever deflection scales as F, 1/E and 1/d^4", "[validation][cantilever]") {
  SingleThread one_thread;
  const int n = 10;
  const DiscreteCantilever base = beam(n);
  const double f0 = load_for(base, 1e-4);
  const double delta0 = static_deflection(base, f0).deflection;

  SECTION("load") {
    for (const double k : {2.0, 4.0}) {
      const double ratio = static_deflection(base, k * f0).deflection / delta0;
      report("cantilever scaling: delta(" + label(k) + " F)/(k delta(F)) - 1", ratio / k - 1.0);
      // Linear to the geometric non-linearity (k delta/a)^2 ~ 2e-7 and the residual motion.
      CHECK(ratio == Approx(k).epsilon(3e-6));
    }
  }
  SECTION("Young's modulus") {
    for (const double k : {2.0, 4.0}) {
      const double ratio = static_deflection(beam(n, 1e-3, k * 6.35e6), f0).deflection / delta0;
      report("cantilever scaling: k delta(" + label(k) + " E)/delta(E) - 1", ratio * k - 1.0);
      // Every stiffness scales with E: exact but for the residual motion.
      CHECK(ratio == Approx(1.0 / k).epsilon(3e-6));
    }
  }
  SECTION("diameter") {
    // Keep a and h fixed: the tip-to-tip length grows with d (L = N h + d).
    for (const double k : {1.5, 2.0}) {
      const double d = k * 1e-3;
      const DiscreteCantilever thick = beam(n, d, 6.35e6, base.length - 1e-3 + d);
      REQUIRE(thick.a() == Approx(base.a()).epsilon(1e-14));
      const double ratio = static_deflection(thick, f0).deflection / delta0;
      // Bending scales as 1/d^4, the shear springs as 1/d^2: the chain's closed form.
      const double predicted = thick.chain_deflection(f0) / base.chain_deflection(f0);
      report("cantilever scaling: delta(" + label(k) + " d)/delta(d) * k^4",
             ratio * std::pow(k, 4));
      report("cantilever scaling: predicted ratio * k^4", predicted * std::pow(k, 4));
      CHECK(ratio == Approx(predicted).epsilon(3e-6));
      // And 1/d^4 itself up to the shear term 3 EI/(G A a^2) (4e-4 at d = 1 mm, x k^2).
      CHECK(ratio * std::pow(k, 4) == Approx(1.0).epsilon(4e-4 * k * k));
    }
  }
}
