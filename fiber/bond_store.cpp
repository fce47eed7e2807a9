#include "fiber/bond_store.h"

#include <numeric>

namespace fiberdem {

std::size_t BondStore::bond_count() const {
  return static_cast<std::size_t>(std::accumulate(active.begin(), active.end(), std::size_t{0}));
}

BondStore make_bonds(const ElementStore& s, const BondMaterial& material,
                     const std::vector<std::uint8_t>& rest_straight) {
  const std::size_t n = s.size();
  BondStore b;
  b.active.assign(n, 0);
  b.params.assign(n, BondParams{});
  b.rest_rotation.assign(n, Quat::Identity());
  b.force_on_lower.assign(n, Vec3::Zero());
  b.torque_on_lower.assign(n, Vec3::Zero());
  b.torque_on_upper.assign(n, Vec3::Zero());
  b.axial_force.assign(n, 0.0);
  b.energy.assign(n, 0.0);
  auto reduced = [](double a, double c) { return a * c / (a + c); };
  for (std::size_t f = 0; f < s.fiber_count(); ++f) {
    const bool straight = rest_straight.empty() || rest_straight[f];
    for (std::size_t i = s.first[f]; i + 1 < s.first[f + 1]; ++i) {
      const std::size_t j = i + 1;
      const double rest_length = straight ? s.half_length[i] + s.half_length[j]
                                          : (s.position[j] - s.position[i]).norm();
      b.active[i] = 1;
      b.rest_rotation[i] =
          straight ? Quat::Identity() : Quat(s.orientation[i].conjugate() * s.orientation[j]);
      b.params[i] = make_bond_params(
          material, 0.5 * (s.radius[i] + s.radius[j]), rest_length, reduced(s.mass[i], s.mass[j]),
          reduced(s.inertia_transverse[i], s.inertia_transverse[j]),
          reduced(s.inertia_axial[i], s.inertia_axial[j]));
    }
  }
  return b;
}

}  // namespace fiberdem
