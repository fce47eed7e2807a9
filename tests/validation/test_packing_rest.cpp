// A settled packing of multi-element fibers comes to rest (issue 5, docs/triaxial.md "The
// unbalanced-force ratio floor").
//
// 30 rubber fibers of aspect ratio 10 (4 elements each, the smoke configuration's material,
// friction 1.4) are prepared as the triaxial driver does: five servo walls at 10 kPa and
// global damping 20 1/s for 0.3 s, by which the servo has settled. Then all six walls are
// frozen and the packing is held for 0.1 s with the same damping. A packing with only
// passive forces must come to rest: nothing is driven once the walls stop.
//
// Before the joint contacts were shared continuously (contact/joint_handoff.h,
// joint_share), this packing never did: one contact near two joints was switched on at an
// overlap of 0.1 r every 84 steps (the discrete duplicate rule picked between the two
// descriptions of a joint, whose overlaps differ by the bond's joint gap) and pumped
// 2e-2 W into the packing, a limit cycle that the damping (1.5e-4 W) could not stop:
// the unbalanced-force ratio stayed at 0.02 and the kinetic energy at 2-8e-6 J.
#include <catch2/catch.hpp>
#include <cmath>

#include "boundary/triaxial_box.h"
#include "drivers/measurements.h"
#include "drivers/packing_generator.h"
#include "drivers/simulation.h"
#include "drivers/triaxial_experiment.h"
#include "io/config_parser.h"
#include "validation_support.h"

using namespace fiberdem;
using namespace fiberdem::validation;

TEST_CASE("a settled packing of multi-element fibers comes to rest with the walls frozen",
          "[validation][contact][joint][rest]") {
  SingleThread one_thread;
  const std::string text = R"(
name: rest
experiment: triaxial
seed: 1
material: {density: 1261.0, youngs_modulus: 6.35e6, poisson_ratio: 0.45, restitution: 0.5,
           bond_damping: 0.1}
contact: {friction: 1.4, wall_friction: 0.0}
fibers: {diameter: 2.4e-3, aspect_ratio: 10, elements_per_fiber: auto, count: 30}
triaxial: {confining_pressure: 1.0e4, initial_solid_fraction: 0.1, compression_strain_rate: 1.0,
           final_strain: 0.1, preparation_damping: 20.0}
)";
  ExperimentConfig config = parse_experiment(text, "rest.yaml");
  Packing packing = generate_packing(packing_spec(config));
  const double side = packing.box_side;
  config.numerics.impact_speed = default_servo_max_speed(side);
  SimulationSetup setup;
  setup.elements = std::move(packing.elements);
  setup.walls = make_box_walls(Vec3::Zero(), Vec3::Constant(side));
  Simulation sim(config, std::move(setup));
  REQUIRE(sim.elements().size() == 120);
  TriaxialBox box(sim.walls());
  const double gamma = config.triaxial.preparation_damping;
  const ServoParams servo = servo_params(config, config.triaxial.confining_pressure,
                                         default_servo_max_speed(side), sim.elements().mass[0]);
  sim.set_global_damping(gamma);
  const double dt = sim.time_step();
  for (std::uint64_t k = 0, n = steps_for(0.3, dt); k < n; ++k) {
    box.update_velocities(servo, dt);
    sim.step();
  }
  // The packing is jammed: every wall carries load (the hold below is not a free gas).
  REQUIRE(sim.contacts().active_count() > 100);
  for (int w = 0; w < 6; ++w) {
    box.set_control(static_cast<BoxWall>(w), WallControl::fixed);
    sim.walls()[w].velocity.setZero();
    REQUIRE(box.normal_force(static_cast<BoxWall>(w)) > 0.0);
  }
  const double ke0 = sim.kinetic_energy(), ufr0 = unbalanced_force_ratio(sim);
  const double hold = 0.1;
  for (std::uint64_t k = 0, n = steps_for(hold, dt); k < n; ++k)
    sim.step();
  const double ke1 = sim.kinetic_energy(), ufr1 = unbalanced_force_ratio(sim);
  report("rest: KE at the freeze, J", ke0);
  report("rest: ufr at the freeze", ufr0);
  report("rest: KE after the hold, J", ke1);
  report("rest: ufr after the hold", ufr1);
  report("rest: KE ratio / exp(-2 gamma t)", (ke1 / ke0) / std::exp(-2.0 * gamma * hold));
  // At rest: the floor before the fix was 0.015-0.08 in every packing tried; at rest the
  // ratio falls without bound (measured 2e-7 after the hold). 1e-3 is two orders of
  // magnitude from either.
  CHECK(ufr1 < 1e-3);
  // The global damping alone removes kinetic energy at the rate 2 gamma, and the contact
  // and bond damping add to it: with no energy input the kinetic energy must fall at least
  // by exp(-2 gamma t) = 0.018 over the hold (measured 1e-3 of that; before the fix it
  // stayed at 2-8e-6 J, a ratio of order 1).
  CHECK(ke1 < ke0 * std::exp(-2.0 * gamma * hold));
}
