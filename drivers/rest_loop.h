// The stepping loop of the preparation phases (servo preparation, deposition): step, and at
// every check_every-th step measure the state and count the consecutive checks at which the
// phase's criteria hold, until hold_checks in a row or max_steps.
#pragma once

#include <cstdint>
#include <functional>

#include "boundary/triaxial_box.h"
#include "drivers/simulation.h"
#include "drivers/triaxial_experiment.h"

namespace fiberdem {

/// Steps `sim`, the box's walls set by `servo` before every step, from the check `from`.
/// At each check `holds(check)` fills the check's measurements (check.step is set, check.held
/// counts the checks held before this one) and says whether the criteria hold; the streak
/// `held` and `at_rest` follow. on_check sees every check; after_step sees the last check
/// after every step the loop goes on from. Either may throw to stop. Returns the check that
/// is at rest or the first at or after criteria.max_steps.
template <class Check, class Holds>
Check step_until_at_rest(Simulation& sim, TriaxialBox& box, const ServoParams& servo,
                         const PreparationCriteria& criteria, Holds holds,
                         const std::function<void(const Check&)>& on_check, const Check& from,
                         const std::function<void(const Check&)>& after_step) {
  const double dt = sim.time_step();
  Check check = from;
  for (bool first = true;; first = false) {
    if (!first && after_step) after_step(check);
    box.update_velocities(servo, dt);
    sim.step();
    const std::uint64_t k = sim.steps_done();
    if (k % criteria.check_every != 0) continue;
    check.step = k;
    const bool ok = holds(check);
    check.held = ok ? check.held + 1 : 0;
    check.at_rest = check.held >= criteria.hold_checks;
    if (on_check) on_check(check);
    if (check.at_rest || k >= criteria.max_steps) return check;
  }
}

}  // namespace fiberdem
