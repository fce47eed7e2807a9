#include "fiber/bond_pass.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include "core/parallel.h"

namespace fiberdem {

namespace {

template <bool kPower>
BondResult evaluate_bond(const ElementStore& s, const BondStore& b, std::size_t i) {
  const std::size_t j = i + 1;
  const BondedPair pair{s.position[i],         s.position[j],    s.orientation[i],
                        s.orientation[j],      s.axis[i],        s.axis[j],
                        s.velocity[i],         s.velocity[j],    s.angular_velocity[i],
                        s.angular_velocity[j], s.half_length[i], s.half_length[j]};
  return bond_force<kPower>(b.params(i), b.rest_rotation[i], pair);
}

}  // namespace

BondResult bond_result(const ElementStore& s, const BondStore& b, std::size_t i) {
  return evaluate_bond<false>(s, b, i);
}

void compute_bonds(ElementStore& s, BondStore& b) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel if (parallel_worth(n))
  {
    // Each thread walks its own ascending range of elements, evaluating the bond above
    // element i and keeping it for element i+1, where it is the bond below. The bond below
    // the first element of a range is evaluated again (once per thread) rather than
    // stored: no per-bond force array (80 bytes a bond) and one pass over the store.
    const ItemRange r = thread_share(n, omp_get_thread_num(), omp_get_num_threads());
    const bool power = !b.damping_power.empty();
    Vec3 below_force = Vec3::Zero(), below_torque = Vec3::Zero();  // on i, on i+1
    if (r.begin > 0 && r.begin < n && b.active[r.begin - 1]) {
      const BondResult below = bond_result(s, b, static_cast<std::size_t>(r.begin - 1));
      below_force = below.force_on_i;
      below_torque = below.torque_on_j;
    }
    for (std::ptrdiff_t i = r.begin; i < r.end; ++i) {
      // Sum in a fixed order: the bond below (i-1, i), then the bond above (i, i+1).
      Vec3 f = Vec3::Zero(), t = Vec3::Zero();
      if (i > 0 && b.active[i - 1]) {
        f -= below_force;
        t += below_torque;
      }
      if (b.active[i]) {
        const std::size_t k = static_cast<std::size_t>(i);
        const BondResult above =
            power ? evaluate_bond<true>(s, b, k) : evaluate_bond<false>(s, b, k);
        b.axial_force[i] = above.axial_force;
        if (power) b.damping_power[i] = above.damping_power;
        f += above.force_on_i;
        t += above.torque_on_i;
        below_force = above.force_on_i;
        below_torque = above.torque_on_j;
      }
      s.force[i] += f;
      s.torque[i] += t;
    }
  }
}

double bond_damping_power(const BondStore& b) {
  double p = 0.0;
  if (b.damping_power.empty()) return p;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.active[i]) p += b.damping_power[i];
  return p;
}

double bond_energy(const ElementStore& s, const BondStore& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.active[i]) e += bond_result(s, b, i).energy;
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
    if (lever > 0.0)
      rocking = std::min(rocking, std::sqrt(it / (p.stiffness_shear * lever * lever)));
  }
  const double k = 1.0 + 2.93 * beta;
  return {{"bond stretch", stretch / k},
          {"bond shear", shear / k},
          {"bond bending", bend / k},
          {"bond twist", twist / k},
          {"bond shear rocking", rocking / k}};
}

}  // namespace fiberdem
