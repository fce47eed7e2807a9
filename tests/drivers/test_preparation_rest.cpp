// Preparation must not call a packing that is still moving "prepared". The case is the paper's
// AR-25 configuration with frictional walls (configs/paper_fig1_ar25.yaml,
// contact.wall_friction = 1.4): its dilute start is pressed by the walls as a gas, and during
// that transient the wall stresses sit within 2 % of p and the unbalanced-force ratio below
// 0.05 for ten checks in a row (first at t ~ 0.05 s, solid fraction ~0.1, about 0.05 contacts
// per element; rms speed 0.7 of the compression speed). The kinetic-energy and
// solid-fraction criteria must reject it. The first 0.08 s of preparation, ~25 s CPU in
// Release.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "boundary/triaxial_box.h"
#include "drivers/measurements.h"
#include "drivers/simulation.h"
#include "drivers/triaxial_experiment.h"
#include "io/config_parser.h"

using namespace fiberdem;

TEST_CASE("preparation: a gas pressed by frictional walls is not at rest",
          "[drivers][triaxial][preparation]") {
  const ExperimentConfig config =
      load_experiment(FIBERDEM_SOURCE_DIR "/configs/paper_fig1_ar25.yaml",
                      {"contact.wall_friction=1.4", "threads=1"});
  TriaxialStart start = triaxial_start(config);
  Simulation sim(start.config, std::move(start.setup));
  TriaxialBox box(sim.walls());
  const ServoParams servo = servo_params(start.config, config.triaxial.confining_pressure,
                                         start.servo_max_speed, sim.elements().mass[0]);
  PreparationCriteria criteria = preparation_criteria(config.triaxial, sim.time_step());
  criteria.max_steps = steps_for(0.08, sim.time_step());
  const double fiber_volume = solid_volume(sim.elements());

  // The streak the stress and force criteria alone would have accepted, and what the
  // packing looked like then.
  int old_streak = 0;
  double fooled_fraction = 0.0, fooled_speed = 0.0;
  const PreparationCheck last =
      prepare_triaxial(sim, box, servo, criteria, [&](const PreparationCheck& c) {
        const bool old_ok =
            c.stress_error < criteria.stress_tolerance && c.unbalanced_force < criteria.force_ratio;
        old_streak = old_ok ? old_streak + 1 : 0;
        if (old_streak == criteria.hold_checks && fooled_fraction == 0.0) {
          fooled_fraction = c.solid_fraction;
          fooled_speed = c.speed_ratio;
        }
        CHECK(c.solid_fraction == Approx(fiber_volume / box.volume()).epsilon(1e-12));
      });

  // The scenario still reproduces: the old criteria were met by a packing that is a gas
  // (solid fraction far below the ~0.37 of the prepared AR-25 packing).
  REQUIRE(fooled_fraction > 0.0);
  CHECK(fooled_fraction < 0.2);
  INFO("speed ratio when the old criteria held: " << fooled_speed);
  CHECK(fooled_speed > 10 * criteria.speed_ratio);
  // The new criteria never held in this time.
  CHECK_FALSE(last.at_rest);
  CHECK(last.held < criteria.hold_checks);
  // It stops at the first check at or after max_steps.
  CHECK(sim.steps_done() >= criteria.max_steps);
  CHECK(sim.steps_done() < criteria.max_steps + criteria.check_every);
}

// With friction 1.4 on every wall, 100 fibers of AR 10 started at solid fraction 0.1 come to a
// true rest that is not a packing: fibers wedged between the walls carry p, and the stress,
// force, speed and solid-fraction criteria all hold at t ~ 0.3 s with φ ~ 0.14 and ~0.1
// contacts per fiber. The coordination criterion must reject it. 0.4 s of preparation.
TEST_CASE("preparation: fibers wedged between frictional walls are not a packing",
          "[drivers][triaxial][preparation]") {
  const ExperimentConfig config =
      load_experiment(FIBERDEM_SOURCE_DIR "/configs/paper_fig1_ar10.yaml",
                      {"contact.wall_friction=1.4", "threads=1", "fibers.total_mass=0.013239",
                       "triaxial.initial_solid_fraction=0.1"});
  TriaxialStart start = triaxial_start(config);
  Simulation sim(start.config, std::move(start.setup));
  REQUIRE(sim.elements().fiber_count() == 100);
  TriaxialBox box(sim.walls());
  const ServoParams servo = servo_params(start.config, config.triaxial.confining_pressure,
                                         start.servo_max_speed, sim.elements().mass[0]);
  PreparationCriteria criteria = preparation_criteria(config.triaxial, sim.time_step());
  criteria.max_steps = steps_for(0.4, sim.time_step());
  REQUIRE(criteria.min_coordination == 2.0);

  // The streak of the criteria without the coordination (coordination is never negative),
  // and the state it accepted.
  PreparationCriteria others = criteria;
  others.min_coordination = 0.0;
  int other_streak = 0;
  double fooled_fraction = 0.0, fooled_coordination = -1.0;
  const PreparationCheck last =
      prepare_triaxial(sim, box, servo, criteria, [&](const PreparationCheck& c) {
        other_streak = preparation_criteria_met(c, others) ? other_streak + 1 : 0;
        if (other_streak == criteria.hold_checks && fooled_coordination < 0.0) {
          fooled_fraction = c.solid_fraction;
          fooled_coordination = c.coordination;
        }
        // 2 C / N_fibers, the same arithmetic: equal to the bit.
        CHECK(c.coordination == 2.0 * static_cast<double>(interfiber_contacts(sim)) / 100.0);
      });

  // The scenario reproduces: the other criteria accepted a wedged, dilute state.
  REQUIRE(fooled_coordination >= 0.0);
  CHECK(fooled_fraction < 0.2);
  CHECK(fooled_coordination < 0.5);
  CHECK_FALSE(last.at_rest);
}
