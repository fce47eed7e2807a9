#include "drivers/measurements.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "contact/pair_history.h"
#include "core/element_order.h"

namespace fiberdem {

double solid_volume(const ElementStore& s) {
  // Fiber by fiber in the set-up order (stable ids), so the sum is the same whatever
  // reorderings the store has seen (a run continued from a checkpoint asks again).
  const double pi = std::numbers::pi;
  const std::vector<std::uint32_t> order = id_order(s);
  double v = 0.0, axis = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    axis += 2.0 * s.half_length[i];
    if (k + 1 < order.size() && s.fiber[order[k + 1]] == s.fiber[i]) continue;
    const double r = s.radius[i];  // one diameter a fiber
    v += pi * r * r * axis + 4.0 / 3.0 * pi * r * r * r;
    axis = 0.0;
  }
  return v;
}

double total_mass(const ElementStore& s) {
  double m = 0.0;
  for (const std::uint32_t i : id_order(s))  // set-up order, as solid_volume
    m += s.mass[i];
  return m;
}

std::size_t interfiber_contacts(const Simulation& sim) {
  const auto& pairs = sim.neighbors().pairs();
  const auto& fiber = sim.elements().fiber;
  std::size_t n = 0;
  for (const PairResult& r : sim.contacts().touching())
    if (r.active && fiber[pairs[r.slot].i] != fiber[pairs[r.slot].j]) ++n;
  return n;
}

double coordination(const Simulation& sim) {
  const std::size_t n = sim.elements().size();
  return n ? 2.0 * static_cast<double>(interfiber_contacts(sim)) / static_cast<double>(n) : 0.0;
}

double unbalanced_force_ratio(const Simulation& sim) {
  const ElementStore& s = sim.elements();
  double net = 0.0;
  std::size_t free = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.fixed[i]) continue;
    net += s.force[i].norm();
    ++free;
  }
  double contact = 0.0;
  std::size_t contacts = 0;
  for (const PairResult& r : sim.contacts().touching())  // evaluation order (fixed)
    if (r.active) {
      contact += r.force_on_first.norm();
      ++contacts;
    }
  for (double fn : sim.wall_contacts().normal_forces()) {
    contact += fn;
    ++contacts;
  }
  if (contacts == 0 || free == 0 || contact == 0.0) return 0.0;
  return (net / static_cast<double>(free)) / (contact / static_cast<double>(contacts));
}

Eigen::Matrix3d fabric_tensor(const Simulation& sim) {
  Eigen::Matrix3d phi = Eigen::Matrix3d::Zero();
  std::size_t n = 0;
  for (const PairResult& r : sim.contacts().touching())  // evaluation order (fixed)
    if (r.active) {
      const Vec3 normal =
          sim.contacts().slot_geometry(sim.elements(), sim.neighbors(), r.slot).normal;
      phi += normal * normal.transpose();
      ++n;
    }
  return n ? Eigen::Matrix3d(phi / static_cast<double>(n)) : phi;
}

std::vector<double> contact_normal_forces(const Simulation& sim) {
  // Sorted by the pair's stable ids, so the file does not depend on the slot order (which
  // follows the store's reorderings).
  std::vector<std::pair<PairKey, double>> keyed;
  const auto& pairs = sim.neighbors().pairs();
  for (const PairResult& r : sim.contacts().touching())
    if (r.active)
      keyed.emplace_back(pair_key(sim.elements(), pairs[r.slot].i, pairs[r.slot].j),
                         r.normal_force);
  std::sort(keyed.begin(), keyed.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> out;
  out.reserve(keyed.size());
  for (const auto& entry : keyed)
    out.push_back(entry.second);
  return out;
}

std::vector<double> normalized_bond_forces(const Simulation& sim) {
  const ElementStore& s = sim.elements();
  const BondStore& b = sim.bonds();
  const double e = sim.config().material.youngs_modulus;
  std::vector<double> out;
  // Bonds by the id of their lower element (the set-up order, whatever the reorderings).
  for (std::uint32_t i : id_order(s)) {
    if (!b.active[i]) continue;
    const double r = 0.5 * (s.radius[i] + s.radius[i + 1]);
    out.push_back(b.axial_force[i] / (e * std::numbers::pi * r * r));
  }
  return out;
}

std::vector<double> fiber_polyline_points(const ElementStore& s) {
  std::vector<double> out;
  out.reserve(3 * (s.size() + s.fiber_count()));
  auto push = [&](const Vec3& p) { out.insert(out.end(), {p.x(), p.y(), p.z()}); };
  // Fibers in set-up order: by the id of their first element (whole fibers move).
  std::vector<std::size_t> fibers(s.fiber_count());
  for (std::size_t f = 0; f < fibers.size(); ++f)
    fibers[f] = f;
  std::sort(fibers.begin(), fibers.end(),
            [&](std::size_t a, std::size_t b) { return s.id[s.first[a]] < s.id[s.first[b]]; });
  for (std::size_t f : fibers) {
    const std::size_t first = s.first[f], last = s.first[f + 1];
    auto end_point = [&](std::size_t i, double sign) {
      return Vec3(s.position[i] + sign * s.half_length[i] * body_axis(s.orientation[i]));
    };
    push(end_point(first, -1.0));
    for (std::size_t i = first; i + 1 < last; ++i)
      push(0.5 * (end_point(i, 1.0) + end_point(i + 1, -1.0)));
    push(end_point(last - 1, 1.0));
  }
  return out;
}

}  // namespace fiberdem
