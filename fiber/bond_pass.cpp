#include "fiber/bond_pass.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include "core/parallel.h"

namespace fiberdem {

void compute_bonds(ElementStore& s, BondStore& b) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel if (parallel_worth(n))
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (!b.active[i]) continue;
      const std::ptrdiff_t j = i + 1;
      const BondedPair pair{s.position[i],         s.position[j],         s.orientation[i],
                            s.orientation[j],      s.velocity[i],         s.velocity[j],
                            s.angular_velocity[i], s.angular_velocity[j], s.half_length[i],
                            s.half_length[j]};
      const BondResult r = bond_force(b.params(i), b.rest_rotation[i], pair);
      b.force_on_lower[i] = r.force_on_i;
      b.torque_on_lower[i] = r.torque_on_i;
      b.torque_on_upper[i] = r.torque_on_j;
      b.axial_force[i] = r.axial_force;
      b.energy[i] = r.energy;
    }
    // Gather in a fixed order: the bond below (i-1, i), then the bond above (i, i+1).
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      Vec3 f = Vec3::Zero(), t = Vec3::Zero();
      if (i > 0 && b.active[i - 1]) {
        f -= b.force_on_lower[i - 1];
        t += b.torque_on_upper[i - 1];
      }
      if (b.active[i]) {
        f += b.force_on_lower[i];
        t += b.torque_on_lower[i];
      }
      s.force[i] += f;
      s.torque[i] += t;
    }
  }
}

double bond_energy(const BondStore& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.active[i]) e += b.energy[i];
  return e;
}

std::vector<TimeStepLimit> bond_time_step_limits(const ElementStore& s, const BondStore& b,
                                                 double beta) {
  const double inf = std::numeric_limits<double>::infinity();
  double stretch = inf, shear = inf, bend = inf, twist = inf, rocking = inf;
  auto reduced = [](double a, double c) { return a * c / (a + c); };
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!b.active[i]) continue;
    const BondParams& p = b.params(i);
    const double m = reduced(s.mass[i], s.mass[i + 1]);
    const double it = reduced(s.inertia_transverse[i], s.inertia_transverse[i + 1]);
    const double ia = reduced(s.inertia_axial[i], s.inertia_axial[i + 1]);
    const double lever = 0.5 * p.rest_length;
    stretch = std::min(stretch, std::sqrt(m / p.stiffness_normal));
    shear = std::min(shear, std::sqrt(m / p.stiffness_shear));
    bend = std::min(bend, std::sqrt(it / p.stiffness_bend));
    twist = std::min(twist, std::sqrt(ia / p.stiffness_twist));
    if (lever > 0.0) rocking = std::min(rocking, std::sqrt(it / (p.stiffness_shear * lever * lever)));
  }
  const double k = 1.0 + 2.93 * beta;
  return {{"bond stretch", stretch / k},
          {"bond shear", shear / k},
          {"bond bending", bend / k},
          {"bond twist", twist / k},
          {"bond shear rocking", rocking / k}};
}

}  // namespace fiberdem
