#include "fiber/bond_store.h"

#include <cstring>
#include <numeric>

#include "core/memory_bytes.h"

namespace fiberdem {

std::size_t BondStore::bond_count() const {
  return static_cast<std::size_t>(std::accumulate(active.begin(), active.end(), std::size_t{0}));
}

std::size_t BondStore::memory_bytes() const {
  return capacity_bytes(active) + capacity_bytes(param_index) + capacity_bytes(param_table) +
         capacity_bytes(rest_rotation) + capacity_bytes(axial_force) +
         capacity_bytes(damping_power);
}

namespace {

// Index of p in the table, appended if new. Equal to the bit (memcmp: BondParams is plain
// doubles), so every bond keeps exactly the constants it was given. Bonds come fiber by
// fiber, so the last entry is the likely match; otherwise a linear search (the table holds
// one entry per distinct element pair: a few for packings of a few fiber kinds; as_given
// fibers of many rest lengths make it long, and their set-up quadratic, still only once).
std::uint32_t table_entry(std::vector<BondParams>& table, const BondParams& p) {
  for (std::size_t k = table.size(); k-- > 0;)
    if (std::memcmp(&table[k], &p, sizeof p) == 0) return static_cast<std::uint32_t>(k);
  table.push_back(p);
  return static_cast<std::uint32_t>(table.size() - 1);
}

}  // namespace

BondStore make_bonds(const ElementStore& s, const BondMaterial& material,
                     const std::vector<std::uint8_t>& rest_straight) {
  const std::size_t n = s.size();
  BondStore b;
  b.active.assign(n, 0);
  b.param_index.assign(n, 0);
  b.param_table.clear();
  b.rest_rotation.assign(n, Quat::Identity());
  b.axial_force.assign(n, 0.0);
  auto reduced = [](double a, double c) { return a * c / (a + c); };
  for (std::size_t f = 0; f < s.fiber_count(); ++f) {
    const bool straight = rest_straight.empty() || rest_straight[f];
    for (std::size_t i = s.first[f]; i + 1 < s.first[f + 1]; ++i) {
      const std::size_t j = i + 1;
      const double rest_length =
          straight ? s.half_length[i] + s.half_length[j] : (s.position[j] - s.position[i]).norm();
      b.active[i] = 1;
      b.rest_rotation[i] =
          straight ? Quat::Identity() : Quat(s.orientation[i].conjugate() * s.orientation[j]);
      const BondParams p = make_bond_params(
          material, 0.5 * (s.radius[i] + s.radius[j]), rest_length, reduced(s.mass[i], s.mass[j]),
          reduced(s.inertia_transverse[i], s.inertia_transverse[j]),
          reduced(s.inertia_axial[i], s.inertia_axial[j]));
      b.param_index[i] = table_entry(b.param_table, p);
    }
  }
  return b;
}

}  // namespace fiberdem
