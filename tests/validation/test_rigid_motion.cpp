// Bonded fibers in rigid motion, through a scene: the total-form bonds must see no
// deformation however far the fiber moves and turns, and a tumbling fiber must carry exactly
// the centripetal load while conserving momentum.
//
// The scene's velocity/angular_velocity give every element of a fiber the rigid-body field
// v_e = v0 + omega x (x_e - x_c), omega_e = omega. A rigid motion without centripetal
// acceleration of the centres -- translation plus spin about the fiber's own axis -- is an
// exact solution with zero bond loads; a fiber tumbling about a transverse axis is not stress
// free (its bonds must pull the elements onto their circles), which is the third test.
#include <catch2/catch.hpp>
#include <cmath>

#include "drivers/simulation.h"
#include "fiber/bond_pass.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

struct BondLoads {
  double force = 0.0;   ///< max |F| / (k_n l_b) over bonds
  double torque = 0.0;  ///< max |T| / (k_n l_b^2) over bonds (the size of the rho x F torques)
};

BondLoads bond_loads(const Simulation& sim) {
  BondLoads m;
  const BondStore& b = sim.bonds();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!b.active[k]) continue;
    const double f = b.params(k).stiffness_normal * b.params(k).rest_length;
    const BondResult r = bond_result(sim.elements(), b, k);
    m.force = std::max(m.force, r.force_on_i.norm() / f);
    m.torque = std::max(m.torque, std::max(r.torque_on_i.norm(), r.torque_on_j.norm()) /
                                      (f * b.params(k).rest_length));
  }
  return m;
}

// Runs sim for duration, reporting the steps and the largest bond loads met (label: the
// report's prefix); returns those loads.
BondLoads worst_bond_loads(Simulation& sim, double duration, const std::string& label) {
  BondLoads worst;
  const std::uint64_t steps = steps_for(duration, sim.time_step());
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    const BondLoads l = bond_loads(sim);
    worst.force = std::max(worst.force, l.force);
    worst.torque = std::max(worst.torque, l.torque);
  }
  report(label + ": steps", static_cast<double>(steps));
  report(label + ": max |F|/(k_n l_b)", worst.force);
  report(label + ": max |T|/(k_n l_b^2)", worst.torque);
  return worst;
}

}  // namespace

TEST_CASE("a straight fiber translating and spinning about its axis stays stress-free",
          "[validation][rigid]") {
  SingleThread one_thread;
  // A 10-element fiber along a generic direction, 0.5 m/s drift and 3000 rad/s spin about
  // its own axis: ~160 rad of rotation over the run. Bond damping on, so that a relative
  // velocity error would show too.
  const Vec3 axis = Vec3(1.0, -2.0, 2.0) / 3.0, v0(0.3, -0.2, 0.35);
  const double spin = 3000.0, length = 0.041;
  const Vec3 start(0.01, 0.02, -0.03);
  SceneMaterial m;
  m.bond_damping = 0.3;
  const double duration = 0.05;
  const std::string text =
      scene_header(m, duration, 0.0) + "    - start: " + yaml(start) +
      "\n      end: " + yaml(start + length * axis) +
      "\n      diameter: 1.0e-3\n      elements: 10\n      velocity: " + yaml(v0) +
      "\n      angular_velocity: " + yaml(spin * axis) + "\n";
  Simulation sim(parse_experiment(text, "spin.yaml"));
  const ElementStore initial = sim.elements();
  const BondLoads worst = worst_bond_loads(sim, duration, "rigid spin+translation");
  // Zero but for round-off: coordinates of ~0.05 m carry eps |x| ~ 1e-17 m per step, a
  // random walk over ~1e4 steps to ~1e-15 m = 3e-13 l_b; orientations carry ~1e-16 rad per
  // step. Measured 3e-15 and 6e-16. 1e-12 is 300x that; a genuine rigid-motion error (a
  // twist measured incrementally, damping of the spin) would be O(1e-3) or more.
  CHECK(worst.force < 1e-12);
  CHECK(worst.torque < 1e-12);
  const double time = sim.time();
  const Quat turn = quat_from_rotation_vector(spin * time * axis);
  double position_error = 0.0, angle_error = 0.0;
  for (std::size_t e = 0; e < initial.size(); ++e) {
    position_error = std::max(
        position_error, (sim.elements().position[e] - (initial.position[e] + time * v0)).norm());
    angle_error = std::max(
        angle_error,
        rotation_vector((turn * initial.orientation[e]).conjugate() * sim.elements().orientation[e])
            .norm());
  }
  report("rigid spin+translation: max position error (m)", position_error);
  report("rigid spin+translation: max orientation error (rad)", angle_error);
  // Round-off of the position sums (n eps |x|, worst case ~1e-13 m; measured 1e-14 m) and
  // of ~1e4 quaternion products over 150 rad (worst case ~1e-12 rad; measured 4e-13 rad).
  CHECK(position_error < 1e-12);
  CHECK(angle_error < 1e-11);
}

TEST_CASE("a curved as_given fiber moved rigidly stays stress-free", "[validation][rigid]") {
  SingleThread one_thread;
  // Six elements on a 3-D helix arc, turned by a large rotation, moving at 2 m/s.
  const Quat r(Eigen::AngleAxisd(2.4, Vec3(0.3, 1.0, -0.6).normalized()));
  std::string nodes;
  for (int k = 0; k <= 6; ++k) {
    const double t = 0.35 * k;
    const Vec3 p = 0.01 * Vec3(std::cos(t), std::sin(t), 0.25 * t);
    nodes += (k ? ", " : "") + yaml(r * p + Vec3(0.1, -0.2, 0.05));
  }
  SceneMaterial m;
  m.bond_damping = 0.3;
  const double duration = 0.02;
  const std::string text = scene_header(m, duration, 0.0) +
                           "    - diameter: 1.0e-3\n      rest: as_given\n      nodes: [" + nodes +
                           "]\n      velocity: [2.0, -1.0, 0.5]\n";
  Simulation sim(parse_experiment(text, "as_given.yaml"));
  const BondLoads start = bond_loads(sim);
  report("rigid as_given: initial max |F|/(k_n l_b)", start.force);
  const BondLoads worst = worst_bond_loads(sim, duration, "rigid as_given");
  // Same round-off argument as for the spinning fiber (measured 1.2e-14 and 3e-15).
  CHECK(worst.force < 1e-12);
  CHECK(worst.torque < 1e-12);
  CHECK(sim.bond_energy() < 1e-20 * sim.kinetic_energy());
}

TEST_CASE("a tumbling fiber carries the centripetal load and conserves momentum",
          "[validation][rigid]") {
  SingleThread one_thread;
  // 10 elements along x, tumbling at 100 rad/s about z through the centre, drifting at
  // 0.2 m/s. The unstretched start is not the rotating equilibrium: the stretch oscillates
  // about it, and bond damping removes that. Bond damping acts on relative velocities, so
  // the slowest axial mode of the chain (free-free, omega ~ 0.31 sqrt(k/m) = 5e3 rad/s) is
  // damped at only beta omega/omega_bond ~ 0.22 beta: with beta = 1 the transient decays
  // as e^{-1100 t}, to 3e-10 in the 20 ms run (2 rad of tumbling).
  const double omega = 100.0;
  SceneMaterial m;
  m.bond_damping = 1.0;
  const double duration = 0.02;
  const std::string text = scene_header(m, duration, 0.0) +
                           "    - start: [0, 0, 0]\n      end: [0.041, 0, 0]\n"
                           "      diameter: 1.0e-3\n      elements: 10\n"
                           "      velocity: [0.2, 0.1, 0.0]\n      angular_velocity: " +
                           yaml(Vec3(0.0, 0.0, omega)) + "\n";
  Simulation sim(parse_experiment(text, "tumble.yaml"));
  const Vec3 p0 = linear_momentum(sim.elements()), l0 = angular_momentum(sim.elements());
  double momentum_drift = 0.0, angular_drift = 0.0;
  const std::uint64_t steps = steps_for(duration, sim.time_step());
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    if (k % 64 == 0 || k + 1 == steps) {
      momentum_drift = std::max(momentum_drift, (linear_momentum(sim.elements()) - p0).norm());
      angular_drift = std::max(angular_drift, (angular_momentum(sim.elements()) - l0).norm());
    }
  }
  const ElementStore& s = sim.elements();
  // Momentum scales: |p| and the spin part of L (the orbital part about the origin is larger).
  double mass = 0.0, spin_scale = 0.0;
  Vec3 centre = Vec3::Zero();
  for (std::size_t e = 0; e < s.size(); ++e) {
    mass += s.mass[e];
    centre += s.mass[e] * s.position[e];
  }
  centre /= mass;
  for (std::size_t e = 0; e < s.size(); ++e)
    spin_scale += s.mass[e] * (s.position[e] - centre).squaredNorm() * omega;
  report("tumbling: |Delta P| / |P|", momentum_drift / p0.norm());
  report("tumbling: |Delta L| / (sum m r^2 omega)", angular_drift / spin_scale);
  // Bond forces cancel in pairs and act with their rho x F torques at one point, and the
  // integrator's kick and drift each conserve P and L exactly: only round-off, a few eps
  // per step over ~1e4 steps (random walk ~1e-14; measured 2e-14 and 4e-15). 1e-12 rejects any
  // non-conserving term.
  CHECK(momentum_drift < 1e-12 * p0.norm());
  CHECK(angular_drift < 1e-12 * spin_scale);

  // Centripetal balance in the rotating frame: bond b (between b and b+1) pulls the outer
  // elements b+1..9 onto their circles, tension w^2 sum_{e > b} m_e s_e with s_e the signed
  // distance of e from the centre along the fiber (sum m_e s_e = 0 makes the same sum the
  // load of the inner part for b < 4).
  const double w = s.angular_velocity[4].norm();  // the current rate, all elements equal
  const Vec3 u = (s.position[9] - s.position[0]).normalized();
  for (std::size_t b = 0; b < 9; ++b) {
    double load = 0.0;
    for (std::size_t e = b + 1; e < 10; ++e)
      load += s.mass[e] * w * w * (s.position[e] - centre).dot(u);
    INFO("bond " << b);
    report("tumbling: bond " + std::to_string(b) + " axial force / centripetal load - 1",
           sim.bonds().axial_force[b] / load - 1.0);
    // A stretched chain rotating rigidly is an exact steady state, and the balance uses the
    // current positions and rate. What remains is the bending libration that the Coriolis
    // forces of the stretch transient excite (the outward speed ~ omega * stretch, stretch/
    // length ~ (omega/omega_axial)^2 ~ 4e-4): it is hardly damped (bending modes are slow for
    // the bond dampers) and makes the orbital rate differ from the spin rate by ~1e-5 to
    // 1e-4 (measured +5e-5 to +8e-5). 1e-3 relative; a wrong mass, a force not at the bond
    // centre or a missing rho x F torque would be O(h/L) ~ 10 %.
    CHECK(sim.bonds().axial_force[b] == Approx(load).epsilon(1e-3));
  }
}
