#include "contact/contact_pass.h"

#include <numeric>
#include "core/parallel.h"

namespace fiberdem {

void ContactPass::on_rebuild(const ElementStore& s, const NeighborList& list) {
  history_.remap(list, s);
  joint_slots_ = joint_neighbor_slots(s, list);
  joints_.on_rebuild(s, list, joint_slots_);
  const std::size_t n = list.pairs().size();
  geometry_.resize(n);
  swapped_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    swapped_[k] = s.id[list.pairs()[k].i] > s.id[list.pairs()[k].j] ? 1 : 0;
  active_.assign(n, 0);
  normal_force_.assign(n, 0.0);
  force_first_.assign(n, Vec3::Zero());
  torque_first_.assign(n, Vec3::Zero());
  torque_second_.assign(n, Vec3::Zero());
  axis_.resize(s.size());
  contacts_per_element_.assign(s.size(), 0);
}

void ContactPass::find_active(const ElementStore& s, const NeighborList& list) {
  const auto& pairs = list.pairs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(pairs.size());
  // Parameter of element e in slot m's geometry (s for body i of the evaluation, t for j).
  auto param_of = [&](std::uint32_t m, std::size_t e) {
    const std::size_t body_i = swapped_[m] ? pairs[m].j : pairs[m].i;
    return body_i == e ? geometry_[m].s : geometry_[m].t;
  };
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const ContactGeometry& g = geometry_[k];
    bool duplicate = false;
    if (g.touching) {
      // Joint slots are ordered {i lower, i upper, j lower, j upper} for pairs()[k].i/j.
      const std::size_t elems[2] = {pairs[k].i, pairs[k].j};
      for (int side = 0; side < 2 && !duplicate; ++side) {
        const std::size_t e = elems[side];
        const double p = param_of(static_cast<std::uint32_t>(k), e);
        for (int d = 0; d < 2 && !duplicate; ++d) {
          const int dir = d == 0 ? -1 : 1;
          if (!at_joint(s, e, p, dir)) continue;
          const std::uint32_t m = joint_slots_[k][2 * side + d];
          if (m == kNoSlot || !geometry_[m].touching) continue;
          const std::size_t f = dir > 0 ? e + 1 : e - 1;
          const bool neighbour_at_joint = at_joint(s, f, param_of(m, f), -dir);
          // Neighbour inside its element: it owns the contact. Both at the joint: the
          // lower element keeps it, so k is dropped when the neighbour is the lower one.
          duplicate = !neighbour_at_joint || dir < 0;
        }
      }
    }
    active_[k] = g.touching && !duplicate ? 1 : 0;
  }
}

void ContactPass::gather(ElementStore& s, const NeighborList& list) {
  const auto& pairs = list.pairs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t e = 0; e < n; ++e) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    std::uint32_t count = 0;
    for (std::size_t k = list.slot_begin(e); k < list.slot_begin(e + 1); ++k) {
      const std::uint32_t slot = list.slots()[k];
      if (!geometry_[slot].touching) continue;
      count += active_[slot];
      if (pairs[slot].i == static_cast<std::uint32_t>(e)) {
        f += force_first_[slot];
        t += torque_first_[slot];
      } else {
        f -= force_first_[slot];
        t += torque_second_[slot];
      }
    }
    s.force[e] += f;
    s.torque[e] += t;
    contacts_per_element_[e] = count;
  }
}

std::size_t ContactPass::active_count() const {
  return static_cast<std::size_t>(std::accumulate(active_.begin(), active_.end(), std::size_t{0}));
}

}  // namespace fiberdem
