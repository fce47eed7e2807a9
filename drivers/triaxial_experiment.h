// `experiment: triaxial`: the paper's numerical triaxial compression test
// (physics.md section 5). A random packing of straight fibers in a cube of six walls is
// prepared under the confining pressure on five servo walls (bottom fixed) until at rest,
// then the top wall moves down at compression_strain_rate * H0 while the four lateral
// walls keep the pressure, until final_strain. Writes the contract's triaxial result file.
#pragma once

#include "boundary/triaxial_box.h"
#include "drivers/run_options.h"
#include "io/config.h"

namespace fiberdem {

/// Runs the test and writes <dir>/<name>.h5. Throws ConfigError for bad input found while
/// building (e.g. an initial solid fraction random placement cannot reach) and RunError when
/// the run fails (instability, preparation not at rest in time); the partial file stays.
RunSummary run_triaxial_experiment(const ExperimentConfig& config, const RunOptions& options);

/// The servo speed cap used when triaxial.servo_max_speed is auto: the initial box side per
/// second (the box can close by a quarter of its size in about a quarter of a second).
double default_servo_max_speed(double box_side);

/// The servo parameters of the configuration's triaxial section at pressure p, speed cap
/// max_speed (m/s) and element mass (kg; the contact-damping estimate uses it).
ServoParams servo_params(const ExperimentConfig& config, double pressure, double max_speed,
                         double element_mass);

}  // namespace fiberdem
