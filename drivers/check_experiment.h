// `fiberdem check`: the derived quantities of an experiment, computed without running it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/time_step.h"
#include "io/config.h"

namespace fiberdem {

/// The preparation of a triaxial test as the estimate models it: the five servo walls
/// close the box at their speed cap until the packing reaches its prepared solid fraction,
/// then the kinetic energy decays under the preparation damping until the rest criteria
/// hold for hold_checks checks.
struct PreparationEstimate {
  double solid_fraction = 0;  ///< expected prepared solid fraction (measured runs, by AR)
  double coordination = 0;    ///< expected inter-fiber contacts per element there, x 2
  double close_time = 0;      ///< s simulated: walls at the cap from the initial fraction
  double settle_time = 0;     ///< s simulated: rms speed from the cap to the rest criterion
  double hold_time = 0;       ///< s simulated: the criteria held over consecutive checks
  std::uint64_t steps = 0;    ///< the three together (at most preparation_max_time)
};

struct CheckReport {
  std::uint64_t fibers = 0, elements = 0, bonds = 0;
  int elements_per_fiber = 0;      ///< triaxial: per fiber; scene: 0 (mixed)
  double element_axis_length = 0;  ///< Lc, m (triaxial)
  double total_mass = 0;           ///< kg
  Vec3 box_size = Vec3::Zero();    ///< m: triaxial initial cube, scene bounding box of elements
  TimeStepChoice time_step;
  std::uint64_t steps = 0;    ///< scene: whole run; triaxial: compression phase only
  double simulated_time = 0;  ///< s covered by `steps`
  int threads = 1;            ///< the run's OpenMP threads, used by the trial
  /// CPU seconds per element-step of the trial (a short run on the real scene or the real
  /// generated packing with `threads` threads), divided by threads: the cost on free cores.
  double seconds_per_element_step = 0;
  std::string throughput_source;  ///< what the trial ran, printed with the throughput
  // Triaxial only: the preparation model (docs/user-guide.md, "Run-time estimates").
  PreparationEstimate preparation;
  double compression_seconds_per_element_step = 0;  ///< at the prepared solid fraction
  double estimated_preparation_seconds = 0;         ///< wall time on free cores
  double estimated_compression_seconds = 0;         ///< scene: the whole run
  double estimated_wall_seconds = 0;                ///< the sum: wall time on free cores
  std::string estimate_note;                        ///< what the estimate includes
  double longest_fiber = 0;                         ///< tip-to-tip length of the longest fiber, m
  /// What is valid but almost surely not meant (check_warnings), printed after the report.
  std::vector<std::string> warnings;
};

/// Above these a valid experiment is almost surely a mistake (a coordinate with a wrong
/// exponent, a rate or duration off by decades): `check` warns, `run` is not refused.
inline constexpr double kAbsurdRunSeconds = 86400.0;  ///< an estimated run time over a day
inline constexpr double kAbsurdGeometryRatio = 1e3;   ///< box size over the longest fiber

/// The warnings of a report: an estimated run time over kAbsurdRunSeconds, a box or bounding
/// box more than kAbsurdGeometryRatio times the longest fiber.
std::vector<std::string> check_warnings(const CheckReport& report);

/// Trial costs already measured, by the geometry of the packing and the thread count
/// (the cases of a sweep share them; a trial is seed-independent in cost).
using TrialCache = std::map<std::string, double>;

struct CheckOptions {
  bool calibrate = true;  ///< run the trial (a few hundred steps in memory) for the estimate
  int threads = 0;        ///< the run's threads: 0 = the config's, else every core
  TrialCache* cache = nullptr;
};

/// Derives the report; throws ConfigError for problems found only here (e.g. time step).
CheckReport check_experiment(const ExperimentConfig& config, const CheckOptions& options = {});

/// The expected prepared solid fraction and coordination at an aspect ratio: the Figure 1
/// runs (friction 1.4, p = 10 kPa, initial solid fraction 0.08), interpolated in ln(AR)
/// and held constant outside AR 2..25.
std::pair<double, double> expected_prepared_state(double aspect_ratio);

/// The preparation model for a triaxial config at time step dt, box side L0 (m), servo
/// speed cap (m/s) and prepared solid fraction phi_p.
PreparationEstimate estimate_preparation(const ExperimentConfig& config, double dt, double box_side,
                                         double servo_max_speed, double prepared_fraction);

/// The report as the lines `fiberdem check` prints.
std::string format_check_report(const ExperimentConfig& config, const CheckReport& report);

}  // namespace fiberdem
