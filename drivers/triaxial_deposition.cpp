#include "drivers/triaxial_deposition.h"

#include <algorithm>
#include <cmath>

#include "drivers/measurements.h"
#include "drivers/rest_loop.h"

namespace fiberdem {

Vec3 deposition_gravity(const ExperimentConfig& config) {
  return config.gravity != Vec3::Zero() ? config.gravity : Vec3(0.0, 0.0, -kStandardGravity);
}

double bed_height(const Simulation& sim, const TriaxialBox& box) {
  const ElementStore& s = sim.elements();
  double mz = 0.0, m = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    mz += s.mass[i] * s.position[i].z();
    m += s.mass[i];
  }
  return 2.0 * (mz / m - box.wall(BoxWall::bottom).plane.point.z());
}

double packing_top(const Simulation& sim) {
  const ElementStore& s = sim.elements();
  double top = -HUGE_VAL;
  for (std::size_t i = 0; i < s.size(); ++i)
    top =
        std::max(top, s.position[i].z() + s.half_length[i] * std::abs(s.axis[i].z()) + s.radius[i]);
  return top;
}

DepositionCheck deposit_triaxial(Simulation& sim, TriaxialBox& box,
                                 const PreparationCriteria& criteria,
                                 const std::function<void(const DepositionCheck&)>& on_check,
                                 const DepositionCheck& from,
                                 const std::function<void(const DepositionCheck&)>& after_step) {
  for (int w = 0; w < 6; ++w)
    box.set_control(static_cast<BoxWall>(w), WallControl::fixed);
  sim.set_global_damping(criteria.damping);
  const double mass = total_mass(sim.elements());
  const ServoParams no_servo;  // every wall is fixed: the servo parameters are not read
  auto holds = [&](DepositionCheck& check) {
    check.bottom_contacts = box.wall(BoxWall::bottom).contacts;
    check.unbalanced_force = unbalanced_force_ratio(sim);
    check.bed_height = bed_height(sim, box);
    check.speed_ratio =
        std::sqrt(2.0 * sim.kinetic_energy() / mass) / (criteria.strain_rate * check.bed_height);
    if (check.held == 0) check.streak_height = check.bed_height;
    return check.bottom_contacts > 0 && check.unbalanced_force < criteria.force_ratio &&
           check.speed_ratio < criteria.speed_ratio &&
           std::abs(check.bed_height - check.streak_height) <
               criteria.fraction_drift * check.streak_height;
  };
  return step_until_at_rest<DepositionCheck>(sim, box, no_servo, criteria, holds, on_check, from,
                                             after_step);
}

void close_box_on_bed(const Simulation& sim, TriaxialBox& box) {
  Wall& top = box.wall(BoxWall::top);
  top.plane.point.z() = packing_top(sim);
  top.velocity = Vec3::Zero();
  box.set_control(BoxWall::top, WallControl::servo);
  for (BoxWall w : kLateralWalls)
    box.set_control(w, WallControl::servo);
}

}  // namespace fiberdem
