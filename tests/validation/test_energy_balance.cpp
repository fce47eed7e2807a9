// The energy ledger (core/energy_ledger.h, docs/physics.md "Energy balance") closes: what
// walls, loads and gravity supplied equals the change of kinetic and elastic energy plus
// what damping and friction dissipated, and each dissipation term has its closed form.
//
// 1. Damped head-on impacts (two spheres; a sphere on a wall): everything the bodies lose
//    is contact damping, D = (1 - e^2) KE_0 once they part. The kinetic energy after the
//    impact is the restitution test's: e within 1.1 C_e/n (n the steps in contact,
//    C_0.5 = 0.50), so the loss is within 2 e^2 1.1 C_e/n KE_0 of (1 - e^2) KE_0. The
//    ledger's damping is a midpoint estimate at the half-kicked velocity, while the force
//    acts through the kicks on both sides of its evaluation, i.e. at the full-step velocity:
//    each step is off by f_d a dt^2/2, a first-order error over the impact, O(KE_0/n) with
//    a constant of order one. So the residual must halve when the step is halved (first
//    order: ratio 0.5, accepted 0.4-0.6) and stay below 2 KE_0/n.
// 2. A sphere launched sliding along a wall without spin ends rolling at 5/7 of its speed
//    (the moment of the friction about the centre spins it up, I = 2/5 m r^2): friction
//    takes 2/7 of the initial kinetic energy. The sphere rests on the wall at its Hertz
//    overlap under gravity when launched, so the normal damping sees only the overlap's
//    small oscillation. What the tangential spring and its stick damping take at the
//    transition is O(mu f_n / k_t) of slip, about 1e-4 of the energy here: tolerance 1 %.
// 3. A bent fiber vibrating freely with bond damping: kinetic + bond energy + bond damping
//    is its initial energy. The undamped case conserves energy to the O(dt^2) oscillation
//    of the symplectic scheme; with damping the dissipation is a midpoint rule of the same
//    order, so the same bound (1e-3 of the initial energy) holds.
// 4. A pile of 100 fibers of 12 elements falling on a frictional floor with gravity, loads,
//    spin, global, bond and contact damping and friction (every term of the ledger): the
//    balance closes to 1 % of the energy turned over, and the ledger is bit-identical on 1,
//    2 and 3 threads.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "drivers/simulation.h"
#include "io/config_parser.h"
#include "tests/drivers/crossed_pile.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

namespace {

constexpr double kDiameter = 1e-3;
constexpr double kRadius = 0.5 * kDiameter;

double turnover(const EnergyBalance& b) {
  return std::abs(b.supplied()) + b.dissipated() + std::abs(b.stored());
}

struct Impact {
  EnergyBalance start, end;
  int contact_steps = 0;
};

// Steps until the contact has come and gone, with the ledger on.
Impact impact(const std::string& text, bool wall) {
  Simulation sim(parse_experiment(text, "impact.yaml"));
  sim.track_energy(true);
  auto touching = [&] {
    return wall ? sim.wall_contacts().active_count() > 0 : sim.contacts().active_count() > 0;
  };
  Impact r;
  r.start = sim.energy_balance();
  for (int k = 0; k < 200000 && !(r.contact_steps > 0 && !touching()); ++k) {
    sim.step();
    if (touching()) ++r.contact_steps;
  }
  REQUIRE(r.contact_steps > 0);
  REQUIRE(!touching());
  r.end = sim.energy_balance();
  return r;
}

std::string impact_header(double safety) {
  SceneMaterial m;
  m.time_step_safety = safety;
  ContactSceneSettings c;
  c.restitution = 0.5;
  return contact_scene_header(m, c);
}

// Checks one impact; returns its residual.
double check_impact(const char* what, const Impact& r) {
  const double e = 0.5, ke0 = r.start.kinetic, n = r.contact_steps;
  const double loss = ke0 - r.end.kinetic;
  const double residual = energy_residual(r.start, r.end);
  INFO(what << ": KE0 " << ke0 << " J, loss " << loss << ", contact damping "
            << r.end.ledger.contact_damping << ", residual " << residual << " J over " << n
            << " steps");
  report(std::string("energy balance: ") + what + " residual * n / KE0", residual * n / ke0);
  CHECK(r.end.ledger.friction == 0.0);
  CHECK(std::abs(loss - (1.0 - e * e) * ke0) <= 2.0 * e * e * 1.1 * 0.50 / n * ke0);
  CHECK(std::abs(residual) <= 2.0 * ke0 / n);
  return residual;
}

}  // namespace

TEST_CASE("contact damping takes (1 - e^2) of a head-on impact's energy, and the ledger closes",
          "[validation][energy]") {
  SingleThread one_thread;
  const double v = 0.1, gap = 1e-3 * kDiameter;
  std::vector<double> spheres_residual, wall_residual;
  for (double safety : {0.2, 0.1}) {
    const double x = kRadius + 0.5 * gap;
    const Vec3 half(0.5 * kDiameter, 0, 0);
    const Impact spheres = impact(impact_header(safety) + "  fibers:\n" +
                                      fiber_entry(Vec3(-x, 0, 0) - half, Vec3(-x, 0, 0) + half,
                                                  kDiameter, 1, Vec3(0.5 * v, 0, 0)) +
                                      fiber_entry(Vec3(x, 0, 0) - half, Vec3(x, 0, 0) + half,
                                                  kDiameter, 1, Vec3(-0.5 * v, 0, 0)),
                                  false);
    spheres_residual.push_back(check_impact("two spheres", spheres));
    const Impact on_wall = impact(
        impact_header(safety) + "  walls:\n" + wall_entry(Vec3::Zero(), Vec3::UnitZ()) +
            "  fibers:\n" +
            fiber_entry(Vec3(0, 0, gap), Vec3(0, 0, gap + kDiameter), kDiameter, 1, Vec3(0, 0, -v)),
        true);
    wall_residual.push_back(check_impact("sphere on a wall", on_wall));
  }
  // First order: halving the step halves the residual.
  CHECK(spheres_residual[1] / spheres_residual[0] == Approx(0.5).margin(0.1));
  CHECK(wall_residual[1] / wall_residual[0] == Approx(0.5).margin(0.1));
}

TEST_CASE("friction takes 2/7 of the energy of a sphere sliding into rolling",
          "[validation][energy]") {
  SingleThread one_thread;
  SceneMaterial m;
  ContactSceneSettings c;
  c.gravity = Vec3(0, 0, -9.81);
  c.wall_friction = 0.3;
  c.duration = 1.0;
  // Resting overlap of a sphere on a wall: m g = (4/3) E* sqrt(r) delta^(3/2), with
  // 1/E* = (1 - nu^2)/E for a rigid wall.
  const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double e_star = m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
  const double delta = std::pow(mass * 9.81 / (4.0 / 3.0 * e_star * std::sqrt(kRadius)), 2.0 / 3.0);
  const double v0 = 0.05, z = kRadius - delta;
  const std::string text =
      contact_scene_header(m, c) + "  walls:\n" + wall_entry(Vec3::Zero(), Vec3::UnitZ()) +
      "  fibers:\n" +
      fiber_entry(Vec3(-kRadius, 0, z), Vec3(kRadius, 0, z), kDiameter, 1, Vec3(v0, 0, 0));
  Simulation sim(parse_experiment(text, "rolling.yaml"));
  sim.track_energy(true);
  const EnergyBalance start = sim.energy_balance();
  // Sliding lasts v0 / (mu g (1 + 5/2)) = 4.9 ms; run to 20 ms.
  while (sim.time() < 0.02)
    sim.step();
  const EnergyBalance end = sim.energy_balance();
  const double ke0 = 0.5 * mass * v0 * v0;
  const double speed = sim.elements().velocity[0].x();
  INFO("KE0 " << ke0 << " J, friction " << end.ledger.friction << " J, damping "
              << end.ledger.contact_damping << " J, final speed " << speed << " m/s");
  report("energy balance: rolling friction / (2/7 KE0)", end.ledger.friction / (2.0 / 7.0 * ke0));
  CHECK(start.kinetic == Approx(ke0).epsilon(1e-12));
  CHECK(speed == Approx(5.0 / 7.0 * v0).epsilon(0.01));
  CHECK(end.ledger.friction == Approx(2.0 / 7.0 * ke0).epsilon(0.01));
  CHECK(std::abs(energy_residual(start, end)) <= 0.01 * 2.0 / 7.0 * ke0);
}

TEST_CASE("bond damping takes what a vibrating fiber loses", "[validation][energy]") {
  SingleThread one_thread;
  const std::string nodes = bent_fiber_nodes();
  SceneMaterial m;
  m.bond_damping = 0.05;
  const double duration = 0.2;
  const std::string text = scene_header(m, duration, 0.0) +
                           "    - diameter: 1.0e-3\n      nodes: [" + nodes +
                           "]\n      rest: straight\n      angular_velocity: [5.0, 20.0, -10.0]\n";
  Simulation sim(parse_experiment(text, "bond_damping.yaml"));
  sim.track_energy(true);
  const EnergyBalance start = sim.energy_balance();
  double worst = 0.0;
  const std::uint64_t steps = steps_for(duration, sim.time_step());
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    if (k % 64 == 0)
      worst = std::max(worst, std::abs(energy_residual(start, sim.energy_balance())));
  }
  const EnergyBalance end = sim.energy_balance();
  INFO("E0 " << start.stored() << " J, bond damping " << end.ledger.bond_damping
             << " J, worst residual " << worst << " J");
  report("energy balance: bond damping / E0", end.ledger.bond_damping / start.stored());
  report("energy balance: bond residual / E0", worst / start.stored());
  // The vibration really decayed: the dampers took a good part of the initial strain energy.
  CHECK(end.ledger.bond_damping > 0.25 * start.bond_elastic);
  CHECK(worst <= 1e-3 * start.stored());
}

TEST_CASE("the ledger of a falling pile closes and is bit-identical on 1 to 3 threads",
          "[validation][energy][determinism]") {
  const std::string text = fiberdem::test::loaded_pile_yaml("pile");
  const int previous = omp_get_max_threads();
  std::vector<EnergyLedger> ledgers;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    Simulation sim(parse_experiment(text, "pile.yaml"));
    sim.track_energy(true);
    sim.set_reorder_interval(200);
    const EnergyBalance start = sim.energy_balance();
    sim.advance(0.008);
    const EnergyBalance end = sim.energy_balance();
    ledgers.push_back(end.ledger);
    if (threads != 1) continue;
    const double residual = energy_residual(start, end);
    INFO("supplied " << end.supplied() - start.supplied() << " J, stored " << start.stored()
                     << " -> " << end.stored() << " J, contact damping "
                     << end.ledger.contact_damping << ", friction " << end.ledger.friction
                     << ", bond damping " << end.ledger.bond_damping << ", global damping "
                     << end.ledger.global_damping << ", residual " << residual << " J");
    report("energy balance: pile residual / turnover", residual / turnover(end));
    CHECK(end.ledger.contact_damping > 0.0);
    CHECK(end.ledger.friction > 0.0);
    CHECK(end.ledger.bond_damping > 0.0);
    CHECK(end.ledger.global_damping > 0.0);
    CHECK(end.ledger.load_work != 0.0);
    CHECK(std::abs(residual) <= 0.01 * turnover(end));
  }
  omp_set_num_threads(previous);
  for (std::size_t k = 1; k < ledgers.size(); ++k) {
    INFO(k + 1 << " threads against 1");
    CHECK(std::memcmp(&ledgers[k], &ledgers[0], sizeof(EnergyLedger)) == 0);
  }
}
