// Energy with all damping off, and the designed decay of the bond damping, through scenes.
//
// 1. A free fiber released from a bent shape (rest: straight) while tumbling, with
//    bond_damping 0 and no global damping: kinetic + bond energy is conserved up to the
//    bounded O(dt^2) oscillation of a symplectic scheme, plus whatever the bond law's
//    non-conservative second-order terms do (the bond force acts at the bond centre, not at
//    the two joint points, and the moment ignores the dependence of the axis n on the
//    orientations: both O(deformation^2), so tiny at small amplitude). Momentum is exact.
// 2. A single bond mode: two free elements pulled apart by constant end forces oscillate
//    along the axis about the static stretch F/k_n. The relative coordinate has reduced mass
//    m/2 and stiffness k_n, and c_n = 2 beta sqrt(m_eff k_n) makes its damping ratio exactly
//    beta, so successive maxima of the oscillation decay by exp(-2 pi beta/sqrt(1-beta^2)).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

TEST_CASE("energy is conserved with all damping off", "[validation][energy]") {
  SingleThread one_thread;
  const std::string nodes = bent_fiber_nodes();  // ~20 bending periods in 0.5 s
  SceneMaterial m;
  const double duration = 0.5;
  const std::string text = scene_header(m, duration, 0.0) +
                           "    - diameter: 1.0e-3\n      nodes: [" + nodes +
                           "]\n      rest: straight\n      velocity: [0.1, 0.0, -0.05]\n"
                           "      angular_velocity: [5.0, 20.0, -10.0]\n";
  Simulation sim(parse_experiment(text, "energy.yaml"));
  const double e0 = sim.kinetic_energy() + sim.bond_energy();
  const double u0 = sim.bond_energy();
  const Vec3 p0 = linear_momentum(sim.elements()), l0 = angular_momentum(sim.elements());
  REQUIRE(u0 > 0.0);
  const std::uint64_t steps = steps_for(duration, sim.time_step());
  double max_deviation = 0.0, first_mean = 0.0, last_mean = 0.0, l_drift = 0.0;
  const std::uint64_t window = steps / 10;
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    const double e = sim.kinetic_energy() + sim.bond_energy();
    max_deviation = std::max(max_deviation, std::abs(e - e0));
    if (k < window) first_mean += e / window;
    if (k >= steps - window) last_mean += e / window;
    if (k % 256 == 0) l_drift = std::max(l_drift, (angular_momentum(sim.elements()) - l0).norm());
  }
  report("energy: steps", static_cast<double>(steps));
  report("energy: bond energy / total at start", u0 / e0);
  report("energy: max |E - E0| / E0", max_deviation / e0);
  report("energy: max |E - E0| / U0 (of the elastic energy)", max_deviation / u0);
  report("energy: drift (mean of last 10 % - first 10 %) / E0", (last_mean - first_mean) / e0);
  report("energy: |Delta L| / |L|", l_drift / l0.norm());
  // Verlet keeps the energy error bounded at O((omega dt)^2) of the vibrating part; the
  // bending modes excited here have omega dt < 1e-2, so < 1e-4 of the elastic energy U0
  // (measured 3e-5). The total E0 is mostly the rigid tumbling energy, so U0 is the scale.
  CHECK(max_deviation < 1e-4 * u0);
  // No secular drift: the mean over the last tenth equals that over the first to well
  // below the oscillation (measured 3e-8 of U0). 1e-6 of U0: a non-conservative term of the
  // bond law at first order would pump or drain O(1) of U0 over 20 periods.
  CHECK(std::abs(last_mean - first_mean) < 1e-6 * u0);
  // Momentum: exact but for round-off (see test_rigid_motion.cpp).
  CHECK((linear_momentum(sim.elements()) - p0).norm() < 1e-12 * p0.norm());
  CHECK(l_drift < 1e-12 * l0.norm());
}

namespace {

// Logarithmic decrement per period of the scheme's own damped oscillator: the step
// kick(dt/2) -> drift -> forces(x_{n+1}, v_{n+1/2}) -> kick(dt/2) makes the half-step velocity
// obey v' = (1 - 2 z w dt) v - w^2 dt x, x' = x + dt v': det = 1 - 2 z w dt,
// trace = 2 - (w dt)^2 - 2 z w dt, eigenvalues |mu| e^{+-i theta}.
double discrete_decrement(double zeta, double w_dt) {
  const double det = 1.0 - 2.0 * zeta * w_dt;
  const double trace = 2.0 - w_dt * w_dt - 2.0 * zeta * w_dt;
  const double theta = std::acos(trace / (2.0 * std::sqrt(det)));
  return -0.5 * std::log(det) * 2.0 * std::numbers::pi / theta;
}

}  // namespace

TEST_CASE("bond damping gives the designed decay of a single bond mode", "[validation][damping]") {
  SingleThread one_thread;
  for (const double beta : {0.05, 0.1, 0.3}) {
    SceneMaterial m;
    m.bond_damping = beta;
    const double f = 1e-3;  // N: static stretch F/k_n = 8e-7 m, 2e-4 of l_b
    const double duration = 0.01;
    const std::string text = scene_header(m, duration, 0.0) +
                             "    - start: [0, 0, 0]\n      end: [0.009, 0, 0]\n"
                             "      diameter: 1.0e-3\n      elements: 2\n      forces:\n"
                             "        - {element: 0, force: " +
                             yaml(Vec3(-f, 0.0, 0.0)) +
                             "}\n        - {element: 1, force: " + yaml(Vec3(f, 0.0, 0.0)) + "}\n";
    Simulation sim(parse_experiment(text, "decay.yaml"));
    const BondParams& p = sim.bonds().params(0);
    const double m_eff = 0.5 * sim.elements().mass[0];
    const double w = std::sqrt(p.stiffness_normal / m_eff), dt = sim.time_step();
    const double rest = p.rest_length, stretch = f / p.stiffness_normal;
    // Record the oscillation about the static stretch and pick its maxima (parabola
    // through three samples), until the amplitude has fallen by 1e-4 or 12 maxima.
    std::vector<double> peaks;
    double u2 = 0.0, u1 = 0.0;
    const double decrement = 2.0 * std::numbers::pi * beta / std::sqrt(1.0 - beta * beta);
    const std::size_t wanted =
        std::min<std::size_t>(12, 1 + static_cast<std::size_t>(9.2 / decrement));
    for (std::uint64_t k = 0; peaks.size() < wanted && k < 1000000; ++k) {
      sim.step();
      const ElementStore& s = sim.elements();
      const double u = (s.position[1] - s.position[0]).norm() - rest - stretch;
      if (k >= 2 && u1 > u2 && u1 >= u && u1 > 0.0) {
        const double curvature = u2 - 2.0 * u1 + u;
        peaks.push_back(u1 - 0.125 * (u - u2) * (u - u2) / curvature);
      }
      u2 = u1;
      u1 = u;
    }
    REQUIRE(peaks.size() == wanted);
    const double measured = std::log(peaks.front() / peaks.back()) / (peaks.size() - 1);
    const double discrete = discrete_decrement(beta, w * dt);
    const std::string tag = "bond damping beta=" + label(beta);
    report(tag + ": w dt", w * dt);
    report(tag + ": measured decrement per period", measured);
    report(tag + ": exp(-2 pi beta/sqrt(1-beta^2)) decrement", decrement);
    report(tag + ": measured / continuous - 1", measured / decrement - 1.0);
    report(tag + ": measured / discrete scheme - 1", measured / discrete - 1.0);
    INFO("beta = " << beta << ", w dt = " << w * dt << ", measured " << measured << ", continuous "
                   << decrement << ", discrete " << discrete);
    // The scheme's own decrement: only the peak interpolation (error ~(w dt)^4/100 of an
    // amplitude, i.e. < 1e-5 after dividing by the number of periods) and round-off of
    // amplitudes >= 8e-11 m in coordinates of 5e-3 m (~1e-8 relative) remain (measured
    // 1e-6 to 6e-6). 1e-4 relative.
    CHECK(measured == Approx(discrete).epsilon(1e-4));
    // Against the closed form: the damping force is evaluated with the half-step velocity,
    // half a step behind, which raises the decrement by about beta w dt / 2 (0.3 %, 0.7 %,
    // 1.8 % here). Bound: beta w dt.
    CHECK(std::abs(measured / decrement - 1.0) < beta * w * dt);
    CHECK(measured > decrement);  // the lag adds damping, never removes it
  }
}
