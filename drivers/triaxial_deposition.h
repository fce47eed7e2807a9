// The deposition of `triaxial.preparation: deposition` (docs/physics.md, "Preparation"): the
// generated packing falls under gravity in the fixed box of six walls until it rests on the
// bottom wall; the top wall is then brought down onto it and the servo preparation follows.
// The servo alone closes five walls on a dilute gas, so its packing is built by the walls;
// the deposited one is built by gravity, as a real sample poured into its membrane is.
#pragma once

#include <cstdint>
#include <functional>

#include "boundary/triaxial_box.h"
#include "core/vec.h"
#include "drivers/simulation.h"
#include "drivers/triaxial_experiment.h"
#include "io/config.h"

namespace fiberdem {

/// Standard gravity, m/s^2: the deposition's pull when the config gives no gravity.
inline constexpr double kStandardGravity = 9.81;

/// The gravity of the deposition: the config's `gravity` when it is non-zero (the parser
/// makes it point down), else kStandardGravity along -z.
Vec3 deposition_gravity(const ExperimentConfig& config);

/// The state of the deposition at a check. The bed is at rest when, for hold_checks
/// consecutive checks (PreparationCriteria: check_every, force_ratio, speed_ratio,
/// fraction_drift, strain_rate, max_steps):
/// - the bottom wall has contacts (a packing in free fall has none, and its unbalanced-force
///   ratio, which has no contact force to compare with, reads 0);
/// - the unbalanced-force ratio (gravity in the net force) is below force_ratio;
/// - the rms speed sqrt(2 KE / M) is below speed_ratio times the speed the compression will
///   give the top wall of a sample of the bed's height (strain_rate x bed_height);
/// - the bed height is within fraction_drift (relative) of its value at the first check of
///   the streak: the bed's solid fraction, inversely proportional to it, no longer changes.
/// The bed height is twice the height of the elements' centre of mass above the bottom wall
/// (the height of a uniform bed of that centre of mass), which one rattler on top does not
/// move as it would move the highest point.
struct DepositionCheck {
  std::uint64_t step = 0;         ///< sim.steps_done()
  int bottom_contacts = 0;        ///< element ends touching the bottom wall
  double unbalanced_force = 0.0;  ///< unbalanced_force_ratio(sim)
  double speed_ratio = 0.0;       ///< sqrt(2 KE / M) / (strain_rate x bed_height)
  double bed_height = 0.0;        ///< m
  double streak_height = 0.0;     ///< bed height at the first check of the streak, m
  int held = 0;                   ///< consecutive checks at rest, this one included
  bool at_rest = false;           ///< held >= hold_checks
};

/// Twice the height of the elements' centre of mass above the bottom wall, m (summed in
/// store order: the same bits on any thread count and after a restart at the same step).
double bed_height(const Simulation& sim, const TriaxialBox& box);

/// The highest point of any element (capsule tip or cap), m.
double packing_top(const Simulation& sim);

/// The deposition: every wall fixed, global damping criteria.damping, the gravity in force
/// as the caller set it; steps until the bed is at rest or sim.steps_done() reaches
/// criteria.max_steps. on_check (if set) sees every check and may throw to stop. Continued
/// from a checkpoint, it starts from its last check `from`; after_step (if set) sees the
/// last check after every step the loop goes on from and may throw to stop. Returns the last
/// check (at_rest false when max_steps ran out first).
DepositionCheck deposit_triaxial(
    Simulation& sim, TriaxialBox& box, const PreparationCriteria& criteria,
    const std::function<void(const DepositionCheck&)>& on_check = {},
    const DepositionCheck& from = {},
    const std::function<void(const DepositionCheck&)>& after_step = {});

/// Ends the deposition: moves the top wall down to the packing's highest point (no contact
/// yet: the servo then closes it at its own pace) and turns the five servo walls back on.
void close_box_on_bed(const Simulation& sim, TriaxialBox& box);

}  // namespace fiberdem
