// First bending frequency of an undamped cantilever, through a scene, against
//   f1 = (1.875^2 / 2 pi) sqrt(EI / (mu L^4)).
//
// Which beam the chain is: the clamp is the centre of the fixed element 0 (see
// test_cantilever.cpp); the bending springs span a = (N-1) h, and the mass of the N-1 free
// elements, each a whole capsule centred at s = k h, spans [h/2, a + h/2]. To first order in
// h this is a uniform beam of length L = a + h/2 = (N - 1/2) h, from the clamp to the end-cap
// centre of the last element (using a instead would be ~h/a too high, -10 % at N = 10).
// Its mass per length is mu = m_element / h = rho A (1 + 4 r /(3 h)): every element carries
// two hemispherical caps, so the chain counts each joint sphere twice (+17 % at N = 10,
// +33 % at N = 20 here) -- rho A alone would put f1 8 % and 15 % too high.
// The remaining difference from the formula is O(h^2/L^2) (lumped masses) and O(r^2/L^2)
// (rotary inertia, shear): +1.4e-3 at N = 10 and -1.8e-4 at N = 20 by the linearised chain
// (validation_support.h), which is what the measured frequency must reproduce.
//
// Set-up: d = 1 mm, L = 41 mm, silicone; the fiber is given as nodes on the continuous first
// mode shape (tip amplitude 1e-4 L, rest: straight), element 0 fixed, released from rest,
// no damping. The tip deflection is sampled every step; f1 = (number of upward zero
// crossings - 1) / (time between the first and the last), over 8 periods.
// time_step_safety 0.5: the Verlet frequency error (omega dt)^2/24 is 1e-8 for this mode.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

// First cantilever mode shape of a beam of length l, phi(l) = 2.
double mode_shape(double s, double l) {
  const double b = 1.8751040687119611 / l;
  const double sigma = (std::cosh(b * l) + std::cos(b * l)) / (std::sinh(b * l) + std::sin(b * l));
  return std::cosh(b * s) - std::cos(b * s) - sigma * (std::sinh(b * s) - std::sin(b * s));
}

}  // namespace

TEST_CASE("cantilever first bending frequency", "[validation][vibration]") {
  SingleThread one_thread;
  for (const int n : {10, 20}) {
    const DiscreteCantilever c{n, 0.041, 1e-3, 6.35e6, 0.45, 1261.0};
    const double l = c.vibrating_length(), r = c.radius(), h = c.h();
    const double amplitude = 1e-4 * l / mode_shape(l, l);
    // Node k is the cap centre between elements k-1 and k, at s = (k - 1/2) h from the clamp;
    // nodes 0 and 1 stay on the axis so that the fixed element 0 is the straight clamp.
    std::string nodes;
    for (int k = 0; k <= n; ++k) {
      const double z = k <= 1 ? 0.0 : amplitude * mode_shape((k - 0.5) * h, l);
      nodes += (k ? ", " : "") + yaml(Vec3(r + k * h, 0.0, z));
    }
    SceneMaterial m;
    m.time_step_safety = 0.5;
    const double f_formula = c.euler_bernoulli_frequency();
    const double periods = 8.0;
    const std::string text = scene_header(m, periods / f_formula, 0.0) +
                             "    - diameter: " + yaml(c.diameter) + "\n      nodes: [" + nodes +
                             "]\n      rest: straight\n      fixed: [0]\n";
    Simulation sim(parse_experiment(text, "vibration.yaml"));
    const std::uint64_t steps = steps_for(periods / f_formula, sim.time_step());
    std::vector<double> up;
    double z_prev = sim.elements().position[n - 1].z(), t_prev = 0.0;
    for (std::uint64_t k = 0; k < steps; ++k) {
      sim.step();
      const double z = sim.elements().position[n - 1].z(), t = sim.time();
      if (z_prev < 0.0 && z >= 0.0) up.push_back(t_prev + (t - t_prev) * (-z_prev) / (z - z_prev));
      z_prev = z;
      t_prev = t;
    }
    REQUIRE(up.size() >= 7);
    const double f_measured = static_cast<double>(up.size() - 1) / (up.back() - up.front());
    const double f_chain = c.chain_frequency();
    const double expected_error = f_chain / f_formula - 1.0;
    const std::string tag = "vibration N=" + std::to_string(n);
    report(tag + ": f1 measured (Hz)", f_measured);
    report(tag + ": f1 / formula(L=(N-1/2)h, mu) - 1", f_measured / f_formula - 1.0);
    report(tag + ": predicted discretisation error (linearised chain)", expected_error);
    report(tag + ": f1 / linearised chain - 1", f_measured / f_chain - 1.0);
    report(tag + ": f1 / formula(L=a, rho A) - 1",
           f_measured / (f_formula * std::sqrt(c.line_density() / (1261.0 * c.area())) *
                         std::pow(l / c.a(), 2)) -
               1.0);
    INFO("N = " << n << ": measured " << f_measured << " Hz, formula " << f_formula
                << " Hz, linearised chain " << f_chain << " Hz");
    // Against the linearised chain: the initial shape is the continuous mode, so a little of
    // the higher modes (~1e-3) is excited and jitters each crossing by ~1e-4 of a period;
    // over 8 periods that is < 5e-5 of f1 (measured: 3e-5 at N = 10, 2e-6 at N = 20). 1e-4
    // is still 13x smaller than the discretisation error at N = 10.
    CHECK(f_measured == Approx(f_chain).epsilon(1e-4));
    // Against the closed form: within the predicted discretisation error plus that margin.
    CHECK(std::abs(f_measured / f_formula - 1.0) < std::abs(expected_error) + 1e-4);
  }
}
