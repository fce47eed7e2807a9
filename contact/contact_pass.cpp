#include "contact/contact_pass.h"

#include <numeric>
#include "core/parallel.h"

namespace fiberdem {

void ContactPass::on_rebuild(const ElementStore& s, const NeighborList& list) {
  history_.remap(list, s);
  joint_slots_ = joint_neighbor_slots(s, list);
  const std::size_t n = list.pairs().size();
  geometry_.resize(n);
  swapped_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    swapped_[k] = s.id[list.pairs()[k].i] > s.id[list.pairs()[k].j] ? 1 : 0;
  active_.assign(n, 0);
  share_.assign(n, 0.0);
  normal_force_.assign(n, 0.0);
  force_first_.assign(n, Vec3::Zero());
  torque_first_.assign(n, Vec3::Zero());
  torque_second_.assign(n, Vec3::Zero());
  new_state_.assign(n, PairState{});
  contacts_per_element_.assign(s.size(), 0);
}

void ContactPass::find_active(const ElementStore& s, const NeighborList& list) {
  const auto& pairs = list.pairs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(pairs.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const ContactGeometry& g = geometry_[k];
    double share = g.touching ? 1.0 : 0.0;
    // Joint slots are ordered {i lower, i upper, j lower, j upper} for pairs()[k].i/j; the
    // factors of the (up to four) joints of the two elements multiply.
    const std::size_t elems[2] = {pairs[k].i, pairs[k].j};
    for (int side = 0; side < 2 && share > 0.0; ++side)
      for (int d = 0; d < 2 && share > 0.0; ++d) {
        const std::uint32_t m = joint_slots_[k][2 * side + d];
        if (m == kNoSlot || !geometry_[m].touching) continue;
        const ContactGeometry& h = geometry_[m];
        share *= joint_share(s, elems[side], d == 0 ? -1 : 1, g.point, g.overlap, g.line_length,
                             h.point, h.overlap, h.line_length);
      }
    share_[k] = share;
    active_[k] = share > 0.0 ? 1 : 0;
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
      if (!active_[slot]) continue;
      ++count;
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
