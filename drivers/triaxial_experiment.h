// `experiment: triaxial`: the paper's numerical triaxial compression test
// (docs/physics.md, "The triaxial test"). A random packing of straight fibers in a cube of six
// walls is prepared under the confining pressure on five servo walls (bottom fixed) until at rest,
// then the top wall moves down at compression_strain_rate * H0 while the four lateral
// walls keep the pressure, until final_strain. Writes the contract's triaxial result file.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "boundary/triaxial_box.h"
#include "drivers/run_options.h"
#include "drivers/simulation.h"
#include "io/config.h"

namespace fiberdem {

/// Runs the test and writes <dir>/<name>.h5. Throws ConfigError for bad input found while
/// building (e.g. an initial solid fraction random placement cannot reach) and RunError when
/// the run fails (instability, preparation not at rest in time); the partial file stays.
RunSummary run_triaxial_experiment(const ExperimentConfig& config, const RunOptions& options);

/// Continues a run from its checkpoint <dir>/<name>.checkpoint.h5 into <dir>/<name>.h5,
/// bit-identical to the run without interruption (on any thread count). Throws ConfigError
/// when the checkpoint does not fit this binary or the result file (the message names what
/// differs); `expected_yaml`, when not empty, must be the checkpoint's config too.
RunSummary restart_triaxial_experiment(const std::string& checkpoint_path,
                                       const RunOptions& options,
                                       const std::string& expected_yaml = "");

/// The servo speed cap used when triaxial.servo_max_speed is auto: the initial box side per
/// second (the box can close by a quarter of its size in about a quarter of a second).
double default_servo_max_speed(double box_side);

/// The servo parameters of the configuration's triaxial section at pressure p, speed cap
/// max_speed (m/s) and element mass (kg; the contact-damping estimate uses it).
ServoParams servo_params(const ExperimentConfig& config, double pressure, double max_speed,
                         double element_mass);

/// Step 1 of the test: the generated packing in the cube [0, box_side]^3 of six walls.
struct TriaxialStart {
  ExperimentConfig config;       ///< the input, numerics.impact_speed set to the servo cap if unset
  SimulationSetup setup;         ///< the packing's elements and the six walls (BoxWall order)
  double box_side = 0.0;         ///< m
  double servo_max_speed = 0.0;  ///< m/s: triaxial.servo_max_speed or the default
};

/// Generates the packing of a triaxial config and its box. Throws ConfigError when random
/// placement cannot reach triaxial.initial_solid_fraction.
TriaxialStart triaxial_start(const ExperimentConfig& config);

/// When preparation is at rest, at hold_checks consecutive checks made every check_every
/// steps (at most max_steps steps):
/// - every servo wall's stress within stress_tolerance of p;
/// - the unbalanced-force ratio below force_ratio;
/// - the kinetic energy, as an rms speed sqrt(2 KE / M), below speed_ratio times the speed
///   the compression will impose on the top wall (compression_strain_rate x box height);
/// - the solid fraction within fraction_drift (relative) of its value at the first check
///   of the streak.
/// The first two can hold in a transient (a gas pressed by the walls), the last two cannot:
/// a packing at rest neither moves nor keeps compacting.
struct PreparationCriteria {
  double damping = 0.0;  ///< global damping during preparation, 1/s
  double stress_tolerance = 0.02;
  double force_ratio = 0.05;
  double speed_ratio = 0.05;
  double fraction_drift = 1e-3;
  double min_coordination = 2.0;  ///< inter-fiber contacts per fiber, 2 C / N_fibers
  double strain_rate = 0.0;       ///< compression strain rate, 1/s: sets the reference speed
  std::uint64_t check_every = 100;
  int hold_checks = 10;
  std::uint64_t max_steps = 0;
};

/// The criteria of a triaxial config's preparation at time step dt (check every 100 steps,
/// 10 checks held, max_steps from preparation_max_time).
PreparationCriteria preparation_criteria(const TriaxialConfig& triaxial, double dt);

/// The state of the preparation at a check.
struct PreparationCheck {
  std::uint64_t step = 0;         ///< sim.steps_done()
  double stress_error = 0.0;      ///< largest |stress - p| / p of the five servo walls
  double unbalanced_force = 0.0;  ///< unbalanced_force_ratio(sim)
  double speed_ratio = 0.0;       ///< sqrt(2 KE / M) / (compression_strain_rate x height)
  double solid_fraction = 0.0;    ///< fiber volume / box volume
  double streak_fraction = 0.0;   ///< solid fraction at the first check of the streak
  double coordination = 0.0;      ///< inter-fiber contacts per fiber, 2 C / N_fibers
  int held = 0;                   ///< consecutive checks at rest, this one included
  bool at_rest = false;           ///< held >= hold_checks
};

/// Whether one check's measurements meet every criterion (the packing is at rest once they
/// do at hold_checks consecutive checks).
bool preparation_criteria_met(const PreparationCheck& check, const PreparationCriteria& criteria);

/// The preparation (step 2): sets the global damping, then steps with the box's servo walls
/// at servo.pressure until the criteria hold or max_steps are done. on_check (if set) sees
/// every check and may throw to stop. The caller restores the damping afterwards. Returns
/// the last check: at_rest is false when max_steps ran out first.
/// A preparation continued from a checkpoint starts from its last check `from` (the
/// counters); after_step (if set) sees the last check after every step the loop goes on
/// from (not after the final one) and may throw to stop.
PreparationCheck prepare_triaxial(
    Simulation& sim, TriaxialBox& box, const ServoParams& servo,
    const PreparationCriteria& criteria,
    const std::function<void(const PreparationCheck&)>& on_check = {},
    const PreparationCheck& from = {},
    const std::function<void(const PreparationCheck&)>& after_step = {});

}  // namespace fiberdem
