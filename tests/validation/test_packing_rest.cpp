// Known defect: a settled packing of multi-element fibers does not come to rest (issue 5,
// docs/triaxial.md "The unbalanced-force ratio floor", docs/validation.md known defect 1).
//
// 30 rubber fibers of aspect ratio 10 (4 elements each, the smoke configuration's material,
// friction 1.4) are prepared as the triaxial driver does: five servo walls at 10 kPa and
// global damping 20 1/s for 0.3 s, by which the servo has settled. Then all six walls are
// frozen and the packing is held for 0.1 s with the same damping. A packing with only
// passive forces must come to rest: nothing is driven once the walls stop.
//
// It does not: the joint duplicate rule (contact/contact_pass.cpp) switches between the two
// descriptions of a contact at a deformed joint, whose overlaps differ by the bond's joint
// gap (up to 0.1 r under these loads). In this packing one contact near two joints is
// switched on at an overlap of 1.3e-4 m (0.6 N in one step) every 84 steps and pumps
// 2e-2 W into the packing, a limit cycle that the global damping (1.5e-4 W) and the bond
// damping (1.1e-2 W) only balance: the unbalanced-force ratio stays near 0.02 and the
// kinetic energy at 2-8e-6 J. This test bounds the defect (a regression makes it worse)
// and names the target of a fix in its comments.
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

TEST_CASE(
    "known defect: a settled packing of multi-element fibers keeps moving with the walls frozen",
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
  const std::uint64_t hold_steps = steps_for(hold, dt);
  double ufr_mean = 0.0, ke_mean = 0.0;  // over the second half of the hold, every 100 steps
  int samples = 0;
  for (std::uint64_t k = 1; k <= hold_steps; ++k) {
    sim.step();
    if (2 * k > hold_steps && k % 100 == 0) {
      ufr_mean += unbalanced_force_ratio(sim);
      ke_mean += sim.kinetic_energy();
      ++samples;
    }
  }
  REQUIRE(samples > 0);
  ufr_mean /= samples;
  ke_mean /= samples;
  report("rest: KE at the freeze, J", ke0);
  report("rest: ufr at the freeze", ufr0);
  report("rest: mean KE over the second half of the hold, J", ke_mean);
  report("rest: mean ufr over the second half of the hold", ufr_mean);
  report("rest: mean KE / (KE at the freeze * exp(-2 gamma t))",
         ke_mean / (ke0 * std::exp(-2.0 * gamma * hold)));
  // Regression bound: the floor measured in every packing tried is 0.015-0.083 (this one:
  // see docs/validation.md); twice the worst is 0.17. The target of a fix is a ratio that
  // falls without bound (< 1e-3; with the continuous joint sharing tried on this branch it
  // reached 1e-8) and a kinetic energy falling at least as exp(-2 gamma t), which the
  // global damping alone gives.
  CHECK(ufr_mean < 0.17);
  // The kinetic energy stays at the level of the limit cycle (measured 2-8e-6 J); 1e-4 J,
  // over ten times that, would mean a stronger source.
  CHECK(ke_mean < 1e-4);
}
